regolith_module(regolith_slam_backend DEPS regolith_slam_common Ceres::ceres)

regolith_module(regolith_slam_vio DEPS regolith_slam_frontend Ceres::ceres)

regolith_module(regolith_slam_common DEPS Eigen3::Eigen ${OpenCV_LIBS} SYSTEM_INCLUDES ${OpenCV_INCLUDE_DIRS})

regolith_module(regolith_slam_frontend DEPS regolith_slam_common ${PCL_LIBRARIES} Ceres::ceres TBB::tbb
                SYSTEM_INCLUDES ${PCL_INCLUDE_DIRS})
add_subdirectory(vio)

# The SLAM core: Eigen, OpenCV, PCL, Ceres only. Never terrain/, sim/ or scenarios/.
add_subdirectory(common)
add_subdirectory(io)
add_subdirectory(frontend)
add_subdirectory(submap)
add_subdirectory(backend)
add_subdirectory(loop)
add_subdirectory(metrics)
add_subdirectory(pipeline)

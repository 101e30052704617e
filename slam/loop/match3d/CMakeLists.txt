# The 3D-structure loop matcher (paper §IV-A): PCL features, FLANN, Hough3D, ICP.
regolith_module(regolith_slam_match3d DEPS regolith_slam_loop ${PCL_LIBRARIES} SYSTEM_INCLUDES ${PCL_INCLUDE_DIRS})

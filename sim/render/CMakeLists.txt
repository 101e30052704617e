regolith_module(regolith_sim_render DEPS regolith_terrain embree TBB::tbb ${OpenCV_LIBS} OpenEXR::OpenEXR
                SYSTEM_INCLUDES ${OpenCV_INCLUDE_DIRS})

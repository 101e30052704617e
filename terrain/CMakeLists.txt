regolith_module(regolith_terrain DEPS Eigen3::Eigen OpenEXR::OpenEXR TBB::tbb)

# Keyframe loop matching, paper §IV-B (issue 8): BoW selection, ORB matching, P3P-RANSAC, depth
# coherence, Ceres refinement, gravity check. The default vocabulary ships in data/vocabulary/.
regolith_module(regolith_slam_matchkf DEPS regolith_slam_loop regolith_slam_bow Ceres::ceres)
target_compile_definitions(regolith_slam_matchkf PRIVATE
  REGOLITH_DEFAULT_VOCABULARY="${PROJECT_SOURCE_DIR}/data/vocabulary/regolith_orb_k10_l4.bin")

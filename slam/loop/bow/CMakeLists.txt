# DBoW2-style bag of words over 256-bit ORB: vocabulary, trainer, formats, database (issue 8).
regolith_module(regolith_slam_bow DEPS regolith_slam_common)

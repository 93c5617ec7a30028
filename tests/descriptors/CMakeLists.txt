# Tests for src/descriptors/ (one file per unit); synthetic_motion.h builds motions in code.
iat_add_tests(descriptors
  SOURCES
    finite_differences_test.cpp
    windows_test.cpp
    efforts_test.cpp
    lowpass_test.cpp
    calibration_test.cpp
    analysis_test.cpp
    plot_test.cpp
  DEPS iamatree::descriptors)
# A travelling dummy root above the hips is not a body joint (BVH files, so also motion).
iat_add_tests(descriptors_bvh_root
  SOURCES dummy_root_test.cpp
  DEPS iamatree::descriptors iamatree::motion)

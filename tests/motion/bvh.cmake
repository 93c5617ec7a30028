# BVH part of the motion module: reader, FK, roles, resampling, CoM, real-capture invariants.
iat_add_tests(motion_bvh
  SOURCES
    bvh_reader_test.cpp
    bvh_fk_test.cpp
    bvh_role_map_test.cpp
    bvh_real_captures_test.cpp
    resample_test.cpp
    center_of_mass_test.cpp
  DEPS iamatree::motion)
target_compile_definitions(iat_motion_bvh_tests PRIVATE IAT_BVH_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/bvh")

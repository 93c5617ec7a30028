# Demo performer + BVH writer (suite motion_synth); the CLI cases run the real binary.
iat_add_tests(motion_synth
  SOURCES synth_test.cpp bvh_writer_test.cpp
  DEPS iamatree::motion iamatree::core)
add_dependencies(iat_motion_synth_tests iamatree)

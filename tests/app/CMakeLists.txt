# CLI tests: run the real binary (test_support run_cli). One suite per area.
iat_add_tests(app
  SOURCES main_test.cpp
  DEPS iamatree::core)
add_dependencies(iat_app_tests iamatree)
include(motion.cmake OPTIONAL)
include(descriptors.cmake OPTIONAL)
include(sim.cmake OPTIONAL)
include(color.cmake OPTIONAL)
include(render.cmake OPTIONAL)
include(farm.cmake OPTIONAL)

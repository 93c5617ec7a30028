# The study kit: statistics, design and orders, answers and the server (in-process, on a free
# loopback port), the analysis; CLI tests of `study make|serve|analyze`; the browser test.
iat_add_tests(study
  SOURCES stats_test.cpp design_test.cpp server_test.cpp analysis_test.cpp
  DEPS iamatree::study iamatree::core)
target_link_libraries(iat_study_tests PRIVATE PkgConfig::CPPHTTPLIB)  # the tests' HTTP client
# CLI tests of `iamatree study make|serve|analyze` (the real binary; the server as a process
# that is killed with SIGKILL mid-study and stopped with SIGTERM).
iat_add_tests(study_cli
  SOURCES study_cli_test.cpp
  DEPS iamatree::study iamatree::core)
target_link_libraries(iat_study_cli_tests PRIVATE PkgConfig::CPPHTTPLIB)
add_dependencies(iat_study_cli_tests iamatree)
target_compile_definitions(iat_study_cli_tests PRIVATE IAT_STUDY_TEST_BINARY="$<TARGET_FILE:iamatree>")
include(${CMAKE_CURRENT_SOURCE_DIR}/browser/browser.cmake)

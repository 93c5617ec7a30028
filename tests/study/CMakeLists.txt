# The study kit: statistics, design and orders, answers and the server (in-process, on a free
# loopback port), the analysis; CLI tests of `study make|serve|analyze`; the browser test.
iat_add_tests(study
  SOURCES stats_test.cpp design_test.cpp server_test.cpp analysis_test.cpp
  DEPS iamatree::study iamatree::core)
target_link_libraries(iat_study_tests PRIVATE PkgConfig::CPPHTTPLIB)  # the tests' HTTP client
include(cli.cmake OPTIONAL)
include(browser/browser.cmake OPTIONAL)

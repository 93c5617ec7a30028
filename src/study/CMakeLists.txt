# Perception study kit: study files, stimuli and orders, the rating page, the answer server
# (cpp-httplib from Debian's libcpp-httplib-dev: the header in its split form plus
# libcpp-httplib.so, found through pkg-config so the TLS/zlib/brotli defines match the library),
# the statistics and the report. Knows nothing of motion, simulation or rendering: stimuli are
# made by running this binary's own `render` and `clip` subcommands.
find_package(Threads REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # tests use it too
iat_add_module(study
  SOURCES study_file.cpp design.cpp answers.cpp server.cpp stats.cpp analysis.cpp
          plot_charts.cpp process.cpp make_study.cpp
  DEPS iamatree::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::CPPHTTPLIB Threads::Threads)
include(page.cmake)

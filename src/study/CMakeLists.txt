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
# The rating page (page/index.html, study.js, study.css) compiled into iat_study, the way
# src/scene/CMakeLists.txt embeds materials, so `study make` writes it into DIR from anywhere.
set(_iat_page_files index.html study.js study.css)
set(_iat_page_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_page.cpp)
list(TRANSFORM _iat_page_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/page/)
iat_embed_files(OUTPUT ${_iat_page_cpp} NAMESPACE iamatree::study HEADER study/embedded_page.h
  FUNCTION embedded_page_files TYPE EmbeddedPageFile TAG iat_page FILES ${_iat_page_files})
target_sources(iat_study PRIVATE ${_iat_page_cpp})

execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE IAT_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT IAT_GIT_REVISION)
  set(IAT_GIT_REVISION "unknown")
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

# One file per subcommand (cmd_<name>.cpp); helpers of a command add themselves in the
# area's .cmake file below with target_sources(iamatree PRIVATE ...).
add_executable(iamatree
  main.cpp
  cmd_info.cpp
  cmd_synth.cpp
  cmd_analyze.cpp
  cmd_calibrate.cpp
  cmd_simulate.cpp
  cmd_render.cpp
  cmd_export.cpp
  cmd_color.cpp
  cmd_palette.cpp
  info_c3d.cpp)
target_include_directories(iamatree PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(iamatree PRIVATE
  iamatree::pipeline iamatree::render_path iamatree::image iamatree::scene iamatree::sim
  iamatree::mapping iamatree::descriptors iamatree::color iamatree::motion iamatree::core
  CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb OpenImageIO::OpenImageIO iat_warnings)
set_target_properties(iamatree PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
include(motion.cmake OPTIONAL)
include(descriptors.cmake OPTIONAL)
include(sim.cmake OPTIONAL)
include(color.cmake OPTIONAL)
include(render.cmake OPTIONAL)

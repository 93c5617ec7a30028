# version.h names the git revision at BUILD time (a configure-time value went stale with every
# commit); cmake/GitRevision.cmake rewrites it only when the revision changes.
set(IAT_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h)
add_custom_target(iat_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
          -DOUTPUT=${IAT_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${IAT_VERSION_HEADER}
  COMMENT "git revision -> version.h" VERBATIM)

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
add_dependencies(iamatree iat_version)
include(motion.cmake OPTIONAL)
include(descriptors.cmake OPTIONAL)
include(sim.cmake OPTIONAL)
include(color.cmake OPTIONAL)
include(render.cmake OPTIONAL)
include(farm.cmake OPTIONAL)

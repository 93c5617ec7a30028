# version.h names the git revision at BUILD time (a configure-time value went stale with every
# commit); cmake/GitRevision.cmake rewrites it only when the revision changes.
set(IAT_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h)
add_custom_target(iat_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
          -DOUTPUT=${IAT_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${IAT_VERSION_HEADER}
  COMMENT "git revision -> version.h" VERBATIM)

# The `iamatree` CLI: one file per subcommand (cmd_<name>.cpp), then the helpers they share.
add_executable(iamatree
  main.cpp
  cmd_info.cpp
  cmd_synth.cpp
  cmd_analyze.cpp
  plot_cli.cpp
  cmd_figure.cpp
  figure_file.cpp
  cmd_calibrate.cpp
  cmd_simulate.cpp
  cmd_render.cpp
  cmd_export.cpp
  cmd_color.cpp
  cmd_palette.cpp
  # info: C3D details
  info_c3d.cpp
  # analyze, calibrate, info: loading and analysis options
  descriptor_cli.cpp
  # render: plan, one frame, run statistics; progress; the default scene
  render_plan.cpp
  figure_options.cpp
  cost_limits.cpp  # film and leaf estimates, checked before simulating
  render_frame.cpp
  render_stats.cpp
  frame_status.cpp    # render --skip-existing and check: is a frame whole and current?
  frame_claim.cpp     # render --claim: one worker per frame
  frame_renderer.cpp  # path tracer or raster, one face for the frame loop
  progress.cpp
  render_common.cpp
  # compare: metrics per domain, conditions, scene mode, the render subprocess
  cmd_compare.cpp
  compare_metrics.cpp
  compare_conditions.cpp
  compare_scene.cpp
  subprocess.cpp
  # study make|serve|analyze (the perception study kit, src/study/)
  cmd_study.cpp
  # clip (ffmpeg) and farm (Slurm job sets); render's farm side: chunks, worker threads
  cmd_clip.cpp
  cmd_check.cpp
  cmd_farm.cpp
  farm_slurm.cpp
  render_chunk.cpp
  worker_threads.cpp)
target_include_directories(iamatree PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(iamatree PRIVATE
  iamatree::pipeline iamatree::render_path iamatree::render_raster iamatree::export iamatree::image iamatree::scene
  iamatree::sim iamatree::mapping iamatree::descriptors iamatree::color iamatree::motion
  iamatree::core iamatree::study iamatree::video CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb iat_warnings)
set_target_properties(iamatree PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(iamatree iat_version)
# The default scene (scenes/figure1.toml) is found in the source tree the binary was built from.
set_property(SOURCE render_common.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

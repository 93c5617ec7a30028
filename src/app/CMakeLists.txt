# version.h names the git revision at BUILD time (a configure-time value went stale with every
# commit); cmake/GitRevision.cmake rewrites it only when the revision changes.
set(IAT_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h)
add_custom_target(iat_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
          -DOUTPUT=${IAT_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${IAT_VERSION_HEADER}
  COMMENT "git revision -> version.h" VERBATIM)

# Two executables, one command (docs/ARCHITECTURE.md): `iamatree`, which users run, holds the
# commands that need no image or render stack (front_main.cpp: --version, info, synth, color)
# and execs `iamatree-render`, beside it, for everything else;
# `iamatree-render` holds every command. The light commands are compiled once, here:
add_library(iat_cli_front STATIC
  cli_app.cpp  # the top-level app, global options, errors -> exit status
  cmd_info.cpp
  cmd_synth.cpp
  cmd_color.cpp
  # info: C3D details
  info_c3d.cpp
  # info (and analyze, calibrate): loading and analysis options
  descriptor_cli.cpp)
target_include_directories(iat_cli_front PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(iat_cli_front PUBLIC
  iamatree::descriptors iamatree::color iamatree::motion iamatree::core CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE iat_warnings)
add_dependencies(iat_cli_front iat_version)

# The `iamatree` CLI in full: one file per subcommand (cmd_<name>.cpp), then the helpers they
# share. A new command goes here (and into main.cpp).
add_executable(iamatree-render
  main.cpp
  # analyze and calibrate read scenes and calibration sets (scene/, pipeline/): not in the front
  cmd_analyze.cpp
  plot_cli.cpp
  cmd_calibrate.cpp
  # figure: the paper's Figures 11-13 (two panels at their performers' moments)
  cmd_figure.cpp
  figure_file.cpp
  cmd_simulate.cpp
  cmd_render.cpp
  cmd_export.cpp
  cmd_palette.cpp
  # render: plan, one frame, run statistics; progress; the default scene
  render_plan.cpp
  figure_options.cpp
  print_size.cpp  # render --size and analyze --plot-size
  cost_limits.cpp  # film and leaf estimates, checked before simulating
  render_frame.cpp
  render_stats.cpp
  frame_status.cpp    # render --skip-existing and check: is a frame whole and current?
  frame_claim.cpp     # render --claim: one worker per frame
  claim_file.cpp      # render --claim: atomic claim files, exact removal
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
target_include_directories(iamatree-render PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(iamatree-render PRIVATE iat_cli_front
  iamatree::pipeline iamatree::render_path iamatree::render_raster iamatree::export iamatree::image iamatree::scene
  iamatree::sim iamatree::mapping iamatree::descriptors iamatree::color iamatree::motion
  iamatree::core iamatree::study iamatree::video CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb iat_warnings)
set_target_properties(iamatree-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# The default scene (scenes/figure1.toml) is found in the source tree the binary was built from.
set_property(SOURCE render_common.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

# The front: building `iamatree` builds both (it is useless without iamatree-render beside it).
add_executable(iamatree front_main.cpp)
target_link_libraries(iamatree PRIVATE iat_cli_front iat_warnings)
set_target_properties(iamatree PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(iamatree iamatree-render)

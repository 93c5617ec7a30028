# Google Benchmark programs; figures go to docs/PERFORMANCE.md with the command that made them.
function(iat_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark benchmark::benchmark_main iat_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

iat_add_bench(bench_core SOURCES core_bench.cpp DEPS iamatree::core)
# Motion benchmarks: BVH load + FK of a generated 6000-frame, 22-joint capture.
iat_add_bench(bench_motion SOURCES motion_bench.cpp DEPS iamatree::motion)
# All descriptors on a 6000-frame, 22-joint synthetic capture at 200 Hz (goal < 5 ms, one core).
iat_add_bench(bench_descriptors SOURCES descriptors_bench.cpp DEPS iamatree::descriptors)
target_include_directories(bench_descriptors PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Simulation benchmark: 30 s of one tree (6000 steps, three emitters at the default rates).
iat_add_bench(bench_sim SOURCES sim_bench.cpp DEPS iamatree::sim)
# Path tracer benchmarks (docs/PERFORMANCE.md, "Path tracer").
iat_add_bench(bench_render SOURCES render_bench.cpp
  DEPS iamatree::render_path iamatree::image iamatree::scene embree)
# The anchor against Embree's pathtracer tutorial: reuses the `iamatree export` Embree XML code.
add_executable(render_anchor render_anchor.cpp)
target_include_directories(render_anchor PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(render_anchor PRIVATE iamatree::render_path iamatree::export iamatree::image
  iamatree::scene nlohmann_json::nlohmann_json iat_warnings)
set_target_properties(render_anchor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Raster renderer: a figure1.toml frame at 1280×720, 4× MSAA, llvmpipe (docs/PERFORMANCE.md).
iat_add_bench(bench_raster SOURCES raster_bench.cpp
  DEPS iamatree::render_raster iamatree::pipeline iamatree::image iamatree::scene)
target_compile_definitions(bench_raster PRIVATE IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# Colour benchmarks (docs/PERFORMANCE.md ## color).
iat_add_bench(bench_color SOURCES color_bench.cpp DEPS iamatree::color)
# bench/noise_at_equal_time.sh and bench/cycles_anchor.sh (docs/PERFORMANCE.md, "Noise at equal
# time"): the anchor frame at any spp/seed, and an image RMSE tool.
add_executable(anchor_spp anchor_spp.cpp)
target_include_directories(anchor_spp PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(anchor_spp PRIVATE iamatree::render_path iamatree::image iamatree::scene iat_warnings)
add_executable(image_rmse image_rmse.cpp)
target_include_directories(image_rmse PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(image_rmse PRIVATE iamatree::image iat_warnings)
set_target_properties(anchor_spp image_rmse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Image metrics of `iamatree compare` (docs/PERFORMANCE.md ## compare).
iat_add_bench(bench_compare SOURCES compare_bench.cpp DEPS iamatree::image)
# bench/scale/run.sh: what a cache holds, its version-2 size, the cost of reading one frame.
add_executable(cache_stats cache_stats.cpp)
target_include_directories(cache_stats PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cache_stats PRIVATE iamatree::sim iat_warnings)
set_target_properties(cache_stats PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# The traversal ceiling of the anchor frame: the renderer's Embree scene and camera rays, paths
# with no shading (docs/PERFORMANCE.md, "Where the time goes").
add_executable(traversal_ceiling traversal_ceiling.cpp)
target_include_directories(traversal_ceiling PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(traversal_ceiling PRIVATE iamatree::render_path iamatree::scene embree TBB::tbb iat_warnings)
set_target_properties(traversal_ceiling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

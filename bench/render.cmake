# Path tracer benchmarks (docs/PERFORMANCE.md, "Path tracer").
iat_add_bench(bench_render SOURCES render_bench.cpp
  DEPS iamatree::render_path iamatree::image iamatree::scene embree)
# The anchor against Embree's pathtracer tutorial: reuses the `iamatree export` Embree XML code.
add_executable(render_anchor render_anchor.cpp ${PROJECT_SOURCE_DIR}/src/app/exporters.cpp)
target_include_directories(render_anchor PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(render_anchor PRIVATE iamatree::render_path iamatree::image iamatree::scene
  nlohmann_json::nlohmann_json iat_warnings)
set_target_properties(render_anchor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Raster renderer: a figure1.toml frame at 1280×720, 4× MSAA, llvmpipe (docs/PERFORMANCE.md).
iat_add_bench(bench_raster SOURCES raster_bench.cpp
  DEPS iamatree::render_raster iamatree::pipeline iamatree::image iamatree::scene)
target_compile_definitions(bench_raster PRIVATE IAT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")

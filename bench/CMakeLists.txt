# Google Benchmark programs; figures go to docs/PERFORMANCE.md with the command that made them.
function(iat_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark benchmark::benchmark_main iat_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

iat_add_bench(bench_core SOURCES core_bench.cpp DEPS iamatree::core)
# One file per area, each adding its own benchmark programs:
include(motion.cmake OPTIONAL)
include(descriptors.cmake OPTIONAL)
include(sim.cmake OPTIONAL)
include(render.cmake OPTIONAL)
include(color.cmake OPTIONAL)
include(noise_at_equal_time.cmake OPTIONAL)
include(compare.cmake OPTIONAL)

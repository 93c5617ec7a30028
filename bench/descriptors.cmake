# All descriptors on a 6000-frame, 22-joint synthetic capture at 200 Hz (goal < 5 ms, one core).
iat_add_bench(bench_descriptors SOURCES descriptors_bench.cpp DEPS iamatree::descriptors)
target_include_directories(bench_descriptors PRIVATE ${PROJECT_SOURCE_DIR}/tests)

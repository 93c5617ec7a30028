# Image metrics of `iamatree compare` (docs/PERFORMANCE.md ## compare).
iat_add_bench(bench_compare SOURCES compare_bench.cpp DEPS iamatree::image)

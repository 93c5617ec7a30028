# Colour benchmarks (docs/PERFORMANCE.md ## color).
iat_add_bench(bench_color SOURCES color_bench.cpp DEPS iamatree::color)

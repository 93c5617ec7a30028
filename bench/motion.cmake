# Motion benchmarks: BVH load + FK of a generated 6000-frame, 22-joint capture.
iat_add_bench(bench_motion SOURCES motion_bench.cpp DEPS iamatree::motion)

# Simulation benchmark: 30 s of one tree (6000 steps, three emitters at the default rates).
iat_add_bench(bench_sim SOURCES sim_bench.cpp DEPS iamatree::sim)

# Tests for src/sim/ (one file per unit). Add: iat_add_tests(sim SOURCES ... DEPS iamatree::sim)

# Tests for src/scene/ (one file per unit). Add: iat_add_tests(scene SOURCES ... DEPS iamatree::scene)

# Tests for src/mapping/ (one file per unit). Add: iat_add_tests(mapping SOURCES ... DEPS iamatree::mapping)

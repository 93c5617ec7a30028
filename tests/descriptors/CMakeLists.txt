# Tests for src/descriptors/ (one file per unit). Add: iat_add_tests(descriptors SOURCES ... DEPS iamatree::descriptors)

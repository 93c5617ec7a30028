# Tests for src/image/ (one file per unit). Add: iat_add_tests(image SOURCES ... DEPS iamatree::image)

# Tests for src/color/ (one file per unit). Add: iat_add_tests(color SOURCES ... DEPS iamatree::color)

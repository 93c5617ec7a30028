# Tests for src/motion/ (one file per unit). Add: iat_add_tests(motion SOURCES ... DEPS iamatree::motion)

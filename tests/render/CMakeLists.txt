# Tests for src/render/ (one file per unit). Add: iat_add_tests(render SOURCES ... DEPS iamatree::render)

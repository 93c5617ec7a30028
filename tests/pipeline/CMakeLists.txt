# Tests for src/pipeline/ (one file per unit). Add: iat_add_tests(pipeline SOURCES ... DEPS iamatree::pipeline)

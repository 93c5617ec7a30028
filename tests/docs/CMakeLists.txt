# Suite docs: the docs list every value of the closed vocabularies users type (scene keys, CLI
# flags, mapping parameters), read from this source tree's docs/.
iat_add_tests(docs
  SOURCES vocabulary_docs_test.cpp
  DEPS iamatree::scene iamatree::image iamatree::descriptors iamatree::mapping iamatree::motion
       iamatree::pipeline)
target_compile_definitions(iat_docs_tests PRIVATE IAT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

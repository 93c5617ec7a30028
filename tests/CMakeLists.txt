# Shared helpers for all suites: locating ../shared (tests skip when it is absent), running the
# iamatree binary, temporary directories inside the build tree.
add_library(iat_test_support STATIC support/test_support.cpp)
target_include_directories(iat_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(iat_test_support PUBLIC GTest::gtest iamatree::core)
target_compile_definitions(iat_test_support PRIVATE
  IAT_TEST_TMP_ROOT="${PROJECT_BINARY_DIR}/test-tmp"
  IAT_DEFAULT_SHARED_DIR="${IAT_SHARED_DIR}"
  IAT_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IAT_DEFAULT_BINARY="$<TARGET_FILE:iamatree>")

# One suite per module, mirroring src/.
add_subdirectory(core)
add_subdirectory(motion)
add_subdirectory(descriptors)
add_subdirectory(mapping)
add_subdirectory(sim)
add_subdirectory(color)
add_subdirectory(scene)
add_subdirectory(pipeline)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(study)
add_subdirectory(app)
add_subdirectory(farm)
add_subdirectory(docs)

# Tests for src/image/ (one file per unit). OIIO is used to read the written files back.
iat_add_tests(image
  SOURCES exr_writer_test.cpp filter_test.cpp view_transform_test.cpp metrics_test.cpp
          rgb_image_io_test.cpp figure_output_test.cpp ocio_view_test.cpp
  DEPS iamatree::image OpenImageIO::OpenImageIO)

# SSIM against the npm package ssim.js: a fixture installs it into the build tree (or says why it
# could not; the test then skips), so the test runs after it even under ctest -j.
set(IAT_SSIM_JS_DIR ${CMAKE_CURRENT_BINARY_DIR}/ssim-js)
add_test(NAME image.ssim_js_install
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/metrics/install-ssim-js.sh ${IAT_SSIM_JS_DIR})
set_tests_properties(image.ssim_js_install PROPERTIES FIXTURES_SETUP iat_ssim_js TIMEOUT 400)
add_executable(iat_image_ssim_reference_tests ssim_reference_test.cpp)
target_include_directories(iat_image_ssim_reference_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(iat_image_ssim_reference_tests PRIVATE iamatree::image iat_test_support GTest::gtest_main iat_warnings)
target_compile_definitions(iat_image_ssim_reference_tests PRIVATE IAT_SSIM_JS_DIR="${IAT_SSIM_JS_DIR}")
gtest_discover_tests(iat_image_ssim_reference_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "image."
  PROPERTIES FIXTURES_REQUIRED iat_ssim_js)

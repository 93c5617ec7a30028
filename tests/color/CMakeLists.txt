# Tests for src/color/ (one file per unit).
iat_add_tests(color
  SOURCES
    munsell_spec_test.cpp
    munsell_data_test.cpp
    munsell_convert_test.cpp
    cie_test.cpp
    value_y_test.cpp
    gamut_test.cpp
    leaf_palette_test.cpp
  DEPS iamatree::color)
target_compile_definitions(iat_color_tests PRIVATE
  IAT_COLOR_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  IAT_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")

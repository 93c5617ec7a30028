# Table 1 as data: mapping files (TOML) -> Controls time series.
iat_add_module(mapping
  SOURCES mapping.cpp controls.cpp
  DEPS iamatree::descriptors iamatree::core)

# Embed scenes/mappings/table1.toml so the default mapping works from any directory.
set(IAT_TABLE1_FILE ${PROJECT_SOURCE_DIR}/scenes/mappings/table1.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${IAT_TABLE1_FILE})
file(READ ${IAT_TABLE1_FILE} IAT_TABLE1_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/mapping/table1_embedded.inc
     CONTENT "R\"IATMAP(${IAT_TABLE1_TEXT})IATMAP\"\n" @ONLY)
target_include_directories(iat_mapping PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

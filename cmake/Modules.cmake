# iat_add_module(NAME SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# One static library per module of docs/ARCHITECTURE.md; DEPS lists the only modules (and
# third-party targets) it may use, so an include across a forbidden edge fails to link.
function(iat_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT M_SOURCES)  # header-only so far; parts may add sources with target_sources()
    set(M_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/iat_${name}_empty.cpp)
    file(WRITE ${M_SOURCES} "// no sources yet\n")
  endif()
  add_library(iat_${name} STATIC ${M_SOURCES})
  target_include_directories(iat_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(iat_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS} iat_warnings)
  add_library(iamatree::${name} ALIAS iat_${name})
endfunction()

# iat_add_tests(MODULE SOURCES ... [DEPS ...]): one GoogleTest executable per module,
# iat_<module>_tests, registered with CTest so `ctest -R <module>` works.
function(iat_add_tests module)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  set(exe iat_${module}_tests)
  add_executable(${exe} ${T_SOURCES})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${exe} PRIVATE ${T_DEPS} iat_test_support GTest::gtest_main GTest::gmock iat_warnings)
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${module}.")
endfunction()

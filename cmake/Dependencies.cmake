# Every dependency is a Debian 12 package (see .ci/install-deps).
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  add_library(CLI11::CLI11 INTERFACE IMPORTED) # header-only, /usr/include/CLI
endif()

if(IAT_FUZZ)
  return() # the fuzz build needs only the readers
endif()

find_package(TBB CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12 bug: OpenImageIOTargets.cmake lists /usr/include/opencv4, which exists only with
# libopencv-dev; CMake then refuses to generate. Strip that path (found with OIIO 2.4.7 on Debian 12).
foreach(_p INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_inc OpenImageIO::OpenImageIO ${_p})
  if(_inc)
    list(FILTER _inc EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_p} "${_inc}")
  endif()
endforeach()
if(IAT_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
endif()
if(IAT_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()

cmake_minimum_required(VERSION 3.25)
project(iamatree VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Motion capture to expressive, path-traced trees (Larboulette & Gibet, MOCO'16)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IAT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(IAT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(IAT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(IAT_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
# Fuzz-only build (clang): core + motion readers + libFuzzer targets, nothing else.
option(IAT_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Modules.cmake)

# Where tests find the read-only shared data (real captures, colour vectors). Absent => tests skip.
set(IAT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared read-only test data")

if(IAT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(src)
if(IAT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
if(IAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(IAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

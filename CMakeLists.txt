cmake_minimum_required(VERSION 3.20)
project(ibdem VERSION 0.1.0 LANGUAGES CXX)

# ibdem: resolved CFD-DEM of grains in pipes. One library per module (src/<module>),
# dependencies one way: core <- geometry <- {dem, grid <- fluid}; io, app on top.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(IBDEM_SANITIZE "Build with address + undefined sanitizers" OFF)
option(IBDEM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(IBDEM_BENCH "Build the benchmarks" ON)
option(IBDEM_NATIVE "Tune for the build machine (-march=native)" OFF)

find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)

add_library(ibdem_warnings INTERFACE)
target_compile_options(ibdem_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas)
# g++ 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ibdem_warnings INTERFACE -Wno-restrict)
endif()
if(IBDEM_NATIVE)
  target_compile_options(ibdem_warnings INTERFACE -march=native)
endif()
if(IBDEM_FUZZ)
  # Every library instrumented for libFuzzer's coverage and checked by the sanitizers (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IBDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version string (ibdem::version(), core/version.hpp) is written at build time by
# cmake/write_version.cmake.

include(cmake/IbdemModule.cmake)
add_subdirectory(src)
enable_testing()
add_subdirectory(tests)
if(IBDEM_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
if(IBDEM_FUZZ)
  add_subdirectory(fuzz)
endif()

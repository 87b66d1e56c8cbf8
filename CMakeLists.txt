cmake_minimum_required(VERSION 3.25)
project(naoxcs VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "On-line XCS learning of where a robot head should look")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NAOXCS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAOXCS_BUILD_TESTS "Build the tests" ON)
option(NAOXCS_BUILD_BENCH "Build the benchmarks" ON)
option(NAOXCS_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)
# Debug info is most of the compile time here (tests/console/session_test.cpp: 205 s with -g,
# 74 s with -g0, one compile each on the same loaded 2-core machine), so builds carry none unless
# asked for: optimised code, sanitizer reports and crash backtraces still name the functions.
option(NAOXCS_DEBUG_INFO "Compile with full debug info (-g); off gives -g0" OFF)

# Every naoxcs target links this: warnings are errors everywhere.
add_library(naoxcs_warnings INTERFACE)
target_compile_options(naoxcs_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror>)
include(cmake/NaoxcsLibrary.cmake)

if(NOT NAOXCS_DEBUG_INFO)
  add_compile_options(-g0)
endif()

if(NAOXCS_SANITIZE)
  # -O1, the optimisation AddressSanitizer's documentation suggests, instead of the build type's
  # -O2: the sanitizer build is for the tests, and -O1 compiles the heaviest test file in 23 s
  # instead of 39 s (tests/console/session_test.cpp, one compile each on this 2-core machine).
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(NAOXCS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NAOXCS_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Every library is instrumented for coverage and checked by ASan + UBSan; only the harnesses
  # link libFuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

set(NAOXCS_CYCLONEDDS_CONFIG "${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml")

find_package(Threads REQUIRED)

# Layers, in dependency order. Every folder is required: a missing one is a configure error, not
# a target (and its tests) silently gone.
add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(common/dds)
add_subdirectory(client/xcs)
add_subdirectory(sim)
add_subdirectory(client/vision)
add_subdirectory(server)
add_subdirectory(client)

if(NAOXCS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(NAOXCS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NAOXCS_FUZZ)
  add_subdirectory(fuzz)
endif()

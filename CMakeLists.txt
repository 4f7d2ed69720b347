cmake_minimum_required(VERSION 3.25)
project(mgf-tools VERSION 0.1.0 DESCRIPTION "MGF language server and validator tooling" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MGF_BUILD_TESTS "Build the unit, corpus and golden tests" ON)
option(MGF_ENABLE_SANITIZERS "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MGF_ENABLE_FUZZ "Build the libFuzzer targets (requires clang)" OFF)
option(MGF_BUILD_BENCH "Build the benchmarks in tests/bench" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# Every target of ours links this: warnings on, and clean.
add_library(mgf_warnings INTERFACE)
target_compile_options(mgf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion)

if(MGF_ENABLE_FUZZ)
  # Coverage instrumentation for every library the fuzz targets link, not only the targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(MGF_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Sources include each other by their path from the repository root ("grammar/syntax/...").
set(MGF_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(grammar)
add_subdirectory(lint)
add_subdirectory(server)

if(MGF_BUILD_TESTS OR MGF_ENABLE_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

cmake_minimum_required(VERSION 3.22)
project(foresight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FORESIGHT_WITH_TORCH "Build the libtorch policy (policy/pi05) and training" ON)
option(FORESIGHT_WITH_CUDA "Build CUDA-only engine paths (needs a CUDA libtorch)" OFF)
option(FORESIGHT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FORESIGHT_BUILD_TESTS "Build GoogleTest tests" ON)
option(FORESIGHT_BUILD_BENCH "Build Google Benchmark targets" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ForesightOptions)
include(ForesightDeps)
include(ForesightSubdirs)

# Absolute source root, so binaries find scenes/ and configs/ without flags.
set(FORESIGHT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(policy)
add_subdirectory(bench)
add_subdirectory(app)
if(FORESIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

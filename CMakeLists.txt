cmake_minimum_required(VERSION 3.25)
project(ToolSight VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TOOLSIGHT_WERROR "Treat warnings as errors" OFF)
option(TOOLSIGHT_SANITIZE "Build with ASan + UBSan" OFF)
option(TOOLSIGHT_BUILD_TESTS "Build tests" ON)
option(TOOLSIGHT_BUILD_BENCH "Build toolsight-bench" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Warnings)
include(Dependencies)

add_subdirectory(engine)
add_subdirectory(scans)
add_subdirectory(app)
if(TOOLSIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

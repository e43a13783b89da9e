# Tests: GoogleTest executables registered with CTest one test per suite
# (cmake/GTestSuites.cmake). Labels: unit (pure CPU), render (Vulkan off-screen),
# window (Xvfb).
find_package(GTest REQUIRED)
include(GTestSuites)

# toolsight_test(NAME n SOURCES ... [LIBS ...] [LABELS ...])
# Under a unity build (ci preset) an executable's sources are one batch, so a
# file-local name that two of its sources define is a compile error, not a
# silent ODR clash. ctest runs every GoogleTest suite in its own process, so
# one executable of many sources isolates its suites as many executables did.
function(toolsight_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest toolsight_test_main toolsight_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    TOOLSIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TOOLSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # TOOLSIGHT_VALIDATION=1: the toolsight binary run by CLI tests validates too and
  # exits non-zero on any validation message (in-process tests use VulkanTest).
  toolsight_add_gtest_suites(TARGET ${T_NAME} LABELS ${T_LABELS} ENVIRONMENT "TOOLSIGHT_VALIDATION=1"
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

# Test-support library (tests/support): linked by the suites that need it.
add_subdirectory(support)

foreach(suite core layering engine render window scene camera calib scans scanview vision sim report input interaction viewer cli bench fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()

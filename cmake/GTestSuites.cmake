# Registers a GoogleTest executable with CTest as one test per suite (fixture),
# run as `EXE --gtest_filter=Suite.*` in a process of its own.
#
# Started once per case, as gtest_discover_tests does, a process spends most of
# a short case on loading its shared libraries (OpenImageIO and OpenCV's codecs
# bring ~260) and creating the Vulkan instance: 0.6 s of CPU per case in
# test_engine_render, whose 26 cases cost 20.8 s of CPU one per process and 5.4 s
# one process per suite. A suite shares a fixture, so its cases already share
# their set-up; the cases of different suites and executables stay apart.
#
# The list is read after each build (the executable's --gtest_list_tests), as
# gtest_discover_tests does, into <binary dir>/<target>_suites.cmake.
#
# toolsight_add_gtest_suites(TARGET t LABELS ... ENVIRONMENT ... WORKING_DIRECTORY d)
function(toolsight_add_gtest_suites)
  cmake_parse_arguments(S "" "TARGET;WORKING_DIRECTORY" "LABELS;ENVIRONMENT" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${S_TARGET}_suites.cmake")
  # Lists are passed with '|' for ';' (add_custom_command would split them).
  string(REPLACE ";" "|" labels "${S_LABELS}")
  string(REPLACE ";" "|" environment "${S_ENVIRONMENT}")
  add_custom_command(TARGET ${S_TARGET} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D "EXE=$<TARGET_FILE:${S_TARGET}>" -D "TARGET=${S_TARGET}" -D "OUT=${out}"
            -D "LABELS=${labels}" -D "ENVIRONMENT=${environment}" -D "WORKING_DIRECTORY=${S_WORKING_DIRECTORY}"
            -P "${PROJECT_SOURCE_DIR}/cmake/gtest_suites_list.cmake"
    BYPRODUCTS "${out}"
    VERBATIM)
  # ctest reads the file when it exists (a test tree configured but not built has none).
  set(include "${CMAKE_CURRENT_BINARY_DIR}/${S_TARGET}_include.cmake")
  file(WRITE "${include}" "if(EXISTS \"${out}\")\n  include(\"${out}\")\nelse()\n"
       "  add_test(${S_TARGET}_NOT_BUILT ${S_TARGET}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include}")
endfunction()

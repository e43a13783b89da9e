# cmake -D EXE=... -D TARGET=... -D OUT=... -D LABELS=a|b -D ENVIRONMENT=K=V|... -D WORKING_DIRECTORY=...
#       -P gtest_suites_list.cmake
# Writes OUT: one CTest test per GoogleTest suite of EXE, named TARGET.Suite and
# run as `EXE --gtest_filter=Suite.*`, and one disabled CTest test per disabled
# case (TARGET.Suite.DISABLED_Case), so that ctest's summary still lists them.
# See GTestSuites.cmake.
cmake_minimum_required(VERSION 3.25)

execute_process(COMMAND "${EXE}" --gtest_list_tests
  WORKING_DIRECTORY "${WORKING_DIRECTORY}"
  TIMEOUT 60
  OUTPUT_VARIABLE listing
  ERROR_VARIABLE errors
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --gtest_list_tests: exit ${rc}\n${listing}${errors}")
endif()

string(REPLACE "|" ";" labels "${LABELS}")
string(REPLACE "|" ";" environment "${ENVIRONMENT}")
# Each value one bracket argument (a list's ';' stays inside it).
set(properties "WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==] LABELS [==[${labels}]==] ENVIRONMENT [==[${environment}]==]")

string(REPLACE ";" "\\;" listing "${listing}")
string(REPLACE "\n" ";" lines "${listing}")

set(script "")
set(suite "")
set(enabled 0)
macro(flush_suite)
  if(NOT suite STREQUAL "" AND enabled GREATER 0)
    string(APPEND script "add_test([==[${TARGET}.${suite}]==] [==[${EXE}]==] [==[--gtest_filter=${suite}.*]==])\n"
           "set_tests_properties([==[${TARGET}.${suite}]==] PROPERTIES ${properties})\n")
  endif()
endmacro()

foreach(line IN LISTS lines)
  string(REGEX REPLACE " *#.*$" "" line "${line}")  # "  # GetParam() = ..." and "  # TypeParam = ..."
  # Names go into bracket arguments unquoted: none of ours holds a bracket or ';', so refuse one.
  if(line MATCHES "[][;]")
    message(FATAL_ERROR "${EXE}: test name '${line}' holds '[', ']' or ';', which this listing does not quote")
  endif()
  if(line STREQUAL "")
    continue()
  elseif(line MATCHES "^  (.+)$")
    set(case "${CMAKE_MATCH_1}")
    if(suite MATCHES "^DISABLED_|/DISABLED_" OR case MATCHES "^DISABLED_")
      string(APPEND script "add_test([==[${TARGET}.${suite}.${case}]==] [==[${EXE}]==] "
             "[==[--gtest_filter=${suite}.${case}]==] --gtest_also_run_disabled_tests)\n"
             "set_tests_properties([==[${TARGET}.${suite}.${case}]==] PROPERTIES DISABLED TRUE)\n")
    else()
      math(EXPR enabled "${enabled} + 1")
    endif()
  elseif(line MATCHES "^([^ ]+)\\.$")
    flush_suite()
    set(suite "${CMAKE_MATCH_1}")
    set(enabled 0)
  else()
    message(FATAL_ERROR "${EXE} --gtest_list_tests: unexpected line '${line}'")
  endif()
endforeach()
flush_suite()

# Written whole, then renamed: ctest never reads a half-written list.
file(WRITE "${OUT}.tmp" "${script}")
file(RENAME "${OUT}.tmp" "${OUT}")

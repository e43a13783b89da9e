# libFuzzer harnesses, one per parser of user input (docs/TESTING.md, Fuzzing).
# TOOLSIGHT_FUZZ=ON (preset fuzz, clang): each is a libFuzzer binary that
# tools/fuzz runs. Otherwise each is linked with replay_main.cpp and ctest
# replays its corpus, tests/fuzz/corpus/<name>/ (label unit).
#
# A harness compiles the parser's own sources where its module is heavy
# (vision, calib, sim pull in the tracker or the engine), so the fuzz build
# stays small; the normal build links the same list, which keeps it complete.
add_custom_target(toolsight_fuzzers)

# toolsight_fuzz_harness(NAME n [SOURCES app sources...] LIBS ...)
function(toolsight_fuzz_harness)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${F_NAME})
  list(TRANSFORM F_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/app/src/)
  if(TOOLSIGHT_FUZZ)
    add_executable(${target} ${F_NAME}_fuzz.cpp ${F_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${F_NAME}_fuzz.cpp replay_main.cpp ${F_SOURCES})
    add_test(NAME fuzz_replay.${F_NAME} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${F_NAME})
    set_tests_properties(fuzz_replay.${F_NAME} PROPERTIES LABELS unit TIMEOUT 60)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/app/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${F_LIBS} toolsight_warnings)
  add_dependencies(toolsight_fuzzers ${target})
endfunction()

toolsight_fuzz_harness(NAME scene_json LIBS toolsight_scene)
toolsight_fuzz_harness(NAME tool_spec SOURCES vision/tool_spec.cpp
  LIBS toolsight_toml toolsight_opencv Eigen3::Eigen)
toolsight_fuzz_harness(NAME motion_script SOURCES sim/motion_script.cpp
  LIBS toolsight_toml toolsight_opencv Eigen3::Eigen)
toolsight_fuzz_harness(NAME calibration_yaml LIBS toolsight_camera)
toolsight_fuzz_harness(NAME seeds_csv LIBS toolsight_interaction)
toolsight_fuzz_harness(NAME dicom LIBS toolsight_scans)
toolsight_fuzz_harness(NAME dicom_series LIBS toolsight_scans)
toolsight_fuzz_harness(NAME switch_bytes LIBS toolsight_input)
toolsight_fuzz_harness(NAME viewer_config SOURCES viewer/viewer_config.cpp viewer/session_recorder.cpp
  LIBS toolsight_interaction toolsight_camera toolsight_frames toolsight_toml)
toolsight_fuzz_harness(NAME recording SOURCES viewer/replay_source.cpp viewer/viewer_config.cpp
  viewer/session_recorder.cpp LIBS toolsight_interaction toolsight_camera toolsight_frames toolsight_toml)
toolsight_fuzz_harness(NAME session_events SOURCES report/session_report.cpp
  LIBS toolsight_core nlohmann_json::nlohmann_json)
toolsight_fuzz_harness(NAME pose_csv LIBS toolsight_compare)

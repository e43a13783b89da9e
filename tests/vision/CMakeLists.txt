# Tests of app/vision (label unit), one executable: the classifier, blobs and
# the tracker on analytic frames (accuracy, tracking, marker model fit, jaw
# spread, stills), the TOML field reader, and `toolsight track` through the binary.
toolsight_test(NAME test_vision
  SOURCES test_vision.cpp test_accuracy.cpp test_tracking.cpp test_track_cli.cpp test_toml_fields.cpp
          test_marker_model_fit.cpp test_still_sequence.cpp test_jaw_spread.cpp test_tool_occlusion.cpp
  LIBS toolsight_report toolsight_testsupport toolsight_opencv toolsight_toml LABELS unit)
add_dependencies(test_vision toolsight)

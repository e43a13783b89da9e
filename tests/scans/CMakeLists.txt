add_library(toolsight_scans_testsupport STATIC scan_test_support.cpp)
target_link_libraries(toolsight_scans_testsupport PUBLIC toolsight_scans toolsight_gdcm PRIVATE toolsight_warnings)
target_compile_definitions(toolsight_scans_testsupport PRIVATE TOOLSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One executable: the phantom is written once per build and shared by all
# test processes (see scan_test_support.cpp).
toolsight_test(NAME test_scans
  SOURCES test_transfer_syntax.cpp test_phantom.cpp test_series_volume.cpp test_pixel_formats.cpp
          test_scan_cli.cpp
  LIBS toolsight_scans_testsupport toolsight_scans toolsight_gdcm toolsight_opencv nlohmann_json::nlohmann_json
  LABELS unit)
# The CLI tests run the real binary.
add_dependencies(test_scans toolsight)

# The library alone, so it builds without the toolsight binary: bad files
# refused in one line; Pixel Data byte order, length rule and RT dose scaling;
# what `scan info` reports (scans/scan_info.hpp), in-process; the
# transfer-function presets as data.
toolsight_test(NAME test_scans_library
  SOURCES test_bad_input.cpp test_pixel_encoding.cpp test_scan_info.cpp test_transfer_presets.cpp
  LIBS toolsight_scans_testsupport toolsight_scans toolsight_gdcm
  LABELS unit)

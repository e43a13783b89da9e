add_library(toolsight_scans_testsupport STATIC scan_test_support.cpp)
target_link_libraries(toolsight_scans_testsupport PUBLIC toolsight_scans PRIVATE toolsight_gdcm toolsight_warnings)
target_compile_definitions(toolsight_scans_testsupport PRIVATE TOOLSIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")

toolsight_test(NAME test_scans
  SOURCES test_transfer_syntax.cpp test_phantom.cpp test_series_volume.cpp test_pixel_formats.cpp
  LIBS toolsight_scans_testsupport toolsight_scans toolsight_gdcm
  LABELS unit)

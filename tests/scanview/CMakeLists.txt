toolsight_test(NAME test_scanview SOURCES test_scan_view.cpp ${PROJECT_SOURCE_DIR}/tests/render/golden_compare.cpp
  LIBS toolsight_scanview nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO LABELS render)
target_include_directories(test_scanview PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/render)

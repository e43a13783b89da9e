# scans/: DICOM reading (GDCM), series -> volume, the patient catalogue, the
# demo phantom, what `scan info` reports (JSON). Knows nothing of Vulkan. See docs/SCANS.md.
add_library(toolsight_scans STATIC
  src/preflight.cpp
  src/gdcm_support.cpp
  src/scan_header.cpp
  src/stored_samples.cpp
  src/scan_image.cpp
  src/display.cpp
  src/series_volume.cpp
  src/dicom_writer.cpp
  src/phantom.cpp
  src/catalogue.cpp
  src/series_images.cpp
  src/scan_info.cpp
  src/transfer_presets.cpp
  src/slice_export.cpp)
target_include_directories(toolsight_scans PUBLIC include PRIVATE src)
target_link_libraries(toolsight_scans
  PUBLIC toolsight_core nlohmann_json::nlohmann_json
  PRIVATE toolsight_gdcm toolsight_warnings)

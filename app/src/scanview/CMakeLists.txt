# scanview: the scan view (issue 4 §3) and the `toolsight scan` subcommand.
toolsight_app_module(NAME scanview SOURCES scan_view.cpp
  PUBLIC toolsight_engine toolsight_scans toolsight_core toolsight_opencv)
target_sources(toolsight PRIVATE ../cli/scan.cpp ../cli/scan_view.cpp)

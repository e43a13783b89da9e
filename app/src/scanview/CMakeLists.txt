# scanview: the scan view (issue 4 §3) and the `toolsight scan` subcommand.
target_sources(toolsight_app PRIVATE scan_view.cpp)
target_sources(toolsight PRIVATE ../cli/scan.cpp ../cli/scan_view.cpp)

# scanview: the scan view (issue 4 §3, needs the engine) will live here; for
# now this folder only adds the `toolsight scan` subcommand.
target_sources(toolsight PRIVATE ../cli/scan.cpp)

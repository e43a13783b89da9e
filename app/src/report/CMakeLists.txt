# app/report: the thesis's experiments reproduced in the simulator (issue 3 §4).
target_sources(toolsight_app PRIVATE
  protocol_poses.cpp
  tracking_protocol.cpp
  tracking_report.cpp)
target_sources(toolsight PRIVATE ../cli/report.cpp)

# app/report: the thesis's experiments reproduced in the simulator (issue 3 §4).
toolsight_app_module(NAME report
  SOURCES
    protocol_poses.cpp
    tracking_protocol.cpp
    tracking_report.cpp
  PUBLIC toolsight_camera toolsight_sim toolsight_vision toolsight_engine toolsight_core Eigen3::Eigen)
target_sources(toolsight PRIVATE ../cli/report.cpp)

# app/report: the thesis's experiments reproduced in the simulator (issue 3 §4).
toolsight_app_module(NAME report
  SOURCES
    crossing_report.cpp
    crossing_scripts.cpp
    protocol_poses.cpp
    tracking_protocol.cpp
    tracking_report.cpp
    session_report.cpp
    gesture_poses.cpp
    gesture_experiment.cpp
    strip_blob_observation.cpp
    cube_ruler.cpp
    cube_ruler_report.cpp
    ordinary_motion.cpp
    simulated_operator.cpp
    menu_trials.cpp
    menu_timing.cpp
  PUBLIC toolsight_tracked toolsight_camera toolsight_sim toolsight_vision toolsight_interaction toolsight_engine toolsight_core Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
target_sources(toolsight PRIVATE ../cli/report.cpp)

# `toolsight compare`: a track run against the simulator's truth (CSV in, tables out); no renderer needed.
toolsight_app_module(NAME compare SOURCES pose_csv.cpp track_comparison.cpp
  PUBLIC toolsight_core nlohmann_json::nlohmann_json)
target_sources(toolsight PRIVATE ../cli/compare.cpp)
target_link_libraries(toolsight PRIVATE toolsight_compare)

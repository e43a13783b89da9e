# app/sim: the simulated endoscope (issue 3 §3, docs/SIM.md).
toolsight_app_module(NAME sim
  SOURCES
    motion_script.cpp
    scene_meshes.cpp
    marker_visibility.cpp
    simulator.cpp
  PUBLIC toolsight_camera toolsight_vision toolsight_calib toolsight_frames toolsight_engine toolsight_core toolsight_opencv Eigen3::Eigen glm::glm
  PRIVATE toolsight_toml)
target_sources(toolsight PRIVATE ../cli/sim.cpp)

# app/sim: the simulated endoscope (issue 3 §3, docs/SIM.md).
target_sources(toolsight_app PRIVATE
  motion_script.cpp
  scene_meshes.cpp
  marker_visibility.cpp
  simulator.cpp)
target_sources(toolsight PRIVATE ../cli/sim.cpp)

# The virtual cube of thesis §3.5 (issue 12 §3): pose, motions, grab state machine, draw data.
target_sources(toolsight_interaction PRIVATE
  virtual_cube.cpp
  cube_manipulation.cpp
  cube_grab.cpp
  cube_draw.cpp
  attached_contour.cpp
  carried_contour.cpp)

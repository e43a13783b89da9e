# The virtual cube (issue 12 §3): geometry and motions as numbers, then the grab state machine and draw data.
toolsight_test(NAME test_cube SOURCES test_virtual_cube.cpp test_cube_grab.cpp test_attached_contour.cpp test_carried_contour.cpp
  LIBS toolsight_interaction)

# Tests of app/sim and app/report, one executable per label (fewer links, one
# unity batch each; docs/TESTING.md, Build time).
# test_sim_unit: motion script parsing and markerVisibleFraction, no Vulkan.
toolsight_test(NAME test_sim_unit SOURCES test_motion_script.cpp test_marker_visibility.cpp
  LIBS toolsight_app LABELS unit)
# test_sim_render, simulated frames on lavapipe:
#   test_sim_render      render accuracy;
#   test_sim_tracking    the tracking report's poses tracked;
#   test_sim_cli         the `toolsight sim` command line: output files, truth rows, errors;
#   test_report          the tracking report (app/report): structure and numbers against
#                        independent computations; test_report_cli its command line;
#   test_sim_robustness, test_sim_tissue  crossing, occlusion, flash, FOV exit, tissue;
#   test_sim_trust       trust (issue 14 §1): a trusted pose is right, partly hidden markers are not trusted;
#   test_gesture_report  tool gestures (issue 13 §2): a small held-out set rendered, tracked, classified;
#   test_crossings       issue 14 §1's crossing targets: the script generator as numbers, a few scripts tracked;
#   test_cube_ruler      thesis table 3.4 (issue 12 §3): the cube measuring 30 mm of ruler;
#   test_menu_timing     issue 13 §4's timing study: the operator model, one trial per target.
toolsight_test(NAME test_sim_render
  SOURCES test_sim_render.cpp test_sim_tracking.cpp test_sim_cli.cpp test_report.cpp test_report_cli.cpp
          test_sim_robustness.cpp test_sim_tissue.cpp test_sim_trust.cpp test_gesture_report.cpp
          test_crossings.cpp test_cube_ruler.cpp test_menu_timing.cpp
  LIBS toolsight_app LABELS render)
target_include_directories(test_sim_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_sim_render PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_sim_render toolsight)

toolsight_test(NAME test_sim_script SOURCES test_motion_script.cpp LIBS toolsight_sim toolsight_toml LABELS unit)
toolsight_test(NAME test_sim_render SOURCES test_sim_render.cpp LIBS toolsight_sim LABELS render)
toolsight_test(NAME test_sim_tracking SOURCES test_sim_tracking.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_sim_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(test_sim_tracking PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The `toolsight sim` command line: output files, truth rows, errors.
toolsight_test(NAME test_sim_cli SOURCES test_sim_cli.cpp LIBS toolsight_opencv LABELS render)
target_compile_definitions(test_sim_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_sim_cli toolsight)

# The tracking report (app/report): structure and numbers against independent computations.
toolsight_test(NAME test_report SOURCES test_report.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
toolsight_test(NAME test_report_cli SOURCES test_report_cli.cpp LABELS render)
target_compile_definitions(test_report_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_report_cli toolsight)

# Tracking robustness on simulated frames: crossing, occlusion, flash, FOV exit, tissue.
toolsight_test(NAME test_sim_robustness SOURCES test_sim_robustness.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_sim_robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(test_report_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
toolsight_test(NAME test_sim_tissue SOURCES test_sim_tissue.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_sim_tissue PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# Trust (issue 14 §1): a trusted pose is right; partly hidden markers are not trusted.
toolsight_test(NAME test_sim_trust SOURCES test_sim_trust.cpp LIBS toolsight_app LABELS render)
target_include_directories(test_sim_trust PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
toolsight_test(NAME test_sim_visibility SOURCES test_marker_visibility.cpp LIBS toolsight_app LABELS unit)
# Tool gestures (issue 13 §2): a small held-out set rendered, tracked, classified.
toolsight_test(NAME test_gesture_report SOURCES test_gesture_report.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_gesture_report PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# Issue 14 §1's crossing targets: the script generator as numbers and a few scripts tracked.
toolsight_test(NAME test_sim_crossings SOURCES test_crossings.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_sim_crossings PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# Thesis table 3.4 (issue 12 §3): the cube measuring 30 mm of ruler, geometry and a short tracked run.
toolsight_test(NAME test_cube_ruler SOURCES test_cube_ruler.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_cube_ruler PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# Issue 13 §4's timing study: the operator model as numbers, one trial per target through the tracker.
toolsight_test(NAME test_menu_timing SOURCES test_menu_timing.cpp LIBS toolsight_report LABELS render)
target_include_directories(test_menu_timing PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

toolsight_test(NAME test_sim_script SOURCES test_motion_script.cpp LIBS toolsight_app LABELS unit)
toolsight_test(NAME test_sim_render SOURCES test_sim_render.cpp LIBS toolsight_app LABELS render)
toolsight_test(NAME test_sim_tracking SOURCES test_sim_tracking.cpp LIBS toolsight_app LABELS render)
target_include_directories(test_sim_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(test_sim_tracking PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The `toolsight sim` command line: output files, truth rows, errors.
toolsight_test(NAME test_sim_cli SOURCES test_sim_cli.cpp LIBS toolsight_app LABELS render)
target_compile_definitions(test_sim_cli PRIVATE TOOLSIGHT_EXE="$<TARGET_FILE:toolsight>")
add_dependencies(test_sim_cli toolsight)

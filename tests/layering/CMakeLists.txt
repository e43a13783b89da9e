# Layering (label unit): an app module's files include another module's
# headers ("app/<other>/...", "app/toml_*.hpp") only if its target links that
# module directly. All modules share the include directory app/include, so the
# compiler alone would accept a wrong-way header-only include; this test does not.
set(deps_file ${CMAKE_CURRENT_BINARY_DIR}/module_links.cmake)
file(WRITE ${deps_file} "# Generated: each app module and the app modules its target links directly.\n")
foreach(module IN LISTS TOOLSIGHT_APP_MODULES)  # set by app/CMakeLists.txt
  if(NOT TARGET toolsight_${module})
    continue()
  endif()
  get_target_property(links toolsight_${module} LINK_LIBRARIES)
  set(linked)
  foreach(lib IN LISTS links)
    if(lib MATCHES "^toolsight_(.+)$")
      list(APPEND linked ${CMAKE_MATCH_1})
    endif()
  endforeach()
  file(APPEND ${deps_file} "list(APPEND modules ${module})\nset(links_${module} ${linked})\n")
endforeach()
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DLINKS_FILE=${deps_file}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)

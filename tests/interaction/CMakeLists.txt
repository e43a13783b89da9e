# Tests of app/interaction: one executable per part (pure CPU, label unit).
toolsight_test(NAME test_interaction_event SOURCES test_event.cpp LIBS toolsight_interaction)
foreach(part contour cube menu)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# app/: the surgical domain (vision, simulation, interaction, viewer) on top of
# engine/ and scans/. One static library per module, toolsight_<module>, built
# from app/src/<module>/ with headers under app/include/app/<module>/; each
# links only the modules and packages it uses (PUBLIC for what its headers
# expose), so a module that calls code it does not link fails to link.
# toolsight_app is their aggregate (INTERFACE): it links every module.
# One binary, toolsight.
configure_file(include/app/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)

# toolsight_app_module(NAME name SOURCES ... [PUBLIC ...] [PRIVATE ...]):
# the static library toolsight_<name> with the app include directory.
function(toolsight_app_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(toolsight_${M_NAME} STATIC ${M_SOURCES})
  target_include_directories(toolsight_${M_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/app/include)
  target_link_libraries(toolsight_${M_NAME} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE} toolsight_warnings)
endfunction()

# Shared by several modules (vision, sim): TOML documents whose syntax errors
# name FILE:LINE, and the field reader with one wording for every field error.
toolsight_app_module(NAME toml SOURCES src/toml_document.cpp src/toml_fields.cpp
  PUBLIC toolsight_core PkgConfig::TOMLPP)

# The aggregate also exposes the packages the one library used to, so that
# whatever links toolsight_app builds as before.
add_library(toolsight_app INTERFACE)
target_link_libraries(toolsight_app INTERFACE toolsight_core toolsight_engine toolsight_scans toolsight_opencv
  Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json PkgConfig::TOMLPP)
add_executable(toolsight src/main.cpp src/cli/commands.cpp)
target_include_directories(toolsight PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(toolsight PRIVATE toolsight_app CLI11::CLI11 toolsight_warnings)

# Module folders, in dependency order (a module links only those before it).
# Each owns its CMakeLists.txt, which defines toolsight_<name> and adds its
# src/cli/<name>.cpp to toolsight.
set(TOOLSIGHT_APP_MODULES camera frames calib vision scene render scanview sim interaction tracked report input viewer)
set(TOOLSIGHT_APP_MODULES ${TOOLSIGHT_APP_MODULES} PARENT_SCOPE)  # tests/layering reads it
foreach(module ${TOOLSIGHT_APP_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
foreach(module toml ${TOOLSIGHT_APP_MODULES})
  if(TARGET toolsight_${module})
    target_link_libraries(toolsight_app INTERFACE toolsight_${module})
  endif()
endforeach()

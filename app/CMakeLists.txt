# app/: the surgical domain (vision, simulation, interaction, viewer) on top of
# engine/ and scans/. One static library, toolsight_app, whose sources each
# module folder adds with target_sources(); one binary, toolsight.
configure_file(include/app/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)

add_library(toolsight_app STATIC)
target_include_directories(toolsight_app PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(toolsight_app
  PUBLIC toolsight_core toolsight_opencv Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json PkgConfig::TOMLPP
  PRIVATE toolsight_warnings)
if(TARGET toolsight_engine)
  target_link_libraries(toolsight_app PUBLIC toolsight_engine)
endif()
if(TARGET toolsight_scans)
  target_link_libraries(toolsight_app PUBLIC toolsight_scans)
endif()

add_executable(toolsight src/main.cpp src/cli/commands.cpp)
target_link_libraries(toolsight PRIVATE toolsight_app CLI11::CLI11 toolsight_warnings)

# Module folders: each owns its CMakeLists.txt, which adds its sources to
# toolsight_app (library code) and to toolsight (its src/cli/<name>.cpp).
foreach(module frames scene calib render vision sim input interaction viewer report scanview)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

# An empty library is not allowed; keep one always-present source.
target_sources(toolsight_app PRIVATE src/app.cpp)
# Helpers shared by several modules (TOML syntax errors for vision and sim).
target_sources(toolsight_app PRIVATE src/toml_document.cpp)

# Every third-party dependency is found here, once, and its headers are
# marked SYSTEM so their warnings never fail our -Werror build.
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d video)
find_package(OpenImageIO REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Freetype REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(GDCM REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Imported targets whose include directories are not SYSTEM by default.
foreach(tgt Vulkan::Vulkan glfw glm::glm Eigen3::Eigen Freetype::Freetype
            CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::TOMLPP
            OpenImageIO::OpenImageIO)
  if(TARGET ${tgt})
    get_target_property(_inc ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      set_target_properties(${tgt} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_inc}")
    endif()
  endif()
endforeach()

# OpenCV as one SYSTEM interface target.
add_library(toolsight_opencv INTERFACE)
target_include_directories(toolsight_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(toolsight_opencv INTERFACE ${OpenCV_LIBS})

# GDCM as one SYSTEM interface target.
add_library(toolsight_gdcm INTERFACE)
target_include_directories(toolsight_gdcm SYSTEM INTERFACE ${GDCM_INCLUDE_DIRS})
target_link_libraries(toolsight_gdcm INTERFACE gdcmMSFF gdcmDSED gdcmCommon)

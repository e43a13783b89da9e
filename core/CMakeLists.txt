# toolsight_core: Vulkan-free basics shared by engine, scans and app
# (Result<T>, the log). Depends on nothing but the standard library.
add_library(toolsight_core STATIC src/log.cpp src/text_file.cpp src/atomic_file.cpp src/output_guard.cpp src/progress.cpp src/process_memory.cpp
  src/library_output.cpp src/markup_precheck.cpp)
target_include_directories(toolsight_core PUBLIC include)
target_link_libraries(toolsight_core PRIVATE toolsight_warnings PUBLIC Threads::Threads)

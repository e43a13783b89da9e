# toolsight_warnings: one interface target that carries the project's warning
# and sanitizer flags; every first-party target links it.
add_library(toolsight_warnings INTERFACE)
target_compile_options(toolsight_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wformat=2 -Wimplicit-fallthrough)
if(TOOLSIGHT_WERROR)
  target_compile_options(toolsight_warnings INTERFACE -Werror)
endif()
if(TOOLSIGHT_SANITIZE)
  target_compile_options(toolsight_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(toolsight_warnings INTERFACE -fsanitize=address,undefined)
endif()

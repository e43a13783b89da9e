# app/input: the switch on the tool handle (issue 12 §1, docs/INPUT.md): the
# thesis's radio module on a serial port (RadioDecoder + SerialPort), keys in
# the surgeon window or a foot pedal, scripted presses; all behind
# SwitchSource, which fills FrameInput::buttons. No Vulkan.
add_library(toolsight_input STATIC
  key_switch.cpp
  radio_decoder.cpp
  scripted_switch.cpp
  serial_port.cpp
  serial_switch.cpp
  switch_monitor.cpp
  switch_source.cpp
  switch_spec.cpp)
target_include_directories(toolsight_input PUBLIC ${PROJECT_SOURCE_DIR}/app/include)
target_link_libraries(toolsight_input
  PUBLIC toolsight_core toolsight_interaction
  PRIVATE toolsight_warnings)
target_sources(toolsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/switch.cpp)

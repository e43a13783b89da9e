# app/tracked: the tracker's states of a frame as the state machines' input
# (interaction::FrameInput) — the one bridge between vision and interaction,
# linked by the viewer and by the reports that run the menus on tracked frames.
toolsight_app_module(NAME tracked
  SOURCES tracked_input.cpp
  PUBLIC toolsight_vision toolsight_interaction toolsight_camera)

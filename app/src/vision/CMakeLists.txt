# app/vision: tool tracking from the endoscope image (issue 3 §2, docs/TRACKING.md).
target_sources(toolsight_app PRIVATE
  camera_intrinsics.cpp
  tool_spec.cpp
  colour_classifier.cpp
  blob.cpp
  blob_detector.cpp
  marker_measurement.cpp
  marker_model_fit.cpp
  silhouette_edges.cpp
  shaft_direction.cpp
  tool_state.cpp
  tool_tracker.cpp
  tracking_thread.cpp
  testing/analytic_endoscope.cpp)
target_sources(toolsight PRIVATE ../cli/track.cpp)

# app/vision: tool tracking from the endoscope image (issue 3 §2, docs/TRACKING.md).
toolsight_app_module(NAME vision
  SOURCES
    tool_spec.cpp
    colour_classifier.cpp
    blob.cpp
    blob_detector.cpp
    marker_measurement.cpp
    marker_edges.cpp
    marker_cylinder.cpp
    marker_model_fit.cpp
    silhouette_edges.cpp
    shaft_direction.cpp
    tool_state.cpp
    tool_occlusion.cpp
    tool_tracker.cpp
    tracking_thread.cpp
    jaw_spread.cpp
  PUBLIC toolsight_camera toolsight_core toolsight_opencv Eigen3::Eigen
  PRIVATE toolsight_toml)
target_sources(toolsight PRIVATE ../cli/track.cpp)

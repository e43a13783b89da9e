# Seed-point contour (issue 12 §2; thesis §3.2–3.3, future work §5.3.1–5.3.2).
target_sources(toolsight_interaction PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/closed_spline.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contour_metrics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/active_contour.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/organ_phantom.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contour_experiment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/seed_contour.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contour_job.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/snake_refinement.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contour_refiner.cpp)
target_sources(toolsight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../cli/contour.cpp)

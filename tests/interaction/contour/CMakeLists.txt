# Seed-point contour (issue 12 §2): spline, metrics, active contour, state machine, CLI job, quick experiment.
toolsight_test(NAME test_contour
  SOURCES test_closed_spline.cpp test_contour_metrics.cpp test_active_contour.cpp test_seed_contour.cpp
          test_contour_job.cpp test_contour_experiment.cpp test_contour_refiner.cpp
  LIBS toolsight_interaction)

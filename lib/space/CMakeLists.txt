# Saturation in space (issue 30, model.md §11): the long box with a step in the wind run
# through the sweep machinery into one folder (space_spec, space_run), each finished sample
# reduced to what is committed (reduced_sample), and its spatial fits (space_analysis, over
# analysis/spatial_saturation and analysis/periodic_relaxation, anchored on the homogeneous runs
# of homogeneous_reference, with what the profile is made of in stretch_state); space.csv and
# the summary (space_report). scripts/plot_space.py draws the figures.
saltation_add_component(space SOURCES space_spec.cpp reduced_sample.cpp homogeneous_reference.cpp stretch_state.cpp space_analysis.cpp space_report.cpp space_run.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json saltation::ensemble saltation::sim saltation::analysis saltation::reproduction
  PRIVATE_DEPS saltation::study saltation::io fmt::fmt)

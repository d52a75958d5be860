# The regression machinery (issue 7; README.md here): the cases and the stored inputs they
# read, their physics-tier tolerances, the tight and physics comparison tiers, and the runner
# that computes, compares or regenerates them, and their outcomes as text (outcome_text).
# `saltation regression` parses flags and prints.
saltation_add_component(regression SOURCES cases.cpp compare.cpp runner.cpp outcome_text.cpp
  PUBLIC_DEPS saltation::sim saltation::io
  PRIVATE_DEPS saltation::ensemble saltation::analysis saltation::integrate saltation::contact saltation::wind
               saltation::core fmt::fmt)

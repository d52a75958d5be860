# Sensitivity studies (issue 27): variations of a base configuration run through the sweep
# machinery into one folder (study_spec, study_record, study_run), and their paired
# differences from the base (study_analysis, study_tables). scripts/plot_study.py draws the
# tornado figures from study.json.
saltation_add_component(study SOURCES study_spec.cpp study_record.cpp study_run.cpp study_analysis.cpp study_tables.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json saltation::ensemble saltation::sim
  PRIVATE_DEPS saltation::reproduction saltation::analysis saltation::io fmt::fmt)

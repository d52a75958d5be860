# Reading what users write, in apps/ (the library never parses the user's text): the study
# file (issue 27).
saltation_add_unit_test(test_app_input
  SOURCES test_study_file.cpp ${PROJECT_SOURCE_DIR}/apps/config_file.cpp ${PROJECT_SOURCE_DIR}/apps/study_file.cpp
  DEPS saltation::study saltation::sim tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(test_app_input PRIVATE ${PROJECT_SOURCE_DIR}/apps)

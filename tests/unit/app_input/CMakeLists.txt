# Reading what users and earlier runs leave on disk, in apps/ (the library never parses
# text): fit input (CSV rows with M = 0) and an existing results folder's identity; and
# which sample of a reproduction takes the movie's snapshots; and the study file (issue 27).
saltation_add_unit_test(test_app_input
  SOURCES test_fit_input.cpp test_reproduce_folder.cpp test_movie_plan.cpp test_study_file.cpp ${PROJECT_SOURCE_DIR}/apps/fit_input.cpp
          ${PROJECT_SOURCE_DIR}/apps/reproduce_folder.cpp ${PROJECT_SOURCE_DIR}/apps/config_file.cpp
          ${PROJECT_SOURCE_DIR}/apps/movie.cpp ${PROJECT_SOURCE_DIR}/apps/study_file.cpp
  DEPS saltation::study saltation::ensemble saltation::sim saltation::analysis saltation::io tomlplusplus::tomlplusplus fmt::fmt
       nlohmann_json::nlohmann_json)
target_include_directories(test_app_input PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_compile_definitions(test_app_input PRIVATE SALTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

saltation_add_unit_test(test_study SOURCES test_study_spec.cpp test_study_record.cpp test_paired_interval.cpp
                        DEPS saltation::study saltation::analysis saltation::ensemble saltation::sim saltation::core
                             nlohmann_json::nlohmann_json)

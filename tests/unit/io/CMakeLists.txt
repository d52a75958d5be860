saltation_add_unit_test(test_io SOURCES test_h5_file.cpp test_h5_tree.cpp test_atomic_commit.cpp test_file_diff.cpp test_diff_report.cpp test_snapshots.cpp test_json_number.cpp test_text_table.cpp
                        DEPS saltation::io saltation::sim)

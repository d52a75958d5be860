# HDF5 is private to this component: no public header includes hdf5.h.
saltation_add_component(io SOURCES h5_file.cpp h5_tree.cpp file_diff.cpp diff_report.cpp text_table.cpp snapshots.cpp
                        PUBLIC_DEPS saltation::core Eigen3::Eigen nlohmann_json::nlohmann_json
                        PRIVATE_DEPS hdf5::hdf5 fmt::fmt)

#pragma once
// HDF5 helpers of the regression cases: provenance of a result file, copying a file's
// tree into another, and listing every dataset and attribute of a file.
#include <string>
#include <vector>

#include "io/h5_file.hpp"
#include "sim/run_files.hpp"

namespace saltation::regression {

/// Writes /provenance (the configuration as TOML, version, commit, compiler, build type,
/// flags, command line, start time) in the layout sim's run files use, and marks the file
/// as the result of `case_name` (attribute "regression_case" on "/").
void write_case_provenance(io::H5File& file, const std::string& case_name, const sim::Provenance& provenance);

/// Copies every group, dataset (1-D and 2-D numeric, string) and attribute below `group`
/// of `from` into `to` (same paths). Throws std::runtime_error for what it cannot copy.
void copy_tree(const io::H5File& from, io::H5File& to, const std::string& group);

/// Every dataset path, and every attribute as "<object>@<name>", of a file, sorted.
[[nodiscard]] std::vector<std::string> list_entries(const io::H5File& file);

}  // namespace saltation::regression

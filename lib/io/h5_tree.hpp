#pragma once
// Copying and listing the objects of HDF5 files through H5File: a whole tree, or one object
// with its attributes. Values are read and written again rather than H5Ocopy'd, so that a
// copy keeps the project's deterministic layout (no timestamps, fixed version bounds) and
// its numbers keep their bits.
#include <string>
#include <vector>

#include "io/h5_file.hpp"

namespace saltation::io {

/// Copies every group, dataset (1-D and 2-D numeric, string) and attribute below `group`
/// of `from` into `to` (same paths). Throws std::runtime_error for what it cannot copy.
void copy_tree(const H5File& from, H5File& to, const std::string& group);

/// Copies one dataset and its attributes to the same path of `to` (intermediate groups
/// created). Throws std::runtime_error for a type or rank copy_tree does not handle.
void copy_dataset(const H5File& from, H5File& to, const std::string& path);

/// Copies the attributes of the object at `path` (which must exist in `to`).
void copy_attributes(const H5File& from, H5File& to, const std::string& path);

/// Every dataset path, and every attribute as "<object>@<name>", of a file, sorted.
[[nodiscard]] std::vector<std::string> list_entries(const H5File& file);

}  // namespace saltation::io

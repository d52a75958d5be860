#include "io/h5_tree.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>

namespace saltation::io {
namespace {

void copy_values(const H5File& from, H5File& to, const std::string& path, ObjectType type) {
  const auto shape = from.dataset_shape(path);
  const DatasetOptions plain;  // units come with the attributes
  if (type == ObjectType::string_dataset) {
    to.write_string(path, from.read_string(path));
  } else if (type == ObjectType::int_dataset && shape.size() == 1) {
    to.write(path, from.read_int_vector(path), plain);
  } else if (type == ObjectType::float_dataset && shape.size() == 1) {
    to.write(path, from.read_vector(path), plain);
  } else if (type == ObjectType::float_dataset && shape.size() == 2) {
    to.write_matrix(path, from.read_matrix(path), plain);
  } else {
    throw std::runtime_error(fmt::format("{}: dataset {} (rank {}) has a type or rank the copy does not handle",
                                         from.path().string(), path, shape.size()));
  }
}

void list_below(const H5File& file, const std::string& path, std::vector<std::string>& out) {
  for (const std::string& name : file.list_attributes(path)) out.push_back(path + "@" + name);
  if (file.object_type(path) != ObjectType::group) return;
  for (const std::string& name : file.list(path)) {
    const std::string child = join(path, name);
    if (file.object_type(child) != ObjectType::group) out.push_back(child);
    list_below(file, child, out);
  }
}

}  // namespace

void copy_attributes(const H5File& from, H5File& to, const std::string& path) {
  for (const std::string& name : from.list_attributes(path)) {
    switch (from.attribute_type(path, name)) {
      case AttributeType::float_value: to.set_attribute(path, name, from.attribute_double(path, name)); break;
      case AttributeType::int_value: to.set_attribute(path, name, from.attribute_int(path, name)); break;
      case AttributeType::string_value: to.set_attribute(path, name, from.attribute_string(path, name)); break;
      case AttributeType::other:
        throw std::runtime_error(fmt::format("{}: attribute {}@{} has a type the copy does not handle",
                                             from.path().string(), path, name));
    }
  }
}

void copy_dataset(const H5File& from, H5File& to, const std::string& path) {
  copy_values(from, to, path, from.object_type(path));
  copy_attributes(from, to, path);
}

void copy_tree(const H5File& from, H5File& to, const std::string& group) {
  if (group != "/") to.create_group(group);
  copy_attributes(from, to, group);
  for (const std::string& name : from.list(group)) {
    const std::string child = join(group, name);
    if (from.object_type(child) == ObjectType::group) {
      copy_tree(from, to, child);
    } else {
      copy_dataset(from, to, child);
    }
  }
}

std::vector<std::string> list_entries(const H5File& file) {
  std::vector<std::string> out;
  list_below(file, "/", out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace saltation::io

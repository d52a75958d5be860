#include "regression/h5_tree.hpp"

#include "sim/provenance_file.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <stdexcept>

namespace saltation::regression {
namespace {

void copy_attributes(const io::H5File& from, io::H5File& to, const std::string& path) {
  for (const std::string& name : from.list_attributes(path)) {
    switch (from.attribute_type(path, name)) {
      case io::AttributeType::float_value: to.set_attribute(path, name, from.attribute_double(path, name)); break;
      case io::AttributeType::int_value: to.set_attribute(path, name, from.attribute_int(path, name)); break;
      case io::AttributeType::string_value: to.set_attribute(path, name, from.attribute_string(path, name)); break;
      case io::AttributeType::other:
        throw std::runtime_error(fmt::format("{}: attribute {}@{} has a type the copy does not handle",
                                             from.path().string(), path, name));
    }
  }
}

void copy_dataset(const io::H5File& from, io::H5File& to, const std::string& path, io::ObjectType type) {
  const auto shape = from.dataset_shape(path);
  const io::DatasetOptions plain;  // units come with the attributes
  if (type == io::ObjectType::string_dataset) {
    to.write_string(path, from.read_string(path));
  } else if (type == io::ObjectType::int_dataset && shape.size() == 1) {
    to.write(path, from.read_int_vector(path), plain);
  } else if (type == io::ObjectType::float_dataset && shape.size() == 1) {
    to.write(path, from.read_vector(path), plain);
  } else if (type == io::ObjectType::float_dataset && shape.size() == 2) {
    to.write_matrix(path, from.read_matrix(path), plain);
  } else {
    throw std::runtime_error(fmt::format("{}: dataset {} (rank {}) has a type or rank the copy does not handle",
                                         from.path().string(), path, shape.size()));
  }
}

void list_below(const io::H5File& file, const std::string& path, std::vector<std::string>& out) {
  for (const std::string& name : file.list_attributes(path)) out.push_back(path + "@" + name);
  if (file.object_type(path) != io::ObjectType::group) return;
  for (const std::string& name : file.list(path)) {
    const std::string child = io::join(path, name);
    if (file.object_type(child) != io::ObjectType::group) out.push_back(child);
    list_below(file, child, out);
  }
}

}  // namespace

void write_case_provenance(io::H5File& f, const std::string& case_name, const sim::Provenance& p) {
  f.set_attribute("/", "regression_case", case_name);
  sim::write_provenance(f, p);
}

void copy_tree(const io::H5File& from, io::H5File& to, const std::string& group) {
  if (group != "/") to.create_group(group);
  copy_attributes(from, to, group);
  for (const std::string& name : from.list(group)) {
    const std::string child = io::join(group, name);
    const io::ObjectType type = from.object_type(child);
    if (type == io::ObjectType::group) {
      copy_tree(from, to, child);
    } else {
      copy_dataset(from, to, child, type);
      copy_attributes(from, to, child);
    }
  }
}

std::vector<std::string> list_entries(const io::H5File& file) {
  std::vector<std::string> out;
  list_below(file, "/", out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace saltation::regression

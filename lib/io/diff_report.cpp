#include "io/diff_report.hpp"

#include <fmt/core.h>

#include <cmath>

namespace saltation::io {
namespace {
// "[1, 2" for open = "[": appended, not "[" + ...: GCC 12's -Wrestrict false positive.
std::string opened_list(const char* open, const std::vector<std::uint64_t>& values) {
  std::string s = open;
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + std::to_string(values[i]);
  return s;
}
}  // namespace

std::string deviation_text(double x) {
  if (x == 0.0) return "0";
  if (std::isinf(x)) return "inf";
  return fmt::format("{:.3e}", x);
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  if (shape.empty()) return "scalar";
  return opened_list("(", shape) + (shape.size() == 1 ? ",)" : ")");
}

std::string where_text(const DatasetDiff& d) {
  if (d.max_abs_index.empty()) return "-";
  std::string s = opened_list("[", d.max_abs_index) + "]";
  if (d.time_at_max_abs) s += fmt::format(" t={:.6g} s", *d.time_at_max_abs);
  return s;
}

bool compares_numbers(const DatasetDiff& d) {
  return !d.is_text && (d.status == DiffStatus::equal || d.status == DiffStatus::within_tolerance ||
                        d.status == DiffStatus::exceeds_tolerance);
}

std::string status_text(const DatasetDiff& d, MismatchShapes shapes) {
  std::string s = to_string(d.status);
  if (d.status == DiffStatus::exceeds_tolerance)
    s = fmt::format("EXCEEDS ({} of {})", d.count_exceeding, d.element_count);
  if (d.status == DiffStatus::shape_mismatch && shapes == MismatchShapes::named)
    s.append(" ").append(shape_text(d.shape_a)).append(" vs ").append(shape_text(d.shape_b));
  if (d.status != DiffStatus::equal && d.is_config) s += " (configuration)";
  else if (d.status != DiffStatus::equal && d.informational) s += " (info)";
  return s;
}

nlohmann::json summary_json(const DatasetDiff& d) {
  nlohmann::json j{{"path", d.path},
                   {"status", to_string(d.status)},
                   {"fails", d.fails},
                   {"element_count", d.element_count},
                   {"count_exceeding", d.count_exceeding},
                   {"max_abs", d.max_abs},
                   {"max_abs_index", d.max_abs_index},
                   {"max_rel", d.max_rel}};
  j["time_at_max_abs"] = d.time_at_max_abs ? nlohmann::json(*d.time_at_max_abs) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json to_json(const DatasetDiff& d) {
  nlohmann::json j = summary_json(d);
  j["informational"] = d.informational;
  j["configuration"] = d.is_config;
  j["shape_a"] = d.shape_a;
  j["shape_b"] = d.shape_b;
  j["a_at_max_abs"] = d.a_at_max_abs;
  j["b_at_max_abs"] = d.b_at_max_abs;
  j["max_rel_index"] = d.max_rel_index;
  j["differing_lines"] = d.differing_lines;
  return j;
}

nlohmann::json to_json(const DiffReport& r) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& d : r.entries) entries.push_back(to_json(d));
  return {{"a", r.a.string()},
          {"b", r.b.string()},
          {"atol", r.options.atol},
          {"rtol", r.options.rtol},
          {"passed", r.passed()},
          {"failure_count", r.failure_count()},
          {"configurations_differ", r.configurations_differ},
          {"config_diff", r.config_diff},
          {"ignored", r.ignored},
          {"entries", entries}};
}

}  // namespace saltation::io

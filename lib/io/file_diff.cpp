#include "io/file_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/h5_file.hpp"

namespace saltation::io {
namespace {

// One comparable thing: a dataset (attribute empty) or an attribute of an object.
struct Item {
  std::string object;
  std::string attribute;
  [[nodiscard]] std::string key() const { return attribute.empty() ? object : object + "@" + attribute; }
  [[nodiscard]] std::string name() const {
    return attribute.empty() ? object.substr(object.rfind('/') + 1) : attribute;
  }
};

void collect(const H5File& f, const std::string& group, std::map<std::string, Item>& out) {
  for (const auto& attr : f.list_attributes(group)) {
    Item it{group, attr};
    out.emplace(it.key(), it);
  }
  for (const auto& name : f.list(group)) {
    const std::string path = join(group, name);
    if (f.object_type(path) == ObjectType::group) {
      collect(f, path, out);
      continue;
    }
    Item ds{path, ""};
    out.emplace(ds.key(), ds);
    for (const auto& attr : f.list_attributes(path)) {
      Item it{path, attr};
      out.emplace(it.key(), it);
    }
  }
}

// True if `path` is `prefix` itself, below it, or one of its attributes.
bool under(const std::string& path, const std::string& prefix) {
  if (prefix == "/") return true;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '/' || path[prefix.size()] == '@';
}

bool matches_any(const Item& item, const std::vector<std::string>& patterns) {
  const std::string key = item.key();
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return p.empty() ? false : p.front() == '/' ? under(key, p) : item.name() == p;
  });
}

struct Value {
  enum class Kind { number, text, other } kind = Kind::other;
  bool integer = false;
  std::vector<std::uint64_t> shape;
  std::vector<double> numbers;
  std::string text;
};

Value load(const H5File& f, const Item& item) {
  Value v;
  if (!item.attribute.empty()) {
    switch (f.attribute_type(item.object, item.attribute)) {
      case AttributeType::float_value:
        v.kind = Value::Kind::number;
        v.numbers = {f.attribute_double(item.object, item.attribute)};
        break;
      case AttributeType::int_value:
        v.kind = Value::Kind::number;
        v.integer = true;
        v.numbers = {static_cast<double>(f.attribute_int(item.object, item.attribute))};
        break;
      case AttributeType::string_value:
        v.kind = Value::Kind::text;
        v.text = f.attribute_string(item.object, item.attribute);
        break;
      case AttributeType::other:
        break;
    }
    return v;
  }
  switch (f.object_type(item.object)) {
    case ObjectType::float_dataset:
    case ObjectType::int_dataset:
      v.kind = Value::Kind::number;
      v.integer = f.object_type(item.object) == ObjectType::int_dataset;
      v.shape = f.dataset_shape(item.object);
      v.numbers = f.read_flat(item.object);
      break;
    case ObjectType::string_dataset:
      v.kind = Value::Kind::text;
      v.text = f.read_string(item.object);
      break;
    default:
      break;
  }
  return v;
}

std::vector<std::uint64_t> multi_index(std::uint64_t flat, const std::vector<std::uint64_t>& shape) {
  std::vector<std::uint64_t> idx(shape.size());
  for (std::size_t k = shape.size(); k-- > 0;) {
    idx[k] = flat % shape[k];
    flat /= shape[k];
  }
  return idx;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Element-wise comparison; b is the reference for the relative deviation and tolerance.
void compare_numbers(const Value& a, const Value& b, const DiffOptions& o, DatasetDiff& d) {
  bool any_difference = false;
  std::uint64_t abs_at = 0, rel_at = 0;
  for (std::size_t i = 0; i < a.numbers.size(); ++i) {
    const double x = a.numbers[i], y = b.numbers[i];
    if (same_bits(x, y) || (std::isnan(x) && std::isnan(y))) continue;
    any_difference = true;
    // One NaN, or infinities of opposite sign, count as an infinite deviation.
    const double dev = std::isnan(x) || std::isnan(y) ? INFINITY : std::fabs(x - y);
    const double rel = dev == 0.0 ? 0.0 : y == 0.0 ? INFINITY : dev / std::fabs(y);
    if (!(dev <= o.atol + o.rtol * std::fabs(y))) ++d.count_exceeding;
    if (dev > d.max_abs || (std::isnan(d.max_abs))) {
      d.max_abs = dev;
      abs_at = i;
      d.a_at_max_abs = x;
      d.b_at_max_abs = y;
    }
    if (rel > d.max_rel) {
      d.max_rel = rel;
      rel_at = i;
    }
  }
  if (!any_difference) return;
  d.status = d.count_exceeding > 0 ? DiffStatus::exceeds_tolerance : DiffStatus::within_tolerance;
  d.max_abs_index = multi_index(abs_at, a.shape);
  d.max_rel_index = multi_index(rel_at, a.shape);
}

// The time of the row where the largest deviation is, when the group has a time axis.
std::optional<double> time_of_row(const H5File& f, const Item& item, std::uint64_t row, std::uint64_t rows) {
  const std::string group = item.object.substr(0, std::max<std::size_t>(item.object.rfind('/'), 1));
  const std::string time_path = join(group, "time");
  if (time_path == item.object || f.object_type(time_path) != ObjectType::float_dataset) return std::nullopt;
  const auto shape = f.dataset_shape(time_path);
  if (shape.size() != 1 || shape[0] != rows) return std::nullopt;
  return f.read_vector(time_path)[row];
}

// "-12: text". Built with append, not "-" + std::to_string(...), which trips GCC 12's false
// -Wrestrict warning at -O3 (a known GCC 12 false positive with std::string operator+).
std::string numbered(char sign, std::size_t line, const std::string& text) {
  std::string out(1, sign);
  out.append(std::to_string(line)).append(": ").append(text);
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

std::vector<std::string> default_diff_ignores() {
  // The program writes the times and the host as attributes of /provenance
  // (sim::write_provenance); wall_time also names other timings (by name, anywhere).
  return {"/provenance@start_time", "/provenance@end_time", "/provenance@hostname", "wall_time"};
}

namespace {
std::string shortest(double x) {
  std::ostringstream os;
  os << x;  // "-1", "1e-06", "nan": readable in a message
  return os.str();
}
}  // namespace

std::vector<std::string> DiffOptions::validate() const {
  std::vector<std::string> problems;
  if (!(atol >= 0.0 && std::isfinite(atol)))
    problems.push_back("atol = " + shortest(atol) + ": allowed [0, inf)");
  if (!(rtol >= 0.0 && std::isfinite(rtol)))
    problems.push_back("rtol = " + shortest(rtol) + ": allowed [0, inf)");
  for (const auto& p : config_paths)
    if (p.empty() || p.front() != '/') problems.push_back("config_paths entry '" + p + "': must start with '/'");
  for (const auto& p : informational)
    if (p.empty() || p.front() != '/') problems.push_back("informational entry '" + p + "': must start with '/'");
  for (const auto& p : ignore)
    if (p.empty()) problems.push_back("ignore entry is empty: give a path ('/final_state') or a name");
  return problems;
}

const char* to_string(DiffStatus status) {
  switch (status) {
    case DiffStatus::equal:
      return "equal";
    case DiffStatus::within_tolerance:
      return "within tolerance";
    case DiffStatus::exceeds_tolerance:
      return "EXCEEDS tolerance";
    case DiffStatus::shape_mismatch:
      return "SHAPE differs";
    case DiffStatus::type_mismatch:
      return "TYPE differs";
    case DiffStatus::only_in_a:
      return "only in A";
    case DiffStatus::only_in_b:
      return "only in B";
    case DiffStatus::text_differs:
      return "text differs";
  }
  return "?";
}

std::vector<std::string> diff_lines(const std::string& a, const std::string& b) {
  const auto la = split_lines(a), lb = split_lines(b);
  const std::size_t n = la.size(), m = lb.size();
  std::vector<std::string> out;
  // LCS table: fine for configuration files (hundreds of lines). Beyond a few million cells,
  // fall back to comparing line by line in place.
  constexpr std::size_t kMaxCells = 4'000'000;
  if (n * m > kMaxCells) {
    for (std::size_t i = 0; i < std::max(n, m); ++i) {
      if (i < n && i < m && la[i] == lb[i]) continue;
      if (i < n) out.push_back(numbered('-', i + 1, la[i]));
      if (i < m) out.push_back(numbered('+', i + 1, lb[i]));
    }
    return out;
  }
  std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
  auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      at(i, j) = la[i] == lb[j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && la[i] == lb[j]) {
      ++i;
      ++j;
    } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
      out.push_back(numbered('-', i + 1, la[i]));  // the old line first, as diff -u does
      ++i;
    } else {
      out.push_back(numbered('+', j + 1, lb[j]));
      ++j;
    }
  }
  return out;
}

bool DiffReport::passed() const { return failure_count() == 0; }

std::size_t DiffReport::failure_count() const {
  return static_cast<std::size_t>(
      std::count_if(entries.begin(), entries.end(), [](const DatasetDiff& d) { return d.fails; }));
}

DiffReport compare_files(const std::filesystem::path& a, const std::filesystem::path& b,
                         const DiffOptions& options) {
  if (const auto problems = options.validate(); !problems.empty()) {
    std::string msg = "invalid diff options:";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
  }
  const H5File fa = H5File::open_read(a);
  const H5File fb = H5File::open_read(b);
  std::map<std::string, Item> items_a, items_b;
  collect(fa, "/", items_a);
  collect(fb, "/", items_b);
  std::map<std::string, Item> all = items_a;
  all.insert(items_b.begin(), items_b.end());

  DiffReport report;
  report.a = a;
  report.b = b;
  report.options = options;
  for (const auto& [key, item] : all) {
    if (matches_any(item, options.ignore)) {
      report.ignored.push_back(key);
      continue;
    }
    DatasetDiff d;
    d.path = key;
    d.is_config = matches_any(item, options.config_paths);
    d.informational = !d.is_config && matches_any(item, options.informational);
    const bool in_a = items_a.count(key) > 0, in_b = items_b.count(key) > 0;
    if (!in_a || !in_b) {
      d.status = in_a ? DiffStatus::only_in_a : DiffStatus::only_in_b;
    } else {
      const Value va = load(fa, item), vb = load(fb, item);
      d.shape_a = va.shape;
      d.shape_b = vb.shape;
      d.is_text = va.kind == Value::Kind::text;
      if (va.kind != vb.kind || va.integer != vb.integer || va.kind == Value::Kind::other) {
        d.status = DiffStatus::type_mismatch;
      } else if (va.shape != vb.shape) {
        d.status = DiffStatus::shape_mismatch;
      } else if (va.kind == Value::Kind::text) {
        d.element_count = 1;
        if (va.text != vb.text) {
          d.status = DiffStatus::text_differs;
          d.differing_lines = diff_lines(va.text, vb.text);
        }
      } else {
        d.element_count = va.numbers.size();
        compare_numbers(va, vb, options, d);
        if (d.status != DiffStatus::equal && item.attribute.empty() && !va.shape.empty())
          d.time_at_max_abs = time_of_row(fb, item, d.max_abs_index[0], va.shape[0]);
      }
    }
    if (d.is_config && d.status != DiffStatus::equal) {
      report.configurations_differ = true;
      for (const auto& line : d.differing_lines) report.config_diff.push_back(key + ": " + line);
      if (d.differing_lines.empty()) report.config_diff.push_back(key + ": " + to_string(d.status));
    }
    const bool bad = d.status != DiffStatus::equal && d.status != DiffStatus::within_tolerance;
    d.fails = bad && (d.is_config ? options.config_policy == ConfigPolicy::fail : !d.informational);
    report.entries.push_back(std::move(d));
  }
  return report;
}

}  // namespace saltation::io

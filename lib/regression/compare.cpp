#include "regression/compare.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "io/diff_report.hpp"
#include "io/h5_file.hpp"
#include "io/h5_tree.hpp"

namespace saltation::regression {
namespace {

// A rule's prefix is a plain string prefix ("/trajectory/position" covers position_0 and
// position_1), so more specific rules must come first.
bool starts_with(const std::string& key, const std::string& prefix) {
  return key.compare(0, prefix.size(), prefix) == 0;
}

// The object a key belongs to for rule matching: a dataset's attributes go with the dataset
// (compare_files ignores them together); a group's attributes stand alone.
std::string owner_of(const std::string& key, const std::set<std::string>& datasets) {
  const auto at = key.find('@');
  if (at == std::string::npos) return key;
  const std::string object = key.substr(0, at);
  return datasets.count(object) ? object : key;
}

}  // namespace

std::size_t TierResult::failure_count() const {
  return static_cast<std::size_t>(
      std::count_if(entries.begin(), entries.end(), [](const TierEntry& e) { return e.diff.fails; }));
}

std::vector<TierRow> shown_rows(const TierResult& tight, const TierResult& physics, bool verbose) {
  std::map<std::string, const TierEntry*> physics_of;
  for (const auto& e : physics.entries) physics_of[e.diff.path] = &e;
  std::vector<TierRow> rows;
  for (const auto& e : tight.entries) {
    const bool quiet_info = e.diff.informational && !e.diff.fails;
    if (!verbose && (e.diff.status == io::DiffStatus::equal || quiet_info)) continue;
    const auto it = physics_of.find(e.diff.path);
    rows.push_back({&e, it == physics_of.end() ? nullptr : it->second});
  }
  return rows;
}

TierResult compare_tight(const std::filesystem::path& result, const std::filesystem::path& reference) {
  io::DiffOptions options;
  options.rtol = kTightRelative;
  const io::DiffReport report = io::compare_files(result, reference, options);
  TierResult tier;
  tier.tier = "tight";
  tier.passed = report.passed();
  for (const auto& d : report.entries) tier.entries.push_back({d, options.atol, options.rtol, "tight"});
  tier.configurations_differ = report.configurations_differ;
  tier.config_diff = report.config_diff;
  return tier;
}

TierResult compare_physics(const std::filesystem::path& result, const std::filesystem::path& reference,
                           const std::vector<ToleranceRule>& rules) {
  // Every key of either file, assigned to the first rule matching its owner (rules.size():
  // no rule, exact).
  std::set<std::string> keys, datasets;
  for (const auto& path : {result, reference}) {
    const io::H5File f = io::H5File::open_read(path);
    for (const auto& k : io::list_entries(f)) {
      keys.insert(k);
      if (k.find('@') == std::string::npos) datasets.insert(k);
    }
  }
  std::map<std::string, std::size_t> group_of;  // owner -> rule index
  for (const auto& k : keys) {
    const std::string owner = owner_of(k, datasets);
    std::size_t g = rules.size();
    for (std::size_t r = 0; r < rules.size(); ++r)
      if (starts_with(owner, rules[r].prefix)) {
        g = r;
        break;
      }
    group_of[owner] = g;
  }
  TierResult tier;
  tier.tier = "physics";
  tier.passed = true;
  for (std::size_t g = 0; g <= rules.size(); ++g) {
    io::DiffOptions options;
    if (g < rules.size()) {
      options.atol = rules[g].atol;
      options.rtol = rules[g].rtol;
    }
    bool any = false;
    for (const auto& [owner, group] : group_of) {
      if (group != g) options.ignore.push_back(owner);
      else any = true;
    }
    if (!any) continue;
    const io::DiffReport report = io::compare_files(result, reference, options);
    for (const auto& d : report.entries)
      tier.entries.push_back({d, options.atol, options.rtol, g < rules.size() ? rules[g].prefix : "exact"});
    tier.passed = tier.passed && report.passed();
    if (report.configurations_differ) {
      tier.configurations_differ = true;
      tier.config_diff = report.config_diff;
    }
  }
  std::sort(tier.entries.begin(), tier.entries.end(),
            [](const TierEntry& a, const TierEntry& b) { return a.diff.path < b.diff.path; });
  return tier;
}

nlohmann::json to_json(const TierResult& t) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& e : t.entries) {
    nlohmann::json j = io::summary_json(e.diff);
    j["atol"] = e.atol;
    j["rtol"] = e.rtol;
    j["rule"] = e.rule;
    entries.push_back(std::move(j));
  }
  return {{"tier", t.tier},
          {"passed", t.passed},
          {"failure_count", t.failure_count()},
          {"configurations_differ", t.configurations_differ},
          {"config_diff", t.config_diff},
          {"entries", entries}};
}

}  // namespace saltation::regression

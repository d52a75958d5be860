// `saltation diff A.h5 B.h5`: the users' audit tool for regression changes (issue 7).
// Compares two outputs dataset by dataset (io::compare_files) and prints, per curve, the
// largest absolute and relative deviation and where it happens. Exit status: 0 within
// tolerance, 1 past it (or configurations differ under --config-must-match), 2 when a file cannot be read (or the options are invalid).
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "io/diff_report.hpp"
#include "io/file_diff.hpp"

namespace {

namespace io = saltation::io;

constexpr int kExitPast = 1;
constexpr int kExitUnreadable = 2;
constexpr std::size_t kMaxTextLines = 20;  // of one text diff in the table; --json has all

struct DiffArgs {
  std::string a, b;
  double atol = 0.0, rtol = 0.0;
  std::vector<std::string> ignore;
  bool no_default_ignores = false;
  bool config_must_match = false;
  bool brief = false;
  bool json = false;
};

void print_table(const io::DiffReport& r, bool brief) {
  fmt::print("A: {}\nB: {} (reference)\n", r.a.string(), r.b.string());
  fmt::print("pass if |A - B| <= atol + rtol*|B|, with atol = {}, rtol = {}\n", r.options.atol, r.options.rtol);
  if (r.configurations_differ) {
    fmt::print("\n*** CONFIGURATIONS DIFFER ***  ('-' lines are A's, '+' lines are B's)\n");
    for (const auto& line : r.config_diff) fmt::print("    {}\n", line);
  }
  std::vector<const io::DatasetDiff*> rows;
  for (const auto& d : r.entries)
    if (!brief || d.status != io::DiffStatus::equal) rows.push_back(&d);
  std::size_t w = std::string("dataset").size();
  std::size_t ws = std::string("shape").size();
  std::size_t ww = std::string("where (max abs)").size();
  for (const auto* d : rows) {
    w = std::max(w, d->path.size());
    ws = std::max(ws, io::shape_text(d->shape_a).size());
    ww = std::max(ww, io::where_text(*d).size());
  }
  fmt::print("\n{:<{}}  {:<{}}  {:>10}  {:<{}}  {:>10}  {}\n", "dataset", w, "shape", ws, "max |A-B|",
             "where (max abs)", ww, "max rel", "status");
  fmt::print("{}\n", std::string(w + ws + ww + 50, '-'));
  for (const auto* d : rows) {
    const bool numeric = io::compares_numbers(*d);
    fmt::print("{:<{}}  {:<{}}  {:>10}  {:<{}}  {:>10}  {}\n", d->path, w, io::shape_text(d->shape_a), ws,
               numeric ? io::deviation_text(d->max_abs) : "-", numeric ? io::where_text(*d) : "-", ww,
               numeric ? io::deviation_text(d->max_rel) : "-", io::status_text(*d, io::MismatchShapes::named));
    if (d->status == io::DiffStatus::text_differs && !d->is_config) {
      const std::size_t shown = std::min(d->differing_lines.size(), kMaxTextLines);
      for (std::size_t i = 0; i < shown; ++i) fmt::print("    {}\n", d->differing_lines[i]);
      if (shown < d->differing_lines.size())
        fmt::print("    ... {} more lines (see --json)\n", d->differing_lines.size() - shown);
    }
  }
  if (brief && rows.empty()) fmt::print("(all {} entries equal)\n", r.entries.size());
  if (!r.ignored.empty()) fmt::print("\nignored ({}): {}\n", r.ignored.size(), fmt::join(r.ignored, ", "));
  const std::size_t failures = r.failure_count();
  fmt::print("\nresult: {} ({} entries compared, {} past tolerance or mismatched{})\n",
             r.passed() ? "WITHIN TOLERANCE" : "PAST TOLERANCE", r.entries.size(), failures,
             r.configurations_differ ? ", configurations differ" : "");
}

void run_diff(const DiffArgs& args) {
  io::DiffOptions options;
  options.atol = args.atol;
  options.rtol = args.rtol;
  if (args.no_default_ignores) options.ignore.clear();
  options.ignore.insert(options.ignore.end(), args.ignore.begin(), args.ignore.end());
  options.config_policy = args.config_must_match ? io::ConfigPolicy::fail : io::ConfigPolicy::report;
  io::DiffReport report;
  try {
    report = io::compare_files(args.a, args.b, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "saltation diff: cannot compare: {}\n", e.what());
    throw CLI::RuntimeError(kExitUnreadable);
  }
  if (args.json) {
    fmt::print("{}\n", io::to_json(report).dump(2));
  } else {
    print_table(report, args.brief);
  }
  std::fflush(stdout);
  if (!report.passed()) throw CLI::RuntimeError(kExitPast);  // main() returns this exit code
}

void register_diff(CLI::App& parent) {
  auto* cmd = parent.add_subcommand(
      "diff",
      "Compare two HDF5 outputs dataset by dataset; exit 0 within tolerance, 1 past it, 2 if unreadable");
  auto args = std::make_shared<DiffArgs>();
  cmd->add_option("A", args->a, "File to check")->required();
  cmd->add_option("B", args->b, "Reference file (rtol is relative to B)")->required();
  cmd->add_option("--atol", args->atol, "Absolute tolerance (default 0: exact)");
  cmd->add_option("--rtol", args->rtol, "Relative tolerance (default 0: exact)");
  cmd->add_option("--ignore", args->ignore,
                  "Skip a path ('/final_state': it, its children and attributes) or a name ('wall_time') "
                  "anywhere; repeatable, added to the defaults");
  cmd->add_flag("--no-default-ignores", args->no_default_ignores,
                "Also compare what is ignored by default (start/end time, wall time, hostname)");
  cmd->add_flag("--config-must-match", args->config_must_match,
                "Fail (exit 1) when the configurations differ, even if every number is within tolerance");
  cmd->add_flag("--brief", args->brief, "Show only the entries that differ");
  cmd->add_flag("--json", args->json, "Print the full report as JSON");
  cmd->callback([args] { run_diff(*args); });
}

const saltation::app::CommandRegistration reg{"diff", register_diff};

}  // namespace

// compare_files: the regression audit engine finds what changed, where, and by how much.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <optional>

#include "io/file_diff.hpp"
#include "io/h5_file.hpp"
#include "sim/provenance_file.hpp"
#include "temp_dir.hpp"

using namespace saltation::io;
using saltation::io::testing::TempDir;

namespace {

const std::string kConfig = "# test run\n[wind]\nshear_velocity = 1.2\n[bed]\ngrains = 1400\n";

struct RunData {
  std::vector<double> time, M, Q;
  Eigen::MatrixXd profile = Eigen::MatrixXd(6, 4);
  std::string config = kConfig;
  std::string git_commit = "abc123";
  std::string start_time = "2025-01-01T00:00:00Z";
  std::string end_time = "2025-01-01T01:00:00Z";
  std::string hostname = "node-a";
  std::optional<std::chrono::steady_clock::time_point> started;  // /provenance@wall_time: NaN without
  double snapshot_time = 0.5;
  RunData() {
    for (int i = 0; i < 100; ++i) {
      time.push_back(0.005 * i);
      M.push_back(0.02 * (1.0 - std::exp(-time.back() / 0.1)));  // ~1e-2: relative != absolute
      Q.push_back(0.03 * M.back());
    }
    for (Eigen::Index i = 0; i < profile.size(); ++i) profile(i) = 1.0 + static_cast<double>(i);
  }
};

void write_run(const std::filesystem::path& p, const RunData& d,
               const std::function<void(H5File&)>& extra = {}) {
  H5File f = H5File::create(p);
  // The provenance as every file of the program has it (the program's own writer).
  saltation::sim::Provenance provenance;
  provenance.config_toml = d.config;
  provenance.git_commit = d.git_commit;
  provenance.start_time = d.start_time;
  provenance.end_time = d.end_time;
  provenance.hostname = d.hostname;
  provenance.started = d.started;
  saltation::sim::write_provenance(f, provenance);
  f.write("/timeseries/time", d.time, "s");
  f.write("/timeseries/M", d.M, "kg/m^2");
  f.write("/timeseries/Q", d.Q, "kg/(m s)");
  f.write_matrix("/profiles/density", d.profile);
  f.create_group("/snapshots/000000");
  f.set_attribute("/snapshots/000000", "time", d.snapshot_time);
  if (extra) extra(f);
  f.commit();
}

const DatasetDiff& entry(const DiffReport& r, const std::string& path) {
  for (const auto& d : r.entries)
    if (d.path == path) return d;
  throw std::runtime_error("no entry " + path);
}

bool has_entry(const DiffReport& r, const std::string& path) {
  return std::any_of(r.entries.begin(), r.entries.end(), [&](const DatasetDiff& d) { return d.path == path; });
}

}  // namespace

TEST(CompareFiles, IdenticalFilesAreEqualEverywhere) {
  TempDir dir;
  write_run(dir / "a.h5", RunData{});
  write_run(dir / "b.h5", RunData{});
  const DiffReport r = compare_files(dir / "a.h5", dir / "b.h5");
  EXPECT_TRUE(r.passed());
  EXPECT_FALSE(r.configurations_differ);
  for (const auto& d : r.entries) EXPECT_EQ(d.status, DiffStatus::equal) << d.path;
  // Datasets and attributes are all visited.
  for (const char* p : {"/timeseries/M", "/timeseries/M@units", "/profiles/density", "/snapshots/000000@time",
                        "/provenance/config", "/provenance@git_commit"})
    EXPECT_TRUE(has_entry(r, p)) << p;
}

TEST(CompareFiles, FindsOneElementOffByOneMillionthWithItsIndexAndTime) {
  TempDir dir;
  RunData a, b;
  a.M[37] += 1e-6;
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  const DiffReport r = compare_files(dir / "a.h5", dir / "b.h5");
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.failure_count(), 1u);
  const auto& m = entry(r, "/timeseries/M");
  EXPECT_EQ(m.status, DiffStatus::exceeds_tolerance);
  EXPECT_EQ(m.count_exceeding, 1u);
  EXPECT_EQ(m.element_count, 100u);
  EXPECT_EQ(m.max_abs, std::fabs(a.M[37] - b.M[37]));  // the same subtraction, exactly
  EXPECT_NEAR(m.max_abs, 1e-6, 1e-15);  // 1e-6 up to rounding of M[37] ~ 0.02 (ulp ~ 3.5e-18)
  EXPECT_EQ(m.max_abs_index, (std::vector<std::uint64_t>{37}));
  EXPECT_EQ(m.max_rel_index, (std::vector<std::uint64_t>{37}));
  EXPECT_DOUBLE_EQ(m.max_rel, m.max_abs / b.M[37]);
  ASSERT_TRUE(m.time_at_max_abs.has_value());
  EXPECT_EQ(*m.time_at_max_abs, b.time[37]);
  EXPECT_EQ(m.a_at_max_abs, a.M[37]);
  EXPECT_EQ(m.b_at_max_abs, b.M[37]);
  EXPECT_EQ(entry(r, "/timeseries/Q").status, DiffStatus::equal);
}

TEST(CompareFiles, TwoDimensionalIndexIsReported) {
  TempDir dir;
  RunData a, b;
  a.profile(3, 1) += 0.5;
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  const DiffReport report = compare_files(dir / "a.h5", dir / "b.h5");
  const auto& d = entry(report, "/profiles/density");
  EXPECT_EQ(d.max_abs_index, (std::vector<std::uint64_t>{3, 1}));
  EXPECT_EQ(d.max_abs, 0.5);
  EXPECT_FALSE(d.time_at_max_abs.has_value());  // /profiles has no time axis here
}

TEST(CompareFiles, ToleranceIsAtolPlusRtolTimesReference) {
  TempDir dir;
  RunData a, b;
  a.M.assign(100, 1.0);  // |a - b| = 1, |b| = 2: exactly representable
  b.M.assign(100, 2.0);
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  auto status = [&](double atol, double rtol) {
    DiffOptions o;
    o.atol = atol;
    o.rtol = rtol;
    return entry(compare_files(dir / "a.h5", dir / "b.h5", o), "/timeseries/M").status;
  };
  EXPECT_EQ(status(1.0, 0.0), DiffStatus::within_tolerance);  // boundary is inclusive
  EXPECT_EQ(status(0.5, 0.25), DiffStatus::within_tolerance);  // 0.5 + 0.25 * 2 = 1
  EXPECT_EQ(status(0.0, 0.5), DiffStatus::within_tolerance);   // relative to b = 2, not a = 1
  EXPECT_EQ(status(0.5, 0.24), DiffStatus::exceeds_tolerance);
  EXPECT_EQ(status(0.0, 0.0), DiffStatus::exceeds_tolerance);
}

TEST(CompareFiles, ToleranceOnTheMillionthDeviation) {
  TempDir dir;
  RunData a, b;
  a.M[37] *= 1.0 + 1e-6;
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  DiffOptions loose, tight;
  loose.rtol = 2e-6;
  tight.rtol = 5e-7;
  EXPECT_TRUE(compare_files(dir / "a.h5", dir / "b.h5", loose).passed());
  EXPECT_FALSE(compare_files(dir / "a.h5", dir / "b.h5", tight).passed());
}

TEST(CompareFiles, ShapeTypeAndMembershipDifferencesFail) {
  TempDir dir;
  RunData a, b;
  b.Q.pop_back();
  write_run(dir / "a.h5", a, [](H5File& f) {
    f.write("/timeseries/extra", std::vector<double>{1});
    f.write("/counts/n", std::vector<double>{1, 2});
  });
  write_run(dir / "b.h5", b, [](H5File& f) { f.write("/counts/n", std::vector<std::int64_t>{1, 2}); });
  const DiffReport r = compare_files(dir / "a.h5", dir / "b.h5");
  EXPECT_FALSE(r.passed());
  const auto& q = entry(r, "/timeseries/Q");
  EXPECT_EQ(q.status, DiffStatus::shape_mismatch);
  EXPECT_EQ(q.shape_a, (std::vector<std::uint64_t>{100}));
  EXPECT_EQ(q.shape_b, (std::vector<std::uint64_t>{99}));
  EXPECT_EQ(entry(r, "/timeseries/extra").status, DiffStatus::only_in_a);
  EXPECT_FALSE(has_entry(r, "/timeseries/extra@units"));  // written without units: no attribute
  EXPECT_EQ(entry(r, "/counts/n").status, DiffStatus::type_mismatch);
  EXPECT_EQ(r.failure_count(), 3u);
  const DiffReport back = compare_files(dir / "b.h5", dir / "a.h5");
  EXPECT_EQ(entry(back, "/timeseries/extra").status, DiffStatus::only_in_b);
}

TEST(CompareFiles, ConfigurationsDifferWithTheLines) {
  TempDir dir;
  RunData a, b;
  b.config = "# test run\n[wind]\nshear_velocity = 1.3\n[bed]\ngrains = 1400\n";
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  const DiffReport r = compare_files(dir / "a.h5", dir / "b.h5");
  EXPECT_TRUE(r.configurations_differ);
  EXPECT_EQ(r.config_diff, (std::vector<std::string>{"/provenance/config: -3: shear_velocity = 1.2",
                                                     "/provenance/config: +3: shear_velocity = 1.3"}));
  EXPECT_TRUE(r.passed()) << "by default differing configurations are reported, not failed";
  DiffOptions strict;
  strict.config_policy = ConfigPolicy::fail;
  EXPECT_FALSE(compare_files(dir / "a.h5", dir / "b.h5", strict).passed());
}

TEST(CompareFiles, IgnoresAndInformationalEntries) {
  TempDir dir;
  RunData a, b;
  b.start_time = "2025-06-01T12:00:00Z";  // ignored by default
  b.end_time = "2025-06-01T13:00:00Z";    // ignored by default
  b.git_commit = "def456";                // informational: shown, never fails
  b.hostname = "node-b";                  // ignored by default
  a.started = std::chrono::steady_clock::now() - std::chrono::seconds(5);  // wall times of 5 s and
  b.started = std::chrono::steady_clock::now() - std::chrono::seconds(100);  // 100 s: ignored by default
  a.M[5] += 1.0;
  write_run(dir / "a.h5", a, [](H5File& f) { f.write("/timeseries/wall_time", std::vector<double>{1.0}); });
  write_run(dir / "b.h5", b, [](H5File& f) { f.write("/timeseries/wall_time", std::vector<double>{2.0}); });
  DiffOptions o;
  const DiffReport r = compare_files(dir / "a.h5", dir / "b.h5", o);
  EXPECT_FALSE(has_entry(r, "/provenance@start_time"));
  EXPECT_FALSE(has_entry(r, "/provenance@end_time"));
  EXPECT_FALSE(has_entry(r, "/provenance@hostname"));
  EXPECT_FALSE(has_entry(r, "/provenance@wall_time"));
  EXPECT_FALSE(has_entry(r, "/timeseries/wall_time"));  // by name, anywhere
  EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "/provenance@start_time"), r.ignored.end());
  EXPECT_NE(std::find(r.ignored.begin(), r.ignored.end(), "/provenance@end_time"), r.ignored.end());
  // Nothing else differs in text: the times do not show up as "text differs" anywhere.
  for (const auto& e : r.entries)
    if (e.status == DiffStatus::text_differs) {
      EXPECT_EQ(e.path, "/provenance@git_commit");
    }
  const auto& g = entry(r, "/provenance@git_commit");
  EXPECT_EQ(g.status, DiffStatus::text_differs);
  EXPECT_TRUE(g.informational);
  EXPECT_FALSE(g.fails);
  EXPECT_EQ(r.failure_count(), 1u);  // only M
  o.ignore.push_back("/timeseries/M");  // the dataset and its attributes
  const DiffReport r2 = compare_files(dir / "a.h5", dir / "b.h5", o);
  EXPECT_TRUE(r2.passed());
  EXPECT_FALSE(has_entry(r2, "/timeseries/M@units"));
  o.ignore = default_diff_ignores();
  o.ignore.push_back("M");  // by name
  EXPECT_TRUE(compare_files(dir / "a.h5", dir / "b.h5", o).passed());
  o.ignore.clear();  // nothing ignored: start_time and wall_time now count
  const DiffReport r3 = compare_files(dir / "a.h5", dir / "b.h5", o);
  EXPECT_EQ(entry(r3, "/timeseries/wall_time").status, DiffStatus::exceeds_tolerance);
  EXPECT_EQ(entry(r3, "/provenance@start_time").status, DiffStatus::text_differs);
  EXPECT_TRUE(entry(r3, "/provenance@start_time").informational);
  EXPECT_EQ(entry(r3, "/provenance@hostname").status, DiffStatus::text_differs);
  EXPECT_EQ(entry(r3, "/provenance@wall_time").status, DiffStatus::exceeds_tolerance);
  EXPECT_TRUE(entry(r3, "/provenance@wall_time").informational);
}

TEST(CompareFiles, NanEqualsNanButNotANumber) {
  TempDir dir;
  RunData a, b;
  a.M[1] = b.M[1] = std::nan("");
  a.M[2] = std::nan("");
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  const DiffReport report = compare_files(dir / "a.h5", dir / "b.h5");
  const auto& m = entry(report, "/timeseries/M");
  EXPECT_EQ(m.count_exceeding, 1u);
  EXPECT_EQ(m.max_abs_index, (std::vector<std::uint64_t>{2}));
  EXPECT_TRUE(std::isinf(m.max_abs));
}

TEST(CompareFiles, NumericAttributesAreCompared) {
  TempDir dir;
  RunData a, b;
  a.snapshot_time = 0.5 + 1e-9;
  write_run(dir / "a.h5", a);
  write_run(dir / "b.h5", b);
  const DiffReport report = compare_files(dir / "a.h5", dir / "b.h5");
  const auto& t = entry(report, "/snapshots/000000@time");
  EXPECT_EQ(t.status, DiffStatus::exceeds_tolerance);
  EXPECT_TRUE(t.max_abs_index.empty());  // a scalar
}

TEST(CompareFiles, UnreadableInputAndBadOptionsThrow) {
  TempDir dir;
  write_run(dir / "a.h5", RunData{});
  EXPECT_THROW((void)compare_files(dir / "a.h5", dir / "missing.h5"), std::runtime_error);
  DiffOptions o;
  o.atol = -1;
  o.rtol = NAN;
  try {
    (void)compare_files(dir / "a.h5", dir / "a.h5", o);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("atol = -1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rtol = nan"), std::string::npos) << msg;  // every problem at once
  }
}

TEST(DiffLines, MinimalLineDiff) {
  EXPECT_TRUE(diff_lines("a\nb\nc\n", "a\nb\nc\n").empty());
  EXPECT_EQ(diff_lines("a\nb\nc\n", "a\nx\nc\nd\n"), (std::vector<std::string>{"-2: b", "+2: x", "+4: d"}));
  EXPECT_EQ(diff_lines("a\nb\n", "b\n"), (std::vector<std::string>{"-1: a"}));
  EXPECT_EQ(diff_lines("", "new\n"), (std::vector<std::string>{"+1: new"}));
}

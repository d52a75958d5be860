#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/h5_file.hpp"
#include "sim/results_folder.hpp"

using namespace saltation;

namespace {
sim::ResultsIdentity full() { return {"full", {{"time.end_time", "3.0"}, {"wind.von_karman", "0.4"}}, {0.4, 0.8}, 15}; }
}  // namespace

TEST(ResultsFolder, EachPresetHasAFolderOfItsOwn) {
  EXPECT_EQ(sim::default_reproduction_folder("full"), "results/paper-reproduction");
  EXPECT_EQ(sim::default_reproduction_folder("quick"), "results/quick-reproduction");
}

TEST(ResultsFolder, TheSameRunMayContinueOrRefit) { EXPECT_EQ(sim::results_conflict(full(), full()), ""); }

TEST(ResultsFolder, AnotherPresetOrConfigurationIsAConflictSayingWhatWasFound) {
  sim::ResultsIdentity quick{"quick", {{"time.end_time", "0.25"}, {"wind.von_karman", "0.4"}}, {0.6, 1.2}, 3};
  const std::string c = sim::results_conflict(full(), quick);
  EXPECT_NE(c.find("preset 'full' (this run: 'quick')"), std::string::npos) << c;
  EXPECT_NE(c.find("15 samples per u* (this run: 3)"), std::string::npos) << c;
  EXPECT_NE(c.find("u* = [0.4, 0.8] m/s (this run: [0.6, 1.2] m/s)"), std::string::npos) << c;
  EXPECT_NE(c.find("time.end_time = 3.0 (this run: 0.25)"), std::string::npos) << c;
  EXPECT_EQ(c.find("von_karman"), std::string::npos) << c;

  sim::ResultsIdentity changed = full();
  changed.config["wind.von_karman"] = "0.41";
  EXPECT_NE(sim::results_conflict(full(), changed).find("wind.von_karman = 0.4 (this run: 0.41)"), std::string::npos);
}

TEST(ResultsFolder, UnknownsAndNewKeysAreNotConflicts) {
  // An interrupted run's bed records only the configuration; a newer build may add keys.
  sim::ResultsIdentity bed_only{"", {{"time.end_time", "3.0"}}, {}, 0};
  sim::ResultsIdentity wanted = full();
  wanted.config["time.new_key"] = "1.0";
  EXPECT_EQ(sim::results_conflict(bed_only, wanted), "");
  EXPECT_EQ(sim::results_conflict(full(), wanted), "");
}

// A folder holds one configuration (issue 28): each reused file is compared with the
// configuration it must have, key by key.
namespace {
const char* kRestitution065 = "[contact]\nrestitution = 0.65\nstiffness = 1e5\n\n[time]\nend_time = 0.25\n";
const char* kRestitution080 = "[contact]\nrestitution = 0.8\nstiffness = 1e5\n\n[time]\nend_time = 0.25\n";

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("saltation_test_results_folder_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

void write_config_file(const std::filesystem::path& path, const std::string& toml) {
  auto f = io::H5File::create(path);
  f.write_string("/provenance/config", toml);
  f.commit();
}
}  // namespace

TEST(ResultsFolder, TomlKeyValuesReadsSectionsAndKeys) {
  const auto kv = sim::toml_key_values(kRestitution065);
  EXPECT_EQ(kv, (std::map<std::string, std::string>{
                    {"contact.restitution", "0.65"}, {"contact.stiffness", "1e5"}, {"time.end_time", "0.25"}}));
}

TEST(ResultsFolder, ConfigDifferencesNameEachKeyWithTheFoundAndTheWantedValue) {
  const auto d = sim::config_differences(kRestitution065, kRestitution080);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, "contact.restitution");
  EXPECT_EQ(d[0].found, "0.65");
  EXPECT_EQ(d[0].wanted, "0.8");
  EXPECT_TRUE(sim::config_differences(kRestitution065, kRestitution065).empty());
}

TEST(ResultsFolder, KeysOnOneSideOnlyAreNotDifferences) {
  // A newer build's key (wanted only) and a key it dropped (found only).
  const std::string newer = std::string(kRestitution065) + "new_key = 1.0\n";
  EXPECT_TRUE(sim::config_differences(kRestitution065, newer).empty());
  EXPECT_TRUE(sim::config_differences(newer, kRestitution065).empty());
  const std::string newer_changed = std::string(kRestitution080) + "new_key = 1.0\n";
  EXPECT_EQ(sim::config_differences(newer, newer_changed).size(), 1u);
}

TEST(ResultsFolder, AFilesConflictNamesTheFileAndEveryDifferingKey) {
  const auto dir = fresh_dir("file_conflict");
  const auto file = dir / "sample_00.h5";
  write_config_file(file, kRestitution065);
  EXPECT_EQ(sim::file_config_conflict(file, kRestitution065), "");
  EXPECT_EQ(sim::file_config_conflict(file, std::string(kRestitution065) + "new_key = 2\n"), "");
  const std::string c = sim::file_config_conflict(file, kRestitution080);
  EXPECT_NE(c.find(file.string() + ": made with contact.restitution = 0.65 (this run: 0.8)"), std::string::npos) << c;
  EXPECT_EQ(c.find("stiffness"), std::string::npos) << c;

  // Unreadable: named as such, or left to the file's own reader.
  const auto junk = dir / "junk.h5";
  std::ofstream(junk) << "not HDF5";
  const std::string u = sim::file_config_conflict(junk, kRestitution080);
  EXPECT_NE(u.find(junk.string() + ": cannot read"), std::string::npos) << u;
  EXPECT_EQ(sim::file_config_conflict(junk, kRestitution080, /*unreadable_is_conflict=*/false), "");
  std::filesystem::remove_all(dir);
}

TEST(ResultsFolder, MovingAsideKeepsEverythingAndLeavesNothingBehind) {
  const auto dir = fresh_dir("move_aside");
  const auto folder = dir / "q1";
  std::filesystem::create_directories(folder / "runs");
  std::ofstream(folder / "runs" / "sample_00.h5") << "old";
  const auto moved = sim::move_results_aside(folder / "");  // a trailing '/' as typed
  EXPECT_FALSE(std::filesystem::exists(folder));
  EXPECT_EQ(moved.parent_path(), dir);
  EXPECT_EQ(moved.filename().string().rfind("q1.replaced-", 0), 0u) << moved;
  EXPECT_EQ(moved.filename().string().size(), std::string("q1.replaced-20261218T101530Z").size()) << moved;
  EXPECT_TRUE(std::filesystem::exists(moved / "runs" / "sample_00.h5"));
  // Again within the same second: a name of its own, the first one untouched.
  std::filesystem::create_directories(folder);
  const auto again = sim::move_results_aside(folder);
  EXPECT_NE(again, moved);
  EXPECT_TRUE(std::filesystem::exists(moved / "runs" / "sample_00.h5"));
  EXPECT_FALSE(std::filesystem::exists(folder));
  std::filesystem::remove_all(dir);
}

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "reproduction/analysis_plan.hpp"
#include "reproduction/results_folder.hpp"

using namespace saltation;

namespace {
std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A configuration as /provenance/config records it (TOML, `key = value` under its section);
// only the end time is compared here.
std::string config_toml(const std::string& end_time) { return "[time]\nend_time = " + end_time + "\n"; }

sim::ResultsIdentity identity_of(const std::string& preset, const std::string& end_time, std::size_t samples) {
  return {preset, sim::toml_key_values(config_toml(end_time)), {0.6, 1.2}, samples};
}

void write_fits(const std::filesystem::path& dir, const sim::ResultsIdentity& id, const std::string& end_time) {
  nlohmann::json j{{"run_info", {{"preset", id.preset}}},
                   {"config", config_toml(end_time)},
                   {"samples", id.samples},
                   {"points", nlohmann::json::array()}};
  for (double u : id.shear_velocities) j["points"].push_back({{"shear_velocity", u}});
  std::ofstream(dir / "fits.json") << j.dump(2);
}
}  // namespace

TEST(ReproduceFolder, AnEmptyOrMatchingFolderIsWritten) {
  const auto dir = fresh_folder("reproduce_folder_same");
  EXPECT_NO_THROW(reproduction::check_results_folder(dir / "new", identity_of("quick", "0.25", 3), {}, false));
  EXPECT_NO_THROW(reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, false));
  write_fits(dir, identity_of("quick", "0.25", 3), "0.25");
  EXPECT_NO_THROW(reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, false));
}

TEST(ReproduceFolder, ResultsOfAnotherPresetAreNotOverwrittenWithoutForce) {
  const auto dir = fresh_folder("reproduce_folder_full");
  write_fits(dir, identity_of("full", "3.0", 15), "3.0");
  try {
    reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, false);
    FAIL() << "a quick run was allowed to write over full results";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir.string()), std::string::npos) << m;
    EXPECT_NE(m.find("preset 'full' (this run: 'quick')"), std::string::npos) << m;
    EXPECT_NE(m.find("time.end_time = 3.0 (this run: 0.25)"), std::string::npos) << m;
    EXPECT_NE(m.find("--force"), std::string::npos) << m;
  }
  // --force moves the whole folder aside, and says where.
  std::optional<reproduction::MovedAside> moved;
  EXPECT_NO_THROW(moved = reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, true));
  ASSERT_TRUE(moved.has_value());
  EXPECT_FALSE(std::filesystem::exists(dir));
  EXPECT_TRUE(std::filesystem::exists(moved->to / "fits.json"));
  EXPECT_NE(moved->reason.find("preset 'full' (this run: 'quick')"), std::string::npos) << moved->reason;
  std::filesystem::remove_all(moved->to);
}

TEST(ReproduceFolder, AFileOfAnotherConfigurationIsRefusedByNameEvenWhenFitsJsonMatches) {
  const auto dir = fresh_folder("reproduce_folder_mixed");
  write_fits(dir, identity_of("quick", "0.25", 3), "0.25");
  const std::vector<std::string> files{"q/runs/ustar_1.20/sample_01.h5: made with contact.restitution = 0.8 (this run: 0.65)"};
  try {
    (void)reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), files, false);
    FAIL() << "a folder holding a sample of another configuration was accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(files[0]), std::string::npos) << m;
    EXPECT_NE(m.find("--force"), std::string::npos) << m;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "fits.json"));
  EXPECT_EQ(reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, true), std::nullopt)
      << "--force moved a folder that holds only this run's results";
  EXPECT_TRUE(std::filesystem::exists(dir / "fits.json"));
}

// fits.json of format 1 (no format_version, before issue 29) is read for the folder's
// identity; a format this build does not know is refused by name (issue 29).
TEST(ReproduceFolder, AnOlderFitsJsonIsReadANewerOneRefusedByName) {
  const auto dir = fresh_folder("reproduce_folder_versions");
  write_fits(dir, identity_of("quick", "0.25", 3), "0.25");
  const auto old_identity = reproduction::read_results_identity(dir);
  ASSERT_TRUE(old_identity.has_value());
  EXPECT_EQ(old_identity->preset, "quick");
  EXPECT_EQ(old_identity->samples, 3u);
  nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "fits.json"));
  j["format_version"] = reproduction::kFitsFormatVersion + 1;
  std::ofstream(dir / "fits.json") << j.dump(2);
  try {
    (void)reproduction::check_results_folder(dir, identity_of("quick", "0.25", 3), {}, false);
    FAIL() << "a fits.json of an unknown format was read";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "fits.json").string()), std::string::npos) << m;
    EXPECT_NE(m.find("format_version " + std::to_string(reproduction::kFitsFormatVersion + 1)), std::string::npos) << m;
  }
}

// A crash or kill never leaves a corrupt or half-written file in place of a good one
// (issue 4), and the same content gives the same bytes (regression diffs rely on it).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "io/h5_file.hpp"
#include "temp_dir.hpp"

using namespace saltation::io;
using saltation::io::testing::TempDir;

namespace {

void write_good(const std::filesystem::path& p) {
  H5File f = H5File::create(p);
  f.write("/timeseries/M", std::vector<double>{1.0, 2.0, 3.0}, "kg/m^2");
  f.commit();
}

void expect_good(const std::filesystem::path& p) {
  const H5File r = H5File::open_read(p);
  EXPECT_EQ(r.list("/"), (std::vector<std::string>{"timeseries"}));
  EXPECT_EQ(r.read_vector("/timeseries/M"), (std::vector<double>{1.0, 2.0, 3.0}));
}

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every kind of object the project writes, in a fixed order.
void write_everything(const std::filesystem::path& p) {
  H5File f = H5File::create(p);
  f.write_string("/provenance/config", "[wind]\nshear_velocity = 1.2\n");
  f.write("/provenance/seed", std::vector<std::int64_t>{12345});
  std::vector<double> t(10000), m(10000);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = 0.005 * static_cast<double>(i);
    m[i] = 1.0 - std::exp(-t[i] / 0.3);
  }
  f.write("/timeseries/time", t, "s");  // compressed (automatic, >= 4096 elements)
  f.write("/timeseries/M", m, "kg/m^2");
  Eigen::MatrixXd pos(1410, 3);
  for (Eigen::Index i = 0; i < pos.size(); ++i) pos(i) = std::sin(static_cast<double>(i));
  f.write_matrix("/snapshots/000000/position", pos, DatasetOptions{Compression::none, 4, "m"});
  f.set_attribute("/snapshots/000000", "time", 0.5);
  f.set_attribute("/", "format_version", 1);
  f.commit();
}

}  // namespace

TEST(AtomicCommit, UncommittedFileLeavesNothing) {
  TempDir dir;
  const auto p = dir / "run.h5";
  std::filesystem::path tmp;
  {
    H5File f = H5File::create(p);
    tmp = f.temporary_path();
    EXPECT_NE(tmp, p);
    EXPECT_NE(tmp.string().find(".partial-"), std::string::npos);
    f.write("/x", std::vector<double>{1.0});
    EXPECT_TRUE(std::filesystem::exists(tmp));
    EXPECT_FALSE(std::filesystem::exists(p)) << "the final name appears only on commit";
  }
  EXPECT_FALSE(std::filesystem::exists(p));
  EXPECT_FALSE(std::filesystem::exists(tmp)) << "an abandoned temporary is removed";
}

TEST(AtomicCommit, UncommittedRewriteKeepsPreviousGoodFile) {
  TempDir dir;
  const auto p = dir / "run.h5";
  write_good(p);
  {
    H5File f = H5File::create(p);
    f.write("/timeseries/M", std::vector<double>{9.0});
    f.write("/other", std::vector<double>{9.0});
  }  // e.g. an exception unwound the writer
  expect_good(p);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << "no stray files";
}

TEST(AtomicCommit, CommitReplacesPreviousFile) {
  TempDir dir;
  const auto p = dir / "run.h5";
  write_good(p);
  H5File f = H5File::create(p);
  f.write("/timeseries/M", std::vector<double>{7.0});
  f.commit();
  EXPECT_EQ(H5File::open_read(p).read_vector("/timeseries/M"), (std::vector<double>{7.0}));
}

TEST(AtomicCommit, KilledWriterLeavesPreviousGoodFileIntact) {
  TempDir dir;
  const auto p = dir / "run.h5";
  write_good(p);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child rewrites the file forever; it is killed mid-write. _exit: no gtest teardown.
    ::close(ready[0]);
    try {
      H5File f = H5File::create(p);
      std::vector<double> block(50000, 3.25);
      for (int i = 0;; ++i) {
        f.write("/timeseries/M" + std::to_string(i), block, DatasetOptions{Compression::none, 4, ""});
        if (i == 2) {
          const char c = 'w';
          if (::write(ready[1], &c, 1) != 1) ::_exit(3);
        }
      }
    } catch (...) {
      ::_exit(2);
    }
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1) << "child did not start writing";
  ::close(ready[0]);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let it get further into the write
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child exited by itself: " << status;

  expect_good(p);
  // The killed child's temporary is left behind (nothing can clean up after SIGKILL), under
  // its own name, never under the final one.
  auto stray = p;
  stray += ".partial-" + std::to_string(child);
  EXPECT_TRUE(std::filesystem::exists(stray));
  EXPECT_GT(std::filesystem::file_size(stray), 3 * 50000 * sizeof(double));
}

TEST(Deterministic, SameContentGivesIdenticalBytes) {
  TempDir dir;
  write_everything(dir / "a.h5");
  // Object timestamps have one-second resolution: wait past a tick so they would differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_everything(dir / "b.h5");
  const std::string a = bytes_of(dir / "a.h5");
  const std::string b = bytes_of(dir / "b.h5");
  ASSERT_GT(a.size(), 1410u * 3 * sizeof(double));
  EXPECT_TRUE(a == b) << "files of " << a.size() << " and " << b.size() << " bytes differ";
}

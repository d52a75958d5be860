// io/h5_tree: a copy holds every object and attribute of the source, with the same bits, and
// the listing names them all, sorted.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "io/h5_tree.hpp"
#include "temp_dir.hpp"

using namespace saltation::io;
using saltation::io::testing::TempDir;

namespace {

H5File source(const std::filesystem::path& p) {
  H5File f = H5File::create(p);
  const std::vector<double> v{1.0, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e-300};
  f.write("/a/v", v, "m");
  f.write("/a/n", std::vector<std::int64_t>{3, -4}, DatasetOptions{});
  Eigen::MatrixXd m(2, 3);
  m << 1.0 / 3.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  f.write_matrix("/a/b/m", m);
  f.write_string("/s", "text");
  f.set_attribute("/a", "x", 0.1);
  f.set_attribute("/a/b", "k", std::int64_t{7});
  f.set_attribute("/a/b/m", "note", "why");
  f.commit();
  return H5File::open_read(p);
}

// The copy `copy(from, to)` makes of source(), committed and reopened.
template <typename Copy>
H5File copied(const TempDir& dir, Copy&& copy) {
  const H5File from = source(dir / "from.h5");
  H5File to = H5File::create(dir / "to.h5");
  copy(from, to);
  to.commit();
  return H5File::open_read(dir / "to.h5");
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(H5Tree, CopyTreeCopiesEveryObjectAndAttributeWithItsBits) {
  TempDir dir;
  const H5File c = copied(dir, [](const H5File& from, H5File& to) { copy_tree(from, to, "/"); });
  const H5File from = H5File::open_read(dir / "from.h5");
  EXPECT_EQ(list_entries(c), list_entries(from));
  EXPECT_TRUE(same_bits(c.read_vector("/a/v"), from.read_vector("/a/v")));  // NaN and -0.0 too
  EXPECT_EQ(c.read_int_vector("/a/n"), from.read_int_vector("/a/n"));
  EXPECT_EQ(c.read_matrix("/a/b/m"), from.read_matrix("/a/b/m"));
  EXPECT_EQ(c.read_string("/s"), "text");
  EXPECT_EQ(c.attribute_string("/a/v", "units"), "m");
  EXPECT_EQ(c.attribute_int("/a/b", "k"), 7);
  EXPECT_EQ(c.attribute_string("/a/b/m", "note"), "why");
}

TEST(H5Tree, CopyDatasetBringsItsAttributesAndMakesItsGroups) {
  TempDir dir;
  const H5File c = copied(dir, [](const H5File& from, H5File& to) { copy_dataset(from, to, "/a/b/m"); });
  const H5File from = H5File::open_read(dir / "from.h5");
  EXPECT_EQ(list_entries(c), (std::vector<std::string>{"/a/b/m", "/a/b/m@note"}));
  EXPECT_EQ(c.read_matrix("/a/b/m"), from.read_matrix("/a/b/m"));
}

TEST(H5Tree, ListEntriesNamesDatasetsAndAttributesSorted) {
  TempDir dir;
  const H5File f = source(dir / "from.h5");
  EXPECT_EQ(list_entries(f), (std::vector<std::string>{"/a/b/m", "/a/b/m@note", "/a/b@k", "/a/n", "/a/v", "/a/v@units",
                                                       "/a@x", "/s"}));
}

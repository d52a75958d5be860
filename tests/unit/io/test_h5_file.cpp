// H5File round trips of every stored type, and the errors a user sees.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "io/h5_file.hpp"
#include "temp_dir.hpp"

using namespace saltation::io;
using saltation::io::testing::TempDir;

namespace {

// Bitwise equality: a round trip must not change a single bit (NaN payloads, -0.0).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Writes through `fill`, commits, and reopens for reading.
template <typename Fill>
H5File written(const std::filesystem::path& p, Fill&& fill) {
  H5File f = H5File::create(p);
  fill(f);
  f.commit();
  return H5File::open_read(p);
}

// Expects `fn` to throw std::runtime_error whose message contains every piece of `needles`.
template <typename Fn>
void expect_error_naming(Fn&& fn, std::initializer_list<std::string> needles) {
  try {
    fn();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::runtime_error& e) {
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(H5File, DoubleVectorRoundTripIsBitExact) {
  TempDir dir;
  const std::vector<double> v{0.0, -0.0, 1.0 / 3.0, -2.5e-310 /* subnormal */,
                              std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                              std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
  const H5File r = written(dir / "a.h5", [&](H5File& f) { f.write("/timeseries/M", v); });
  const auto back = r.read_vector("/timeseries/M");
  ASSERT_EQ(back.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(same_bits(back[i], v[i])) << "index " << i;
  EXPECT_EQ(r.dataset_shape("/timeseries/M"), (std::vector<std::uint64_t>{v.size()}));
  EXPECT_EQ(r.object_type("/timeseries/M"), ObjectType::float_dataset);
}

TEST(H5File, IntVectorRoundTripKeepsExtremes) {
  TempDir dir;
  const std::vector<std::int64_t> v{0, -1, 42, std::numeric_limits<std::int64_t>::min(),
                                    std::numeric_limits<std::int64_t>::max()};
  const H5File r = written(dir / "a.h5", [&](H5File& f) { f.write("/counts/root_imaginary", v); });
  EXPECT_EQ(r.read_int_vector("/counts/root_imaginary"), v);
  EXPECT_EQ(r.object_type("/counts/root_imaginary"), ObjectType::int_dataset);
}

TEST(H5File, EmptyVectorsRoundTrip) {
  TempDir dir;
  const H5File r = written(dir / "a.h5", [&](H5File& f) {
    f.write("/e/d", std::vector<double>{});
    f.write("/e/i", std::vector<std::int64_t>{});
    f.write_matrix("/e/m", Eigen::MatrixXd(0, 3));
  });
  EXPECT_TRUE(r.read_vector("/e/d").empty());
  EXPECT_TRUE(r.read_int_vector("/e/i").empty());
  const Eigen::MatrixXd m = r.read_matrix("/e/m");
  EXPECT_EQ(m.rows(), 0);
  EXPECT_EQ(m.cols(), 3);
}

TEST(H5File, MatrixKeepsShapeAndIsRowMajorOnDisk) {
  TempDir dir;
  Eigen::MatrixXd m(3, 5);  // not square, so a transposed write cannot pass
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 5; ++j) m(i, j) = 10.0 * static_cast<double>(i) + static_cast<double>(j);
  const H5File r = written(dir / "a.h5", [&](H5File& f) { f.write_matrix("/snapshots/000000/position", m); });
  EXPECT_EQ(r.dataset_shape("/snapshots/000000/position"), (std::vector<std::uint64_t>{3, 5}));
  EXPECT_EQ(r.read_matrix("/snapshots/000000/position"), m);
  // h5py sees shape (rows, cols): the flat file order is row after row.
  const auto flat = r.read_flat("/snapshots/000000/position");
  ASSERT_EQ(flat.size(), 15u);
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 5; ++j) EXPECT_EQ(flat[static_cast<std::size_t>(i * 5 + j)], m(i, j));
}

TEST(H5File, CompressedLargeDatasetRoundTripsAndIsSmaller) {
  TempDir dir;
  const std::size_t n = 200000;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i % 100) * 0.25;  // compressible
  DatasetOptions gz;
  gz.compression = Compression::gzip;
  DatasetOptions raw;
  raw.compression = Compression::none;
  const H5File r1 = written(dir / "gz.h5", [&](H5File& f) { f.write("/x", v, gz); });
  const H5File r2 = written(dir / "raw.h5", [&](H5File& f) { f.write("/x", v, raw); });
  EXPECT_EQ(r1.read_vector("/x"), v);
  EXPECT_EQ(r2.read_vector("/x"), v);
  const auto raw_bytes = std::filesystem::file_size(dir / "raw.h5");
  const auto gz_bytes = std::filesystem::file_size(dir / "gz.h5");
  EXPECT_GE(raw_bytes, n * sizeof(double));
  EXPECT_LT(gz_bytes * 10, raw_bytes) << "gzip+shuffle should shrink a 100-periodic series tenfold";
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(30000, 3, 1.5);
  const H5File r3 = written(dir / "m.h5", [&](H5File& f) { f.write_matrix("/m", m); });  // automatic
  EXPECT_EQ(r3.read_matrix("/m"), m);
  EXPECT_LT(std::filesystem::file_size(dir / "m.h5"), 90000u * sizeof(double) / 10);
}

TEST(H5File, StringsRoundTrip) {
  TempDir dir;
  const std::string toml =
      "# saltation configuration\n[wind]\nshear_velocity = 1.2 # [m/s]\nname = \"Pähtz \\\"GRL\\\"\"\n\n";
  const H5File r = written(dir / "a.h5", [&](H5File& f) {
    f.write_string("/provenance/config", toml);
    f.write_string("/provenance/empty", "");
    f.write_string("/provenance/version", "0.1.0");
  });
  EXPECT_EQ(r.read_string("/provenance/config"), toml);
  EXPECT_EQ(r.read_string("/provenance/empty"), "");
  EXPECT_EQ(r.read_string("/provenance/version"), "0.1.0");
  EXPECT_EQ(r.object_type("/provenance/config"), ObjectType::string_dataset);
  EXPECT_TRUE(r.dataset_shape("/provenance/config").empty());  // scalar
}

TEST(H5File, AttributesRoundTripAndReplace) {
  TempDir dir;
  const H5File r = written(dir / "a.h5", [&](H5File& f) {
    f.write("/timeseries/M", std::vector<double>{1, 2}, "kg/m^2");
    f.create_group("/snapshots/000001");
    f.set_attribute("/snapshots/000001", "time", 0.125);
    f.set_attribute("/snapshots/000001", "step", 3);  // int literal: stored as int64
    f.set_attribute("/snapshots/000001", "note", "first");
    f.set_attribute("/snapshots/000001", "note", std::string("replaced"));
    f.set_attribute("/", "format_version", std::int64_t{1});
  });
  EXPECT_EQ(r.attribute_string("/timeseries/M", "units"), "kg/m^2");
  EXPECT_EQ(r.attribute_double("/snapshots/000001", "time"), 0.125);
  EXPECT_EQ(r.attribute_int("/snapshots/000001", "step"), 3);
  EXPECT_EQ(r.attribute_string("/snapshots/000001", "note"), "replaced");
  EXPECT_EQ(r.attribute_int("/", "format_version"), 1);
  EXPECT_EQ(r.list_attributes("/snapshots/000001"), (std::vector<std::string>{"note", "step", "time"}));
  EXPECT_EQ(r.attribute_type("/snapshots/000001", "step"), AttributeType::int_value);
  EXPECT_EQ(r.attribute_type("/snapshots/000001", "time"), AttributeType::float_value);
  EXPECT_EQ(r.attribute_type("/snapshots/000001", "note"), AttributeType::string_value);
  EXPECT_TRUE(r.has_attribute("/timeseries/M", "units"));
  EXPECT_FALSE(r.has_attribute("/timeseries/M", "nope"));
  EXPECT_FALSE(r.has_attribute("/nope", "units"));
}

TEST(H5File, GroupsListSortedAndExists) {
  TempDir dir;
  const H5File r = written(dir / "a.h5", [&](H5File& f) {
    for (const char* name : {"Q", "M", "time", "V", "bed_height"})
      f.write(join("/timeseries", name), std::vector<double>{0.0});
    f.write("/a/b/c/d", std::vector<double>{1.0});
  });
  EXPECT_EQ(r.list("/timeseries"), (std::vector<std::string>{"M", "Q", "V", "bed_height", "time"}));
  EXPECT_EQ(r.list("/"), (std::vector<std::string>{"a", "timeseries"}));
  EXPECT_TRUE(r.exists("/"));
  EXPECT_TRUE(r.exists("/a/b/c"));
  EXPECT_TRUE(r.exists("/a/b/c/d"));
  EXPECT_FALSE(r.exists("/a/b/x"));
  EXPECT_FALSE(r.exists("/a/b/c/d/e"));  // below a dataset
  EXPECT_FALSE(r.exists("/missing/deep/path"));
  EXPECT_EQ(r.object_type("/a/b"), ObjectType::group);
  EXPECT_EQ(r.object_type("/a/zzz"), ObjectType::missing);
}

TEST(H5File, ReadingBackBeforeCommitWorks) {
  TempDir dir;
  H5File f = H5File::create(dir / "a.h5");
  f.write("/x", std::vector<double>{1.5, 2.5});
  EXPECT_EQ(f.read_vector("/x"), (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(f.mode(), FileMode::write);
}

TEST(H5File, MissingFileErrorNamesPath) {
  TempDir dir;
  const auto p = dir / "does-not-exist.h5";
  expect_error_naming([&] { (void)H5File::open_read(p); }, {p.string(), "no such file"});
}

TEST(H5File, NonHdf5FileErrorNamesPath) {
  TempDir dir;
  const auto p = dir / "config.toml";
  std::ofstream(p) << "[wind]\nshear_velocity = 1.2\n";
  expect_error_naming([&] { (void)H5File::open_read(p); }, {p.string(), "not an HDF5 file"});
}

TEST(H5File, MissingDatasetErrorNamesFileAndDataset) {
  TempDir dir;
  const auto p = dir / "a.h5";
  const H5File r = written(p, [&](H5File& f) { f.write("/timeseries/M", std::vector<double>{1}); });
  expect_error_naming([&] { (void)r.read_vector("/timeseries/Q"); }, {p.string(), "/timeseries/Q", "no such"});
  expect_error_naming([&] { (void)r.read_vector("/nothing/here"); }, {p.string(), "/nothing/here"});
  expect_error_naming([&] { (void)r.read_string("/timeseries/Q"); }, {"/timeseries/Q"});
  expect_error_naming([&] { (void)r.attribute_double("/timeseries/M", "units"); },
                      {p.string(), "/timeseries/M@units", "no such attribute"});
  expect_error_naming([&] { (void)r.list("/timeseries/M"); }, {"/timeseries/M", "not a group"});
}

TEST(H5File, WrongKindAndShapeErrors) {
  TempDir dir;
  const H5File r = written(dir / "a.h5", [&](H5File& f) {
    f.write("/i", std::vector<std::int64_t>{1, 2});
    f.write_matrix("/m", Eigen::MatrixXd::Zero(2, 2));
    f.write_string("/s", "text");
  });
  expect_error_naming([&] { (void)r.read_vector("/i"); }, {"/i", "integers"});
  expect_error_naming([&] { (void)r.read_int_vector("/m"); }, {"/m", "not an integer"});
  expect_error_naming([&] { (void)r.read_vector("/m"); }, {"/m", "(2, 2)", "1-D"});
  expect_error_naming([&] { (void)r.read_matrix("/s"); }, {"/s"});
  expect_error_naming([&] { (void)r.read_string("/i"); }, {"/i", "not a string"});
  expect_error_naming([&] { (void)r.read_vector("relative/path"); }, {"relative/path", "absolute"});
}

TEST(H5File, WritingErrors) {
  TempDir dir;
  const auto p = dir / "a.h5";
  H5File f = H5File::create(p);
  f.write("/x", std::vector<double>{1});
  expect_error_naming([&] { f.write("/x", std::vector<double>{2}); }, {"/x", "already exists"});
  expect_error_naming([&] { f.write("/x/y", std::vector<double>{2}); }, {"/x", "not a group"});
  expect_error_naming([&] { f.set_attribute("/nope", "units", "m"); }, {"/nope"});
  DatasetOptions bad;
  bad.gzip_level = 11;
  expect_error_naming([&] { f.write("/z", std::vector<double>{1}, bad); }, {"gzip_level = 11", "[1, 9]"});
  f.commit();
  expect_error_naming([&] { f.write("/y", std::vector<double>{1}); }, {"closed"});
  const H5File r = H5File::open_read(p);
  expect_error_naming([&] { const_cast<H5File&>(r).write("/y", std::vector<double>{1}); }, {"read-only"});
  expect_error_naming([&] { (void)H5File::create(dir / "no-such-dir" / "b.h5"); }, {"no-such-dir", "cannot create"});
}

TEST(H5File, MoveTransfersOwnership) {
  TempDir dir;
  H5File a = H5File::create(dir / "a.h5");
  a.write("/x", std::vector<double>{1});
  H5File b = std::move(a);
  b.write("/y", std::vector<double>{2});
  b.commit();
  const H5File r = H5File::open_read(dir / "a.h5");
  EXPECT_EQ(r.list("/"), (std::vector<std::string>{"x", "y"}));
}

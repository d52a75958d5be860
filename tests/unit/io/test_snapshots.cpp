// Snapshots and the XDMF file ParaView opens: the XML is well formed (checked by a small
// independent parser here) and every DataItem references a dataset that exists with the
// declared dimensions.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

#include "io/snapshots.hpp"
#include "temp_dir.hpp"

using namespace saltation::io;
using saltation::io::testing::TempDir;

namespace {

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::unique_ptr<XmlNode>> children;
  [[nodiscard]] std::vector<const XmlNode*> all(const std::string& n) const {
    std::vector<const XmlNode*> out;
    for (const auto& c : children) {
      if (c->name == n) out.push_back(c.get());
      const auto below = c->all(n);
      out.insert(out.end(), below.begin(), below.end());
    }
    return out;
  }
};

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    if (semi == std::string::npos) throw std::runtime_error("bare '&'");
    const std::string ent = s.substr(i, semi - i + 1);
    static const std::map<std::string, char> known{
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    if (!known.count(ent)) throw std::runtime_error("unknown entity " + ent);
    out += known.at(ent);
    i = semi;
  }
  return out;
}

// A strict little XML parser: prolog, one root element, matched tags, quoted attributes,
// no '<' in text or values, only the five predefined entities. Throws on any violation.
class XmlParser {
 public:
  explicit XmlParser(std::string s) : s_(std::move(s)) {}
  std::unique_ptr<XmlNode> parse() {
    skip_prolog();
    auto root = element();
    skip_space();
    if (i_ != s_.size()) throw std::runtime_error("content after the root element");
    return root;
  }

 private:
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_prolog() {
    skip_space();
    while (s_.compare(i_, 2, "<?") == 0 || s_.compare(i_, 2, "<!") == 0) {
      const std::size_t end = s_.find('>', i_);
      if (end == std::string::npos) throw std::runtime_error("unterminated prolog");
      i_ = end + 1;
      skip_space();
    }
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == ':' || s_[i_] == '-' || s_[i_] == '.'))
      ++i_;
    if (i_ == start) throw std::runtime_error("expected a name at " + std::to_string(i_));
    return s_.substr(start, i_ - start);
  }
  std::unique_ptr<XmlNode> element() {
    if (s_[i_] != '<') throw std::runtime_error("expected '<' at " + std::to_string(i_));
    ++i_;
    auto node = std::make_unique<XmlNode>();
    node->name = name();
    for (;;) {
      skip_space();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return node;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = name();
      if (s_[i_++] != '=' || s_[i_] != '"') throw std::runtime_error("attribute " + key + " not name=\"value\"");
      const std::size_t end = s_.find('"', ++i_);
      const std::string value = s_.substr(i_, end - i_);
      if (value.find('<') != std::string::npos) throw std::runtime_error("'<' in attribute " + key);
      if (!node->attributes.emplace(key, unescape(value)).second) throw std::runtime_error("duplicate " + key);
      i_ = end + 1;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) throw std::runtime_error("unclosed <" + node->name + ">");
      node->text += unescape(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string closing = name();
        if (closing != node->name) throw std::runtime_error("</" + closing + "> closes <" + node->name + ">");
        skip_space();
        if (s_[i_++] != '>') throw std::runtime_error("bad closing tag");
        return node;
      }
      node->children.push_back(element());
    }
  }
  std::string s_;
  std::size_t i_ = 0;
};

saltation::core::ParticleState grains(std::size_t n, double shift) {
  saltation::core::ParticleState s;
  for (std::size_t i = 0; i < n; ++i)
    s.add_grain(Eigen::Vector3d(0.001 * static_cast<double>(i) + shift, 0.002, 0.003 * static_cast<double>(i)),
                2.5e-4 + 1e-6 * static_cast<double>(i), 2650.0);
  s.velocity.row(0).setConstant(1.0);
  return s;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(Snapshots, GroupNamesSortInTimeOrder) {
  EXPECT_EQ(snapshot_group(3), "/snapshots/000003");
  EXPECT_LT(snapshot_group(9), snapshot_group(10));
}

TEST(Snapshots, WriteSnapshotStoresRowsPerGrain) {
  TempDir dir;
  const auto state = grains(7, 0.0);
  H5File f = H5File::create(dir / "run.h5");
  write_snapshot(f, 0, state, 0.25);
  f.commit();
  const H5File r = H5File::open_read(dir / "run.h5");
  EXPECT_EQ(r.dataset_shape("/snapshots/000000/position"), (std::vector<std::uint64_t>{7, 3}));
  EXPECT_EQ(r.read_matrix("/snapshots/000000/position"), Eigen::MatrixXd(state.position.transpose()));
  EXPECT_EQ(r.read_matrix("/snapshots/000000/velocity"), Eigen::MatrixXd(state.velocity.transpose()));
  const auto d = r.read_vector("/snapshots/000000/diameter");
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(d[i], 2.0 * state.radius(static_cast<Eigen::Index>(i)));
  EXPECT_EQ(r.attribute_double("/snapshots/000000", "time"), 0.25);
  EXPECT_EQ(r.attribute_string("/snapshots/000000/velocity", "units"), "m/s");
}

TEST(Xdmf, WellFormedAndReferencesExistingDatasets) {
  TempDir dir;
  const auto h5 = dir / "run & co.h5";  // a name that needs escaping in XML
  {
    H5File f = H5File::create(h5);
    // Written out of order and with unpadded names too: the XDMF orders by number.
    write_snapshot(f, 10, grains(5, 1.0), 1.0);
    write_snapshot(f, 2, grains(4, 0.5), 0.2);
    f.create_group("/snapshots/7");
    f.write_matrix("/snapshots/7/position", Eigen::MatrixXd::Zero(3, 3));
    f.write("/snapshots/7/id", std::vector<std::int64_t>{4, 5, 6});
    f.write("/snapshots/7/not_per_grain", std::vector<double>{1.0});  // skipped: not one per grain
    f.set_attribute("/snapshots/7", "time", 0.7);
    f.commit();
  }
  const auto xdmf = xdmf_path_for(h5);
  EXPECT_EQ(xdmf.filename(), "run & co.xdmf");
  write_xdmf(h5, xdmf);
  const auto root = XmlParser(read_text(xdmf)).parse();
  ASSERT_EQ(root->name, "Xdmf");
  const auto collections = root->all("Grid");
  ASSERT_EQ(collections.size(), 4u);  // the temporal collection + 3 snapshots
  EXPECT_EQ(collections[0]->attributes.at("CollectionType"), "Temporal");

  const H5File r = H5File::open_read(h5);
  std::vector<double> times;
  std::vector<std::string> names;
  for (const auto& grid : collections[0]->children) {
    if (grid->name != "Grid") continue;
    names.push_back(grid->attributes.at("Name"));
    times.push_back(std::stod(grid->all("Time").at(0)->attributes.at("Value")));
    const auto n = grid->all("Topology").at(0)->attributes.at("NumberOfElements");
    EXPECT_EQ(grid->all("Topology").at(0)->attributes.at("TopologyType"), "Polyvertex");
    for (const XmlNode* item : grid->all("DataItem")) {
      const std::string ref = item->text;
      const std::size_t colon = ref.find(':');
      ASSERT_NE(colon, std::string::npos) << ref;
      EXPECT_EQ(ref.substr(0, colon), "run & co.h5") << "referenced by name: the pair can move together";
      const std::string path = ref.substr(colon + 1);
      ASSERT_TRUE(r.exists(path)) << path;
      std::string dims;
      for (auto d : r.dataset_shape(path)) {
        if (!dims.empty()) dims += ' ';
        dims += std::to_string(d);
      }
      EXPECT_EQ(item->attributes.at("Dimensions"), dims) << path;
      EXPECT_EQ(dims.substr(0, dims.find(' ')), n) << "one row per grain: " << path;
      EXPECT_EQ(item->attributes.at("NumberType"),
                r.object_type(path) == ObjectType::int_dataset ? "Int" : "Float");
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"000002", "7", "000010"}));
  EXPECT_EQ(times, (std::vector<double>{0.2, 0.7, 1.0}));
  const auto attrs = root->all("Attribute");
  std::vector<std::string> attr_names;
  for (const auto* a : attrs) attr_names.push_back(a->attributes.at("Name"));
  EXPECT_EQ(attr_names, (std::vector<std::string>{"diameter", "velocity", "id", "diameter", "velocity"}));
}

TEST(Xdmf, EmptyFileGivesEmptyCollectionAndMissingTimeIsAnError) {
  TempDir dir;
  {
    H5File f = H5File::create(dir / "empty.h5");
    f.write("/timeseries/M", std::vector<double>{1.0});
    f.commit();
  }
  write_xdmf(dir / "empty.h5", dir / "empty.xdmf");
  EXPECT_TRUE(XmlParser(read_text(dir / "empty.xdmf")).parse()->all("Topology").empty());
  {
    H5File f = H5File::create(dir / "bad.h5");
    f.write_matrix("/snapshots/000000/position", Eigen::MatrixXd::Zero(2, 3));
    f.commit();
  }
  try {
    write_xdmf(dir / "bad.h5", dir / "bad.xdmf");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/snapshots/000000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.xdmf"));
}

TEST(XmlParserSelfTest, RejectsMalformedXml) {
  // The checker must have teeth: each of these is not well formed.
  for (const char* bad : {"<a><b></a></b>", "<a x=1/>", "<a>1 < 2</a>", "<a>&nbsp;</a>", "<a/><b/>", "<a>"})
    EXPECT_THROW((void)XmlParser(bad).parse(), std::exception) << bad;
  EXPECT_NO_THROW((void)XmlParser("<?xml version=\"1.0\"?><a x=\"&amp;\"><b/>t</a>").parse());
}

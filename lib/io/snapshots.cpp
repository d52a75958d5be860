#include "io/snapshots.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace saltation::io {
namespace {

// XML-escapes text for element content and attribute values.
std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Group names in numeric order ("2" before "10") where they are numbers, then the rest.
std::vector<std::string> numeric_order(std::vector<std::string> names) {
  auto key = [](const std::string& s) {
    unsigned long long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    const bool numeric = ec == std::errc() && ptr == s.data() + s.size();
    return std::make_tuple(!numeric, numeric ? v : 0ULL, s);
  };
  std::sort(names.begin(), names.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  return names;
}

std::string data_item(const std::string& file_ref, const std::string& path, const std::vector<std::uint64_t>& shape,
                      ObjectType type) {
  std::string dims;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) dims += ' ';
    dims += std::to_string(shape[i]);  // appended: "a" + to_string trips GCC 12's false -Wrestrict
  }
  const char* number_type = type == ObjectType::int_dataset ? "Int" : "Float";
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number_type +
         "\" Precision=\"8\" Format=\"HDF\">" + xml_escape(file_ref + ":" + path) + "</DataItem>";
}

}  // namespace

std::string snapshot_group(std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06zu", index);
  return join("/snapshots", buffer);
}

void write_snapshot(H5File& file, std::size_t index, const core::ParticleState& state, double time) {
  const std::string group = snapshot_group(index);
  // ParticleState holds one column per grain; files hold one row per grain (N×3), as
  // ParaView and numpy expect.
  DatasetOptions m;
  m.units = "m";
  DatasetOptions ms;
  ms.units = "m/s";
  file.write_matrix(join(group, "position"), state.position.transpose(), m);
  file.write_matrix(join(group, "velocity"), state.velocity.transpose(), ms);
  const Eigen::VectorXd diameter = 2.0 * state.radius;
  file.write(join(group, "diameter"), std::span<const double>(diameter.data(), diameter.size()), m);
  file.set_attribute(group, "time", time);
  file.set_attribute(group, "time_units", "s");
}

std::filesystem::path xdmf_path_for(const std::filesystem::path& h5_path) {
  auto p = h5_path;
  p.replace_extension(".xdmf");
  return p;
}

void write_xdmf(const std::filesystem::path& h5_path, const std::filesystem::path& xdmf_path) {
  const H5File f = H5File::open_read(h5_path);
  const auto same_dir = std::filesystem::absolute(h5_path).parent_path().lexically_normal() ==
                        std::filesystem::absolute(xdmf_path).parent_path().lexically_normal();
  const std::string file_ref =
      same_dir ? h5_path.filename().string() : std::filesystem::absolute(h5_path).lexically_normal().string();
  auto fail = [&](const std::string& path, const std::string& what) {
    throw std::runtime_error("XDMF for '" + h5_path.string() + "', path '" + path + "': " + what);
  };

  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::vector<std::string> names =
      f.object_type("/snapshots") == ObjectType::group ? numeric_order(f.list("/snapshots")) : std::vector<std::string>{};
  for (const auto& name : names) {
    const std::string group = join("/snapshots", name);
    if (f.object_type(group) != ObjectType::group) continue;
    const std::string pos = join(group, "position");
    if (f.object_type(pos) != ObjectType::float_dataset) fail(pos, "missing (every snapshot needs positions)");
    const auto shape = f.dataset_shape(pos);
    if (shape.size() != 2 || shape[1] != 3) fail(pos, "must be N×3");
    if (!f.has_attribute(group, "time")) fail(group, "has no 'time' attribute");
    const std::uint64_t n = shape[0];
    std::ostringstream t;
    t.precision(17);  // round-trip precision, so ParaView's time equals the file's
    t << f.attribute_double(group, "time");
    x << "      <Grid Name=\"" << xml_escape(name) << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << t.str() << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          " << data_item(file_ref, pos, shape, ObjectType::float_dataset) << "\n"
      << "        </Geometry>\n";
    for (const auto& member : f.list(group)) {
      const std::string path = join(group, member);
      const ObjectType type = f.object_type(path);
      if (member == "position" || (type != ObjectType::float_dataset && type != ObjectType::int_dataset)) continue;
      const auto s = f.dataset_shape(path);
      const bool scalar = s.size() == 1 && s[0] == n;
      const bool vector = s.size() == 2 && s[0] == n && s[1] == 3;
      if (!scalar && !vector) continue;  // not one value per grain: ParaView cannot show it
      x << "        <Attribute Name=\"" << xml_escape(member) << "\" AttributeType=\""
        << (vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
        << "          " << data_item(file_ref, path, s, type) << "\n"
        << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";

  // Atomic like the HDF5 file: a reader never sees half an XML file.
  auto tmp = xdmf_path;
  tmp += ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << x.str();
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write XDMF file '" + tmp.string() + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xdmf_path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename '" + tmp.string() + "' onto '" + xdmf_path.string() + "'");
  }
}

}  // namespace saltation::io

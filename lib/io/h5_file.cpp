#include "io/h5_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace saltation::io {
namespace {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "H5File stores hid_t as int64");

// The library never prints (common.md): HDF5's automatic error printing is switched off,
// and its innermost message is put into the exception instead. The setting is per thread
// in a thread-safe HDF5 build, hence thread_local.
void silence_hdf5_errors() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}

herr_t innermost_message(unsigned /*n*/, const H5E_error2_t* err, void* client) {
  auto* out = static_cast<std::string*>(client);
  if (err->desc != nullptr) *out = err->desc;  // walking downward: the last one is innermost
  return 0;
}

std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost_message, &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? std::string() : " (HDF5: " + reason + ")";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& path, const std::string& what) {
  std::string msg = "HDF5 file '" + file.string() + "'";
  if (!path.empty()) msg += ", path '" + path + "'";
  throw std::runtime_error(msg + ": " + what + hdf5_reason());
}

// Closes one HDF5 identifier when it goes out of scope.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

// Splits "/a/b/c" into {"a", "b", "c"}; "/" gives {}. Rejects relative or empty pieces so a
// typo cannot silently address something else.
std::vector<std::string> components(const std::filesystem::path& file, const std::string& path) {
  if (path.empty() || path.front() != '/') fail(file, path, "paths must be absolute, starting with '/'");
  std::vector<std::string> parts;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end == start) {
      if (end == path.size() && path.size() == 1) break;  // just "/"
      fail(file, path, "empty path component");
    }
    parts.push_back(path.substr(start, end - start));
    if (parts.back() == "." || parts.back() == "..") fail(file, path, "'.' and '..' are not allowed");
    start = end + 1;
  }
  return parts;
}

std::string parent_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == 0 ? std::string("/") : path.substr(0, slash);
}

// Object-creation property list without timestamps, so identical content gives identical
// bytes (H5Pset_obj_track_times; an access or modification time would differ per run).
Handle untimed_plist(hid_t cls) {
  Handle plist(H5Pcreate(cls), H5Pclose);
  if (plist.valid()) H5Pset_obj_track_times(plist.get(), false);
  return plist;
}

Handle fixed_string_type(std::size_t length) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  // HDF5 does not allow a zero-size string type: the empty string is one NUL pad byte.
  H5Tset_size(type.get(), std::max<std::size_t>(length, 1));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Reads a string (fixed-length as we write it, or variable-length as h5py writes it) from a
// dataset or attribute.
template <typename ReadFn>
std::string read_text(hid_t type, hid_t space, ReadFn&& read, const std::filesystem::path& file,
                      const std::string& where) {
  if (H5Tget_class(type) != H5T_STRING) fail(file, where, "is not a string");
  if (H5Sget_simple_extent_npoints(space) != 1) fail(file, where, "is not a single string");
  if (H5Tis_variable_str(type) > 0) {
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type));
    char* buffer = nullptr;
    if (read(mem.get(), &buffer) < 0) fail(file, where, "cannot read string");
    std::string text = buffer != nullptr ? std::string(buffer) : std::string();
    H5free_memory(buffer);
    return text;
  }
  const std::size_t size = H5Tget_size(type);
  std::string text(size, '\0');
  Handle mem(H5Tcopy(type), H5Tclose);
  if (read(mem.get(), text.data()) < 0) fail(file, where, "cannot read string");
  text.resize(std::strlen(text.c_str()));  // drop the NUL padding
  return text;
}

std::vector<std::uint64_t> shape_of(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

herr_t collect_name(hid_t /*loc*/, const char* name, const void* /*info*/, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
herr_t collect_link(hid_t loc, const char* name, const H5L_info_t* info, void* out) {
  return collect_name(loc, name, info, out);
}
herr_t collect_attribute(hid_t loc, const char* name, const H5A_info_t* info, void* out) {
  return collect_name(loc, name, info, out);
}

}  // namespace

std::string join(std::string_view group, std::string_view name) {
  std::string out(group);
  if (out.empty() || out.back() != '/') out += '/';
  out += name;
  return out;
}

// ---------------------------------------------------------------- life cycle

H5File H5File::create(const std::filesystem::path& final_path) {
  silence_hdf5_errors();
  H5File f;
  f.mode_ = FileMode::write;
  f.final_path_ = final_path;
  f.work_path_ = final_path;
  f.work_path_ += ".partial-" + std::to_string(::getpid());

  Handle fcpl = untimed_plist(H5P_FILE_CREATE);  // the root group is created from the fcpl
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // Fixed format bounds: the same objects are always encoded the same way, and files stay
  // readable by HDF5 >= 1.8 (older h5py, ParaView).
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  // Strong close: commit() must know every object is closed before it fsyncs and renames.
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  const hid_t id = H5Fcreate(f.work_path_.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get());
  if (id < 0) fail(f.work_path_, "", "cannot create (for '" + final_path.string() + "')");
  f.file_id_ = id;
  return f;
}

H5File H5File::open_read(const std::filesystem::path& path) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) fail(path, "", "is a directory, not an HDF5 file");
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    fail(path, "", "not an HDF5 file (or unreadable)");
  }
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (id < 0) fail(path, "", "cannot open");
  H5File f;
  f.mode_ = FileMode::read;
  f.final_path_ = path;
  f.work_path_ = path;
  f.file_id_ = id;
  return f;
}

H5File::H5File(H5File&& other) noexcept
    : file_id_(std::exchange(other.file_id_, -1)),
      mode_(other.mode_),
      committed_(other.committed_),
      final_path_(std::move(other.final_path_)),
      work_path_(std::move(other.work_path_)) {
  other.mode_ = FileMode::read;  // a moved-from object owns no temporary
  other.work_path_.clear();
}

H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    H5File old(std::move(*this));  // releases (and, if uncommitted, removes) what we held
    file_id_ = std::exchange(other.file_id_, -1);
    mode_ = std::exchange(other.mode_, FileMode::read);
    committed_ = other.committed_;
    final_path_ = std::move(other.final_path_);
    work_path_ = std::move(other.work_path_);
    other.work_path_.clear();
  }
  return *this;
}

H5File::~H5File() {
  close_handles();
  if (mode_ == FileMode::write && !committed_ && !work_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(work_path_, ec);  // never throw from a destructor
  }
}

void H5File::close_handles() noexcept {
  if (file_id_ >= 0) {
    H5Fclose(file_id_);
    file_id_ = -1;
  }
}

void H5File::commit() {
  require_writable("commit");
  if (H5Fflush(file_id_, H5F_SCOPE_GLOBAL) < 0) fail(work_path_, "", "flush failed");
  const hid_t id = std::exchange(file_id_, -1);
  if (H5Fclose(id) < 0) fail(work_path_, "", "close failed");

  // fsync the bytes, then rename (atomic on POSIX), then fsync the directory so the rename
  // itself survives a power loss.
  const int fd = ::open(work_path_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    if (fd >= 0) ::close(fd);
    fail(work_path_, "", std::string("fsync failed: ") + std::strerror(errno));
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(work_path_, final_path_, ec);
  if (ec) fail(work_path_, "", "cannot rename onto '" + final_path_.string() + "': " + ec.message());
  committed_ = true;
  std::filesystem::path dir = final_path_.parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems refuse fsync on directories
    ::close(dfd);
  }
}

void H5File::require_writable(const std::string& what) const {
  if (file_id_ < 0) fail(final_path_, "", what + ": the file is closed (committed or moved from)");
  if (mode_ != FileMode::write) fail(final_path_, "", what + ": the file was opened read-only");
}

// ---------------------------------------------------------------- writing

void H5File::create_group(const std::string& path) {
  require_writable("create_group");
  const auto parts = components(final_path_, path);
  Handle gcpl = untimed_plist(H5P_GROUP_CREATE);
  std::string current;
  for (const auto& part : parts) {
    current += "/" + part;
    const htri_t there = H5Lexists(file_id_, current.c_str(), H5P_DEFAULT);
    if (there < 0) fail(final_path_, current, "cannot look up");
    if (there > 0) {
      if (object_type(current) != ObjectType::group) fail(final_path_, path, "'" + current + "' is not a group");
      continue;
    }
    // Created one by one rather than with H5Pset_create_intermediate_group, whose implicit
    // groups would carry timestamps.
    Handle g(H5Gcreate2(file_id_, current.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(final_path_, current, "cannot create group");
  }
}

void H5File::write_numeric(const std::string& path, const void* data, std::span<const std::uint64_t> dims,
                           bool is_integer, const DatasetOptions& options) {
  require_writable("write");
  const auto parts = components(final_path_, path);
  if (parts.empty()) fail(final_path_, path, "cannot write a dataset at the root");
  if (exists(path)) fail(final_path_, path, "already exists (datasets are written once)");
  if (options.gzip_level < 1 || options.gzip_level > 9)
    fail(final_path_, path, "gzip_level = " + std::to_string(options.gzip_level) + ", allowed [1, 9]");
  create_group(parent_of(path));

  std::vector<hsize_t> hdims(dims.begin(), dims.end());
  hsize_t count = 1;
  for (hsize_t d : hdims) count *= d;
  Handle space(H5Screate_simple(static_cast<int>(hdims.size()), hdims.data(), nullptr), H5Sclose);
  Handle dcpl = untimed_plist(H5P_DATASET_CREATE);
  const bool compress = count > 0 && (options.compression == Compression::gzip ||
                                      (options.compression == Compression::automatic &&
                                       count >= kAutoCompressMinElements));
  if (compress) {
    // Chunks of about 64 Ki elements (512 KiB), whole rows: a function of the shape only,
    // so the bytes stay deterministic.
    constexpr hsize_t kChunkElements = 65536;
    std::vector<hsize_t> chunk = hdims;
    hsize_t row = 1;
    for (std::size_t i = 1; i < chunk.size(); ++i) row *= chunk[i];
    chunk[0] = std::clamp<hsize_t>(kChunkElements / std::max<hsize_t>(row, 1), 1, hdims[0]);
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.get());  // byte shuffle: doubles compress much better
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(options.gzip_level));
  }
  const hid_t file_type = is_integer ? H5T_STD_I64LE : H5T_IEEE_F64LE;
  const hid_t mem_type = is_integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  Handle ds(H5Dcreate2(file_id_, path.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) fail(final_path_, path, "cannot create dataset");
  if (count > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(final_path_, path, "cannot write dataset");
  if (!options.units.empty()) set_attribute(path, "units", options.units);
}

void H5File::write(const std::string& path, std::span<const double> data, const DatasetOptions& options) {
  const std::uint64_t dims[] = {data.size()};
  write_numeric(path, data.data(), dims, false, options);
}

void H5File::write(const std::string& path, std::span<const std::int64_t> data, const DatasetOptions& options) {
  const std::uint64_t dims[] = {data.size()};
  write_numeric(path, data.data(), dims, true, options);
}

void H5File::write(const std::string& path, std::span<const double> data, std::string_view units) {
  DatasetOptions options;
  options.units = std::string(units);
  write(path, data, options);
}

void H5File::write_matrix(const std::string& path, const Eigen::MatrixXd& matrix, const DatasetOptions& options) {
  // Eigen is column-major; HDF5 and numpy are row-major. Transpose in memory so the file
  // holds (rows, cols) as the reader expects.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = matrix;
  const std::uint64_t dims[] = {static_cast<std::uint64_t>(matrix.rows()),
                                static_cast<std::uint64_t>(matrix.cols())};
  write_numeric(path, row_major.data(), dims, false, options);
}

void H5File::write_string(const std::string& path, const std::string& text) {
  require_writable("write_string");
  const auto parts = components(final_path_, path);
  if (parts.empty()) fail(final_path_, path, "cannot write a dataset at the root");
  if (exists(path)) fail(final_path_, path, "already exists (datasets are written once)");
  create_group(parent_of(path));
  Handle type = fixed_string_type(text.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle dcpl = untimed_plist(H5P_DATASET_CREATE);
  Handle ds(H5Dcreate2(file_id_, path.c_str(), type.get(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
            H5Dclose);
  if (!ds.valid()) fail(final_path_, path, "cannot create string dataset");
  std::string buffer = text;
  buffer.resize(std::max<std::size_t>(text.size(), 1), '\0');
  if (H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
    fail(final_path_, path, "cannot write string dataset");
}

namespace {
void put_attribute(hid_t file, const std::filesystem::path& fname, const std::string& object_path,
                   const std::string& name, hid_t file_type, hid_t mem_type, const void* value) {
  const std::string where = object_path + "@" + name;
  if (name.empty()) fail(fname, where, "attribute name is empty");
  Handle obj(H5Oopen(file, object_path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid()) fail(fname, object_path, "no such object to attach attribute '" + name + "' to");
  if (H5Aexists(obj.get(), name.c_str()) > 0 && H5Adelete(obj.get(), name.c_str()) < 0)
    fail(fname, where, "cannot replace attribute");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(fname, where, "cannot create attribute");
  if (H5Awrite(attr.get(), mem_type, value) < 0) fail(fname, where, "cannot write attribute");
}
}  // namespace

void H5File::set_attribute(const std::string& object_path, const std::string& name, double value) {
  require_writable("set_attribute");
  components(final_path_, object_path);
  put_attribute(file_id_, final_path_, object_path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void H5File::set_attribute(const std::string& object_path, const std::string& name, std::int64_t value) {
  require_writable("set_attribute");
  components(final_path_, object_path);
  put_attribute(file_id_, final_path_, object_path, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void H5File::set_attribute(const std::string& object_path, const std::string& name, const std::string& value) {
  require_writable("set_attribute");
  components(final_path_, object_path);
  Handle type = fixed_string_type(value.size());
  std::string buffer = value;
  buffer.resize(std::max<std::size_t>(value.size(), 1), '\0');
  put_attribute(file_id_, final_path_, object_path, name, type.get(), type.get(), buffer.data());
}

// ---------------------------------------------------------------- reading

bool H5File::exists(const std::string& path) const {
  if (file_id_ < 0) fail(final_path_, path, "the file is closed (committed or moved from)");
  const auto parts = components(final_path_, path);
  std::string current;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    current += "/" + parts[i];
    // H5Lexists requires every intermediate link to exist, hence the walk.
    const htri_t there = H5Lexists(file_id_, current.c_str(), H5P_DEFAULT);
    if (there <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    if (i + 1 < parts.size() && object_type(current) != ObjectType::group) return false;
  }
  return true;
}

ObjectType H5File::object_type(const std::string& path) const {
  if (file_id_ < 0) fail(final_path_, path, "the file is closed (committed or moved from)");
  components(final_path_, path);
  if (path != "/") {
    // Check the parent chain without recursing through exists() for the last element.
    const std::string parent = parent_of(path);
    if (parent != "/" && object_type(parent) != ObjectType::group) return ObjectType::missing;
    if (H5Lexists(file_id_, path.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return ObjectType::missing;
    }
  }
  Handle obj(H5Oopen(file_id_, path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid()) {
    H5Eclear2(H5E_DEFAULT);
    return ObjectType::other;  // e.g. a dangling soft link
  }
  switch (H5Iget_type(obj.get())) {
    case H5I_GROUP:
      return ObjectType::group;
    case H5I_DATASET: {
      Handle type(H5Dget_type(obj.get()), H5Tclose);
      switch (H5Tget_class(type.get())) {
        case H5T_FLOAT:
          return ObjectType::float_dataset;
        case H5T_INTEGER:
          return ObjectType::int_dataset;
        case H5T_STRING:
          return ObjectType::string_dataset;
        default:
          return ObjectType::other;
      }
    }
    default:
      return ObjectType::other;
  }
}

std::vector<std::string> H5File::list(const std::string& group_path) const {
  const ObjectType t = object_type(group_path);
  if (t == ObjectType::missing) fail(final_path_, group_path, "no such group");
  if (t != ObjectType::group) fail(final_path_, group_path, "is not a group");
  Handle g(H5Gopen2(file_id_, group_path.c_str(), H5P_DEFAULT), H5Gclose);
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_link, &names) < 0)
    fail(final_path_, group_path, "cannot list group");
  std::sort(names.begin(), names.end());
  return names;
}

std::int64_t H5File::open_dataset(const std::string& path) const {
  const ObjectType t = object_type(path);
  if (t == ObjectType::missing) fail(final_path_, path, "no such dataset");
  if (t == ObjectType::group) fail(final_path_, path, "is a group, not a dataset");
  const hid_t ds = H5Dopen2(file_id_, path.c_str(), H5P_DEFAULT);
  if (ds < 0) fail(final_path_, path, "cannot open dataset");
  return ds;
}

std::vector<std::uint64_t> H5File::dataset_shape(const std::string& path) const {
  Handle ds(open_dataset(path), H5Dclose);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  return shape_of(space.get());
}

namespace {
std::size_t element_count(const std::vector<std::uint64_t>& shape) {
  std::size_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}
}  // namespace

std::vector<std::uint64_t> H5File::numeric_shape(const std::string& path, NumericKind kind, int rank) const {
  const ObjectType t = object_type(path);
  if (t == ObjectType::missing) fail(final_path_, path, "no such dataset");
  if (t == ObjectType::group) fail(final_path_, path, "is a group, not a dataset");
  const bool ok = (kind == NumericKind::floating && t == ObjectType::float_dataset) ||
                  (kind == NumericKind::integer && t == ObjectType::int_dataset) ||
                  (kind == NumericKind::any && (t == ObjectType::float_dataset || t == ObjectType::int_dataset));
  if (!ok && kind == NumericKind::floating && t == ObjectType::int_dataset)
    fail(final_path_, path, "holds integers: use read_int_vector");
  if (!ok) {
    fail(final_path_, path,
         kind == NumericKind::integer ? "is not an integer dataset"
         : kind == NumericKind::floating ? "is not a floating-point dataset"
                                         : "is not a numeric dataset");
  }
  auto shape = dataset_shape(path);
  if (rank >= 0 && shape.size() != static_cast<std::size_t>(rank))
    fail(final_path_, path, "has shape " + shape_text(shape) + ", expected " + std::to_string(rank) + "-D");
  return shape;
}

void H5File::read_into(const std::string& path, NumericKind memory, void* out, std::size_t count) const {
  Handle ds(open_dataset(path), H5Dclose);
  const hid_t mem_type = memory == NumericKind::integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  if (count > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail(final_path_, path, "cannot read dataset");
}

std::vector<double> H5File::read_vector(const std::string& path) const {
  std::vector<double> out(numeric_shape(path, NumericKind::floating, 1)[0]);
  read_into(path, NumericKind::floating, out.data(), out.size());
  return out;
}

std::vector<std::int64_t> H5File::read_int_vector(const std::string& path) const {
  std::vector<std::int64_t> out(numeric_shape(path, NumericKind::integer, 1)[0]);
  read_into(path, NumericKind::integer, out.data(), out.size());
  return out;
}

Eigen::MatrixXd H5File::read_matrix(const std::string& path) const {
  const auto shape = numeric_shape(path, NumericKind::floating, 2);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major(
      static_cast<Eigen::Index>(shape[0]), static_cast<Eigen::Index>(shape[1]));
  read_into(path, NumericKind::floating, row_major.data(), element_count(shape));
  return row_major;
}

std::vector<double> H5File::read_flat(const std::string& path) const {
  std::vector<double> out(element_count(numeric_shape(path, NumericKind::any, -1)));
  read_into(path, NumericKind::floating, out.data(), out.size());  // HDF5 converts integers
  return out;
}

std::string H5File::read_string(const std::string& path) const {
  Handle ds(open_dataset(path), H5Dclose);
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const hid_t id = ds.get();
  return read_text(
      type.get(), space.get(),
      [id](hid_t mem, void* buf) { return H5Dread(id, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); }, final_path_,
      path);
}

namespace {
Handle open_attribute(hid_t file, const std::filesystem::path& fname, const std::string& object_path,
                      const std::string& name) {
  Handle obj(H5Oopen(file, object_path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!obj.valid()) fail(fname, object_path, "no such object (reading attribute '" + name + "')");
  if (H5Aexists(obj.get(), name.c_str()) <= 0) fail(fname, object_path + "@" + name, "no such attribute");
  Handle attr(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail(fname, object_path + "@" + name, "cannot open attribute");
  return attr;
}

H5T_class_t attribute_class(hid_t attr) {
  Handle type(H5Aget_type(attr), H5Tclose);
  return H5Tget_class(type.get());
}
}  // namespace

double H5File::attribute_double(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) fail(final_path_, object_path, "no such object (reading attribute '" + name + "')");
  Handle attr = open_attribute(file_id_, final_path_, object_path, name);
  if (attribute_class(attr.get()) != H5T_FLOAT) fail(final_path_, object_path + "@" + name, "is not a float");
  double value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(final_path_, object_path + "@" + name, "cannot read attribute");
  return value;
}

std::int64_t H5File::attribute_int(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) fail(final_path_, object_path, "no such object (reading attribute '" + name + "')");
  Handle attr = open_attribute(file_id_, final_path_, object_path, name);
  if (attribute_class(attr.get()) != H5T_INTEGER)
    fail(final_path_, object_path + "@" + name, "is not an integer");
  std::int64_t value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT64, &value) < 0)
    fail(final_path_, object_path + "@" + name, "cannot read attribute");
  return value;
}

std::string H5File::attribute_string(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) fail(final_path_, object_path, "no such object (reading attribute '" + name + "')");
  Handle attr = open_attribute(file_id_, final_path_, object_path, name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hid_t id = attr.get();
  return read_text(
      type.get(), space.get(), [id](hid_t mem, void* buf) { return H5Aread(id, mem, buf); }, final_path_,
      object_path + "@" + name);
}

bool H5File::has_attribute(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) return false;
  Handle obj(H5Oopen(file_id_, object_path.c_str(), H5P_DEFAULT), H5Oclose);
  return obj.valid() && H5Aexists(obj.get(), name.c_str()) > 0;
}

std::vector<std::string> H5File::list_attributes(const std::string& object_path) const {
  if (!exists(object_path)) fail(final_path_, object_path, "no such object (listing attributes)");
  Handle obj(H5Oopen(file_id_, object_path.c_str(), H5P_DEFAULT), H5Oclose);
  std::vector<std::string> names;
  hsize_t index = 0;
  if (H5Aiterate2(obj.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute, &names) < 0)
    fail(final_path_, object_path, "cannot list attributes");
  std::sort(names.begin(), names.end());
  return names;
}

AttributeType H5File::attribute_type(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) fail(final_path_, object_path, "no such object (reading attribute '" + name + "')");
  Handle attr = open_attribute(file_id_, final_path_, object_path, name);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return AttributeType::other;
  switch (attribute_class(attr.get())) {
    case H5T_FLOAT:
      return AttributeType::float_value;
    case H5T_INTEGER:
      return AttributeType::int_value;
    case H5T_STRING:
      return AttributeType::string_value;
    default:
      return AttributeType::other;
  }
}

}  // namespace saltation::io

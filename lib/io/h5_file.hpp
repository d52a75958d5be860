#pragma once
// One HDF5 file, owned (RAII, move-only). HDF5 stays private to lib/io: nothing here
// exposes an hdf5.h type, so the rest of the project never includes it.
//
// Writing is atomic: create() writes to a temporary sibling "<final>.partial-<pid>" and
// commit() flushes, closes, fsyncs and renames it onto the final path (then fsyncs the
// directory). A file destroyed without commit() removes its temporary, and a process that
// is killed leaves at most a stray ".partial-<pid>" file: never a corrupt or half-written
// file in place of a good one (issue 4, "Nothing lost").
//
// Output is deterministic: object timestamps are off and the library-version bounds are
// fixed, so the same writes give byte-identical files (regression diffs rely on it).
//
// Paths are absolute HDF5 paths ("/timeseries/M"); intermediate groups are created on
// write. Layout conventions: docs/output-format.md.
#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace saltation::io {

/// Whether a numeric dataset is stored gzip-compressed (chunked). Compression is
/// deterministic for a given zlib; `automatic` compresses only datasets of at least
/// kAutoCompressMinElements elements, where it pays for the chunk overhead.
enum class Compression { automatic, none, gzip };

inline constexpr std::size_t kAutoCompressMinElements = 4096;

/// How one dataset is written.
struct DatasetOptions {
  Compression compression = Compression::automatic;
  int gzip_level = 4;  ///< [1, 9]; 4 is near zlib's knee of size against time
  std::string units;   ///< stored as the "units" attribute when not empty, e.g. "kg/m^2"
};

/// What an HDF5 path names, as far as this project's files are concerned.
enum class ObjectType { missing, group, float_dataset, int_dataset, string_dataset, other };

/// What an attribute holds.
enum class AttributeType { float_value, int_value, string_value, other };

/// Whether an H5File writes (a temporary, renamed on commit) or only reads.
enum class FileMode { write, read };

class H5File {
 public:
  /// Starts a new file that appears at `final_path` only on commit(). Throws
  /// std::runtime_error if the temporary cannot be created (e.g. missing directory).
  [[nodiscard]] static H5File create(const std::filesystem::path& final_path);

  /// Opens an existing file read-only. Throws std::runtime_error naming the file if it is
  /// missing or not an HDF5 file.
  [[nodiscard]] static H5File open_read(const std::filesystem::path& path);

  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  /// Closes the file; an uncommitted written file's temporary is removed.
  ~H5File();

  /// Flushes, closes and fsyncs the temporary, renames it onto the final path and fsyncs
  /// the directory. The object is closed afterwards. Only for files from create().
  void commit();

  [[nodiscard]] FileMode mode() const { return mode_; }
  /// The path the file has (read) or will have after commit (write).
  [[nodiscard]] const std::filesystem::path& path() const { return final_path_; }
  /// Where the bytes are being written now (the temporary, for a file from create()).
  [[nodiscard]] const std::filesystem::path& temporary_path() const { return work_path_; }

  // --- writing (FileMode::write only). Writing an existing path throws. ---
  void write(const std::string& path, std::span<const double> data, const DatasetOptions& options = {});
  void write(const std::string& path, std::span<const std::int64_t> data,
             const DatasetOptions& options = {});
  /// Convenience: a dataset with a "units" attribute, e.g. write("/timeseries/M", m, "kg/m^2").
  void write(const std::string& path, std::span<const double> data, std::string_view units);
  /// A rows×cols 2-D dataset, row-major on disk so h5py/numpy see shape (rows, cols).
  void write_matrix(const std::string& path, const Eigen::MatrixXd& matrix,
                    const DatasetOptions& options = {});
  /// A scalar fixed-length string dataset (e.g. the full TOML configuration).
  void write_string(const std::string& path, const std::string& text);
  /// Creates a group (and its parents) if it does not exist yet.
  void create_group(const std::string& path);

  /// Attributes on a group or dataset (which must exist). Setting one again replaces it.
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value) {
    set_attribute(object_path, name, std::string(value));
  }
  /// Any other signed integer type (int, long) is stored as int64, so that
  /// set_attribute(p, "n", 3) is not ambiguous between double and int64.
  template <std::signed_integral T>
  void set_attribute(const std::string& object_path, const std::string& name, T value) {
    set_attribute(object_path, name, static_cast<std::int64_t>(value));
  }

  // --- reading (both modes). Errors name the file and the dataset path. ---
  [[nodiscard]] std::vector<double> read_vector(const std::string& path) const;
  [[nodiscard]] std::vector<std::int64_t> read_int_vector(const std::string& path) const;
  [[nodiscard]] Eigen::MatrixXd read_matrix(const std::string& path) const;
  [[nodiscard]] std::string read_string(const std::string& path) const;
  /// All elements of a float or integer dataset of any rank, in row-major order (as doubles).
  [[nodiscard]] std::vector<double> read_flat(const std::string& path) const;

  [[nodiscard]] double attribute_double(const std::string& object_path, const std::string& name) const;
  [[nodiscard]] std::int64_t attribute_int(const std::string& object_path, const std::string& name) const;
  [[nodiscard]] std::string attribute_string(const std::string& object_path, const std::string& name) const;
  [[nodiscard]] bool has_attribute(const std::string& object_path, const std::string& name) const;
  /// Attribute names of an object, sorted.
  [[nodiscard]] std::vector<std::string> list_attributes(const std::string& object_path) const;
  [[nodiscard]] AttributeType attribute_type(const std::string& object_path, const std::string& name) const;

  /// True if the path names a group or dataset ("/" always exists).
  [[nodiscard]] bool exists(const std::string& path) const;
  [[nodiscard]] ObjectType object_type(const std::string& path) const;
  /// Names of the members of a group, sorted (byte order).
  [[nodiscard]] std::vector<std::string> list(const std::string& group_path) const;
  /// Dimensions of a dataset; {} for a scalar (e.g. a string).
  [[nodiscard]] std::vector<std::uint64_t> dataset_shape(const std::string& path) const;

 private:
  H5File() = default;
  void close_handles() noexcept;
  void require_writable(const std::string& what) const;
  void write_numeric(const std::string& path, const void* data, std::span<const std::uint64_t> dims,
                     bool is_integer, const DatasetOptions& options);
  [[nodiscard]] std::int64_t open_dataset(const std::string& path) const;
  enum class NumericKind { floating, integer, any };
  // Checks that `path` is a numeric dataset of the kind and rank (-1: any) and returns its shape.
  [[nodiscard]] std::vector<std::uint64_t> numeric_shape(const std::string& path, NumericKind kind,
                                                         int rank) const;
  void read_into(const std::string& path, NumericKind memory, void* out, std::size_t count) const;

  std::int64_t file_id_ = -1;  // hid_t, kept as int64 so hdf5.h stays out of this header
  FileMode mode_ = FileMode::read;
  bool committed_ = false;
  std::filesystem::path final_path_;
  std::filesystem::path work_path_;
};

/// Joins HDF5 path pieces: join("/snapshots", "000003") == "/snapshots/000003".
[[nodiscard]] std::string join(std::string_view group, std::string_view name);

}  // namespace saltation::io

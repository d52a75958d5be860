#pragma once
// A per-slab series of a space file (rows: times, columns: slabs) as the rows the analysis's
// functions take (analysis/spatial_saturation.hpp).
#include <string>
#include <vector>

#include "io/h5_file.hpp"

namespace saltation::space {

[[nodiscard]] inline std::vector<std::vector<double>> read_rows(const io::H5File& f, const std::string& path) {
  const Eigen::MatrixXd m = f.read_matrix(path);
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) rows[static_cast<std::size_t>(r)].assign(m.row(r).begin(), m.row(r).end());
  return rows;
}

}  // namespace saltation::space

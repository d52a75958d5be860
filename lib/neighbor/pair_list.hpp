#pragma once
// A half list of candidate pairs (each unordered pair once), as two parallel index arrays
// so the force loop streams through them. Built by CellList / VerletList.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace saltation::neighbor {

struct PairList {
  std::vector<std::uint32_t> first;   ///< grain index i of pair k (first[k] < second[k])
  std::vector<std::uint32_t> second;  ///< grain index j of pair k

  [[nodiscard]] std::size_t size() const { return first.size(); }
  void clear() {
    first.clear();
    second.clear();
  }
};

}  // namespace saltation::neighbor

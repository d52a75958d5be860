#pragma once
// The reference the neighbour searches are checked against: every pair, minimum image.
#include <algorithm>
#include <set>
#include <utility>

#include "core/particle_state.hpp"
#include "core/periodic_box.hpp"
#include "neighbor/pair_list.hpp"

namespace saltation::neighbor::testing {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

inline double min_image_distance2(const Eigen::Matrix3Xd& x, Eigen::Index i, Eigen::Index j,
                                  const core::PeriodicBox& box) {
  const Eigen::Vector3d d = box.minimum_image(x.col(i) - x.col(j));
  return d.squaredNorm();
}

inline PairSet brute_force_pairs(const core::ParticleState& s, const core::PeriodicBox& box,
                                 double skin) {
  PairSet out;
  const auto n = static_cast<Eigen::Index>(s.size());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const double cut = s.radius[i] + s.radius[j] + skin;
      if (min_image_distance2(s.position, i, j, box) < cut * cut)
        out.emplace(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  return out;
}

/// The list as a set; also checks that no pair is listed twice or as (i, i) or (j, i).
inline PairSet as_set(const PairList& list, bool& well_formed) {
  PairSet out;
  well_formed = list.first.size() == list.second.size();
  for (std::size_t k = 0; k < list.size(); ++k) {
    well_formed = well_formed && list.first[k] < list.second[k];
    well_formed = out.emplace(list.first[k], list.second[k]).second && well_formed;
  }
  return out;
}

}  // namespace saltation::neighbor::testing

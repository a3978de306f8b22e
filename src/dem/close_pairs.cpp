#include "dem/close_pairs.hpp"

namespace spreadsim::dem {

void PartnerIndex::build(const std::vector<std::uint32_t>& partner, std::size_t particle_count) {
  start_.assign(particle_count + 1, 0);
  for (const std::uint32_t j : partner) ++start_[j + 1];
  for (std::size_t i = 0; i < particle_count; ++i) start_[i + 1] += start_[i];
  pairs_.resize(partner.size());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::uint32_t k = 0; k < partner.size(); ++k) pairs_[next[partner[k]]++] = k;
}

std::optional<std::vector<std::uint32_t>> particles_beyond(double share, const ClosePairs& sets,
                                                           const std::vector<Vec3>& position,
                                                           const Vec3& shift, std::size_t at_most) {
  const double limit = share * share * sets.limit_squared();
  std::vector<std::uint32_t> moved;
  for (std::uint32_t i = 0; i < position.size(); ++i)
    if (norm_squared(position[i] - shift - sets.position_at_refresh[i]) > limit) {
      if (moved.size() == at_most) return std::nullopt;
      moved.push_back(i);
    }
  return moved;
}

}  // namespace spreadsim::dem

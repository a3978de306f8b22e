#pragma once
// Pairs within reach, gathered from the neighbour list into one array per component, so that the
// contact law runs over a whole batch with one contact per SIMD lane. The law is the same one
// walls use, written without branches (contact_roles.hpp); the loop in evaluate() is what the
// compiler vectorises. That needs -O3, -fno-math-errno and -fno-trapping-math (CMakeLists.txt
// says why). Batches span rows, since a row holds only a few pairs within reach.
#include <cstdint>

#include "dem/contact_law.hpp"

namespace spreadsim::dem {

class PairBatch {
 public:
  static constexpr std::uint32_t capacity = 64;
  // The batch is padded to whole registers (8 doubles: AVX-512), with lanes that lie out of
  // reach, so every contact goes through the same vector code wherever it sits in the batch.
  static constexpr std::uint32_t lane_group = 8;

  // Who a slot belongs to: the pair's place in its range's close pairs (a wall contact: the
  // particle) and its two particles.
  struct Pair {
    std::uint32_t index, i, j;
  };
  // What the law needs of one pair, before the geometry is worked out.
  struct Input {
    Vec3 offset;  // centre of j (its periodic image) minus centre of i
    double radius_i, radius_j, effective_radius, root_effective_mass;
    ContactMotion motion;
    ContactHistory history;              // zero unless the pair touched at the last step
    double surface_energy_factor = 1.0;  // kept only `with_surface_energy` (scattered adhesion)
  };

  std::uint32_t size() const { return count_; }
  bool full() const { return count_ == capacity; }
  void clear() { count_ = 0; }
  template <bool with_surface_energy = false>
  void add(const Pair& pair, const Input& in) {
    offer<with_surface_energy>(pair, in, true);
  }
  // Writes the pair into the next slot, which it keeps only if `keep`: a pass that selects pairs
  // fills the batch without a branch.
  template <bool with_surface_energy = false>
  void offer(const Pair& pair, const Input& in, bool keep);

  // Runs the law on every slot; afterwards each slot holds its result and its new history. With
  // `onto_a_surface`, each partner j is a body's surface point (radius zero): the contact point's
  // velocity on it is given, so its spin acts over no lever.
  template <typename Law, bool onto_a_surface = false>
  void evaluate(const ContactParameters& params, double dt);

  const Pair& pair(std::uint32_t c) const { return pairs_[c]; }
  bool overlapping(std::uint32_t c) const { return gap_[c] < 0.0; }
  ContactHistory history(std::uint32_t c) const { return {tangential_.at(c), rolling_.at(c)}; }
  ContactResult result(std::uint32_t c) const {
    return {force_.at(c), torque_i_.at(c), torque_j_.at(c)};
  }

 private:
  struct alignas(64) Lanes {
    double x[capacity], y[capacity], z[capacity];
    Vec3 at(std::uint32_t c) const { return {x[c], y[c], z[c]}; }
    void set(std::uint32_t c, const Vec3& v) {
      x[c] = v.x;
      y[c] = v.y;
      z[c] = v.z;
    }
  };
  std::uint32_t pad_to_lane_group();  // returns the padded size

  std::uint32_t count_ = 0;
  Pair pairs_[capacity];
  Lanes offset_, velocity_i_, velocity_j_, angular_velocity_i_, angular_velocity_j_;
  Lanes tangential_, rolling_;  // history in, history out
  Lanes force_, torque_i_, torque_j_;
  alignas(64) double radius_i_[capacity], radius_j_[capacity];
  alignas(64) double effective_radius_[capacity], root_effective_mass_[capacity];
  alignas(64) double gap_[capacity];
  alignas(64) double surface_energy_factor_[capacity];
};

template <bool with_surface_energy>
void PairBatch::offer(const Pair& pair, const Input& in, bool keep) {
  const std::uint32_t c = count_;
  count_ += keep;
  pairs_[c] = pair;
  offset_.set(c, in.offset);
  radius_i_[c] = in.radius_i;
  radius_j_[c] = in.radius_j;
  effective_radius_[c] = in.effective_radius;
  root_effective_mass_[c] = in.root_effective_mass;
  velocity_i_.set(c, in.motion.velocity_i);
  velocity_j_.set(c, in.motion.velocity_j);
  angular_velocity_i_.set(c, in.motion.angular_velocity_i);
  angular_velocity_j_.set(c, in.motion.angular_velocity_j);
  tangential_.set(c, in.history.tangential_spring);
  rolling_.set(c, in.history.rolling_spring);
  if constexpr (with_surface_energy) surface_energy_factor_[c] = in.surface_energy_factor;
}

// Far apart, at rest, no history: the law gives zero and every step stays finite.
inline std::uint32_t PairBatch::pad_to_lane_group() {
  const std::uint32_t padded = (count_ + lane_group - 1) / lane_group * lane_group;
  for (std::uint32_t c = count_; c < padded; ++c) {
    offset_.set(c, {1.0, 0.0, 0.0});
    radius_i_[c] = radius_j_[c] = effective_radius_[c] = root_effective_mass_[c] = 1e-6;
    for (Lanes* zero : {&velocity_i_, &velocity_j_, &angular_velocity_i_, &angular_velocity_j_,
                        &tangential_, &rolling_})
      zero->set(c, {});
  }
  return padded;
}

template <typename Law, bool onto_a_surface>
void PairBatch::evaluate(const ContactParameters& params, double dt) {
  const std::uint32_t padded = pad_to_lane_group();
  if constexpr (Law::scattered_adhesion)
    for (std::uint32_t c = count_; c < padded; ++c) surface_energy_factor_[c] = 1.0;
  const ContactParameters p = params;  // a local copy, so that its loads leave the loop
  // Only GCC builds are vectorised; clang builds (the fuzzers) are not timed.
#if !defined(__clang__)
#pragma GCC ivdep
#endif
  for (std::uint32_t c = 0; c < padded; ++c) {
    ContactGeometry geometry = sphere_pair_geometry(offset_.at(c), radius_i_[c], radius_j_[c],
                                                    effective_radius_[c], root_effective_mass_[c]);
    if constexpr (onto_a_surface) geometry.lever_j = 0.0;
    if constexpr (Law::scattered_adhesion)
      geometry.surface_energy_factor = surface_energy_factor_[c];
    const ContactMotion motion{velocity_i_.at(c), velocity_j_.at(c), angular_velocity_i_.at(c),
                               angular_velocity_j_.at(c)};
    ContactHistory history{tangential_.at(c), rolling_.at(c)};
    const ContactResult r = Law::evaluate(geometry, motion, history, p, dt);
    gap_[c] = geometry.gap;
    tangential_.set(c, history.tangential_spring);
    rolling_.set(c, history.rolling_spring);
    force_.set(c, r.force_i);
    torque_i_.set(c, r.torque_i);
    torque_j_.set(c, r.torque_j);
  }
}

}  // namespace spreadsim::dem

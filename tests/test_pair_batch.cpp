// The batched law (one contact per SIMD lane) against the law evaluated one contact at a time:
// sticking, sliding and rolling-limited contacts, a contact in the adhesion range only and one
// out of reach, in every position of a batch, in batches that are full and that need padding.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dem/pair_batch.hpp"

namespace spreadsim::dem {
namespace {

using Law = SpringDashpotLaw<CoulombRolling, DmtAdhesion>;

constexpr double radius = 10e-6;
constexpr double dt = 1e-7;

// Contact number s of a varied set: the gap runs from overlap through the adhesion range to out
// of reach, the sliding speed from sticking to sliding, with a history spring on some.
PairBatch::Input sample_contact(int s) {
  const double gaps[] = {-2e-7, -1e-8, 1e-9, 2e-8, 5e-7};  // overlap ... beyond the 50 nm cut-off
  const double gap = gaps[s % 5];
  const double rj = radius * (1.0 + 0.1 * (s % 3));
  const Vec3 tilted{1.0, 0.3 * (s % 4), -0.2 * (s % 7)};
  const Vec3 direction = (1.0 / norm(tilted)) * tilted;
  PairBatch::Input in{};
  in.offset = (radius + rj + gap) * direction;
  in.radius_i = radius;
  in.radius_j = rj;
  in.effective_radius = effective_radius(radius, rj);
  in.root_effective_mass = root_effective_mass(2e-11, 2e-11 * (1.0 + 0.3 * (s % 3)));
  in.motion = {{1e-3 * (s % 6), -2e-3, 0.0},
               {0.0, 1e-3 * (s % 5), 0.0},
               {0.0, 0.0, 50.0 * (s % 3)},
               {20.0, 0.0, 0.0}};
  if (s % 2 == 1) in.history = {{0.0, 3e-9 * s, 1e-9}, {1e-9, 0.0, -2e-9 * (s % 4)}};
  return in;
}

// Agreement to rounding: the vector code may fuse other multiply-adds than the scalar code, and
// the spring of a sliding contact, (f + d v) / k, loses digits to cancellation. A wrong lane or a
// wrong choice between stick and slip is off by the whole value.
void expect_near(const Vec3& batched, const Vec3& single, const char* what, int s) {
  const double scale = std::max(norm(single), 1e-30);
  EXPECT_LE(norm(batched - single), 1e-9 * scale)
      << what << " of contact " << s << ": batched (" << batched.x << ", " << batched.y << ", "
      << batched.z << "), single (" << single.x << ", " << single.y << ", " << single.z << ")";
}

// The law for one sample contact, one contact at a time, as walls use it; `history` is advanced.
struct SingleContact {
  double gap;
  Vec3 normal;
  ContactResult result;
};
SingleContact single_contact(const PairBatch::Input& in, ContactHistory& history,
                             const ContactParameters& p) {
  const double distance = norm(in.offset), gap = distance - in.radius_i - in.radius_j;
  const Vec3 n = (1.0 / distance) * in.offset;
  return {gap, n,
          Law::evaluate({n, gap, in.effective_radius, in.root_effective_mass,
                         in.radius_i + 0.5 * gap, in.radius_j + 0.5 * gap},
                        in.motion, history, p, dt)};
}

void check_batch(int first, int count) {
  const ContactParameters p = derive_contact_parameters(Material{});
  PairBatch batch;
  for (int s = first; s < first + count; ++s)
    batch.add({static_cast<std::uint32_t>(s), 0, 1}, sample_contact(s));
  batch.evaluate<Law>(p, dt);
  ASSERT_EQ(batch.size(), static_cast<std::uint32_t>(count));
  for (int c = 0; c < count; ++c) {
    const int s = first + c;
    ContactHistory history = sample_contact(s).history;
    const auto [gap, normal, single] = single_contact(sample_contact(s), history, p);
    const ContactResult batched = batch.result(c);
    EXPECT_EQ(batch.pair(c).index, static_cast<std::uint32_t>(s));
    EXPECT_EQ(batch.overlapping(c), gap < 0.0);
    expect_near(batched.force_i, single.force_i, "force", s);
    expect_near(batched.torque_i, single.torque_i, "torque on i", s);
    expect_near(batched.torque_j, single.torque_j, "torque on j", s);
    expect_near(batch.history(c).tangential_spring, history.tangential_spring, "tangential spring",
                s);
    expect_near(batch.history(c).rolling_spring, history.rolling_spring, "rolling spring", s);
  }
}

TEST(PairBatch, AFullBatchGivesTheLawOfEachContact) {
  check_batch(0, PairBatch::capacity);
}

TEST(PairBatch, APaddedBatchGivesTheLawOfEachContact) {
  check_batch(7, 13);
}

TEST(PairBatch, SetCoversEveryRegimeOfTheLaw) {
  // The sample must reach sliding, sticking, adhesion-only and out-of-reach contacts, or the
  // comparison above would not test those lanes.
  const ContactParameters p = derive_contact_parameters(Material{});
  int sliding = 0, sticking = 0, adhesion_only = 0, out_of_reach = 0;
  for (int s = 0; s < static_cast<int>(PairBatch::capacity); ++s) {
    const PairBatch::Input in = sample_contact(s);
    ContactHistory history = in.history;
    const auto [gap, n, r] = single_contact(in, history, p);
    const Vec3 tangential = r.force_i - dot(r.force_i, n) * n;
    if (gap >= 0.0) {
      (norm(r.force_i) > 0.0 ? adhesion_only : out_of_reach) += 1;
    } else {
      const double normal = -dot(r.force_i, n) + DmtAdhesion::force(gap, in.effective_radius, p);
      (norm(tangential) >= p.friction * normal * (1 - 1e-9) ? sliding : sticking) += 1;
    }
  }
  EXPECT_GT(sliding, 0);
  EXPECT_GT(sticking, 0);
  EXPECT_GT(adhesion_only, 0);
  EXPECT_GT(out_of_reach, 0);
}

}  // namespace
}  // namespace spreadsim::dem

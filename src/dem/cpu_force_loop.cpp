#include "dem/cpu_force_loop.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "dem/state_format.hpp"
#include "dem/threading.hpp"
#include "dem/work_split.hpp"

namespace spreadsim::dem {

namespace {

// A contact's surface energy over the law's (dem/surface_energy_scatter.hpp), from the roots of
// the particles' factors: sqrt(f_i f_j) for a pair, sqrt(f_i) on a wall; 1 unless the law
// scatters it (`roots` is then null).
template <typename Law>
double surface_energy_factor(const double* roots, std::uint32_t i) {
  if constexpr (Law::scattered_adhesion)
    return roots[i];
  else
    return 1.0;
}
template <typename Law>
double surface_energy_factor(const double* roots, std::uint32_t i, std::uint32_t j) {
  return surface_energy_factor<Law>(roots, i) * surface_energy_factor<Law>(roots, j);
}

// v where `keep`, else zero, by a mask rather than a branch.
Vec3 kept_if(bool keep, const Vec3& v) {
  const std::uint64_t mask = 0 - static_cast<std::uint64_t>(keep);
  const auto bits = [mask](double x) {
    return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & mask);
  };
  return {bits(v.x), bits(v.y), bits(v.z)};
}

// A close pair's history if it touched at the last step, else zero (a fresh contact). Not a
// branch: pairs within the bound touch and part in no predictable order. The wall and body loops
// keep their select, which spares the history's load for a candidate apart (bench/README.md).
ContactHistory history_if(bool touched, const ContactHistory& h) {
  return {kept_if(touched, h.tangential_spring), kept_if(touched, h.rolling_spring)};
}

}  // namespace

CpuForceLoop::CpuForceLoop(World& world)
    : world_(world), law_(choose_contact_law(world.settings.material)) {
  for (const auto& mesh : world_.meshes)
    body_levers_.push_back(rotation_lever(mesh.surface, mesh.motion.axis));
  if (world_.settings.close_pair_sets)
    close_pairs_.margin = kClosePairMarginOfSkin * world_.settings.neighbours.skin;
  rebuild();
  compute_forces();
}

void CpuForceLoop::rebuild() {
  const auto start = std::chrono::steady_clock::now();
  // The list carries the history over, from the sets where they stand (the touching pairs are
  // among theirs, a fraction of the list); the sets are then of another list.
  const bool sets_stand = !close_pairs_.stale && !close_pairs_.per_range.empty();
  std::optional<std::vector<NeighbourList::LiveContact>> live;
  if (sets_stand)
    live = live_contacts_of_sets();
  else
    return_history(neighbours_);
  close_pairs_.clear_sets();
  const std::vector<std::uint32_t> keep = world_.particles_to_keep();
  const bool removing =
      !world_.settings.keep_regions.empty() && keep.size() < world_.particles.size();
  if (removing) world_.removed += static_cast<std::int64_t>(world_.particles.size() - keep.size());
  const auto order =
      neighbours_.build(world_.particles, world_.settings.domain, world_.settings.neighbours,
                        removing ? &keep : nullptr, std::move(live));
  if (!order.empty() || removing) {  // removing every particle leaves the order empty
    // One boundary's arrays per thread at a time: each is a copy through the whole store.
    const auto boundaries = static_cast<std::int64_t>(world_.wall_history.size());
#pragma omp parallel for schedule(dynamic, 1) if (worth_threading(world_.particles.size()))
    for (std::int64_t b = 0; b < boundaries; ++b) {
      apply_permutation(world_.wall_history[static_cast<std::size_t>(b)], order);
      apply_permutation(world_.wall_touching[static_cast<std::size_t>(b)], order);
    }
  }
  close_pairs_.stale = true;
  frame_ = {world_.settings.drift_frame
                ? common_drift_per_step(world_.particles.velocity, world_.settings.domain.periodic,
                                        world_.time_step)
                : Vec3{},
            0};
  // The rows are weighed by the bodies' candidates as they now are, then split; each range's
  // candidates are then the found ones of its rows.
  const CandidateFlags near =
      std::visit([&](auto law) { return body_candidates_at_build<decltype(law)>(); }, law_);
  balance_ranges(near);
  take_body_candidates(near);
  rebuild_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Moved CpuForceLoop::kick_and_drift(int kicks) {
  const std::size_t n = world_.particles.size();
  const Kick kick = half_kick();
  Vec3* const position = world_.particles.position.data();
  const double dt = world_.time_step;
  ++frame_.steps;  // the positions of the step's end
  const Vec3 shift = frame_.shift();
  // The thresholds in locals too: a position store could alias the members they come from.
  const Vec3* const built = neighbours_.positions_at_build().data();
  const Vec3* const refreshed = close_pairs_.position_at_refresh.data();
  const double skin_limit = NeighbourList::move_limit_squared(world_.settings.neighbours.skin);
  const double margin_limit = close_pairs_.limit_squared();
  const double needs_a_test_beyond = squared_drift_needing_a_test();
  int beyond_skin = !neighbours_.built_for(n);
  // A stale set is made again anyway (and its positions may be for other particles). A reduction's
  // private copies start from zero, so the loop asks whether to check, not the flag.
  const bool check_margin = !close_pairs_.stale;
  int beyond_margin = close_pairs_.stale;
#pragma omp parallel reduction(| : beyond_skin, beyond_margin) if (worth_threading(n))
  {
    // Whether some particle of this thread may have moved half the skin since the build. Without a
    // valid close-pair set there is no bound: every particle is tested. The flags are locals (the
    // reduction's copies, reached through the lambda, were stored at every particle), the rest is
    // captured by value (a position store could alias a limit captured by reference, which was
    // then read again for every particle).
    int suspect = !check_margin, margin = 0;
    const auto kick_and_drift_one = [=, &margin, &suspect](long i, int times) {
      const Vec3 x = drifted(position[i], kick(i, times), dt);
      position[i] = x;
      if (!check_margin) return;
      const double moved = norm_squared(x - shift - refreshed[i]);
      margin |= moved > margin_limit;
      suspect |= moved > needs_a_test_beyond;
    };
    const auto [begin, end] = particle_share(omp_get_thread_num(), omp_get_num_threads());
    if (kicks == 2)
      for (long i = begin; i < end; ++i) kick_and_drift_one(i, 2);
    else
      for (long i = begin; i < end; ++i) kick_and_drift_one(i, 1);
    beyond_margin |= margin;
    if (suspect)
      for (long i = begin; i < end; ++i)
        beyond_skin |= norm_squared(position[i] - shift - built[i]) > skin_limit;
  }
  return {beyond_skin != 0, beyond_margin != 0};
}

// A particle lies from its build position at most its distance from where the close pairs were
// made plus the farthest any particle then lay from its build position. So while each stays
// within half the skin less that farthest distance of its refresh position, none can have moved
// half the skin, and the drift reads the refresh positions alone (one stream fewer); a particle
// beyond it asks for the exact test of its thread's particles. The bound is shrunk by a millionth,
// far more than rounding in the distances, so the exact test decides every rebuild as it would
// alone: the same steps rebuild. Negative (always suspect) once the farthest distance reaches half
// the skin.
double CpuForceLoop::squared_drift_needing_a_test() const {
  double farthest = 0.0;
  for (const double d : close_pairs_.farthest_from_build) farthest = std::max(farthest, d);
  const double allowance = 0.5 * world_.settings.neighbours.skin - farthest;
  return allowance > 0.0 ? (1.0 - 1e-6) * allowance * allowance : -1.0;
}

CpuForceLoop::Kick CpuForceLoop::half_kick() {
  auto& p = world_.particles;
  return {p.inverse_mass.data(),   p.inverse_inertia.data(), p.force.data(),
          p.torque.data(),         p.velocity.data(),        p.angular_velocity.data(),
          world_.settings.gravity, 0.5 * world_.time_step};
}

template <typename Law>
void CpuForceLoop::pair_forces(int range, std::uint32_t row_begin, std::uint32_t row_end) {
  const PairLoopArrays a = pair_loop_arrays(range);
  std::fill(a.force + row_begin, a.force + row_end, Vec3{});
  std::fill(a.torque + row_begin, a.torque + row_end, Vec3{});
  const ReachBound reach_bound(world_.settings.neighbours);
  // One branch-free pass: every close pair is written into the batch's next slot, which only a
  // pair within the bound keeps (on the pile three in four, in no predictable order); the batch
  // then runs the law on many rows' pairs at once.
  PairBatch batch;
  const ClosePair* close = a.close;
  const auto close_count = static_cast<std::uint32_t>(close_pairs_.per_range[range].size());
  for (std::uint32_t s = 0; s < close_count; ++s) {
    const ClosePair& pair = close[s];
    const std::uint32_t i = pair.i, j = pair.j;
    const Vec3 d = a.position[j] + a.image_shift[pair.image] - a.position[i];
    const double bound = reach_bound(a.radius[i], a.radius[j]);
    const bool within = norm_squared(d) < bound * bound;
    const bool touched = a.touching[pair.index] && within;
    a.touching[pair.index] = touched;
    batch.offer<Law::scattered_adhesion>(
        {s, i, j},
        {d,
         a.radius[i],
         a.radius[j],
         pair.effective_radius,
         pair.root_effective_mass,
         {a.velocity[i], a.velocity[j], a.angular_velocity[i], a.angular_velocity[j]},
         history_if(touched, a.history[s]),
         surface_energy_factor<Law>(a.surface_energy_root, i, j)},
        within);
    if (batch.full()) apply_batch<Law>(batch, a, range, row_begin, row_end);
  }
  if (batch.size() > 0) apply_batch<Law>(batch, a, range, row_begin, row_end);
}

CpuForceLoop::PairLoopArrays CpuForceLoop::pair_loop_arrays(int range) {
  auto& p = world_.particles;
  auto& nl = neighbours_;
  return {p.position.data(),
          p.velocity.data(),
          p.angular_velocity.data(),
          p.radius.data(),
          p.force.data(),
          p.torque.data(),
          &nl.image_shift(0),
          nl.touching.data(),
          close_pairs_.per_range[range].data(),
          close_pairs_.history[range].data(),
          p.surface_energy_root.empty() ? nullptr : p.surface_energy_root.data()};
}

// Runs the law on a full batch and hands its loads out. This range owns the forces of its rows;
// a partner outside them gets its share after the barrier (see apply_deferred_loads), so no two
// threads write the same particle.
template <typename Law>
void CpuForceLoop::apply_batch(PairBatch& batch, const PairLoopArrays a, int range,
                               std::uint32_t row_begin, std::uint32_t row_end) {
  batch.evaluate<Law>(world_.pair_parameters, world_.time_step);
  std::vector<DeferredLoad>& deferred = deferred_loads_[range];
  for (std::uint32_t c = 0; c < batch.size(); ++c) {
    const auto [slot, i, j] = batch.pair(c);
    const ContactResult r = batch.result(c);
    a.touching[a.close[slot].index] = batch.overlapping(c);
    a.history[slot] = batch.history(c);
    a.force[i] += r.force_i;
    a.torque[i] += r.torque_i;
    if (j >= row_begin && j < row_end) {
      a.force[j] -= r.force_i;
      a.torque[j] += r.torque_j;
    } else {
      deferred.push_back({j, -r.force_i, r.torque_j});
    }
  }
  batch.clear();
}

// One body contact off the lanes (a centre behind the surface), with its history: live while
// overlapping, fresh at a new contact (the lanes, apply_wall_batch, keep the same rule).
template <typename Law>
void CpuForceLoop::wall_contact(std::size_t i, const ContactGeometry& geometry,
                                const ContactMotion& motion, std::size_t boundary,
                                const ContactParameters& params, ContactResult& result) {
  auto& touching = world_.wall_touching[boundary][i];
  auto& history = world_.wall_history[boundary][i];
  if (geometry.gap >= 0.0) {
    touching = 0;
  } else if (!touching) {
    history = {};
    touching = 1;
  }
  result = Law::evaluate(geometry, motion, history, params, world_.time_step);
  world_.particles.force[i] += result.force_i;
  world_.particles.torque[i] += result.torque_i;
}

// A plane wall's contacts run on the lanes like pairs: the wall is a partner of radius zero at the
// particle's foot on the plane (offset -height n), with R* = R_i, sqrt(m*) = sqrt(m_i) and the
// plane's velocity; its spin is zero, so the partner's lever does not matter.
template <typename Law>
void CpuForceLoop::wall_forces(int range, long begin, long end) {
  auto& p = world_.particles;
  PairBatch batch;
  for (std::size_t w = 0; w < world_.walls.size(); ++w) {
    const PlaneWall& wall = world_.walls[w];
    const ContactParameters& params = world_.wall_parameters[w];
    const Vec3 wall_point = wall.point_at(world_.time);
    const std::vector<std::uint32_t>& candidates =
        plane_candidates<Law>(range, w, wall_point, begin, end).particles;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::uint32_t i = candidates[c];
      const double height = dot(p.position[i] - wall_point, wall.normal);
      const double gap = height - p.radius[i];
      if (height <= 0.0 || gap > Law::reach(p.radius[i], params)) {
        world_.wall_touching[w][i] = 0;
        continue;
      }
      batch.add<Law::scattered_adhesion>(
          {i, i, i}, {-height * wall.normal,
                      p.radius[i],
                      0.0,
                      p.radius[i],
                      std::sqrt(p.mass[i]),
                      {p.velocity[i], wall.velocity, p.angular_velocity[i], {}},
                      world_.wall_touching[w][i] ? world_.wall_history[w][i] : ContactHistory{},
                      surface_energy_factor<Law>(p.surface_energy_root.data(), i)});
      if (batch.full()) apply_wall_batch<Law>(batch, w);
    }
    if (batch.size() > 0) apply_wall_batch<Law>(batch, w);
  }
}

template <typename Law>
void CpuForceLoop::apply_wall_batch(PairBatch& batch, std::size_t boundary, BodyBatchLoad* body) {
  auto& p = world_.particles;
  if (body)
    batch.evaluate<Law, true>(world_.wall_parameters[boundary], world_.time_step);
  else
    batch.evaluate<Law>(world_.wall_parameters[boundary], world_.time_step);
  for (std::uint32_t c = 0; c < batch.size(); ++c) {
    const std::uint32_t i = batch.pair(c).i;
    const ContactResult r = batch.result(c);
    world_.wall_touching[boundary][i] = batch.overlapping(c);
    world_.wall_history[boundary][i] = batch.history(c);
    p.force[i] += r.force_i;
    p.torque[i] += r.torque_i;
    if (!body) continue;
    body->load->force -= r.force_i;
    body->load->torque -= cross(body->lever[c], r.force_i);
  }
  batch.clear();
}

template <typename Law>
void CpuForceLoop::mesh_forces(int range, long begin, long end) {
  for (std::size_t m = 0; m < world_.meshes.size(); ++m)
    std::visit(
        [&](const auto& surface) {
          const auto& shape = shape_of(surface);
          const motion::BodyState state = world_.meshes[m].motion.at(world_.time);
          // Summed on this thread's stack, written once: the ranges' small load arrays may share
          // a cache line, which a store per contact from two threads would then bounce.
          BodyLoad load;
          body_forces<Law>(m, shape, state, candidates<Law>(range, m, shape, state, begin, end),
                           load);
          range_mesh_loads_[range][m] = load;
        },
        world_.meshes[m].surface);
}

// The range's candidates for plane wall w: the particles whose build position lay no further
// than reach + skin in front of the plane (or behind it).
template <typename Law>
const BodyCandidates& CpuForceLoop::plane_candidates(int range, std::size_t w,
                                                     const Vec3& wall_point, long begin, long end) {
  const PlaneWall& wall = world_.walls[w];
  const motion::BodyState now{wall_point, wall.velocity};
  return candidates_near<Law>(range, w, now, 0.0, begin, end, [&](const Vec3& at, double margin) {
    return dot(at - wall_point, wall.normal) <= margin;
  });
}

// Whether a particle whose build position the drift frame has carried to `at` may come within
// `margin` of body m's surface `shape`, the body standing at `now`.
template <typename Shape>
bool CpuForceLoop::near_body(std::size_t m, const Shape& shape, const motion::BodyState& now,
                             const Vec3& at, double margin) const {
  const motion::Rotor to_body = motion::Rotor(world_.meshes[m].motion.axis, now.angle).inverse();
  return margin > reach_limit(shape) ||
         surface_contact(shape, to_body(at - now.position), margin).has_value();
}

// How deep behind a body's surface the force loop looks for a centre: as deep as the shape
// answers less the skin, so that the body's candidates, found by looking as deep as it answers,
// hold every centre that can come within that depth before they are found again (a particle and
// the surface each move at most half the skin meanwhile). A shape that answers no deeper than the
// skin has every particle for a candidate (near_body) and is looked into as deep as it answers.
template <typename Shape>
double CpuForceLoop::depth_behind(const Shape& shape) const {
  const double limit = reach_limit(shape), skin = world_.settings.neighbours.skin;
  return limit > skin ? limit - skin : limit;
}

// The range's candidates for body m.
template <typename Law, typename Shape>
BodyCandidates& CpuForceLoop::candidates(int range, std::size_t m, const Shape& shape,
                                         const motion::BodyState& now, long begin, long end) {
  return candidates_near<Law>(
      range, world_.walls.size() + m, now, body_levers_[m], begin, end,
      [&](const Vec3& at, double margin) { return near_body(m, shape, now, at, margin); });
}

// Per body, whether each particle is its candidate at the build (every particle without
// candidate lists): the rows' costs count them, and the ranges take them as their first lists.
template <typename Law>
CpuForceLoop::CandidateFlags CpuForceLoop::body_candidates_at_build() const {
  const std::vector<Vec3>& built = neighbours_.positions_at_build();
  const auto n = static_cast<std::int64_t>(built.size());
  const Vec3 shift = frame_.shift();
  CandidateFlags near(world_.meshes.size(), std::vector<std::uint8_t>(built.size()));
  for (std::size_t m = 0; m < world_.meshes.size(); ++m) {
    const std::size_t boundary = world_.walls.size() + m;
    const motion::BodyState now = world_.meshes[m].motion.at(world_.time);
    std::vector<std::uint8_t>& flags = near[m];
    std::visit(
        [&](const auto& surface) {
          const auto& shape = shape_of(surface);
#pragma omp parallel for schedule(static) if (worth_threading(built.size()))
          for (std::int64_t i = 0; i < n; ++i)
            flags[i] =
                !world_.settings.candidate_lists ||
                near_body(m, shape, now, built[i] + shift, candidate_margin<Law>(i, boundary));
        },
        world_.meshes[m].surface);
  }
  return near;
}

// Each range's lists of body candidates, from those found at the build: valid, as a search of
// its own would be, until the body moves half the skin relative to the drift frame.
void CpuForceLoop::take_body_candidates(const CandidateFlags& near) {
  size_boundary_candidates();
  for (std::size_t range = 0; range + 1 < range_bounds_.size(); ++range)
    for (std::size_t m = 0; m < near.size(); ++m) {
      const std::size_t boundary = world_.walls.size() + m;
      fill_candidates(boundary_candidates_[range][boundary], boundary,
                      world_.meshes[m].motion.at(world_.time), range_bounds_[range],
                      range_bounds_[range + 1], [&](long i) { return near[m][i] != 0; });
    }
}

void CpuForceLoop::size_boundary_candidates() {
  const std::size_t ranges = range_bounds_.size() - 1;
  if (boundary_candidates_.size() != ranges)
    boundary_candidates_.resize(
        ranges, std::vector<BodyCandidates>(world_.walls.size() + world_.meshes.size()));
}

// The range's candidates for a boundary (dem/body_candidates.hpp), found again when the neighbour
// list was rebuilt, the range's rows changed or the boundary moved half the skin relative to the
// drift frame since they were found. `near(at, margin)` says whether a particle whose build
// position the frame has carried to `at` may come within `margin` of it.
template <typename Law, typename Near>
BodyCandidates& CpuForceLoop::candidates_near(int range, std::size_t boundary,
                                              const motion::BodyState& now, double lever,
                                              long begin, long end, Near near) {
  BodyCandidates& c = boundary_candidates_[range][boundary];
  const Vec3 shift = frame_.shift();
  if (c.still_valid(neighbours_.builds(), begin, end, now, shift, lever,
                    world_.settings.neighbours.skin))
    return c;
  const std::vector<Vec3>& built = neighbours_.positions_at_build();
  fill_candidates(c, boundary, now, begin, end, [&](long i) {
    return !world_.settings.candidate_lists ||
           near(built[i] + shift, candidate_margin<Law>(i, boundary));
  });
  return c;
}

// The particles of [begin, end) that `keep` keeps become the boundary's candidates `c`, found for
// the body at `now`; the others cannot be touching it.
template <typename Keep>
void CpuForceLoop::fill_candidates(BodyCandidates& c, std::size_t boundary,
                                   const motion::BodyState& now, long begin, long end, Keep keep) {
  c.particles.clear();
  for (long i = begin; i < end; ++i) {
    if (keep(i))
      c.particles.push_back(static_cast<std::uint32_t>(i));
    else
      world_.wall_touching[boundary][i] = 0;
  }
  c.faces.assign(c.particles.size(), geometry::FaceRegion{});
  c.state = now;
  c.frame_shift = frame_.shift();
  c.neighbour_build = neighbours_.builds();
  c.begin = begin;
  c.end = end;
}

// How near a boundary a particle's build position must lie for it to be a candidate: its radius,
// the law's reach and the skin.
template <typename Law>
double CpuForceLoop::candidate_margin(std::size_t i, std::size_t boundary) const {
  const double radius = world_.particles.radius[i];
  return radius + Law::reach(radius, world_.wall_parameters[boundary]) +
         world_.settings.neighbours.skin;
}

// A body's contacts run on the lanes as the plane walls' do: the partner is the closest surface
// point, of radius zero, moving with the body's surface there. A centre on or behind the surface
// (pushed through it) goes alone: the lanes would take the normal from it to the surface point,
// which points the wrong way there.
template <typename Law, typename Shape>
void CpuForceLoop::body_forces(std::size_t m, const Shape& shape, const motion::BodyState& state,
                               BodyCandidates& candidates, BodyLoad& load) {
  auto& p = world_.particles;
  const MeshWall& body = world_.meshes[m];
  const std::size_t boundary = world_.walls.size() + m;
  const ContactParameters& params = world_.wall_parameters[boundary];
  const Vec3& axis = body.motion.axis;
  const Vec3 spin = state.angular_velocity * axis;
  const motion::Rotor to_world(axis, state.angle);
  const motion::Rotor to_body = to_world.inverse();
  const double depth = depth_behind(shape);
  PairBatch batch;
  BodyBatchLoad on_the_body;
  on_the_body.load = &load;
  for (std::size_t c = 0; c < candidates.particles.size(); ++c) {
    const std::uint32_t i = candidates.particles[c];
    // Into the body frame: the surface stays put, the particle moves.
    const Vec3 local = to_body(p.position[i] - state.position);
    const auto hit = surface_contact(shape, local, p.radius[i] + Law::reach(p.radius[i], params),
                                     &candidates.faces[c], depth);
    if (!hit) {
      world_.wall_touching[boundary][i] = 0;
      continue;
    }
    const Vec3 lever = to_world(hit->point);  // contact point - reference
    const Vec3 normal = to_world(hit->normal);
    const ContactMotion motion{p.velocity[i],
                               state.velocity + state.angular_velocity * cross(axis, lever),
                               p.angular_velocity[i], spin};
    if (hit->centre_distance <= 0.0) {
      const double gap = hit->centre_distance - p.radius[i];
      ContactResult r;
      wall_contact<Law>(i,
                        {normal, gap, p.radius[i], std::sqrt(p.mass[i]), p.radius[i] + 0.5 * gap,
                         0.0, surface_energy_factor<Law>(p.surface_energy_root.data(), i)},
                        motion, boundary, params, r);
      load.force -= r.force_i;
      load.torque -= cross(lever, r.force_i);
      continue;
    }
    on_the_body.lever[batch.size()] = lever;
    batch.add<Law::scattered_adhesion>(
        {i, i, i},
        {hit->centre_distance * normal, p.radius[i], 0.0, p.radius[i], std::sqrt(p.mass[i]), motion,
         world_.wall_touching[boundary][i] ? world_.wall_history[boundary][i] : ContactHistory{},
         surface_energy_factor<Law>(p.surface_energy_root.data(), i)});
    if (batch.full()) apply_wall_batch<Law>(batch, boundary, &on_the_body);
  }
  if (batch.size() > 0) apply_wall_batch<Law>(batch, boundary, &on_the_body);
}

// In range order, so that the sums do not depend on which thread finished first.
void CpuForceLoop::apply_deferred_loads(long begin, long end) {
  for (const auto& loads : deferred_loads_)
    for (const DeferredLoad& load : loads)
      if (load.particle >= begin && load.particle < end) {
        world_.particles.force[load.particle] += load.force;
        world_.particles.torque[load.particle] += load.torque;
      }
}

// An estimate of each row's force work for the list just built (see work_split.hpp).
std::vector<double> CpuForceLoop::estimated_row_costs(const std::vector<std::uint8_t>& within,
                                                      const CandidateFlags& near_bodies) const {
  constexpr WorkCosts costs;
  const auto& p = world_.particles;
  const auto& nl = neighbours_;
  const NeighbourSettings& reach = world_.settings.neighbours;
  std::vector<double> cost(p.size());
  const auto rows = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (worth_threading(p.size()))
  for (std::int64_t row = 0; row < rows; ++row) {
    const auto i = static_cast<std::size_t>(row);
    double c = costs.row + costs.listed_pair * (nl.row_start[i + 1] - nl.row_start[i]);
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
      if (within[k]) c += costs.near_pair;
    for (const PlaneWall& wall : world_.walls) {
      const double gap = wall.height_of(p.position[i], world_.time) - p.radius[i];
      if (gap < reach.cutoff_relative * p.radius[i] + reach.cutoff_absolute)
        c += costs.wall_contact;
    }
    // A body's contacts fall to the few rows at its surface (the heap before a tool): as they
    // were at the last step, which the next steps resemble.
    for (std::size_t b = world_.walls.size(); b < world_.wall_touching.size(); ++b)
      if (world_.wall_touching[b][i]) c += costs.body_contact;
    // Every body candidate costs its closest point, touching or not.
    for (const std::vector<std::uint8_t>& near : near_bodies)
      if (near[i]) c += costs.body_candidate;
    cost[i] = c;
  }
  return cost;
}

// Whether listed pair k lies within the force loop's reach bound plus `extra` now.
bool CpuForceLoop::within_reach(std::size_t k, double extra) const {
  const auto& p = world_.particles;
  const auto& nl = neighbours_;
  return within_reach(k, p.position[nl.owner[k]], p.position[nl.partner[k]], extra);
}

// The same, with its owner's centre at `at_i` and its partner's at `at_j`.
bool CpuForceLoop::within_reach(std::size_t k, const Vec3& at_i, const Vec3& at_j,
                                double extra) const {
  const auto& p = world_.particles;
  const auto& nl = neighbours_;
  const double bound =
      ReachBound(world_.settings.neighbours)(p.radius[nl.owner[k]], p.radius[nl.partner[k]]) +
      extra;
  return norm_squared(at_j + nl.image_shift(nl.image[k]) - at_i) < bound * bound;
}

std::vector<std::uint8_t> CpuForceLoop::pairs_within_reach() const {
  std::vector<std::uint8_t> within(neighbours_.pair_count());
  const auto pairs = static_cast<std::int64_t>(within.size());
#pragma omp parallel for schedule(static) if (worth_threading(world_.particles.size()))
  for (std::int64_t k = 0; k < pairs; ++k)
    within[static_cast<std::size_t>(k)] = within_reach(static_cast<std::size_t>(k), 0.0);
  return within;
}

void CpuForceLoop::balance_ranges(const CandidateFlags& near_bodies) {
  const std::vector<std::uint8_t> within = pairs_within_reach();
  row_costs_ = estimated_row_costs(within, near_bodies);
  split_ranges();
  plan_closing_pass(within);
}

void CpuForceLoop::split_ranges() {
  range_bounds_ = split_by_cost(row_costs_, omp_get_max_threads());
}

// The pass after the barrier (deferred loads, and at a run's last step the kick) may split the
// particles anywhere: each particle's loads are added in range order whichever thread adds them.
// The loads deferred into a range land mostly on its first rows (partners lie ahead in cell order,
// after a re-sort), so a split at the range bounds would leave them to one thread (on the pile,
// 2.4 times the other's work in this pass); each split moves to the median of those partners.
void CpuForceLoop::plan_closing_pass(const std::vector<std::uint8_t>& within) {
  const auto& nl = neighbours_;
  const auto& ranges = range_bounds_;
  const auto range_of = [&](std::uint32_t i) {
    return static_cast<std::size_t>(std::upper_bound(ranges.begin(), ranges.end(), i) -
                                    ranges.begin() - 1);
  };
  // Each thread collects the partners of its share of the pairs; the order they are joined in
  // does not matter, since only their median is taken.
  std::vector<std::vector<std::uint32_t>> deferred_into(ranges.size() - 1);
  const auto pairs = static_cast<std::int64_t>(nl.pair_count());
#pragma omp parallel if (worth_threading(world_.particles.size()))
  {
    std::vector<std::vector<std::uint32_t>> found(deferred_into.size());
#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < pairs; ++k) {
      const std::uint32_t i = nl.owner[k], j = nl.partner[k];
      const std::size_t target = range_of(j);
      if (within[k] && target != range_of(i)) found[target].push_back(j);
    }
#pragma omp critical
    for (std::size_t r = 0; r < found.size(); ++r)
      deferred_into[r].insert(deferred_into[r].end(), found[r].begin(), found[r].end());
  }
  closing_bounds_ = ranges;
  for (std::size_t r = 1; r + 1 < ranges.size(); ++r) {
    auto& partners = deferred_into[r];
    if (partners.empty()) continue;
    const auto median = partners.begin() + static_cast<std::ptrdiff_t>(partners.size() / 2);
    std::nth_element(partners.begin(), median, partners.end());
    closing_bounds_[r] = std::clamp(*median, closing_bounds_[r - 1], ranges[r + 1]);
  }
}

// The particles a thread kicks and drifts: an even share, since each costs the same (the
// deferred-load ranges are uneven on a pack).
std::pair<long, long> CpuForceLoop::particle_share(int thread, int team) const {
  const long n = static_cast<long>(world_.particles.size());
  return {n * thread / team, n * (thread + 1) / team};
}

// The particles whose deferred loads a thread adds after the barrier (see plan_closing_pass).
std::pair<long, long> CpuForceLoop::deferred_load_range(int thread, int team) const {
  if (team + 1 == static_cast<int>(closing_bounds_.size()))
    return {closing_bounds_[thread], closing_bounds_[thread + 1]};
  return particle_share(thread, team);
}

void CpuForceLoop::compute_forces(bool close_step) {
  const auto& bounds = range_bounds_;
  const int ranges = static_cast<int>(bounds.size()) - 1;
  const std::size_t n = world_.particles.size();
  deferred_loads_.resize(ranges);
  if (close_pairs_.some_moved && !close_pairs_.stale) find_moved_particles();
  const bool refresh_close_pairs_now = close_pairs_.stale;
  const bool refresh_near_moved = !refresh_close_pairs_now && close_pairs_.some_moved;
  if (refresh_close_pairs_now) {
    ++close_pair_refreshes_;
    close_pairs_.per_range.resize(ranges);
    close_pairs_.history.resize(ranges);
    close_pairs_.farthest_from_build.resize(ranges);
    close_pairs_.position_at_refresh.resize(n);
  }
  if (refresh_near_moved) ++close_pair_refreshes_near_moved_;
  // Each range stores every body's load at every step: sized when the ranges change, not made
  // again each step.
  const auto range_count = static_cast<std::size_t>(ranges);
  if (range_mesh_loads_.size() != range_count)
    range_mesh_loads_.assign(range_count, std::vector<BodyLoad>(world_.meshes.size()));
  size_boundary_candidates();
  std::visit(
      [&](auto law) {
        using Law = decltype(law);
    // A small system runs every range on one thread: same sums, no fork (see threading.hpp).
#pragma omp parallel num_threads(worth_threading(n) ? ranges : 1)
        {
          const int thread = omp_get_thread_num();
          const int team = omp_get_num_threads();
          for (int range = thread; range < ranges; range += team) {
            const std::uint32_t first = bounds[range], last = bounds[range + 1];
            deferred_loads_[range].clear();
            if (refresh_close_pairs_now) refresh_close_pairs(range, first, last);
            if (refresh_near_moved) refresh_close_pairs_near_moved(range, first, last);
            pair_forces<Law>(range, first, last);
            wall_forces<Law>(range, first, last);
            mesh_forces<Law>(range, first, last);
          }
#pragma omp barrier
          // The loads on particles of other ranges; then these particles' forces are complete.
          // At a run's last step they get the closing half kick here (else the next drift does).
          const auto [begin, end] = deferred_load_range(thread, team);
          apply_deferred_loads(begin, end);
          if (close_step) {
            const Kick kick = half_kick();
            for (long i = begin; i < end; ++i) kick(i);
          }
        }
      },
      law_);
  if (refresh_near_moved) take_references_of_moved_particles();
  close_pairs_.stale = false;
  close_pairs_.some_moved = false;
  sum_mesh_loads();
}

// In range order, so the totals do not depend on which thread finished first.
void CpuForceLoop::sum_mesh_loads() {
  world_.mesh_loads.assign(world_.meshes.size(), BodyLoad{});
  for (const auto& partial : range_mesh_loads_)
    for (std::size_t m = 0; m < partial.size(); ++m) {
      world_.mesh_loads[m].force += partial[m].force;
      world_.mesh_loads[m].torque += partial[m].torque;
    }
}

void CpuForceLoop::save(BinaryWriter& out) const {
  NeighbourList list = neighbours_;  // with the close pairs' history, which the sets hold
  return_history(list);
  list.save(out);
  out.array(row_costs_);
  out.value(frame_.per_step);
  out.value(frame_.steps);
}

void CpuForceLoop::restore(BinaryReader& in, std::uint64_t format) {
  const std::size_t n = world_.particles.size();
  neighbours_.load(in);
  close_pairs_.clear_sets();  // of the list before, with its history
  if (!neighbours_.indexes_valid_for(n)) throw Error(in.source() + ": inconsistent neighbour list");
  neighbours_.refresh_owners();
  row_costs_.clear();
  saved_range_bounds_.clear();
  frame_ = {};  // at rest until the next build, as the run that saved a format before 5 was
  if (format > kStateFormatWithRanges) {
    in.array(row_costs_);
    if (row_costs_.size() != n) throw Error(in.source() + ": inconsistent row costs");
    if (format > kStateFormatWithoutFrame) {
      frame_.per_step = in.value<Vec3>();
      frame_.steps = in.value<std::int64_t>();
    }
    return;
  }
  in.array(saved_range_bounds_);
  const auto& bounds = saved_range_bounds_;
  if (bounds.empty() || bounds.front() != 0 || bounds.back() != n ||
      !std::is_sorted(bounds.begin(), bounds.end()))
    throw Error(in.source() + ": inconsistent thread ranges");
}

// A checkpoint of format 3 or older holds the run's ranges but not the costs they came from: on
// as many threads the ranges are taken as they were (the run continues as it would have), the
// costs are estimated from the state now for the checkpoints to come.
void CpuForceLoop::resume() {
  const std::vector<std::uint8_t> within = pairs_within_reach();
  if (row_costs_.empty()) row_costs_ = estimated_row_costs(within, {});
  if (saved_range_bounds_.size() == static_cast<std::size_t>(omp_get_max_threads()) + 1)
    range_bounds_ = saved_range_bounds_;
  else
    split_ranges();
  saved_range_bounds_.clear();
  plan_closing_pass(within);
  boundary_candidates_.clear();  // found from the positions of another list
  close_pairs_.stale = true;
}

std::size_t CpuForceLoop::touching_pairs() const {
  return static_cast<std::size_t>(
      std::count(neighbours_.touching.begin(), neighbours_.touching.end(), std::uint8_t{1}));
}

std::vector<std::uint16_t> CpuForceLoop::contact_counts() const {
  std::vector<std::uint32_t> count(world_.particles.size(), 0);
  const auto& nl = neighbours_;
  for (std::size_t k = 0; k < nl.pair_count(); ++k)
    if (nl.touching[k]) {
      ++count[nl.owner[k]];
      ++count[nl.partner[k]];
    }
  for (const auto& boundary : world_.wall_touching)
    for (std::size_t i = 0; i < boundary.size() && i < count.size(); ++i) count[i] += boundary[i];
  std::vector<std::uint16_t> out(count.size());
  for (std::size_t i = 0; i < count.size(); ++i)
    out[i] = static_cast<std::uint16_t>(std::min<std::uint32_t>(count[i], 65535));
  return out;
}

std::size_t CpuForceLoop::close_pair_count() const {
  std::size_t count = 0;
  for (const auto& range : close_pairs_.per_range) count += range.size();
  return count;
}

std::size_t CpuForceLoop::candidate_count(std::size_t boundary) const {
  std::size_t count = 0;
  for (const auto& range : boundary_candidates_) count += range[boundary].particles.size();
  return count;
}

double CpuForceLoop::elastic_energy() const {
  return std::visit([&](auto law) { return elastic_energy<typename decltype(law)::normal_role>(); },
                    law_);
}

template <typename Normal>
double CpuForceLoop::elastic_energy() const {
  const auto& p = world_.particles;
  const auto& nl = neighbours_;
  double energy = 0.0;
  for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
    for (std::uint32_t q = nl.row_start[i]; q < nl.row_start[i + 1]; ++q) {
      const std::uint32_t j = nl.partner[q];
      const double overlap = p.radius[i] + p.radius[j] - norm(nl.offset(q, p.position));
      if (overlap > 0.0)
        energy += Normal::energy(overlap, effective_radius(p.radius[i], p.radius[j]),
                                 world_.pair_parameters);
    }
  for (std::size_t w = 0; w < world_.walls.size(); ++w)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double overlap = p.radius[i] - world_.walls[w].height_of(p.position[i], world_.time);
      if (overlap > 0.0 && overlap < p.radius[i])
        energy += Normal::energy(overlap, p.radius[i], world_.wall_parameters[w]);
    }
  return energy;
}

}  // namespace spreadsim::dem

#include "dem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"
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

}  // namespace

NeighbourSettings with_reach_of(const Material& material, NeighbourSettings settings) {
  const bool adhesive = std::visit([](auto law) { return decltype(law)::has_adhesion; },
                                   choose_contact_law(material));
  const AdhesionCutoff cutoff = adhesion_cutoff(material);
  settings.cutoff_relative = adhesive ? cutoff.relative : 0.0;
  settings.cutoff_absolute = adhesive ? cutoff.absolute : 0.0;
  return settings;
}

double shortest_periodic_length(const Material& material, const NeighbourSettings& settings,
                                double largest_radius) {
  return 3.0 * cell_size_for(largest_radius, with_reach_of(material, settings));
}

Simulation::Simulation(SimulationSettings settings, ParticleStore particles,
                       std::vector<PlaneWall> walls, std::vector<MeshWall> meshes)
    : settings_(std::move(settings)),
      particles_(std::move(particles)),
      walls_(std::move(walls)),
      meshes_(std::move(meshes)),
      law_(choose_contact_law(settings_.material)),
      pair_parameters_(derive_contact_parameters(settings_.material)) {
  if (particles_.size() == 0) throw Error("the simulation has no particles");
  assign_surface_energies();
  const double stable = stable_time_step();
  time_step_ = settings_.time_step > 0.0 ? settings_.time_step : stable;
  const std::string excess = time_step_excess(settings_.material, time_step_, stable);
  if (!excess.empty() && !settings_.allow_unstable_time_step)
    throw Error("time step " + excess + "; set allow_unstable_time_step = true to force it");
  const auto add_boundary = [&](const auto& boundary) {
    wall_parameters_.push_back(boundary.contact ? *boundary.contact
                                                : with_wall(pair_parameters_, boundary.friction,
                                                            boundary.surface_energy_factor));
    wall_history_.emplace_back(particles_.size());
    wall_touching_.emplace_back(particles_.size(), 0);
  };
  for (const auto& wall : walls_) add_boundary(wall);
  for (const auto& mesh : meshes_) {
    const auto* triangles = std::get_if<std::shared_ptr<const geometry::MeshIndex>>(&mesh.surface);
    if (triangles && !*triangles) throw Error("body '" + mesh.name + "' has no surface");
    add_boundary(mesh);
  }
  mesh_loads_.assign(meshes_.size(), {});
  driven_states_.assign(meshes_.size(), {});
  for (const auto& mesh : meshes_) {
    if (mesh.driven && !(mesh.driven->mass_kg > 0.0 && mesh.driven->drive))
      throw Error("body '" + mesh.name + "': a driven axis needs a positive mass and a drive");
    body_levers_.push_back(rotation_lever(mesh.surface, mesh.motion.axis));
  }
  settings_.neighbours = with_reach_of(settings_.material, settings_.neighbours);
  if (settings_.close_pair_sets)
    close_pairs_.margin = kClosePairMarginOfSkin * settings_.neighbours.skin;
  rebuild_neighbours();
  compute_forces();
}

double Simulation::stable_time_step() const {
  return default_time_step(settings_.material, particles_.smallest_mass());
}

std::vector<std::uint32_t> Simulation::particles_to_keep() const {
  const auto& regions = settings_.keep_regions;
  std::vector<std::uint32_t> keep;
  if (regions.empty()) return keep;
  for (std::uint32_t i = 0; i < particles_.size(); ++i) {
    const Vec3 x = settings_.domain.wrapped(particles_.position[i]);
    if (std::any_of(regions.begin(), regions.end(), [&](const Bounds& b) { return b.contains(x); }))
      keep.push_back(i);
  }
  return keep;
}

void Simulation::rebuild_neighbours() {
  // The list carries the history over; the sets are then of another list.
  return_history(neighbours_);
  close_pairs_.clear_sets();
  const std::vector<std::uint32_t> keep = particles_to_keep();
  const bool removing = !settings_.keep_regions.empty() && keep.size() < particles_.size();
  if (removing) removed_ += static_cast<std::int64_t>(particles_.size() - keep.size());
  const auto order = neighbours_.build(particles_, settings_.domain, settings_.neighbours,
                                       removing ? &keep : nullptr);
  if (!order.empty() || removing)  // removing every particle leaves the order empty
    for (std::size_t w = 0; w < wall_history_.size(); ++w) {
      apply_permutation(wall_history_[w], order);
      apply_permutation(wall_touching_[w], order);
    }
  balance_ranges();  // weighs the body contacts of the rows as they now are
  close_pairs_.stale = true;
}

// A velocity-Verlet step is a half kick and a drift, the forces, and a second half kick. Within a
// run, the second half kick of a step waits for the first of the next, and both are done in the
// pass that drifts: a pass through memory fewer per step (a large system does not fit in cache).
// The two kicks are applied one after the other, as in separate steps, so the results are the
// same bit for bit; the run's last step closes at once (bench/README.md, "Design choices").
void Simulation::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) {
    const Moved moved = kick_and_drift(s == 0 ? 1 : 2);
    const double step_start = time_;
    move_driven_axes(step_start, open_axis_step);
    time_ += time_step_;
    if (moved.beyond_skin) rebuild_neighbours();
    if (moved.beyond_margin) close_pairs_.some_moved = true;
    compute_forces(s + 1 == steps);
    move_driven_axes(step_start, close_axis_step);
    ++steps_;
  }
}

void Simulation::move_driven_axes(double time_s, AxisHalfStep half_step) {
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    MeshWall& body = meshes_[m];
    if (!body.driven) continue;
    const DrivenAxis& axis = *body.driven;
    DrivenAxisState& state = driven_states_[m];
    half_step(axis, state, time_s, time_step_, dot(mesh_loads_[m].force, axis.direction));
    place_on_axis(body.motion, axis, state);
  }
}

Simulation::Moved Simulation::kick_and_drift(int kicks) {
  const std::size_t n = particles_.size();
  const Kick kick = half_kick();
  Vec3* const position = particles_.position.data();
  const double dt = time_step_;
  // The thresholds in locals too: a position store could alias the members they come from.
  const Vec3* const built = neighbours_.positions_at_build().data();
  const Vec3* const refreshed = close_pairs_.position_at_refresh.data();
  const double skin_limit = NeighbourList::move_limit_squared(settings_.neighbours.skin);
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
    // then read again for every particle: pack +2 % at 2 threads, +6 % at 1; pile +1.7 %).
    int suspect = !check_margin, margin = 0;
    const auto kick_and_drift_one = [=, &margin, &suspect](long i, int times) {
      const Vec3 x = drifted(position[i], kick(i, times), dt);
      position[i] = x;
      if (!check_margin) return;
      const double moved = norm_squared(x - refreshed[i]);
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
        beyond_skin |= norm_squared(position[i] - built[i]) > skin_limit;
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
double Simulation::squared_drift_needing_a_test() const {
  double farthest = 0.0;
  for (const double d : close_pairs_.farthest_from_build) farthest = std::max(farthest, d);
  const double allowance = 0.5 * settings_.neighbours.skin - farthest;
  return allowance > 0.0 ? (1.0 - 1e-6) * allowance * allowance : -1.0;
}

Simulation::Kick Simulation::half_kick() {
  auto& p = particles_;
  return {p.inverse_mass.data(), p.inverse_inertia.data(),  p.force.data(),    p.torque.data(),
          p.velocity.data(),     p.angular_velocity.data(), settings_.gravity, 0.5 * time_step_};
}

template <typename Law>
void Simulation::pair_forces(int range, std::uint32_t row_begin, std::uint32_t row_end) {
  const PairLoopArrays a = pair_loop_arrays(range);
  std::fill(a.force + row_begin, a.force + row_end, Vec3{});
  std::fill(a.torque + row_begin, a.torque + row_end, Vec3{});
  const ReachBound reach_bound(settings_.neighbours);
  // The range's close pairs are taken in chunks, each in two passes: a branch-free pass that keeps
  // the pairs within the bound (on the pile three in four, in no predictable order), then those
  // pairs go into the batch, which runs the law on many rows' pairs at once.
  constexpr std::uint32_t chunk = 64;
  std::uint32_t near[chunk];  // positions in the set
  Vec3 offset[chunk];
  PairBatch batch;
  const ClosePair* close = a.close;
  const auto close_count = static_cast<std::uint32_t>(close_pairs_.per_range[range].size());
  for (std::uint32_t first = 0; first < close_count; first += chunk) {
    const std::uint32_t last = std::min(first + chunk, close_count);
    std::uint32_t count = 0;
    for (std::uint32_t s = first; s < last; ++s) {
      const ClosePair& pair = close[s];
      // The pass that fills the batch reads the partner's motion, and the batch then adds to its
      // force and torque, which this pass does not touch: asking for them now lets the misses on
      // partners in other cell layers overlap.
      __builtin_prefetch(&a.velocity[pair.j]);
      __builtin_prefetch(&a.angular_velocity[pair.j]);
      __builtin_prefetch(&a.force[pair.j], 1);
      __builtin_prefetch(&a.torque[pair.j], 1);
      const Vec3 d = a.position[pair.j] + a.image_shift[pair.image] - a.position[pair.i];
      const double bound = reach_bound(a.radius[pair.i], a.radius[pair.j]);
      const bool within = norm_squared(d) < bound * bound;
      near[count] = s;
      offset[count] = d;
      count += within;
      a.touching[pair.index] &= static_cast<std::uint8_t>(within);
    }
    for (std::uint32_t c = 0; c < count; ++c) {
      const ClosePair& pair = close[near[c]];
      const std::uint32_t i = pair.i, j = pair.j;
      batch.add<Law::scattered_adhesion>(
          {near[c], i, j},
          {offset[c],
           a.radius[i],
           a.radius[j],
           pair.effective_radius,
           pair.root_effective_mass,
           {a.velocity[i], a.velocity[j], a.angular_velocity[i], a.angular_velocity[j]},
           a.touching[pair.index] ? a.history[near[c]] : ContactHistory{},
           surface_energy_factor<Law>(a.surface_energy_root, i, j)});
      if (batch.full()) apply_batch<Law>(batch, a, range, row_begin, row_end);
    }
  }
  if (batch.size() > 0) apply_batch<Law>(batch, a, range, row_begin, row_end);
}

Simulation::PairLoopArrays Simulation::pair_loop_arrays(int range) {
  auto& p = particles_;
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
void Simulation::apply_batch(PairBatch& batch, const PairLoopArrays a, int range,
                             std::uint32_t row_begin, std::uint32_t row_end) {
  batch.evaluate<Law>(pair_parameters_, time_step_);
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
void Simulation::wall_contact(std::size_t i, const ContactGeometry& geometry,
                              const ContactMotion& motion, std::size_t boundary,
                              const ContactParameters& params, ContactResult& result) {
  auto& touching = wall_touching_[boundary][i];
  auto& history = wall_history_[boundary][i];
  if (geometry.gap >= 0.0) {
    touching = 0;
  } else if (!touching) {
    history = {};
    touching = 1;
  }
  result = Law::evaluate(geometry, motion, history, params, time_step_);
  particles_.force[i] += result.force_i;
  particles_.torque[i] += result.torque_i;
}

// A plane wall's contacts run on the lanes like pairs: the wall is a partner of radius zero at the
// particle's foot on the plane (offset -height n), with R* = R_i, sqrt(m*) = sqrt(m_i) and the
// plane's velocity; its spin is zero, so the partner's lever does not matter.
template <typename Law>
void Simulation::wall_forces(int range, long begin, long end) {
  auto& p = particles_;
  PairBatch batch;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const PlaneWall& wall = walls_[w];
    const ContactParameters& params = wall_parameters_[w];
    const Vec3 wall_point = wall.point_at(time_);
    const std::vector<std::uint32_t>& candidates =
        plane_candidates<Law>(range, w, wall_point, begin, end).particles;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::uint32_t i = candidates[c];
      const double height = dot(p.position[i] - wall_point, wall.normal);
      const double gap = height - p.radius[i];
      if (height <= 0.0 || gap > Law::reach(p.radius[i], params)) {
        wall_touching_[w][i] = 0;
        continue;
      }
      batch.add<Law::scattered_adhesion>(
          {i, i, i}, {-height * wall.normal,
                      p.radius[i],
                      0.0,
                      p.radius[i],
                      std::sqrt(p.mass[i]),
                      {p.velocity[i], wall.velocity, p.angular_velocity[i], {}},
                      wall_touching_[w][i] ? wall_history_[w][i] : ContactHistory{},
                      surface_energy_factor<Law>(p.surface_energy_root.data(), i)});
      if (batch.full()) apply_wall_batch<Law>(batch, w);
    }
    if (batch.size() > 0) apply_wall_batch<Law>(batch, w);
  }
}

template <typename Law>
void Simulation::apply_wall_batch(PairBatch& batch, std::size_t boundary, BodyBatchLoad* body) {
  auto& p = particles_;
  if (body)
    batch.evaluate<Law, true>(wall_parameters_[boundary], time_step_);
  else
    batch.evaluate<Law>(wall_parameters_[boundary], time_step_);
  for (std::uint32_t c = 0; c < batch.size(); ++c) {
    const std::uint32_t i = batch.pair(c).i;
    const ContactResult r = batch.result(c);
    wall_touching_[boundary][i] = batch.overlapping(c);
    wall_history_[boundary][i] = batch.history(c);
    p.force[i] += r.force_i;
    p.torque[i] += r.torque_i;
    if (!body) continue;
    body->load->force -= r.force_i;
    body->load->torque -= cross(body->lever[c], r.force_i);
  }
  batch.clear();
}

template <typename Law>
void Simulation::mesh_forces(int range, long begin, long end) {
  for (std::size_t m = 0; m < meshes_.size(); ++m)
    std::visit(
        [&](const auto& surface) {
          const auto& shape = shape_of(surface);
          const motion::BodyState state = meshes_[m].motion.at(time_);
          // Summed on this thread's stack, written once: the ranges' small load arrays may share
          // a cache line, which a store per contact from two threads would then bounce.
          BodyLoad load;
          body_forces<Law>(m, shape, state,
                           candidates<Law>(range, m, shape, state, begin, end).particles, load);
          range_mesh_loads_[range][m] = load;
        },
        meshes_[m].surface);
}

// The range's candidates for plane wall w: the particles whose build position lay no further
// than reach + skin in front of the plane (or behind it).
template <typename Law>
const BodyCandidates& Simulation::plane_candidates(int range, std::size_t w, const Vec3& wall_point,
                                                   long begin, long end) {
  const PlaneWall& wall = walls_[w];
  const motion::BodyState now{wall_point, wall.velocity};
  return candidates_near<Law>(range, w, now, 0.0, begin, end,
                              [&](const Vec3& built, double margin) {
                                return dot(built - wall_point, wall.normal) <= margin;
                              });
}

// The range's candidates for body m.
template <typename Law, typename Shape>
const BodyCandidates& Simulation::candidates(int range, std::size_t m, const Shape& shape,
                                             const motion::BodyState& now, long begin, long end) {
  const motion::Rotor to_body = motion::Rotor(meshes_[m].motion.axis, now.angle).inverse();
  return candidates_near<Law>(
      range, walls_.size() + m, now, body_levers_[m], begin, end,
      [&](const Vec3& built, double margin) {
        return margin > reach_limit(shape) ||
               surface_contact(shape, to_body(built - now.position), margin).has_value();
      });
}

// The range's candidates for a boundary (dem/body_candidates.hpp), found again when the neighbour
// list was rebuilt, the range's rows changed or the boundary moved half the skin since they were
// found. `near(built, margin)` says whether a particle built there may come within `margin` of it.
template <typename Law, typename Near>
const BodyCandidates& Simulation::candidates_near(int range, std::size_t boundary,
                                                  const motion::BodyState& now, double lever,
                                                  long begin, long end, Near near) {
  const auto& p = particles_;
  BodyCandidates& c = boundary_candidates_[range][boundary];
  const double skin = settings_.neighbours.skin;
  if (c.still_valid(neighbours_.builds(), begin, end, now, lever, skin)) return c;
  const ContactParameters& params = wall_parameters_[boundary];
  const std::vector<Vec3>& built = neighbours_.positions_at_build();
  c.particles.clear();
  for (long i = begin; i < end; ++i) {
    const double margin = p.radius[i] + Law::reach(p.radius[i], params) + skin;
    if (!settings_.candidate_lists || near(built[i], margin))
      c.particles.push_back(static_cast<std::uint32_t>(i));
    else
      wall_touching_[boundary][i] = 0;
  }
  c.state = now;
  c.neighbour_build = neighbours_.builds();
  c.begin = begin;
  c.end = end;
  return c;
}

// A body's contacts run on the lanes as the plane walls' do: the partner is the closest surface
// point, of radius zero, moving with the body's surface there. A centre on or behind the surface
// (pushed through it) goes alone: the lanes would take the normal from it to the surface point,
// which points the wrong way there.
template <typename Law, typename Shape>
void Simulation::body_forces(std::size_t m, const Shape& shape, const motion::BodyState& state,
                             const std::vector<std::uint32_t>& particles, BodyLoad& load) {
  auto& p = particles_;
  const MeshWall& body = meshes_[m];
  const std::size_t boundary = walls_.size() + m;
  const ContactParameters& params = wall_parameters_[boundary];
  const Vec3& axis = body.motion.axis;
  const Vec3 spin = state.angular_velocity * axis;
  const motion::Rotor to_world(axis, state.angle);
  const motion::Rotor to_body = to_world.inverse();
  PairBatch batch;
  BodyBatchLoad on_the_body;
  on_the_body.load = &load;
  for (const std::uint32_t i : particles) {
    // Into the body frame: the surface stays put, the particle moves.
    const Vec3 local = to_body(p.position[i] - state.position);
    const auto hit = surface_contact(shape, local, p.radius[i] + Law::reach(p.radius[i], params));
    if (!hit) {
      wall_touching_[boundary][i] = 0;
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
         wall_touching_[boundary][i] ? wall_history_[boundary][i] : ContactHistory{},
         surface_energy_factor<Law>(p.surface_energy_root.data(), i)});
    if (batch.full()) apply_wall_batch<Law>(batch, boundary, &on_the_body);
  }
  if (batch.size() > 0) apply_wall_batch<Law>(batch, boundary, &on_the_body);
}

// In range order, so that the sums do not depend on which thread finished first.
void Simulation::apply_deferred_loads(long begin, long end) {
  for (const auto& loads : deferred_loads_)
    for (const DeferredLoad& load : loads)
      if (load.particle >= begin && load.particle < end) {
        particles_.force[load.particle] += load.force;
        particles_.torque[load.particle] += load.torque;
      }
}

// An estimate of each row's force work for the list just built (see work_split.hpp).
std::vector<double> Simulation::estimated_row_costs(const std::vector<std::uint8_t>& within) const {
  constexpr WorkCosts costs;
  const auto& p = particles_;
  const auto& nl = neighbours_;
  const NeighbourSettings& reach = settings_.neighbours;
  std::vector<double> cost(p.size());
  const auto rows = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (worth_threading(p.size()))
  for (std::int64_t row = 0; row < rows; ++row) {
    const auto i = static_cast<std::size_t>(row);
    double c = costs.row + costs.listed_pair * (nl.row_start[i + 1] - nl.row_start[i]);
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k)
      if (within[k]) c += costs.near_pair;
    for (const PlaneWall& wall : walls_) {
      const double gap = wall.height_of(p.position[i], time_) - p.radius[i];
      if (gap < reach.cutoff_relative * p.radius[i] + reach.cutoff_absolute)
        c += costs.wall_contact;
    }
    // A body's contacts fall to the few rows at its surface (the heap before a tool): as they
    // were at the last step, which the next steps resemble.
    for (std::size_t b = walls_.size(); b < wall_touching_.size(); ++b)
      if (wall_touching_[b][i]) c += costs.body_contact;
    cost[i] = c;
  }
  return cost;
}

// Whether listed pair k lies within the force loop's reach bound plus `extra` now.
bool Simulation::within_reach(std::size_t k, double extra) const {
  const auto& p = particles_;
  const auto& nl = neighbours_;
  return within_reach(k, p.position[nl.owner[k]], p.position[nl.partner[k]], extra);
}

// The same, with its owner's centre at `at_i` and its partner's at `at_j`.
bool Simulation::within_reach(std::size_t k, const Vec3& at_i, const Vec3& at_j,
                              double extra) const {
  const auto& p = particles_;
  const auto& nl = neighbours_;
  const double bound =
      ReachBound(settings_.neighbours)(p.radius[nl.owner[k]], p.radius[nl.partner[k]]) + extra;
  return norm_squared(at_j + nl.image_shift(nl.image[k]) - at_i) < bound * bound;
}

std::vector<std::uint8_t> Simulation::pairs_within_reach() const {
  std::vector<std::uint8_t> within(neighbours_.pair_count());
  const auto pairs = static_cast<std::int64_t>(within.size());
#pragma omp parallel for schedule(static) if (worth_threading(particles_.size()))
  for (std::int64_t k = 0; k < pairs; ++k)
    within[static_cast<std::size_t>(k)] = within_reach(static_cast<std::size_t>(k), 0.0);
  return within;
}

void Simulation::balance_ranges() {
  const std::vector<std::uint8_t> within = pairs_within_reach();
  range_bounds_ = split_by_cost(estimated_row_costs(within), omp_get_max_threads());
  plan_closing_pass(within);
}

// The pass after the barrier (deferred loads, and at a run's last step the kick) may split the
// particles anywhere: each particle's loads are added in range order whichever thread adds them.
// The loads deferred into a range land mostly on its first rows (partners lie ahead in cell order,
// after a re-sort), so a split at the range bounds would leave them to one thread (on the pile,
// 2.4 times the other's work in this pass); each split moves to the median of those partners.
void Simulation::plan_closing_pass(const std::vector<std::uint8_t>& within) {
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
#pragma omp parallel if (worth_threading(particles_.size()))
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
std::pair<long, long> Simulation::particle_share(int thread, int team) const {
  const long n = static_cast<long>(particles_.size());
  return {n * thread / team, n * (thread + 1) / team};
}

// The particles whose deferred loads a thread adds after the barrier (see plan_closing_pass).
std::pair<long, long> Simulation::deferred_load_range(int thread, int team) const {
  if (team + 1 == static_cast<int>(closing_bounds_.size()))
    return {closing_bounds_[thread], closing_bounds_[thread + 1]};
  return particle_share(thread, team);
}

void Simulation::compute_forces(bool close_step) {
  const auto& bounds = range_bounds_;
  const int ranges = static_cast<int>(bounds.size()) - 1;
  const std::size_t n = particles_.size();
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
  range_mesh_loads_.assign(ranges, std::vector<BodyLoad>(meshes_.size()));
  boundary_candidates_.resize(ranges, std::vector<BodyCandidates>(walls_.size() + meshes_.size()));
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
void Simulation::sum_mesh_loads() {
  mesh_loads_.assign(meshes_.size(), BodyLoad{});
  for (const auto& partial : range_mesh_loads_)
    for (std::size_t m = 0; m < partial.size(); ++m) {
      mesh_loads_[m].force += partial[m].force;
      mesh_loads_[m].torque += partial[m].torque;
    }
}

std::optional<Instability> Simulation::find_instability(double speed_limit_m_s) const {
  const auto& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = norm(p.velocity[i]);
    const Vec3& x = p.position[i];
    const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) &&
                        std::isfinite(speed) && std::isfinite(norm(p.angular_velocity[i]));
    if (!finite || speed > speed_limit_m_s) return Instability{p.id[i], x, speed};
  }
  return std::nullopt;
}

namespace {
// Format 3 adds the driven axes' states; a state of format 2 has none (bodies at rest on them).
constexpr std::uint64_t state_format = 3;
constexpr std::uint64_t state_format_without_axes = 2;

// The particle arrays, in one order for writing (const store) and reading.
template <typename Archive, typename Store>
void transfer_particles(Archive& archive, Store& p) {
  archive.array(p.id);
  archive.array(p.radius);
  archive.array(p.mass);
  archive.array(p.inverse_mass);
  archive.array(p.inverse_inertia);
  archive.array(p.position);
  archive.array(p.velocity);
  archive.array(p.angular_velocity);
  archive.array(p.force);
  archive.array(p.torque);
}
}  // namespace

// From the ids: the same factors whatever order the particles are in, and after a restore.
void Simulation::assign_surface_energies() {
  const SurfaceEnergyScatter& scatter = settings_.material.surface_energy_scatter;
  particles_.surface_energy_root.clear();
  if (scatter.enabled())
    particles_.surface_energy_root = surface_energy_roots(scatter, particles_.id);
}

void Simulation::save_state(BinaryWriter& out) const {
  out.value(state_format);
  out.value(time_step_);
  out.value(time_);
  out.value(steps_);
  out.value(removed_);
  transfer_particles(out, particles_);
  NeighbourList list = neighbours_;  // with the close pairs' history, which the sets hold
  return_history(list);
  list.save(out);
  out.array(range_bounds_);
  out.value(static_cast<std::uint64_t>(wall_history_.size()));
  for (std::size_t b = 0; b < wall_history_.size(); ++b) {
    out.array(wall_history_[b]);
    out.array(wall_touching_[b]);
  }
  out.array(mesh_loads_);
  out.array(driven_states_);
}

void Simulation::restore_state(BinaryReader& in) {
  const auto format = in.value<std::uint64_t>();
  if (format != state_format && format != state_format_without_axes)
    throw Error(in.source() + ": checkpoint format " + std::to_string(format) +
                ", this spreadsim reads formats " + std::to_string(state_format_without_axes) +
                " and " + std::to_string(state_format) +
                " (a checkpoint of another version: run the case again)");
  if (in.value<double>() != time_step_)
    throw Error(in.source() +
                ": the checkpoint was made with another time step than this scenario gives");
  auto& p = particles_;
  in.value(time_);
  in.value(steps_);
  in.value(removed_);
  transfer_particles(in, p);
  assign_surface_energies();
  const std::size_t n = p.size();
  for (const std::size_t size : {p.radius.size(), p.mass.size(), p.inverse_mass.size(),
                                 p.inverse_inertia.size(), p.position.size(), p.velocity.size(),
                                 p.angular_velocity.size(), p.force.size(), p.torque.size()})
    if (size != n) throw Error(in.source() + ": inconsistent particle arrays");
  neighbours_.load(in);
  close_pairs_.clear_sets();  // of the list before, with its history
  if (!neighbours_.indexes_valid_for(n)) throw Error(in.source() + ": inconsistent neighbour list");
  neighbours_.refresh_owners();
  in.array(range_bounds_);
  if (range_bounds_.empty() || range_bounds_.front() != 0 || range_bounds_.back() != n ||
      !std::is_sorted(range_bounds_.begin(), range_bounds_.end()))
    throw Error(in.source() + ": inconsistent thread ranges");
  // A run on another number of threads splits afresh (its sums differ from the saved run's anyway).
  if (range_bounds_.size() != static_cast<std::size_t>(omp_get_max_threads()) + 1)
    balance_ranges();
  else
    plan_closing_pass(pairs_within_reach());
  boundary_candidates_.clear();  // found from the positions of another list
  close_pairs_.stale = true;
  if (in.value<std::uint64_t>() != wall_history_.size())
    throw Error(in.source() +
                ": the checkpoint has another number of walls and bodies than this scenario");
  for (std::size_t b = 0; b < wall_history_.size(); ++b) {
    in.array(wall_history_[b]);
    in.array(wall_touching_[b]);
    if (wall_history_[b].size() != p.size() || wall_touching_[b].size() != p.size())
      throw Error(in.source() + ": inconsistent wall contact history");
  }
  in.array(mesh_loads_);
  if (mesh_loads_.size() != meshes_.size()) throw Error(in.source() + ": inconsistent body loads");
  restore_driven_axes(in, format == state_format);
}

void Simulation::restore_driven_axes(BinaryReader& in, bool saved) {
  if (saved)
    in.array(driven_states_);
  else
    driven_states_.assign(meshes_.size(), {});
  if (driven_states_.size() != meshes_.size())
    throw Error(in.source() + ": inconsistent body axes");
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    MeshWall& body = meshes_[m];
    const DrivenAxisState& state = driven_states_[m];
    if (!body.driven) {
      if (state.displacement_m != 0.0 || state.velocity_m_s != 0.0 || state.samples != 0)
        throw Error(in.source() + ": body '" + body.name +
                    "' moved on a driven axis that this scenario does not give it");
      continue;
    }
    if (!saved && time_ >= body.driven->start_s)
      throw Error(in.source() + ": a checkpoint after the start of the driven axis of body '" +
                  body.name + "', without the axis' state");
    place_on_axis(body.motion, *body.driven, state);
  }
}

std::size_t Simulation::touching_pairs() const {
  return static_cast<std::size_t>(
      std::count(neighbours_.touching.begin(), neighbours_.touching.end(), std::uint8_t{1}));
}

std::vector<std::uint16_t> Simulation::contact_counts() const {
  std::vector<std::uint32_t> count(particles_.size(), 0);
  const auto& nl = neighbours_;
  for (std::size_t k = 0; k < nl.pair_count(); ++k)
    if (nl.touching[k]) {
      ++count[nl.owner[k]];
      ++count[nl.partner[k]];
    }
  for (const auto& boundary : wall_touching_)
    for (std::size_t i = 0; i < boundary.size() && i < count.size(); ++i) count[i] += boundary[i];
  std::vector<std::uint16_t> out(count.size());
  for (std::size_t i = 0; i < count.size(); ++i)
    out[i] = static_cast<std::uint16_t>(std::min<std::uint32_t>(count[i], 65535));
  return out;
}

std::size_t Simulation::close_pair_count() const {
  std::size_t count = 0;
  for (const auto& range : close_pairs_.per_range) count += range.size();
  return count;
}

std::size_t Simulation::candidate_count(std::size_t boundary) const {
  std::size_t count = 0;
  for (const auto& range : boundary_candidates_) count += range[boundary].particles.size();
  return count;
}

double Simulation::elastic_energy() const {
  return std::visit([&](auto law) { return elastic_energy<typename decltype(law)::normal_role>(); },
                    law_);
}

template <typename Normal>
double Simulation::elastic_energy() const {
  const auto& p = particles_;
  const auto& nl = neighbours_;
  double energy = 0.0;
  for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
    for (std::uint32_t q = nl.row_start[i]; q < nl.row_start[i + 1]; ++q) {
      const std::uint32_t j = nl.partner[q];
      const double overlap = p.radius[i] + p.radius[j] - norm(nl.offset(q, p.position));
      if (overlap > 0.0)
        energy +=
            Normal::energy(overlap, effective_radius(p.radius[i], p.radius[j]), pair_parameters_);
    }
  for (std::size_t w = 0; w < walls_.size(); ++w)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double overlap = p.radius[i] - walls_[w].height_of(p.position[i], time_);
      if (overlap > 0.0 && overlap < p.radius[i])
        energy += Normal::energy(overlap, p.radius[i], wall_parameters_[w]);
    }
  return energy;
}

}  // namespace spreadsim::dem

#include "process/spreading_setup.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "analysis/grid_limit.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "process/scenario_sections.hpp"

namespace spreadsim::process {
namespace {

constexpr double pi = std::numbers::pi;

// Packing assumed for the lifted pile when the tool's start is placed behind it: looser than
// the piles measured (0.35 in the demo), so the tool does not start inside the powder.
constexpr double loosest_pile_packing = 0.25;

// Between layers the tool returns this far above its spreading height, clear of the layer it
// laid and of what is left on the piston (both reach about the gap).
constexpr double return_clearance_m = 1e-3;

// The lift's duration for a rise: peak acceleration pi^2 rise / (2 T^2) of 2 g, which the
// pile's cohesion (about 100 times its weight) holds on the piston; at least 5 ms.
double lift_duration(double rise_m, const Vec3& gravity) {
  const double g = std::max(norm(gravity), 1e-9);
  return std::max(5e-3, std::sqrt(pi * pi * rise_m / (4.0 * g)));
}

// The tool's return between layers: up by the clearance, back along the bed, down again, each
// with the velocity profile of a smooth traverse peaking at the return velocity.
struct ReturnPath {
  double travel_m = 0.0;  // from the tool's stop back to its start
  double rise_s = 0.0, back_s = 0.0;
  double duration() const { return 2.0 * rise_s + back_s; }
};

ReturnPath return_path(const StageSpec& s) {
  const double travel = *s.tool_stop_x_m - *s.tool_start_x_m;
  return {travel, 0.5 * pi * return_clearance_m / s.return_velocity_m_s,
          0.5 * pi * travel / s.return_velocity_m_s};
}

// How far short of its end height the first lift stops: the later layers' doses.
double doses_held_back(const StageSpec& s) {
  return s.layers > 1 ? (s.layers - 1) * *s.dose_m : 0.0;
}

// Uniform in [0, 1) from the 53 high bits: the same numbers with every standard library.
double unit_uniform(std::mt19937_64& bits) {
  return static_cast<double>(bits() >> 11) * 0x1.0p-53;
}

struct FillGrid {
  int nx = 0, ny = 0, layers = 0;
  double pitch_x = 0.0, pitch_y = 0.0, pitch_z = 0.0;
  double depth() const { return layers * pitch_z; }
};

FillGrid fill_grid(const BedSpec& bed, std::size_t count, double largest_diameter) {
  // A little more than the largest particle, so every particle can be nudged within its site.
  const double pitch = 1.02 * largest_diameter;
  FillGrid g;
  g.nx = static_cast<int>(std::floor(bed.reservoir_length_m / pitch));
  g.ny = static_cast<int>(std::floor(bed.width_m / pitch));
  if (g.nx < 1 || g.ny < 1)
    throw Error(
        "geometry.reservoir_length_mm and geometry.width_mm must each hold the largest particle (" +
        format_number(largest_diameter * 1e6) + " um)");
  g.pitch_x = bed.reservoir_length_m / g.nx;
  g.pitch_y = bed.width_m / g.ny;
  g.pitch_z = pitch;
  const std::size_t per_layer = static_cast<std::size_t>(g.nx) * g.ny;
  g.layers = static_cast<int>((count + per_layer - 1) / per_layer);
  return g;
}

// Particles at random positions on the grid: site k (bottom layer first), nudged at random
// within the room the site leaves around it, so no two overlap.
dem::ParticleStore fill_reservoir(const std::vector<double>& diameters, const FillGrid& g,
                                  const BedSpec& bed, double density, std::uint64_t seed) {
  std::mt19937_64 bits(seed ^ 0x5eed'f111'0000'0001ull);
  dem::ParticleStore store;
  const double bottom = -g.depth();
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const double d = diameters[k];
    const std::size_t column = k % (static_cast<std::size_t>(g.nx) * g.ny);
    const std::size_t layer = k / (static_cast<std::size_t>(g.nx) * g.ny);
    const auto nudge = [&](double pitch) { return (unit_uniform(bits) - 0.5) * (pitch - d); };
    const Vec3 centre{-bed.reservoir_length_m +
                          (static_cast<double>(column % g.nx) + 0.5) * g.pitch_x + nudge(g.pitch_x),
                      (static_cast<double>(column / g.nx) + 0.5) * g.pitch_y + nudge(g.pitch_y),
                      bottom + (static_cast<double>(layer) + 0.5) * g.pitch_z + nudge(g.pitch_z)};
    store.add(static_cast<std::int64_t>(k + 1), centre, 0.5 * d, density);
  }
  return store;
}

std::vector<double> sample_diameters(const PowderSpec& p) {
  const auto fit = powder::fit_d10_d50_d90(p.d10_m, p.d50_m, p.d90_m, p.basis);
  powder::DiameterSampler sampler(fit.distribution, 0.0, p.cutoff_m, p.seed);
  return sampler.sample(static_cast<std::size_t>(p.particles));
}

// The tool's shape in its body frame, not yet indexed; the rotation axis (rollers) is the
// body's y axis.
using ToolGeometry = std::variant<geometry::TriangleMesh, geometry::Cylinder>;

// A roller whose centre lies `runout` from the axis it turns about (the body's y axis), at
// `phase` from straight below it, turning towards +x.
geometry::TriangleMesh eccentric(geometry::TriangleMesh roller, double runout, double phase) {
  const Vec3 centre{runout * std::sin(phase), 0.0, -runout * std::cos(phase)};
  for (Vec3& v : roller.vertices) v += centre;
  return roller;
}

// Beyond this a rough roller's mesh takes about a gigabyte to index (docs/guide/kinematics.md).
constexpr std::size_t most_rough_roller_triangles = 2'000'000;

// The rough roller for the periodic width `period`, or an error naming the key that makes its
// mesh too fine.
geometry::TriangleMesh rough_roller(const ToolSpec& t, double y_begin, double y_end,
                                    double period) {
  const std::size_t triangles = geometry::rough_roller_triangles(
      t.diameter_m, t.segments, y_begin, y_end, period, t.roughness.correlation_m);
  if (triangles > most_rough_roller_triangles)
    throw Error(
        "tool.roughness_correlation_um = " + format_number(t.roughness.correlation_m * 1e6) +
        " needs " + std::to_string(triangles) + " triangles on the roller (a vertex every " +
        format_number(0.25 * t.roughness.correlation_m * 1e6) + " um over " +
        format_number((y_end - y_begin) * 1e3) + " mm), more than " +
        std::to_string(most_rough_roller_triangles) + ": raise it or narrow geometry.width_mm");
  return geometry::make_rough_roller(t.diameter_m, t.segments, y_begin, y_end, period, t.roughness);
}

ToolGeometry tool_geometry(const ToolSpec& t, double y_begin, double y_end, double period) {
  switch (t.shape) {
    case ToolShape::cylinder:
      return geometry::Cylinder{0.5 * t.diameter_m};
    case ToolShape::blade:
      return geometry::make_blade(t.blade_thickness_m, t.blade_height_m, y_begin, y_end);
    case ToolShape::stl:
      return geometry::read_stl(t.stl_file, t.stl_unit_m);
    default:
      return eccentric(t.roughness.ra_m > 0.0
                           ? rough_roller(t, y_begin, y_end, period)
                           : geometry::make_roller(t.diameter_m, t.segments, y_begin, y_end),
                       t.runout_m, t.runout_phase_rad);
  }
}

dem::BodySurface indexed(ToolGeometry tool, double query_radius) {
  if (const auto* c = std::get_if<geometry::Cylinder>(&tool)) return *c;
  return std::make_shared<const geometry::MeshIndex>(
      std::get<geometry::TriangleMesh>(std::move(tool)), query_radius);
}

// Lowest point and the foremost point below `height` above the lowest, in the body frame.
struct ToolExtent {
  double lowest_z = 0.0;
  double front_x_below = 0.0;
};

ToolExtent tool_extent(const ToolGeometry& tool, double height) {
  if (const auto* c = std::get_if<geometry::Cylinder>(&tool)) {
    const double r = c->radius, h = std::min(height, r);
    return {-r, std::sqrt(std::max(0.0, r * r - (r - h) * (r - h)))};
  }
  const auto& mesh = std::get<geometry::TriangleMesh>(tool);
  const geometry::Box3 box = geometry::bounding_box(mesh);
  ToolExtent e{box.min.z, -1e300};
  for (const auto& v : mesh.vertices)
    if (v.z <= box.min.z + height) e.front_x_below = std::max(e.front_x_below, v.x);
  return e;
}

// The contact constants of a body of material `name`; none (the powder's, with the body's
// friction and surface energy factor) when the name is empty.
std::optional<dem::ContactParameters> body_contact(const SpreadingScenario& sc,
                                                   const std::string& name) {
  if (name.empty()) return std::nullopt;
  return sc.body_materials.contact(sc.material, name);
}

dem::MeshWall static_body(std::string name, geometry::TriangleMesh mesh, double query_radius,
                          const SpreadingScenario& sc) {
  return {std::move(name),
          std::make_shared<const geometry::MeshIndex>(std::move(mesh), query_radius),
          {},
          sc.bed.substrate_friction,
          sc.bed.substrate_surface_energy_factor,
          body_contact(sc, sc.bed.substrate_material)};
}

// Everything derived from the scenario before the world is built: the drawn powder, the fill
// grid, the tool's shape and every default that depends on them.
struct Resolution {
  SpreadingScenario sc;
  std::vector<double> diameters;
  FillGrid grid;
  double d_max = 0.0, solid_volume = 0.0, margin = 0.0;
  double pile_top = 0.0;  // estimated top of the lifted pile above the substrate
  ToolGeometry tool;
  ToolExtent extent;
};

void require_analysis_grid(double cell_m, const char* key, const SpreadingScenario& sc) {
  analysis::require_grid_within_limit(sc.analysis.window_length_m, sc.bed.width_m, cell_m,
                                      std::string("analysis.") + key);
}

// Everything the run will need to hold or count, checked before it starts: the step and frame
// counts and the analysis grids (errors naming the key).
void require_feasible_run(const SpreadingScenario& sc) {
  const std::int64_t steps = steps_for(stage_times(sc).end_s(), *sc.numerics.time_step_s);
  if (sc.output.frames_every_s)
    steps_between_frames(*sc.output.frames_every_s, *sc.numerics.time_step_s, steps);
  if (sc.analysis.voxel_m > sc.analysis.bin_m)
    throw Error("analysis.voxel_um = " + format_number(sc.analysis.voxel_m * 1e6) +
                " must not exceed analysis.bin_um = " + format_number(sc.analysis.bin_m * 1e6));
  require_analysis_grid(sc.analysis.voxel_m, "voxel_um", sc);
  require_analysis_grid(sc.analysis.pixel_m, "pixel_um", sc);
}

// Vertical terms of the tool must not press it into the powder on the piston, whose top the tool
// clears by gap - piston_end_height (none by default): there the terms start only once the part of
// the tool within their amplitude of its lowest point has passed the piston's front (a largest
// diameter ahead of the bed's start).
void check_vertical_clearance(const Resolution& r) {
  const SpreadingScenario& sc = r.sc;
  const double tool = vertical_amplitude(sc.kinematics, MovedBody::tool);
  const auto um = [](double m) { return format_number(m * 1e6) + " um"; };
  const double clearance = sc.bed.gap_m - *sc.bed.piston_end_height_m;
  if (tool == 0.0 || tool < clearance) return;
  const double past_piston = r.d_max + tool_extent(r.tool, tool).front_x_below;
  const double start = sc.kinematics.start_x_m.value_or(*sc.stages.tool_start_x_m);
  if (start < past_piston)
    throw Error("kinematics.terms: a vertical vibration of the tool by " + um(tool) +
                " would press it into the powder on the piston, which it clears by " +
                um(clearance) + ": start the terms past the piston, kinematics.start_x_mm >= " +
                format_number(past_piston * 1e3) + " (or lower geometry.piston_end_height_um)");
}

// Multi-layer defaults and what they must leave: the first lift stops the later layers' doses
// short, so the reservoir's powder must stand taller than they are, even at its loosest.
void resolve_layers(Resolution& r) {
  SpreadingScenario& sc = r.sc;
  StageSpec& st = sc.stages;
  if (st.layers == 1) return;
  if (sc.kinematics.actuator)
    throw Error("kinematics.actuator drives the tool over one layer: spreading.layers = " +
                std::to_string(st.layers) + " must be 1 with it");
  const BedSpec& bed = sc.bed;
  if (!st.layer_thickness_m) st.layer_thickness_m = bed.gap_m;
  if (!st.dose_m)
    st.dose_m = 2.0 * *st.layer_thickness_m * bed.bed_length_m / bed.reservoir_length_m;
  const double tallest_column =
      r.solid_volume / (loosest_pile_packing * bed.reservoir_length_m * bed.width_m);
  if (doses_held_back(st) >= tallest_column)
    throw Error("spreading.layers = " + std::to_string(st.layers) +
                " with spreading.dose_um = " + format_number(*st.dose_m * 1e6) + " holds " +
                format_number(doses_held_back(st) * 1e6) +
                " um of the reservoir back for the later layers, but powder.particles = " +
                std::to_string(sc.powder.particles) + " stand at most " +
                format_number(tallest_column * 1e6) +
                " um tall in it (at packing 0.25): the first layer would get no powder; raise "
                "powder.particles or lower spreading.dose_um");
}

Resolution resolve(const SpreadingScenario& scenario) {
  Resolution r{
      scenario, sample_diameters(scenario.powder), {}, 0.0, 0.0, 0.0, 0.0, geometry::Cylinder{},
      {}};
  SpreadingScenario& sc = r.sc;
  const BedSpec& bed = sc.bed;
  const double g = norm(sc.numerics.gravity);
  const double d_max = r.d_max = *std::max_element(r.diameters.begin(), r.diameters.end());
  double d_min = d_max;
  for (const double d : r.diameters) {
    r.solid_volume += pi / 6.0 * d * d * d;
    d_min = std::min(d_min, d);
  }
  r.grid = fill_grid(bed, r.diameters.size(), d_max);
  const double depth = r.grid.depth();

  // Numerics. The smallest mass as the particle store computes it, so the step matches the
  // engine's own check to the last bit.
  dem::ParticleStore smallest;
  smallest.add(0, {}, 0.5 * d_min, sc.material.density_kg_m3);
  const double stable = dem::default_time_step(sc.material, smallest.smallest_mass());
  if (!sc.numerics.time_step_s) sc.numerics.time_step_s = stable;
  const std::string excess = dem::time_step_excess(sc.material, *sc.numerics.time_step_s, stable);
  if (!excess.empty() && !sc.numerics.allow_unstable_time_step)
    throw Error("simulation.time_step_s = " + excess +
                "; set simulation.allow_unstable_time_step = true to force it");
  if (!sc.numerics.neighbour_skin_m) sc.numerics.neighbour_skin_m = 0.25 * d_max;
  if (!sc.bed.piston_end_height_m) sc.bed.piston_end_height_m = bed.gap_m;
  if (!sc.analysis.layer_top_m) sc.analysis.layer_top_m = 2.0 * bed.gap_m;
  const double piston_end = *sc.bed.piston_end_height_m;
  resolve_layers(r);
  const double held_back = doses_held_back(sc.stages);

  // Stage schedule: the top layer's fall and 5 ms to come to rest (cohesion and e = 0.4 damp
  // fast), then the lift.
  const double g_safe = std::max(g, 1e-9);
  if (!sc.stages.settle_s) sc.stages.settle_s = std::sqrt(2.0 * depth / g_safe) + 5e-3;
  if (!sc.stages.lift_s)
    sc.stages.lift_s = lift_duration(depth + piston_end - held_back, sc.numerics.gravity);

  // The tool: its lowest point at the gap, starting behind the pile (estimated at its loosest).
  // Beyond the width by the largest transverse amplitude (the width itself), two particles and
  // the skin: the same bodies for every kinematic.
  r.margin = bed.width_m + 2.0 * d_max + *sc.numerics.neighbour_skin_m;
  r.tool = tool_geometry(sc.tool, -r.margin, bed.width_m + r.margin, bed.width_m);
  r.pile_top = piston_end - held_back +
               r.solid_volume / (loosest_pile_packing * bed.reservoir_length_m * bed.width_m);
  if (r.pile_top <= bed.gap_m)
    throw Error("geometry.gap_um = " + format_number(bed.gap_m * 1e6) +
                " puts the tool's lowest point above the lifted pile (its top about " +
                format_number(r.pile_top * 1e6) +
                " um, from geometry.piston_end_height_um = " + format_number(piston_end * 1e6) +
                " and the powder): the tool would spread nothing; lower the gap or raise the "
                "piston's end height");
  r.extent = tool_extent(r.tool, r.pile_top - bed.gap_m);
  const auto described = [](const char* key, double x_m, bool given) {
    return std::string("spreading.") + key + " = " + format_number(x_m * 1e3) +
           (given ? " mm" : " mm (its default)");
  };
  const bool start_given = sc.stages.tool_start_x_m.has_value(),
             stop_given = sc.stages.tool_stop_x_m.has_value();
  if (!start_given)
    sc.stages.tool_start_x_m = -bed.reservoir_length_m - r.extent.front_x_below - d_max;
  if (!stop_given) sc.stages.tool_stop_x_m = bed.bed_length_m + d_max;
  if (*sc.stages.tool_stop_x_m <= *sc.stages.tool_start_x_m)
    throw Error(described("tool_stop_x_mm", *sc.stages.tool_stop_x_m, stop_given) +
                " must lie ahead of " +
                described("tool_start_x_mm", *sc.stages.tool_start_x_m, start_given) +
                (start_given ? "" : ", which puts the tool's front behind the reservoir") +
                ": the tool moves in +x");
  if (const auto x = sc.kinematics.start_x_m;
      x && !(*x >= *sc.stages.tool_start_x_m && *x < *sc.stages.tool_stop_x_m))
    throw Error("kinematics.start_x_mm = " + format_number(*x * 1e3) +
                " mm must lie on the tool's path: from " +
                described("tool_start_x_mm", *sc.stages.tool_start_x_m, start_given) + " to " +
                described("tool_stop_x_mm", *sc.stages.tool_stop_x_m, stop_given));
  check_vertical_clearance(r);
  require_feasible_run(sc);
  return r;
}

}  // namespace

StageTimes stage_times(const SpreadingScenario& resolved) {
  const StageSpec& s = resolved.stages;
  StageTimes st;
  st.lift_start_s = *s.settle_s;
  st.lift_end_s = st.lift_start_s + *s.lift_s;
  st.spread_end_s =
      st.lift_end_s + (*s.tool_stop_x_m - *s.tool_start_x_m) / s.traverse_velocity_m_s;
  st.relax_end_s = st.spread_end_s + s.relax_s;
  const auto start_x = resolved.kinematics.start_x_m;
  const double kinematics_delay =
      start_x ? (*start_x - *s.tool_start_x_m) / s.traverse_velocity_m_s : 0.0;
  st.kinematics_start_s = st.lift_end_s + kinematics_delay;
  for (int layer = 2; layer <= s.layers; ++layer) {
    LayerStages l;
    l.lift_start_s = st.end_s() + return_path(s).duration();
    l.lift_end_s = l.lift_start_s + lift_duration(*s.dose_m, resolved.numerics.gravity);
    l.spread_end_s = l.lift_end_s + (st.spread_end_s - st.lift_end_s);
    l.relax_end_s = l.spread_end_s + s.relax_s;
    l.kinematics_start_s = l.lift_end_s + kinematics_delay;
    st.later_layers.push_back(l);
  }
  return st;
}

std::vector<LayerStages> every_layer(const StageTimes& st) {
  std::vector<LayerStages> layers{st};
  layers.insert(layers.end(), st.later_layers.begin(), st.later_layers.end());
  return layers;
}

std::string stage_at(const StageTimes& s, double t) {
  if (t < s.settle_end_s()) return "settle";
  if (t < s.lift_end_s) return "lift";
  if (t < s.spread_end_s) return "spread";
  if (t < s.relax_end_s) return "relax";
  for (std::size_t k = 0; k < s.later_layers.size(); ++k) {
    const LayerStages& l = s.later_layers[k];
    const std::string layer = " " + std::to_string(k + 2);
    if (t < l.lift_start_s) return "return" + layer;
    if (t < l.lift_end_s) return "lift" + layer;
    if (t < l.spread_end_s) return "spread" + layer;
    if (t < l.relax_end_s) return "relax" + layer;
  }
  return "analyse";
}

TimeWindow analysis_window_pass(const SpreadingScenario& sc, const StageTimes& st) {
  const auto at_x = [&](double x) {
    return st.lift_end_s + (x - *sc.stages.tool_start_x_m) / sc.stages.traverse_velocity_m_s;
  };
  return {
      std::max(at_x(sc.analysis.window_start_m), st.kinematics_start_s),
      std::min(at_x(sc.analysis.window_start_m + sc.analysis.window_length_m), st.spread_end_s)};
}

SpreadingScenario resolve_spreading_scenario(const SpreadingScenario& scenario) {
  return resolve(scenario).sc;
}

// A term of the tool's motion within its window. Counter-rotation turns the lower surface with
// the traverse: negative about +y (motion/motion_law.hpp).
void add_motion_term(motion::BodyMotion& tool, const MotionTerm& k,
                     const motion::ActiveWindow& window) {
  switch (k.type) {
    case Kinematic::counter_rotation:
      tool.rotations.push_back(motion::Rotation{-k.rpm * 2.0 * pi / 60.0, window});
      break;
    case Kinematic::angular_oscillation:
      tool.rotations.push_back(
          motion::AngularOscillation{k.amplitude_rad, k.frequency_hz, window, k.phase_rad});
      break;
    case Kinematic::transverse_oscillation:
      tool.translations.push_back(
          motion::LinearOscillation{{0, 1, 0}, k.amplitude_m, k.frequency_hz, window, k.phase_rad});
      break;
    case Kinematic::vertical_oscillation:
      tool.translations.push_back(
          motion::LinearOscillation{{0, 0, 1}, k.amplitude_m, k.frequency_hz, window, k.phase_rad});
      break;
    case Kinematic::none:
      break;
  }
}

// The tool's return after a layer that ended at `from_s`: up by the clearance, back to its start,
// down again, ending when the next layer's lift begins.
void add_return(motion::BodyMotion& tool, const StageSpec& s, double from_s) {
  const ReturnPath path = return_path(s);
  const double up_end = from_s + path.rise_s, back_end = up_end + path.back_s;
  tool.translations.push_back(motion::SmoothTraverse{{0, 0, return_clearance_m}, from_s, up_end});
  tool.translations.push_back(motion::SmoothTraverse{{-path.travel_m, 0, 0}, up_end, back_end});
  tool.translations.push_back(
      motion::SmoothTraverse{{0, 0, -return_clearance_m}, back_end, back_end + path.rise_s});
}

// The window cut at the oscillation's last zero before its end, so that a vibrating plate
// carries the layer it was spread on back to its own height for the analysis.
motion::ActiveWindow at_rest_by_the_end(const MotionTerm& k, const motion::ActiveWindow& window) {
  const double w = 2.0 * pi * k.frequency_hz;
  const double half_periods = std::floor((w * (window.end_s - window.start_s) + k.phase_rad) / pi);
  return {window.start_s, window.start_s + (half_periods * pi - k.phase_rad) / w};
}

// The substrate's top, facing +z, from x = 0 to the bed's length; with a raised edge, its first
// edge_length at edge_height and a step down facing +x.
geometry::TriangleMesh substrate(const BedSpec& bed, double y0, double wide) {
  const double h = bed.edge_height_m, l = bed.edge_length_m;
  geometry::TriangleMesh top =
      geometry::make_rectangle({l, y0, 0}, {bed.bed_length_m - l, 0, 0}, {0, wide, 0});
  if (h > 0.0) {
    top.append(geometry::make_rectangle({0, y0, h}, {l, 0, 0}, {0, wide, 0}));  // the edge
    top.append(geometry::make_rectangle({l, y0, 0}, {0, wide, 0}, {0, 0, h}));  // its step
  }
  return top;
}

SpreadingSetup build_spreading_setup(const SpreadingScenario& scenario) {
  Resolution r = resolve(scenario);
  SpreadingSetup setup;
  SpreadingScenario& sc = setup.resolved = r.sc;
  const BedSpec& bed = sc.bed;
  const double d_max = setup.largest_diameter_m = r.d_max;
  setup.powder_solid_volume_m3 = r.solid_volume;
  const double depth = setup.reservoir_depth_m = r.grid.depth();
  setup.particles =
      fill_reservoir(r.diameters, r.grid, bed, sc.material.density_kg_m3, sc.powder.seed);
  const double piston_end = *sc.bed.piston_end_height_m;
  const double first_lift = depth + piston_end - doses_held_back(sc.stages);
  const double margin = r.margin;
  const double query_radius = d_max;
  const ToolExtent& extent = r.extent;
  const dem::BodySurface tool = indexed(std::move(r.tool), query_radius);
  const double pile_top = r.pile_top;
  const StageTimes& st = setup.stages = stage_times(sc);

  const std::vector<LayerStages> layers = every_layer(st);
  motion::BodyMotion tool_motion;
  tool_motion.origin = {*sc.stages.tool_start_x_m, 0.0, bed.gap_m - extent.lowest_z};
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const LayerStages& l = layers[k];
    if (k > 0) add_return(tool_motion, sc.stages, layers[k - 1].relax_end_s);
    tool_motion.translations.push_back(
        motion::Traverse{{sc.stages.traverse_velocity_m_s, 0, 0}, l.lift_end_s, l.spread_end_s});
    const motion::ActiveWindow kinematic{l.kinematics_start_s, l.spread_end_s};
    if (!sc.kinematics.actuator) add_motion_term(tool_motion, sc.kinematics, kinematic);
    for (const auto& term : sc.kinematics.terms)
      if (term.body == MovedBody::tool) add_motion_term(tool_motion, term, kinematic);
  }

  // The bed: substrate, reservoir walls and the frame behind the reservoir, one rigid body.
  // The substrate is a block's top with a face at its far end: powder falling off the end meets
  // that face, never the underside of an open sheet, which would shoot it up through the bed.
  const double y0 = -margin, wide = bed.width_m + 2.0 * margin;
  const double floor_z = -depth - 2.0 * d_max;
  const double frame_begin = std::min(*sc.stages.tool_start_x_m, -bed.reservoir_length_m) -
                             0.5 * sc.tool.diameter_m - 1e-3;
  geometry::TriangleMesh plate = substrate(bed, y0, wide);
  plate.append(geometry::make_rectangle({bed.bed_length_m, y0, floor_z}, {0, wide, 0},
                                        {0, 0, -floor_z}));  // far end
  // A single layer's bed is one body; with several, the plate (substrate and far end) lowers
  // alone between layers and the piston's front face walls the step down to it.
  const bool separate_plate = layers.size() > 1;
  geometry::TriangleMesh frame;
  if (!separate_plate) frame = std::move(plate);
  frame.append(geometry::make_rectangle({0, y0, floor_z}, {0, 0, bed.edge_height_m - floor_z},
                                        {0, wide, 0}));  // front wall
  frame.append(geometry::make_rectangle({-bed.reservoir_length_m, y0, floor_z}, {0, wide, 0},
                                        {0, 0, piston_end - floor_z}));  // back wall
  // The frame ends where the piston's top begins, so that the two do not overlap when level.
  frame.append(geometry::make_rectangle({frame_begin, y0, piston_end},
                                        {-bed.reservoir_length_m - d_max - frame_begin, 0, 0},
                                        {0, wide, 0}));  // frame
  frame.name = "bed";
  setup.bodies.push_back(static_body("bed", std::move(frame), query_radius, sc));
  motion::BodyMotion plate_motion;
  const double lowering = layers.size() > 1 ? *sc.stages.layer_thickness_m : 0.0;
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const LayerStages& l = layers[k];
    if (k > 0)
      plate_motion.translations.push_back(
          motion::SmoothTraverse{{0, 0, -lowering}, layers[k - 1].relax_end_s, l.lift_start_s});
    const motion::ActiveWindow kinematic{l.kinematics_start_s, l.spread_end_s};
    for (const auto& term : sc.kinematics.terms)
      if (term.body == MovedBody::plate)
        add_motion_term(plate_motion, term, at_rest_by_the_end(term, kinematic));
    setup.plate_levels_m.push_back(k == 0 ? 0.0 : -lowering * static_cast<double>(k));
  }

  // The piston is a solid block: its top lifts the powder and, once above the substrate, its
  // front face is the step of one gap down onto the bed (the bed is a layer below the supply).
  // It reaches one largest diameter under the reservoir walls on either side, so that powder
  // stuck to a wall is scraped upwards by the top face instead of being found inside the block
  // nearer to a side face, which would push it out through the wall.
  const double block = depth + piston_end + 4.0 * d_max;
  const double back = -bed.reservoir_length_m - d_max, front = d_max;
  geometry::TriangleMesh block_mesh;
  block_mesh.append(
      geometry::make_rectangle({back, y0, -depth}, {front - back, 0, 0}, {0, wide, 0}));  // top, +z
  block_mesh.append(geometry::make_rectangle({front, y0, -depth - block}, {0, wide, 0},
                                             {0, 0, block}));  // front, +x
  block_mesh.append(geometry::make_rectangle({back, y0, -depth - block}, {0, 0, block},
                                             {0, wide, 0}));  // back, -x
  block_mesh.name = "piston";
  dem::MeshWall piston = static_body("piston", std::move(block_mesh), query_radius, sc);
  for (std::size_t k = 0; k < layers.size(); ++k)
    piston.motion.translations.push_back(
        motion::SmoothTraverse{{0, 0, k == 0 ? first_lift : *sc.stages.dose_m},
                               layers[k].lift_start_s,
                               layers[k].lift_end_s});
  setup.bodies.push_back(std::move(piston));
  setup.bodies.push_back({"tool", tool, tool_motion, sc.tool.friction,
                          sc.tool.surface_energy_factor, body_contact(sc, sc.tool.material)});
  if (sc.kinematics.actuator) {
    setup.actuator = actuator_drive(sc, st.kinematics_start_s, st.spread_end_s);
    setup.bodies.back().driven = driven_axis(*setup.actuator);
  }
  if (separate_plate) {
    plate.name = "plate";
    setup.bodies.push_back(static_body("plate", std::move(plate), query_radius, sc));
    setup.bodies.back().motion = std::move(plate_motion);
  } else {
    setup.bodies.front().motion = std::move(plate_motion);
  }

  // The world: open in x and z, periodic across the width; powder leaving the bed's end or
  // falling below the substrate's level is removed.
  dem::SimulationSettings& sim = setup.simulation;
  const double plate_lowest = setup.plate_levels_m.back();
  sim.domain.min = {frame_begin, 0.0, std::min(floor_z, plate_lowest - 2.0 * d_max) - d_max};
  sim.domain.max = {bed.bed_length_m + 4.0 * d_max, bed.width_m,
                    std::max(pile_top, piston_end) + 2e-3};
  sim.domain.periodic = {false, true, false};
  sim.gravity = sc.numerics.gravity;
  sim.material = sc.material;
  sim.time_step = *sc.numerics.time_step_s;
  sim.allow_unstable_time_step = sc.numerics.allow_unstable_time_step;
  sim.neighbours.skin = *sc.numerics.neighbour_skin_m;
  sim.neighbours.resort_every_builds = sc.numerics.resort_every_builds;
  constexpr double huge = dem::Bounds::huge;
  sim.keep_regions = {
      dem::Bounds{{-huge, -huge, floor_z}, {0.0, huge, huge}},  // reservoir, frame
      dem::Bounds{
          {0.0, -huge, plate_lowest - d_max - vertical_amplitude(sc.kinematics, MovedBody::plate)},
          {bed.bed_length_m + 2.0 * d_max, huge, huge}}};  // over the bed
  const double needed = dem::shortest_periodic_length(sim.material, sim.neighbours, 0.5 * d_max);
  if (bed.width_m < needed)
    throw Error("geometry.width_mm (" + format_number(bed.width_m * 1e3) +
                " mm) must be at least three interaction ranges (" + format_number(needed * 1e3) +
                " mm) for a periodic width");

  analysis::LayerAnalysisSettings& a = setup.analysis;
  a.window = {sc.analysis.window_start_m,
              sc.analysis.window_start_m + sc.analysis.window_length_m,
              0.0,
              bed.width_m,
              plate_lowest,
              bed.width_m};
  a.packing = {sc.analysis.bin_m, sc.analysis.voxel_m};
  a.pixel_m = sc.analysis.pixel_m;
  return setup;
}

}  // namespace spreadsim::process

#include "process/spreading_scenario.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "actuator/frequency_sweep.hpp"
#include "core/format.hpp"
#include "motion/equivalence.hpp"
#include "process/scenario_sections.hpp"

namespace spreadsim::process {
namespace {

constexpr double mm = 1e-3, um = 1e-6;
constexpr double degree = std::numbers::pi / 180.0;

double positive(const ConfigSection& s, const std::string& key, double fallback, double unit) {
  const double value = s.number(key, fallback / unit) * unit;
  require(value > 0.0, s, key, "must be positive");
  return value;
}

double required_positive(const ConfigSection& s, const std::string& key, double unit) {
  const double value = s.required_number(key) * unit;
  require(value > 0.0, s, key, "must be positive");
  return value;
}

// What a spreading run holds per particle (its state, neighbour list, contact history, close
// pairs and the analysis' share): about 2.6 kB on the paper's case (110 MB resident for 42,000
// particles), rounded up.
constexpr double bytes_per_particle = 3000.0;

// Refuses a particle count whose run could not fit this machine's memory, before any of it is
// allocated (an allocation failure names no key).
void require_memory_for(long particles, const ConfigSection& s) {
  const double available = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
                           static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  const double needed = static_cast<double>(particles) * bytes_per_particle;
  if (available > 0.0 && needed > 0.8 * available)
    s.fail("particles", "a run of " + std::to_string(particles) + " particles needs about " +
                            format_number(needed / 1073741824.0) +
                            " GiB of memory; this machine has " +
                            format_number(available / 1073741824.0) + " GiB");
}

PowderSpec read_powder(const ConfigSection& s) {
  PowderSpec p;
  p.particles = s.integer("particles", p.particles, 1, 99'999'999);
  require_memory_for(p.particles, s);
  p.d10_m = positive(s, "d10_um", p.d10_m, um);
  p.d50_m = positive(s, "d50_um", p.d50_m, um);
  p.d90_m = positive(s, "d90_um", p.d90_m, um);
  require(p.d10_m < p.d50_m && p.d50_m < p.d90_m, s, "d90_um",
          "percentiles must increase: D10 < D50 < D90");
  p.cutoff_m = positive(s, "cutoff_um", p.cutoff_m, um);
  require(p.cutoff_m > p.d90_m, s, "cutoff_um", "must exceed D90");
  p.basis = s.choice("basis", "number", {"number", "volume"}) == "volume"
                ? powder::PercentileBasis::volume
                : powder::PercentileBasis::number;
  p.seed = static_cast<std::uint64_t>(s.integer("seed", 1, 0, std::numeric_limits<long>::max()));
  return p;
}

BedSpec read_bed(const ConfigSection& g, const ConfigSection& substrate,
                 const dem::Material& material, const BodyMaterials& bodies) {
  BedSpec b;
  b.width_m = positive(g, "width_mm", b.width_m, mm);
  b.bed_length_m = positive(g, "bed_length_mm", b.bed_length_m, mm);
  b.gap_m = positive(g, "gap_um", b.gap_m, um);
  b.reservoir_length_m = positive(g, "reservoir_length_mm", b.reservoir_length_m, mm);
  if (const auto h = g.optional_number("piston_end_height_um")) b.piston_end_height_m = *h * um;
  b.edge_height_m = g.number("edge_height_um", 0.0) * um;
  require(b.edge_height_m >= 0.0 && b.edge_height_m < b.gap_m, g, "edge_height_um",
          "must lie from 0 to less than gap_um");
  if (b.edge_height_m > 0.0) {
    b.edge_length_m = required_positive(g, "edge_length_mm", mm);
    require(b.edge_length_m < b.bed_length_m, g, "edge_length_mm",
            "must be less than bed_length_mm");
  }
  b.substrate_material = read_material_name(substrate, bodies);
  if (!b.substrate_material.empty()) return b;
  b.substrate_friction = substrate.number("friction", material.friction);
  require(b.substrate_friction >= 0.0, substrate, "friction", "must not be negative");
  b.substrate_surface_energy_factor = substrate.number("surface_energy_factor", 1.0);
  require(b.substrate_surface_energy_factor >= 0.0, substrate, "surface_energy_factor",
          "must not be negative");
  return b;
}

ToolSpec read_tool(const ConfigSection& s, const dem::Material& material,
                   const BodyMaterials& bodies) {
  ToolSpec t;
  const std::string shape = s.choice("type", "roller", {"roller", "cylinder", "blade", "stl"});
  t.shape = shape == "roller"     ? ToolShape::roller
            : shape == "cylinder" ? ToolShape::cylinder
            : shape == "blade"    ? ToolShape::blade
                                  : ToolShape::stl;
  if (t.shape == ToolShape::roller || t.shape == ToolShape::cylinder)
    t.diameter_m = positive(s, "diameter_mm", t.diameter_m, mm);
  if (t.shape == ToolShape::roller) {
    t.segments = static_cast<int>(s.integer("segments", t.segments, 3, 10'000));
    t.runout_m = s.number("runout_um", 0.0) * um;
    require(t.runout_m >= 0.0 && t.runout_m < 0.1 * t.diameter_m, s, "runout_um",
            "must lie from 0 to a tenth of the diameter");
    t.runout_phase_rad = s.number("runout_phase_deg", 0.0) * degree;
    t.roughness.ra_m = s.number("roughness_ra_um", 0.0) * um;
    require(t.roughness.ra_m >= 0.0 && t.roughness.ra_m < 0.01 * t.diameter_m, s, "roughness_ra_um",
            "must lie from 0 to a hundredth of the diameter");
    if (t.roughness.ra_m > 0.0) {
      t.roughness.correlation_m = required_positive(s, "roughness_correlation_um", um);
      t.roughness.seed = static_cast<std::uint64_t>(
          s.integer("roughness_seed", 1, 0, std::numeric_limits<long>::max()));
    }
  }
  if (t.shape == ToolShape::blade) {
    t.blade_thickness_m = positive(s, "thickness_mm", t.blade_thickness_m, mm);
    t.blade_height_m = positive(s, "height_mm", t.blade_height_m, mm);
  }
  if (t.shape == ToolShape::stl) {
    t.stl_file = s.existing_file("stl_file");
    t.stl_unit_m = positive(s, "stl_unit_m", t.stl_unit_m, 1.0);
  }
  t.material = read_material_name(s, bodies);
  if (!t.material.empty()) return t;
  t.friction = s.number("friction", material.friction);
  require(t.friction >= 0.0, s, "friction", "must not be negative");
  t.surface_energy_factor = s.number("surface_energy_factor", 1.0);
  require(t.surface_energy_factor >= 0.0, s, "surface_energy_factor", "must not be negative");
  return t;
}

// An oscillation is given by its frequency or by its equivalent rpm, not both.
double oscillation_frequency(const ConfigSection& s, double rpm_to_hz) {
  const auto f = s.optional_number("frequency_hz");
  const auto rpm = s.optional_number("rpm");
  if (f && rpm) s.fail("rpm", "give frequency_hz or the equivalent rpm, not both");
  if (!f && !rpm)
    s.fail("frequency_hz", "an oscillation needs frequency_hz (or its equivalent rpm)");
  if (f) {
    require(*f > 0.0, s, "frequency_hz", "must be positive");
    return *f;
  }
  require(*rpm > 0.0, s, "rpm", "must be positive");
  return *rpm * rpm_to_hz;
}

// The keys of one motion term: [kinematics]'s own (where a vertical oscillation is not one of
// the choices, the summaries' kinematic being the tool's main motion) or one [[kinematics.terms]].
MotionTerm read_term(const ConfigSection& s, const ToolSpec& tool, bool in_terms) {
  std::vector<std::string> types{"none", "counter_rotation", "angular_oscillation",
                                 "transverse_oscillation"};
  if (in_terms)
    types = {"counter_rotation", "angular_oscillation", "transverse_oscillation",
             "vertical_oscillation"};
  MotionTerm k;
  if (in_terms && s.choice("body", "tool", {"tool", "plate"}) == "plate") k.body = MovedBody::plate;
  const std::string type =
      in_terms ? s.required_choice("type", types) : s.choice("type", "none", types);
  const double radius = 0.5 * tool.diameter_m;
  const double speed_per_rpm = motion::rpm_to_surface_speed(1.0, radius);
  if (type == "counter_rotation") {
    k.type = Kinematic::counter_rotation;
    k.rpm = s.required_number("rpm");
    require(k.rpm > 0.0, s, "rpm",
            "must be positive (the sense is fixed: the lower surface moves with the traverse)");
    return k;
  }
  if (type == "angular_oscillation") {
    k.type = Kinematic::angular_oscillation;
    k.amplitude_rad = required_positive(s, "amplitude_deg", degree);
    k.frequency_hz =
        oscillation_frequency(s, motion::angular_oscillation_frequency_for_surface_speed(
                                     speed_per_rpm, k.amplitude_rad, radius));
  } else if (type == "transverse_oscillation") {
    k.type = Kinematic::transverse_oscillation;
    k.amplitude_m = required_positive(s, "amplitude_mm", mm);
    k.frequency_hz = oscillation_frequency(
        s, motion::transverse_frequency_for_surface_speed(speed_per_rpm, k.amplitude_m));
  } else if (type == "vertical_oscillation") {
    k.type = Kinematic::vertical_oscillation;
    k.amplitude_m = required_positive(s, "amplitude_um", um);
    k.frequency_hz = required_positive(s, "frequency_hz", 1.0);
  } else {
    return k;
  }
  k.phase_rad = s.number("phase_deg", 0.0) * degree;
  return k;
}

// [kinematics.actuator]: the design's file and spring set (by default the one that needs the least
// force for the oscillation), checked here so that errors name the key.
ActuatorDriveSpec read_actuator_drive(const ConfigSection& s, const MotionTerm& oscillation) {
  ActuatorDriveSpec a;
  a.spring_sets_file = s.path("spring_sets_file", actuator::default_spring_sets_file().string());
  if (!std::filesystem::is_regular_file(a.spring_sets_file))
    s.fail("spring_sets_file", "file not found: " + a.spring_sets_file.string());
  const actuator::ActuatorDesign design = actuator::read_actuator_design(a.spring_sets_file);
  if (design.sets.empty()) s.fail("spring_sets_file", "the design has no spring sets");
  a.spring_set = s.string(
      "spring_set",
      actuator::least_force_set(design, oscillation.amplitude_m, oscillation.frequency_hz).name);
  if (!actuator::find_spring_set(design, a.spring_set)) {
    std::string names;
    for (const auto& set : design.sets) names += (names.empty() ? "" : ", ") + set.name;
    s.fail("spring_set", "'" + a.spring_set + "' is not a set of " + a.spring_sets_file.string() +
                             " (" + names + ")");
  }
  a.continuous_force_limit =
      s.choice("force_limit", "intermittent", {"continuous", "intermittent"}) == "continuous";
  a.controller_rate_hz = positive(s, "controller_rate_hz", a.controller_rate_hz, 1.0);
  require(a.controller_rate_hz > 2.0 * oscillation.frequency_hz, s, "controller_rate_hz",
          "must exceed twice the oscillation's frequency (" +
              format_number(oscillation.frequency_hz) + " Hz)");
  a.roller_length_m = positive(s, "roller_length_mm", a.roller_length_m, mm);
  return a;
}

KinematicSpec read_kinematics(const ConfigSection& s, const ToolSpec& tool) {
  KinematicSpec k;
  static_cast<MotionTerm&>(k) = read_term(s, tool, false);
  // Keys of the other kinematics may stay in the file (a study switches type with --set).
  for (const char* key : {"rpm", "frequency_hz", "amplitude_mm", "amplitude_deg", "phase_deg"})
    (void)s.optional_number(key);
  for (const ConfigSection& term : s.table_array("terms"))
    k.terms.push_back(read_term(term, tool, true));
  if (const auto x = s.optional_number("start_x_mm")) k.start_x_m = *x * mm;
  if (s.has("actuator")) {
    if (k.type != Kinematic::transverse_oscillation)
      s.fail("actuator", "drives a transverse oscillation: give type = \"transverse_oscillation\"");
    k.actuator = read_actuator_drive(s.section("actuator"), k);
  }
  return k;
}

StageSpec read_stages(const ConfigSection& s) {
  StageSpec st;
  st.traverse_velocity_m_s = positive(s, "traverse_velocity_mm_s", st.traverse_velocity_m_s, mm);
  st.settle_s = optional_positive(s, "settle_s", 1.0);
  st.lift_s = optional_positive(s, "lift_s", 1.0);
  st.relax_s = s.number("relax_s", st.relax_s);
  require(st.relax_s >= 0.0, s, "relax_s", "must not be negative");
  if (const auto x = s.optional_number("tool_start_x_mm")) st.tool_start_x_m = *x * mm;
  if (const auto x = s.optional_number("tool_stop_x_mm")) st.tool_stop_x_m = *x * mm;
  if (st.tool_start_x_m && st.tool_stop_x_m && *st.tool_stop_x_m <= *st.tool_start_x_m)
    s.fail("tool_stop_x_mm", "must lie ahead of tool_start_x_mm (the tool moves in +x)");
  st.layers = static_cast<int>(s.integer("layers", st.layers, 1, 1000));
  st.layer_thickness_m = optional_positive(s, "layer_thickness_um", um);
  st.dose_m = optional_positive(s, "dose_um", um);
  st.return_velocity_m_s = positive(s, "return_velocity_mm_s", st.return_velocity_m_s, mm);
  return st;
}

AnalysisSpec read_analysis(const ConfigSection& s, const BedSpec& bed) {
  AnalysisSpec a;
  a.window_start_m = s.number("window_start_mm", a.window_start_m / mm) * mm;
  a.window_length_m = positive(s, "window_length_mm", a.window_length_m, mm);
  require(a.window_start_m >= 0.0 && a.window_start_m + a.window_length_m <= bed.bed_length_m, s,
          "window_length_mm", "the evaluation window must lie on the bed (0 to bed_length_mm)");
  a.bin_m = positive(s, "bin_um", a.bin_m, um);
  a.voxel_m = positive(s, "voxel_um", a.voxel_m, um);
  a.pixel_m = positive(s, "pixel_um", a.pixel_m, um);
  a.layer_top_m = optional_positive(s, "layer_top_um", um);
  return a;
}

NumericsSpec read_numerics(const ConfigSection& s) {
  NumericsSpec n;
  n.gravity = s.vec3("gravity_m_s2", n.gravity);
  n.time_step_s = optional_positive(s, "time_step_s", 1.0);
  n.allow_unstable_time_step = s.boolean("allow_unstable_time_step", false);
  n.neighbour_skin_m = optional_positive(s, "neighbour_skin_m", 1.0);
  n.resort_every_builds =
      static_cast<int>(s.integer("resort_every_builds", n.resort_every_builds, 0, 1'000'000));
  n.max_particle_speed_m_s = positive(s, "max_particle_speed_m_s", n.max_particle_speed_m_s, 1.0);
  return n;
}

SpreadOutputSpec read_output(const ConfigSection& s) {
  SpreadOutputSpec o;
  o.frames_every_s = optional_positive(s, "frames_every_s", 1.0);
  o.thermo_every_s = optional_positive(s, "thermo_every_s", 1.0);
  o.checkpoint_every_min = positive(s, "checkpoint_every_min", o.checkpoint_every_min, 1.0);
  o.final_state_csv = read_final_state_csv(s, o.final_state_csv);
  return o;
}

// What each term needs of the tool and the bed: a turning tool is round, a vertical tool term
// starts at or above its height, a plate term is a vertical oscillation from rest.
void check_term(const MotionTerm& term, const SpreadingScenario& sc, const ConfigSection& s,
                const std::string& where) {
  const bool turns =
      term.type == Kinematic::counter_rotation || term.type == Kinematic::angular_oscillation;
  if (turns && sc.tool.shape != ToolShape::roller && sc.tool.shape != ToolShape::cylinder)
    s.fail(where + "type", to_string(term.type) + " needs a roller or cylinder tool");
  if (term.type == Kinematic::vertical_oscillation && term.body == MovedBody::tool &&
      std::sin(term.phase_rad) < -1e-12)
    s.fail(where + "phase_deg",
           "would start the tool below its height, a step down into the powder: give 0 to 180");
  if (term.body == MovedBody::plate && term.type != Kinematic::vertical_oscillation)
    s.fail(where + "type", "the plate moves by a vertical_oscillation only");
  // A step of the plate would kick the powder against its walls: it starts where it rests (lock
  // a tool's term to it by that term's phase).
  if (term.body == MovedBody::plate &&
      std::abs(std::remainder(term.phase_rad, std::numbers::pi)) > 1e-12)
    s.fail(where + "phase_deg",
           "the plate starts from rest: 0 or 180 (give the tool's term the phase)");
}

// And all together: the transverse strokes within the width the tool and the bed reach beyond
// the periodic width (so that the prepared powder does not depend on the kinematic,
// process/preparation.hpp), the vertical ones within the gap.
void check_terms(const SpreadingScenario& sc, const ConfigSection& s) {
  check_term(sc.kinematics, sc, s, "");
  double transverse =
      sc.kinematics.type == Kinematic::transverse_oscillation ? sc.kinematics.amplitude_m : 0.0;
  for (std::size_t i = 0; i < sc.kinematics.terms.size(); ++i) {
    const MotionTerm& term = sc.kinematics.terms[i];
    check_term(term, sc, s, "terms[" + std::to_string(i) + "].");
    if (term.type == Kinematic::transverse_oscillation) transverse += term.amplitude_m;
  }
  // The tool stays above the plate however their vibrations meet.
  const double tool = vertical_amplitude(sc.kinematics, MovedBody::tool),
               plate = vertical_amplitude(sc.kinematics, MovedBody::plate);
  if (tool + plate >= sc.bed.gap_m)
    s.fail("terms", "the vertical amplitudes, tool " + format_number(tool * 1e6) +
                        " um and plate " + format_number(plate * 1e6) +
                        " um, add up to the gap or more: their sum must be less than "
                        "geometry.gap_um (" +
                        format_number(sc.bed.gap_m * 1e6) + " um)");
  if (transverse > sc.bed.width_m)
    s.fail(sc.kinematics.terms.empty() ? "amplitude_mm" : "terms",
           "the transverse amplitudes (" + format_number(transverse * 1e3) +
               " mm in all) must not exceed geometry.width_mm (" +
               format_number(sc.bed.width_m * 1e3) + " mm)");
}

}  // namespace

double vertical_amplitude(const KinematicSpec& k, MovedBody body) {
  double sum = 0.0;
  for (const auto& term : k.terms)
    if (term.type == Kinematic::vertical_oscillation && term.body == body) sum += term.amplitude_m;
  return sum;
}

std::string to_string(Kinematic kinematic) {
  switch (kinematic) {
    case Kinematic::counter_rotation:
      return "counter_rotation";
    case Kinematic::angular_oscillation:
      return "angular_oscillation";
    case Kinematic::transverse_oscillation:
      return "transverse_oscillation";
    case Kinematic::vertical_oscillation:
      return "vertical_oscillation";
    default:
      return "none";
  }
}

std::string to_string(ToolShape shape) {
  switch (shape) {
    case ToolShape::cylinder:
      return "cylinder";
    case ToolShape::blade:
      return "blade";
    case ToolShape::stl:
      return "stl";
    default:
      return "roller";
  }
}

bool is_spreading_scenario(ConfigDocument& document) {
  return document.root().has("spreading");
}

SpreadingScenario read_spreading_scenario(ConfigDocument& document) {
  ConfigSection root = document.root();
  SpreadingScenario sc;
  sc.source = document.source_name();
  sc.name = std::filesystem::path(document.source_name()).stem().string();
  sc.material = read_powder_material(root.section("material"));
  sc.body_materials = read_body_materials(root, sc.material);
  sc.powder = read_powder(root.section("powder"));
  sc.bed =
      read_bed(root.section("geometry"), root.section("substrate"), sc.material, sc.body_materials);
  sc.tool = read_tool(root.section("tool"), sc.material, sc.body_materials);
  sc.kinematics = read_kinematics(root.section("kinematics"), sc.tool);
  sc.stages = read_stages(root.section("spreading"));
  sc.analysis = read_analysis(root.section("analysis"), sc.bed);
  sc.numerics = read_numerics(root.section("simulation"));
  sc.output = read_output(root.section("output"));
  check_terms(sc, root.section("kinematics"));
  if (sc.bed.edge_length_m > sc.analysis.window_start_m)
    root.section("geometry")
        .fail("edge_length_mm",
              "the raised edge must end before the evaluation window (analysis.window_start_mm = " +
                  format_number(sc.analysis.window_start_m / mm) +
                  "): the layer is measured from the substrate's level");
  document.reject_unknown_keys();
  return sc;
}

namespace {

// `value / unit` with the fewest digits that read back (times `unit`) to exactly `value`, so that
// 100 um is written as 100, not 100.00000000000001.
double in_unit(double value, double unit) {
  const double exact = value / unit;
  for (int digits = 1; digits <= 17; ++digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, exact);
    const double candidate = std::strtod(text, nullptr);
    if (candidate * unit == value) return candidate;
  }
  return exact;
}

void insert_optional(toml::table& t, const char* key, const std::optional<double>& value,
                     double unit) {
  if (value) t.insert(key, in_unit(*value, unit));
}

toml::table term_table(const MotionTerm& k) {
  toml::table t{{"type", to_string(k.type)}};
  if (k.body == MovedBody::plate) t.insert("body", "plate");
  if (k.type == Kinematic::counter_rotation) t.insert("rpm", k.rpm);
  if (k.type == Kinematic::none || k.type == Kinematic::counter_rotation) return t;
  t.insert("frequency_hz", k.frequency_hz);
  if (k.type == Kinematic::angular_oscillation)
    t.insert("amplitude_deg", in_unit(k.amplitude_rad, degree));
  if (k.type == Kinematic::transverse_oscillation)
    t.insert("amplitude_mm", in_unit(k.amplitude_m, mm));
  if (k.type == Kinematic::vertical_oscillation)
    t.insert("amplitude_um", in_unit(k.amplitude_m, um));
  if (k.phase_rad != 0.0) t.insert("phase_deg", in_unit(k.phase_rad, degree));
  return t;
}

toml::table kinematics_table(const KinematicSpec& k) {
  toml::table t = term_table(k);
  if (!k.terms.empty()) {
    toml::array terms;
    for (const auto& term : k.terms) terms.push_back(term_table(term));
    t.insert("terms", std::move(terms));
  }
  insert_optional(t, "start_x_mm", k.start_x_m, mm);
  if (const auto& a = k.actuator)
    t.insert(
        "actuator",
        toml::table{{"spring_sets_file", std::filesystem::absolute(a->spring_sets_file).string()},
                    {"spring_set", a->spring_set},
                    {"force_limit", a->continuous_force_limit ? "continuous" : "intermittent"},
                    {"controller_rate_hz", a->controller_rate_hz},
                    {"roller_length_mm", in_unit(a->roller_length_m, mm)}});
  return t;
}

// A body's own material, or its friction and surface energy factor.
toml::table surface_table(const std::string& material, double friction,
                          double surface_energy_factor) {
  if (!material.empty()) return toml::table{{"material", material}};
  return toml::table{{"friction", friction}, {"surface_energy_factor", surface_energy_factor}};
}

toml::table tool_table(const ToolSpec& t) {
  toml::table out = surface_table(t.material, t.friction, t.surface_energy_factor);
  out.insert("type", to_string(t.shape));
  if (t.shape == ToolShape::roller || t.shape == ToolShape::cylinder)
    out.insert("diameter_mm", in_unit(t.diameter_m, mm));
  if (t.shape == ToolShape::roller) out.insert("segments", t.segments);
  if (t.runout_m > 0.0) {
    out.insert("runout_um", in_unit(t.runout_m, um));
    out.insert("runout_phase_deg", in_unit(t.runout_phase_rad, degree));
  }
  if (t.roughness.ra_m > 0.0) {
    out.insert("roughness_ra_um", in_unit(t.roughness.ra_m, um));
    out.insert("roughness_correlation_um", in_unit(t.roughness.correlation_m, um));
    out.insert("roughness_seed", static_cast<std::int64_t>(t.roughness.seed));
  }
  if (t.shape == ToolShape::blade) {
    out.insert("thickness_mm", in_unit(t.blade_thickness_m, mm));
    out.insert("height_mm", in_unit(t.blade_height_m, mm));
  }
  if (t.shape == ToolShape::stl) {
    out.insert("stl_file", std::filesystem::absolute(t.stl_file).string());
    out.insert("stl_unit_m", t.stl_unit_m);
  }
  return out;
}

}  // namespace

toml::table scenario_table(const SpreadingScenario& sc) {
  const auto& p = sc.powder;
  const auto& b = sc.bed;
  toml::table geometry{{"width_mm", in_unit(b.width_m, mm)},
                       {"bed_length_mm", in_unit(b.bed_length_m, mm)},
                       {"gap_um", in_unit(b.gap_m, um)},
                       {"reservoir_length_mm", in_unit(b.reservoir_length_m, mm)}};
  insert_optional(geometry, "piston_end_height_um", b.piston_end_height_m, um);
  if (b.edge_height_m > 0.0) {
    geometry.insert("edge_height_um", in_unit(b.edge_height_m, um));
    geometry.insert("edge_length_mm", in_unit(b.edge_length_m, mm));
  }
  toml::table spreading{{"traverse_velocity_mm_s", in_unit(sc.stages.traverse_velocity_m_s, mm)},
                        {"relax_s", sc.stages.relax_s}};
  insert_optional(spreading, "settle_s", sc.stages.settle_s, 1.0);
  insert_optional(spreading, "lift_s", sc.stages.lift_s, 1.0);
  insert_optional(spreading, "tool_start_x_mm", sc.stages.tool_start_x_m, mm);
  insert_optional(spreading, "tool_stop_x_mm", sc.stages.tool_stop_x_m, mm);
  if (sc.stages.layers > 1) {
    spreading.insert("layers", sc.stages.layers);
    insert_optional(spreading, "layer_thickness_um", sc.stages.layer_thickness_m, um);
    insert_optional(spreading, "dose_um", sc.stages.dose_m, um);
    spreading.insert("return_velocity_mm_s", in_unit(sc.stages.return_velocity_m_s, mm));
  }
  const auto& n = sc.numerics;
  toml::table simulation{{"gravity_m_s2", to_array(n.gravity)},
                         {"allow_unstable_time_step", n.allow_unstable_time_step},
                         {"resort_every_builds", n.resort_every_builds},
                         {"max_particle_speed_m_s", n.max_particle_speed_m_s}};
  insert_optional(simulation, "time_step_s", n.time_step_s, 1.0);
  insert_optional(simulation, "neighbour_skin_m", n.neighbour_skin_m, 1.0);
  toml::table output{{"checkpoint_every_min", sc.output.checkpoint_every_min},
                     {"final_state_csv", sc.output.final_state_csv}};
  insert_optional(output, "frames_every_s", sc.output.frames_every_s, 1.0);
  insert_optional(output, "thermo_every_s", sc.output.thermo_every_s, 1.0);
  const auto& a = sc.analysis;
  toml::table table{{"spreading", spreading},
                    {"geometry", geometry},
                    {"substrate", surface_table(b.substrate_material, b.substrate_friction,
                                                b.substrate_surface_energy_factor)},
                    {"powder", toml::table{{"particles", p.particles},
                                           {"d10_um", in_unit(p.d10_m, um)},
                                           {"d50_um", in_unit(p.d50_m, um)},
                                           {"d90_um", in_unit(p.d90_m, um)},
                                           {"cutoff_um", in_unit(p.cutoff_m, um)},
                                           {"basis", powder::basis_name(p.basis)},
                                           {"seed", static_cast<std::int64_t>(p.seed)}}},
                    {"material", material_table(sc.material)},
                    {"tool", tool_table(sc.tool)},
                    {"kinematics", kinematics_table(sc.kinematics)},
                    {"analysis", toml::table{{"window_start_mm", in_unit(a.window_start_m, mm)},
                                             {"window_length_mm", in_unit(a.window_length_m, mm)},
                                             {"bin_um", in_unit(a.bin_m, um)},
                                             {"voxel_um", in_unit(a.voxel_m, um)},
                                             {"pixel_um", in_unit(a.pixel_m, um)}}},
                    {"simulation", simulation},
                    {"output", output}};
  insert_optional(*table["analysis"].as_table(), "layer_top_um", a.layer_top_m, um);
  insert_body_materials(table, sc.body_materials);
  return table;
}

}  // namespace spreadsim::process

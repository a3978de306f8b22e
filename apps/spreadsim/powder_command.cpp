// `spreadsim powder`: the log-normal size distribution of a powder fitted to D10/D50/D90, samples
// of it, and the self-similarity scaling of cohesion (DESIGN.md section 3, "Powder").
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "powder/self_similarity.hpp"
#include "powder/size_distribution.hpp"

namespace spreadsim::cli {
namespace {

using powder::PercentileBasis;

constexpr double kMetresPerMicrometre = 1e-6;
constexpr double kJoulesPerMillijoule = 1e-3;
constexpr double kFractions[] = {0.1, 0.5, 0.9};

struct FitArguments {
  double d10_um = 0.0, d50_um = 0.0, d90_um = 0.0;
  double cutoff_um = 0.0, min_um = 0.0;
  std::string basis_name = "number";
  double density_kg_m3 = 4430.0;
  double surface_energy_mj_m2 = 0.64;
  std::size_t sample = 0;
  std::uint64_t seed = 1;
  std::string out;
  PercentileBasis basis() const {
    return basis_name == "volume" ? PercentileBasis::volume : PercentileBasis::number;
  }
};

struct ScaleArguments {
  double gamma_mj_m2 = 0.0, d50_coarse_um = 0.0, d50_fine_um = 0.0;
  double density_kg_m3 = 4430.0;
};

double um(double metres) {
  return metres / kMetresPerMicrometre;
}

PercentileBasis other(PercentileBasis basis) {
  return basis == PercentileBasis::number ? PercentileBasis::volume : PercentileBasis::number;
}

void print_fit(const powder::LogNormalFit& fit) {
  const auto& d = fit.distribution;
  std::printf(
      "log-normal fit, %s-based percentiles (least squares in ln D against z = -1.2816, 0, "
      "+1.2816)\n",
      powder::basis_name(fit.basis).c_str());
  std::printf("  sigma_ln: %.4f\n", d.sigma_ln);
  for (auto basis : {PercentileBasis::number, PercentileBasis::volume})
    std::printf("  median, %s basis: %.3f um\n", powder::basis_name(basis).c_str(),
                um(powder::median_m(d, basis)));
  std::printf("  (Hatch-Choate: ln d50_volume = ln d50_number + 3 sigma^2)\n");
  std::printf("  residual in ln D: rms %.5f\n", fit.residual_rms_ln());
  std::printf("percentile  given_um  fitted_um  error_%%  fitted_%s_um\n",
              powder::basis_name(other(fit.basis)).c_str());
  for (std::size_t i = 0; i < fit.given.size(); ++i) {
    const auto& point = fit.given[i];
    const double fitted_m = powder::percentile_m(d, point.fraction, fit.basis);
    std::printf("  %-8s  %8.3f  %9.3f  %7.3f  %9.3f\n",
                powder::percentile_name(point.fraction).c_str(), um(point.diameter_m), um(fitted_m),
                100.0 * (fitted_m / point.diameter_m - 1.0),
                um(powder::percentile_m(d, point.fraction, other(fit.basis))));
  }
}

void print_truncation(const powder::LogNormalDistribution& d, const powder::DiameterRange& range) {
  std::printf("truncated to %.4g - %.4g um (draws outside are redrawn, not clamped)\n",
              um(range.min_m), um(range.max_m));
  for (auto basis : {PercentileBasis::number, PercentileBasis::volume}) {
    const auto share = powder::share_outside(d, range, basis);
    std::printf("  share of %s below %.3g, above %.3g\n",
                basis == PercentileBasis::number ? "particles" : "volume", share.below,
                share.above);
  }
  const auto means = powder::mean_diameters(d, range);
  std::printf("mean diameters of the truncated distribution:\n");
  std::printf("  number mean D[1,0]: %.3f um\n", um(means.number_mean_m));
  std::printf("  mean-volume D[3,0]: %.3f um\n", um(means.mean_volume_m));
  std::printf("  Sauter D[3,2]: %.3f um\n", um(means.sauter_mean_m));
  std::printf("  volume mean D[4,3]: %.3f um\n", um(means.volume_weighted_mean_m));
}

void print_cohesion(const powder::CohesivePowder& p, const char* d50_source) {
  std::printf(
      "cohesion: gamma %.4g mJ/m^2, rho %.4g kg/m^3, g %.4g m/s^2, r = D50/2 = %.4g um (%s)\n",
      p.surface_energy_j_m2 / kJoulesPerMillijoule, p.density_kg_m3, p.gravity_m_s2,
      0.5 * um(p.d50_m), d50_source);
  std::printf("  gamma/(rho g r^2): %.4g\n", powder::cohesion_gravity_ratio(p));
  std::printf("  pull-off/weight 4 pi gamma R*/(m g), two median particles, R* = r/2: %.4g\n",
              powder::pull_off_weight_ratio(p));
}

void write_diameters(const std::string& file, const std::vector<double>& diameters_m) {
  std::ofstream out(file);
  out << "diameter_m\n";
  char text[32];
  for (double d : diameters_m) {
    std::snprintf(text, sizeof text, "%.17g\n", d);
    out << text;
  }
  if (!out) throw Error("cannot write " + file);
}

void print_sample(const std::vector<double>& sorted_m, const powder::LogNormalDistribution& d,
                  const powder::DiameterRange& range) {
  std::printf("sample percentiles vs the truncated distribution:\n");
  std::printf("percentile  number_um  expected_um  error_%%  volume_um  expected_um  error_%%\n");
  for (double fraction : kFractions) {
    std::printf("  %-8s", powder::percentile_name(fraction).c_str());
    for (auto basis : {PercentileBasis::number, PercentileBasis::volume}) {
      const double sample_m = powder::sample_percentile_m(sorted_m, fraction, basis);
      const double expected_m = powder::truncated_percentile_m(d, range, fraction, basis);
      std::printf("  %9.3f  %11.3f  %7.3f", um(sample_m), um(expected_m),
                  100.0 * (sample_m / expected_m - 1.0));
    }
    std::printf("\n");
  }
}

void sample(powder::DiameterSampler& sampler, const FitArguments& a,
            const powder::LogNormalDistribution& d, const powder::DiameterRange& range) {
  auto diameters_m = sampler.sample(a.sample);
  if (!a.out.empty()) write_diameters(a.out, diameters_m);
  std::printf("sample: %zu diameters, seed %llu%s%s\n", a.sample,
              static_cast<unsigned long long>(a.seed), a.out.empty() ? "" : ", written to ",
              a.out.c_str());
  std::sort(diameters_m.begin(), diameters_m.end());
  print_sample(diameters_m, d, range);
}

// Checked before anything is printed, in the options' own names.
void check_fit_arguments(const FitArguments& a) {
  if (!(a.min_um >= 0.0))
    throw Error("--min-um must be zero or positive, got " + format_number(a.min_um));
  if (!(a.cutoff_um > a.min_um))
    throw Error("--cutoff-um (" + format_number(a.cutoff_um, "um") + ") must be above --min-um (" +
                format_number(a.min_um, "um") + ")");
  if (!(a.density_kg_m3 > 0.0))
    throw Error("--density-kg-m3 must be positive, got " + format_number(a.density_kg_m3));
  if (!(a.surface_energy_mj_m2 >= 0.0))
    throw Error("--surface-energy-mj-m2 must be zero or positive, got " +
                format_number(a.surface_energy_mj_m2));
}

void fit(const FitArguments& a) {
  check_fit_arguments(a);
  const auto result =
      powder::fit_d10_d50_d90(a.d10_um * kMetresPerMicrometre, a.d50_um * kMetresPerMicrometre,
                              a.d90_um * kMetresPerMicrometre, a.basis());
  const powder::DiameterRange range{a.min_um * kMetresPerMicrometre,
                                    a.cutoff_um * kMetresPerMicrometre};
  std::optional<powder::DiameterSampler> sampler;
  if (a.sample > 0) sampler.emplace(result.distribution, range.min_m, range.max_m, a.seed);
  print_fit(result);
  print_truncation(result.distribution, range);
  const std::string d50_source = "the given D50, " + a.basis_name + " basis";
  print_cohesion({a.surface_energy_mj_m2 * kJoulesPerMillijoule, a.density_kg_m3,
                  a.d50_um * kMetresPerMicrometre},
                 d50_source.c_str());
  if (sampler) sample(*sampler, a, result.distribution, range);
}

void scale(const ScaleArguments& a) {
  const double gamma_coarse_j_m2 = a.gamma_mj_m2 * kJoulesPerMillijoule;
  const double d50_coarse_m = a.d50_coarse_um * kMetresPerMicrometre;
  const double d50_fine_m = a.d50_fine_um * kMetresPerMicrometre;
  const double gamma_fine_j_m2 =
      powder::self_similar_surface_energy_j_m2(gamma_coarse_j_m2, d50_coarse_m, d50_fine_m);
  std::printf("self-similarity: gamma_fine = (D50_coarse / D50_fine)^2 gamma_coarse\n");
  std::printf("  (%.4g um / %.4g um)^2 = %.4g\n", a.d50_coarse_um, a.d50_fine_um,
              powder::self_similar_surface_energy_j_m2(1.0, d50_coarse_m, d50_fine_m));
  std::printf("  gamma_fine: %.4g mJ/m^2\n", gamma_fine_j_m2 / kJoulesPerMillijoule);
  std::printf("cohesion/gravity, r = D50/2, rho %.4g kg/m^3, g %.4g m/s^2:\n", a.density_kg_m3,
              powder::CohesivePowder{}.gravity_m_s2);
  std::printf("  %-34s  gamma_mJ_m2  D50_um  gamma/(rho g r^2)  pull-off/weight\n", "");
  const struct {
    const char* label;
    double gamma_j_m2, d50_m;
  } rows[] = {{"coarse powder, gamma_coarse", gamma_coarse_j_m2, d50_coarse_m},
              {"fine powder, gamma_coarse", gamma_coarse_j_m2, d50_fine_m},
              {"model: coarse sizes, gamma_fine", gamma_fine_j_m2, d50_coarse_m}};
  for (const auto& row : rows) {
    const powder::CohesivePowder p{row.gamma_j_m2, a.density_kg_m3, row.d50_m};
    std::printf("  %-34s  %11.4g  %6.4g  %17.4g  %15.4g\n", row.label,
                row.gamma_j_m2 / kJoulesPerMillijoule, um(row.d50_m),
                powder::cohesion_gravity_ratio(p), powder::pull_off_weight_ratio(p));
  }
  std::printf("  (the model keeps the fine powder's ratio: r^2 scales as gamma)\n");
}

void add_fit_command(CLI::App& powder) {
  auto a = std::make_shared<FitArguments>();
  CLI::App* cmd = powder.add_subcommand("fit",
                                        "Fit a log-normal size distribution to D10/D50/D90, "
                                        "truncate it, report cohesion and sample it");
  cmd->add_option("--d10-um", a->d10_um, "D10 [um]")->required();
  cmd->add_option("--d50-um", a->d50_um, "D50 [um]")->required();
  cmd->add_option("--d90-um", a->d90_um, "D90 [um]")->required();
  cmd->add_option("--cutoff-um", a->cutoff_um,
                  "Largest diameter kept [um]; larger draws are redrawn")
      ->required();
  cmd->add_option("--min-um", a->min_um,
                  "Smallest diameter kept [um] (default 0: no lower cut-off)");
  cmd->add_option("--basis", a->basis_name,
                  "What the percentiles count: number (particles) or volume (laser diffraction) "
                  "(default number)")
      ->check(CLI::IsMember({"number", "volume"}));
  cmd->add_option("--density-kg-m3", a->density_kg_m3, "Particle density [kg/m^3] (default 4430)");
  cmd->add_option("--surface-energy-mj-m2", a->surface_energy_mj_m2,
                  "Surface energy gamma [mJ/m^2] (default 0.64)");
  auto* count = cmd->add_option("--sample", a->sample,
                                "Draw this many diameters and compare their percentiles")
                    ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "Seed of the sample's random stream (default 1)")
      ->needs(count);
  cmd->add_option("--out", a->out, "CSV file for the sample (column diameter_m)")->needs(count);
  cmd->callback([a] { fit(*a); });
}

void add_scale_command(CLI::App& powder) {
  auto a = std::make_shared<ScaleArguments>();
  CLI::App* cmd = powder.add_subcommand(
      "scale",
      "Self-similarity: the surface energy that makes coarse particles cohere like a fine powder");
  cmd->add_option("--gamma-mj-m2", a->gamma_mj_m2,
                  "Surface energy of the powder, gamma_coarse [mJ/m^2]")
      ->required();
  cmd->add_option("--d50-coarse-um", a->d50_coarse_um,
                  "D50 of the size distribution simulated [um]")
      ->required();
  cmd->add_option("--d50-fine-um", a->d50_fine_um, "D50 of the fine powder it stands for [um]")
      ->required();
  cmd->add_option("--density-kg-m3", a->density_kg_m3, "Particle density [kg/m^3] (default 4430)");
  cmd->callback([a] { scale(*a); });
}

}  // namespace

void add_powder_command(CLI::App& app) {
  CLI::App* powder =
      app.add_subcommand("powder", "Particle size distributions and cohesion scaling");
  powder->require_subcommand(1);
  add_fit_command(*powder);
  add_scale_command(*powder);
}

}  // namespace spreadsim::cli

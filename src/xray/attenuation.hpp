#pragma once
// Mass attenuation of an alloy for the Beer-Lambert depth h = -ln T / ((mu/rho) rho): element
// coefficients from a table (reference/xray_mass_attenuation.csv, NIST SRD 126), interpolated
// log-log in energy, combined by the mixture rule (mu/rho) = sum_i w_i (mu/rho)_i over the
// alloy's composition (reference/ti64_composition.csv).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace spreadsim::xray {

// The reference study's tables, shipped in data/reference (build_info::reference_dir).
std::filesystem::path default_attenuation_csv();
std::filesystem::path default_composition_csv();

// Materials are named in lower case ("Ti", "ti" and "TI" are one): the name as the tables key it.
std::string lower_case(std::string name);

// Column energy_kev and one column of mu/rho [cm^2/g] per material (element symbols, lower case).
struct MassAttenuationTable {
  std::filesystem::path file;
  std::vector<double> energy_kev;                    // strictly increasing
  std::map<std::string, std::vector<double>> cm2_g;  // by lower-case column name
};
MassAttenuationTable read_mass_attenuation_table(const std::filesystem::path& file);

// mu/rho of one material, log-log between the two energies around `energy_kev`. Throws for an
// unknown material or an energy outside the table (absorption edges make extrapolation unsafe).
double mass_attenuation_cm2_g(const MassAttenuationTable& table, const std::string& material,
                              double energy_kev);

// Columns element,wt_pct; one element may be "balance" (100 minus the others).
struct CompositionEntry {
  std::string element;
  double mass_fraction = 0.0;
};
struct Composition {
  std::filesystem::path file;
  std::vector<CompositionEntry> entries;  // fractions sum to 1
};
Composition read_composition(const std::filesystem::path& file);

struct MixtureAttenuation {
  double cm2_g = 0.0;
  // Elements the table does not list (impurities such as O, Fe, "other"): their mass is given the
  // mean coefficient of the listed ones, i.e. the listed fractions are renormalised.
  double unmodelled_mass_fraction = 0.0;
  std::vector<std::string> unmodelled_elements;
};
// Throws when no listed element remains.
MixtureAttenuation mixture_mass_attenuation(const MassAttenuationTable& table,
                                            const Composition& composition, double energy_kev);

// Linear attenuation coefficient mu = (mu/rho) rho [1/m] from cm^2/g and kg/m^3.
inline double attenuation_per_m(double mass_attenuation_cm2_g, double density_kg_m3) {
  return 0.1 * mass_attenuation_cm2_g * density_kg_m3;  // 1 cm^2/g = 0.1 m^2/kg
}

}  // namespace spreadsim::xray

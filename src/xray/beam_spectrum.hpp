#pragma once
// The photons a polychromatic beam brings to the detector, energy by energy: read from a file or
// an X-ray tube's bremsstrahlung by Kramers' law, hardened by the filters in its path (the build
// plate is one: both images of a layer see it) and weighted by how the detector counts them.
// DepthConversion::polychromatic turns it into the transmission-to-depth curve of a powder.
#include <filesystem>
#include <string>
#include <vector>

#include "xray/attenuation.hpp"

namespace spreadsim::xray {

struct SpectrumBin {
  double energy_kev = 0.0;
  double photons = 0.0;  // relative: only the shape matters
};

struct BeamSpectrum {
  std::vector<SpectrumBin> bins;  // energies strictly increasing, photons >= 0, some > 0
  double mean_energy_kev() const;
};

// Columns energy_kev,relative_photons. Throws naming file and line for energies that do not grow,
// negative photons, or none at all.
BeamSpectrum read_spectrum(const std::filesystem::path& file);

// Kramers' thick-target bremsstrahlung, photons per energy interval proportional to
// (E0 - E) / E for a tube at E0 = tube_kv, in bins of `bin_kev` from `lowest_kev` to E0. The
// anode sets only the scale, which cancels in a transmission; its characteristic lines are not
// modelled (tungsten's K lines need more than 69.5 kV, its L lines lie below 12 keV).
BeamSpectrum kramers_spectrum(double tube_kv, double lowest_kev, double bin_kev);

// A slab in the beam: an element or alloy of the attenuation table, its thickness and density.
struct Filter {
  std::string material;  // a column of the attenuation table, lower case
  double thickness_m = 0.0;
  double density_kg_m3 = 0.0;
};
// "MATERIAL:MM" or "MATERIAL:MM:KG_M3"; without a density, that of al, ti, v or ti6al4v.
Filter parse_filter(const std::string& text);
// Each bin times exp(-(mu/rho)(E) rho t). Throws for a material or energy the table lacks.
void pass_through(BeamSpectrum& spectrum, const MassAttenuationTable& table, const Filter& filter);

// An energy-integrating detector (a scintillator on a flat panel) gives each photon a signal in
// proportion to its energy; a photon-counting one counts each once (the spectrum as it is).
void weight_by_energy(BeamSpectrum& spectrum);
// Each bin times the detector's relative response at its energy: columns energy_kev,response,
// linear between rows; throws for a bin outside the rows' energies.
void weight_by_response(BeamSpectrum& spectrum, const std::filesystem::path& response_csv);

}  // namespace spreadsim::xray

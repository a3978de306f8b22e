#pragma once
// Cohesion relative to gravity, and the self-similarity rule that lets a coarse size distribution
// stand in for a fine powder (paper.tex, "Powder model parameters", eqs. "Gravitation to
// Cohesion" and "powder cohesion transformation"; Meier et al. 2019). SI units.
namespace spreadsim::powder {

// A powder as the cohesion/gravity ratio sees it: one median particle.
struct CohesivePowder {
  double surface_energy_j_m2 = 0.0;
  double density_kg_m3 = 0.0;
  double d50_m = 0.0;
  double gravity_m_s2 = 9.81;
};

// gamma / (rho g r^2) with r = D50 / 2: powders with equal ratios spread alike (Meier et al. 2019).
double cohesion_gravity_ratio(const CohesivePowder& powder);

// Pull-off force over weight for two median particles: 4 pi gamma R* / (m g) with R* = r / 2
// (DMT pull-off, DESIGN.md section 3) and m = rho 4/3 pi r^3; equal to 1.5 gamma / (rho g r^2).
double pull_off_weight_ratio(const CohesivePowder& powder);

// gamma_fine = (D50_coarse / D50_fine)^2 gamma_coarse: the surface energy that gives particles of
// the coarse size distribution the cohesion/gravity ratio of a fine powder of surface energy
// gamma_coarse. Any basis for the two D50s, as long as it is the same.
double self_similar_surface_energy_j_m2(double surface_energy_coarse_j_m2, double d50_coarse_m,
                                        double d50_fine_m);

}  // namespace spreadsim::powder

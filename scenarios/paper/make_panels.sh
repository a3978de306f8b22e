#!/usr/bin/env bash
# Writes the study's six panels (cohesion 0.5, 1 and 2 gamma_fine; substrate adhesion 1 and 0.1
# of the particles') times its four kinematics as small scenarios extending setup.toml. The
# oscillations are at the equivalent of 500 rpm (477 Hz); the study sweeps 10 to 1000 rpm, e.g.
# --set kinematics.rpm=250.
set -euo pipefail
cd "$(dirname "$0")"
gamma_fine=0.64e-3
for cohesion in 0.5 1 2; do
  for substrate in 1 0.1; do
    folder="gamma_${cohesion}_substrate_${substrate}"
    mkdir -p "$folder"
    gamma=$(python3 -c "print(f'{${cohesion} * ${gamma_fine}:.3g}')")
    for kinematic in none counter_rotation angular_oscillation transverse_oscillation; do
      case $kinematic in
        none) keys='type = "none"' ;;
        counter_rotation) keys=$'type = "counter_rotation"\nrpm = 500.0' ;;
        angular_oscillation) keys=$'type = "angular_oscillation"\namplitude_deg = 1.0\nrpm = 500.0' ;;
        transverse_oscillation) keys=$'type = "transverse_oscillation"\namplitude_mm = 0.087\nrpm = 500.0' ;;
      esac
      cat > "$folder/$kinematic.toml" <<TOML
# Study panel: gamma = ${cohesion} gamma_fine (${gamma} J/m^2), substrate adhesion ${substrate} x gamma;
# kinematic: ${kinematic//_/ }.
extends = "../setup.toml"

[material]
surface_energy_j_m2 = ${gamma}

[substrate]
surface_energy_factor = ${substrate}

[kinematics]
${keys}
TOML
    done
  done
done

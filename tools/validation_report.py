#!/usr/bin/env python3
"""The validation tables and figures from a finished (or partly finished) study folder, such as
`spreadsim study scenarios/paper/validation.toml --out runs/validation` leaves:

  OUT/results.csv              one row per finished case, from its metrics.json
  OUT/packing_vs_frequency.png packing fraction (mean +- std over the window) against frequency,
                               one line per kinematic and amplitude, one panel per cohesion
  OUT/top_views_477hz.png      the layer's top surface of the cases at 477 Hz and of the case
                               without a kinematic, side by side

Usage: python3 tools/validation_report.py STUDY_FOLDER [OUT]   (OUT defaults to docs/validation)
       python3 tools/validation_report.py --from-results RESULTS_CSV [OUT]
The second form redraws packing_vs_frequency.png from a results.csv alone (rows gathered from
study folders that are gone; the roller of the study's set-up, 10 mm, is assumed).
Needs Debian's python3-matplotlib. Cases not finished yet are left out and listed on stderr."""
import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

from study_cases import finished_rows, study_and_output

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

GAMMA_FINE_J_M2 = 0.64e-3  # paper.tex, "Powder model parameters"
COLUMNS = ["case", "kinematics_type", "frequency_hz", "amplitude_mm", "amplitude_deg", "rpm", "gamma_factor",
           "substrate_factor", "packing_fraction_mean", "packing_fraction_std", "mean_layer_height_um", "coverage",
           "particles_removed", "wall_s", "particle_steps_per_s", "commit"]


def equivalent_frequency_hz(kinematics, radius_mm):
    """The oscillation frequency, or the one equivalent to a counter-rotation's rpm (peak surface
    speed; DESIGN.md section 4), so that every kinematic has a place on the frequency axis."""
    if kinematics.get("frequency_hz"):
        return kinematics["frequency_hz"]
    if kinematics.get("type") == "counter_rotation":
        surface_speed_mm_s = kinematics["rpm"] * 2 * math.pi / 60 * radius_mm
        return surface_speed_mm_s / (2 * math.pi * 0.087)  # as transverse oscillation of 0.087 mm
    return None


def row_of(case_folder):
    metrics = json.loads((case_folder / "metrics.json").read_text())
    scenario = metrics.get("scenario", {})
    kinematics = scenario.get("kinematics", {})
    material = scenario.get("material", {})
    steps = metrics.get("steps", 0)
    return {
        "case": case_folder.name,
        "kinematics_type": kinematics.get("type", "none"),
        "frequency_hz": kinematics.get("frequency_hz", ""),
        "amplitude_mm": kinematics.get("amplitude_mm", ""),
        "amplitude_deg": kinematics.get("amplitude_deg", ""),
        "rpm": kinematics.get("rpm", ""),
        "gamma_factor": round(material.get("surface_energy_j_m2", 0.0) / GAMMA_FINE_J_M2, 6),
        "substrate_factor": scenario.get("substrate", {}).get("surface_energy_factor", ""),
        "packing_fraction_mean": metrics.get("packing_fraction_mean"),
        "packing_fraction_std": metrics.get("packing_fraction_std"),
        "mean_layer_height_um": metrics.get("mean_layer_height_um"),
        "coverage": metrics.get("coverage"),
        "particles_removed": metrics.get("particles_removed"),
        "wall_s": metrics.get("wall_time_s"),
        "particle_steps_per_s": metrics.get("particle_steps_per_s"),
        "commit": metrics.get("spreadsim_commit", ""),
        "_steps": steps,
        "_radius_mm": 0.5 * scenario.get("tool", {}).get("diameter_mm", 10.0),
        "_kinematics": kinematics,
    }


def write_results(rows, out):
    with open(out / "results.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


def line_label(row):
    kind = row["kinematics_type"].replace("_", " ")
    if row["amplitude_mm"] != "":
        return f"{kind} {row['amplitude_mm']} mm"
    if row["amplitude_deg"] != "":
        return f"{kind} {row['amplitude_deg']} deg"
    return kind


def plot_packing(rows, out):
    panels = defaultdict(lambda: defaultdict(list))
    for r in rows:
        panels[r["gamma_factor"]][line_label(r)].append(r)
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False, constrained_layout=True)
    for ax, (gamma, lines) in zip(axes[0], sorted(panels.items())):
        for label, cases in sorted(lines.items()):
            if label == "none":
                r = cases[0]
                ax.axhspan(r["packing_fraction_mean"] - r["packing_fraction_std"],
                           r["packing_fraction_mean"] + r["packing_fraction_std"], color="0.85")
                ax.axhline(r["packing_fraction_mean"], color="0.4", linestyle="--", label="none")
                continue
            points = sorted(((equivalent_frequency_hz(c["_kinematics"], c["_radius_mm"]), c) for c in cases),
                            key=lambda p: p[0])
            ax.errorbar([p[0] for p in points], [p[1]["packing_fraction_mean"] for p in points],
                        yerr=[p[1]["packing_fraction_std"] for p in points], marker="o", capsize=3, label=label)
        ax.set_title(f"gamma = {gamma:g} gamma_fine")
        ax.set_xlabel("frequency [Hz] (counter-rotation: equivalent)")
        ax.set_ylabel("packing fraction (mean +- std over the window)")
        ax.set_ylim(0.0, 0.7)
        ax.legend(fontsize=8)
    fig.savefig(out / "packing_vs_frequency.png", dpi=130)


def plot_top_views(rows, study, out):
    chosen = [r for r in rows if r["kinematics_type"] == "none" and r["gamma_factor"] == 1.0]
    chosen += sorted((r for r in rows if r["frequency_hz"] == 477.0 and r["gamma_factor"] == 1.0),
                     key=lambda r: (r["kinematics_type"], str(r["amplitude_mm"])))
    chosen = [r for r in chosen if (study / "cases" / r["case"] / "layer_top.png").exists()]
    if not chosen:
        return False
    fig, axes = plt.subplots(len(chosen), 1, figsize=(8, 1.6 * len(chosen) + 0.5), squeeze=False,
                             constrained_layout=True)
    for ax, r in zip(axes[:, 0], chosen):
        ax.imshow(mpimg.imread(study / "cases" / r["case"] / "layer_top.png"))
        ax.set_title(f"{line_label(r)}{', 477 Hz' if r['frequency_hz'] else ''}: packing "
                     f"{r['packing_fraction_mean']:.3f}", fontsize=9)
        ax.axis("off")
    fig.savefig(out / "top_views_477hz.png", dpi=130)
    return True


def rows_of_results(path):
    """The rows of a results.csv as row_of gives them, for plot_packing."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            for key in ("frequency_hz", "amplitude_mm", "amplitude_deg", "rpm", "gamma_factor",
                        "packing_fraction_mean", "packing_fraction_std"):
                r[key] = float(r[key]) if r[key] != "" else ""
            kinematics = {"type": r["kinematics_type"]}
            for key in ("frequency_hz", "amplitude_mm", "amplitude_deg", "rpm"):
                if r[key] != "":
                    kinematics[key] = r[key]
            r["_kinematics"], r["_radius_mm"] = kinematics, 5.0
            rows.append(r)
    return rows


def redraw_from_results(argv):
    results = Path(argv[0])
    out = Path(argv[1]) if len(argv) == 2 else results.parent
    plot_packing(rows_of_results(results), out)
    print(out / "packing_vs_frequency.png")


def main():
    if len(sys.argv) in (3, 4) and sys.argv[1] == "--from-results":
        return redraw_from_results(sys.argv[2:])
    study, out = study_and_output(sys.argv, __doc__)
    rows = finished_rows(study, row_of)
    out.mkdir(parents=True, exist_ok=True)
    write_results(rows, out)
    plot_packing(rows, out)
    made = ["results.csv", "packing_vs_frequency.png"]
    if plot_top_views(rows, study, out):
        made.append("top_views_477hz.png")
    for name in made:
        print(out / name)


if __name__ == "__main__":
    main()

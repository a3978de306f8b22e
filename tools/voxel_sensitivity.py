#!/usr/bin/env python3
"""How much the voxel size of the packing metric moves a finished spreading run's numbers.

Usage: python3 tools/voxel_sensitivity.py RUN_FOLDER... [--voxel-um 2.5 1.25] [--out CSV]
Each RUN_FOLDER is a finished spreading run (a study's cases/case_NNNN). Its layer is measured
again from final.csv with the run's own window, bins, pixels and statistics (metrics.json and the
resolved scenario), once per voxel size; the first size should give the run's own numbers (the
check column says whether it does). Prints one CSV row per run and size, and writes them to --out.
Needs `import spreadsim` (PYTHONPATH=build/python from a build tree)."""
import argparse
import csv
import sys
from pathlib import Path

import spreadsim

KEYS = ("packing_fraction_mean", "packing_fraction_std", "mean_layer_height_um", "coverage")


def measure(run, voxel_um):
    metrics, state = run.metrics, run.final_state
    below_top = state["position"][:, 2] <= run.scenario["analysis"]["layer_top_um"] * 1e-6
    layer = spreadsim.analyze({"position": state["position"][below_top], "radius": state["radius"][below_top]},
                              window_mm=metrics["window_mm"], substrate_z_mm=metrics["substrate_z_mm"],
                              periodic_width_mm=metrics["periodic_width_mm"], pixel_um=metrics["pixel_um"][0],
                              bin_um=metrics["bin_size_um"][0], voxel_um=voxel_um,
                              coverage_threshold_um=metrics["coverage_threshold_um"],
                              sector_deg=metrics["psd_sector_half_angle_deg"],
                              band_per_mm=metrics["psd_band_per_mm"], hann=metrics["psd_hann_window"])
    return layer["metrics"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--voxel-um", nargs="+", type=float, default=[2.5, 1.25])
    parser.add_argument("--out", type=Path)
    a = parser.parse_args()
    rows = []
    for folder in a.runs:
        run = spreadsim.Run(folder)
        if not run.finished:
            sys.exit(f"{folder}: not a finished run (no metrics.json)")
        for voxel_um in a.voxel_um:
            m = measure(run, voxel_um)
            row = {"run": str(folder), "voxel_um": voxel_um, **{k: m[k] for k in KEYS}}
            if voxel_um == run.metrics["voxel_um"]:
                row["matches_run"] = all(abs(m[k] - run.metrics[k]) <= 1e-12 * max(1.0, abs(m[k])) for k in KEYS)
            rows.append(row)
    columns = ["run", "voxel_um", *KEYS, "matches_run"]
    writer = csv.DictWriter(sys.stdout, columns)
    writer.writeheader()
    writer.writerows(rows)
    if a.out:
        with open(a.out, "w", newline="") as f:
            out = csv.DictWriter(f, columns)
            out.writeheader()
            out.writerows(rows)


if __name__ == "__main__":
    main()

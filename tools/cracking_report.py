#!/usr/bin/env python3
"""The cracking study's table and figures from its study folder (scenarios/paper/cracking.toml):
does vertical vibration of the roller crack the layer as the experiment's X-ray images show?

  OUT/cracking.csv  one row per finished case: frequency, transverse amplitude, vertical
                    vibration, coverage, mean effective depth, packing, the effective depth's
                    spread, the share of pixels under a third of the nominal thickness (the
                    "cracks" mode of a bimodal CDF), the PSD's peak wavelength along spreading
  OUT/cracking.png  per frequency: the effective-depth CDFs, one line per vibration amplitude,
                    and the PSDs along the spreading direction

Usage: python3 tools/cracking_report.py STUDY_FOLDER [OUT]   (OUT defaults to docs/validation)
Needs Debian's python3-matplotlib. Cases not finished yet are left out and listed on stderr."""
import csv
import json
import sys
import tomllib

from study_cases import finished_rows, study_and_output

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ["case", "frequency_hz", "amplitude_um", "vertical_um", "coverage", "effective_depth_mean_um",
           "effective_depth_std_um", "packing_fraction_mean", "thin_share", "psd_peak_wavelength_mm_spreading",
           "mean_layer_height_um"]


def read_table(file):
    with open(file, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def vertical_um(kinematics):
    """The tool's vertical vibration amplitude: its terms' sum (0 without one)."""
    return sum(t["amplitude_um"] for t in kinematics.get("terms", [])
               if t["type"] == "vertical_oscillation" and t.get("body", "tool") == "tool")


def thin_share(cdf, nominal_um):
    """The share of pixels whose effective depth lies under a third of the nominal thickness."""
    below = [c for depth, c in zip(cdf["effective_depth_um"], cdf["cdf"]) if depth <= nominal_um / 3]
    return below[-1] if below else 0.0


def row_of(case):
    metrics = json.loads((case / "metrics.json").read_text())
    scenario = tomllib.loads((case / "scenario.toml").read_text())
    kinematics, gap_um = scenario["kinematics"], scenario["geometry"]["gap_um"]
    cdf = read_table(case / "depth_cdf.csv")
    return {"case": case.name, "frequency_hz": kinematics["frequency_hz"],
            "amplitude_um": kinematics["amplitude_mm"] * 1e3, "vertical_um": vertical_um(kinematics),
            "coverage": metrics["coverage"], "effective_depth_mean_um": metrics["effective_depth_mean_um"],
            "effective_depth_std_um": metrics["effective_depth_variance_um2"] ** 0.5,
            "packing_fraction_mean": metrics["packing_fraction_mean"], "thin_share": thin_share(cdf, gap_um),
            "psd_peak_wavelength_mm_spreading": metrics["psd_peak_wavelength_mm_spreading"],
            "mean_layer_height_um": metrics["mean_layer_height_um"]}


def plot(rows, study, out):
    frequencies = sorted({r["frequency_hz"] for r in rows})
    fig, axes = plt.subplots(2, len(frequencies), figsize=(5.5 * len(frequencies), 7.5), squeeze=False,
                             constrained_layout=True)
    for k, f in enumerate(frequencies):
        for r in sorted((r for r in rows if r["frequency_hz"] == f), key=lambda r: r["vertical_um"]):
            label = f"vertical {r['vertical_um']:g} um"
            cdf = read_table(study / "cases" / r["case"] / "depth_cdf.csv")
            psd = read_table(study / "cases" / r["case"] / "depth_psd.csv")
            axes[0][k].plot(cdf["effective_depth_um"], cdf["cdf"], label=label)
            axes[1][k].semilogy(psd["frequency_per_mm"][1:], psd["spreading_um2_mm"][1:], label=label)
        amplitude = next(r["amplitude_um"] for r in rows if r["frequency_hz"] == f)
        axes[0][k].set(xlabel="effective depth [um]", ylabel="CDF", title=f"{f:.0f} Hz, {amplitude:g} um transverse")
        axes[1][k].set(xlabel="spatial frequency [1/mm]", ylabel="PSD along spreading [um^2 mm]")
        axes[0][k].legend()
        axes[1][k].legend()
    fig.savefig(out, dpi=110)


def main():
    study, out = study_and_output(sys.argv, __doc__)
    rows = finished_rows(study, row_of)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "cracking.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    plot(rows, study, out / "cracking.png")
    print(out / "cracking.csv")
    print(out / "cracking.png")


if __name__ == "__main__":
    main()

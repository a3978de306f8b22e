#!/usr/bin/env python3
"""The figures of an image set (spreadsim xray analyze-set): coverage and mean covered depth against
the oscillation frequency, the CDF and the directional PSD of each parameter set, and the peak
wavelength against 1/(f A) with the least-squares fit lambda = C_f / (f A), one fit per traverse
velocity. With --study STUDY_FOLDER the study's simulated layers (its summary.csv) go on the same
axes, and a panel puts the packing fractions of both on one metric: the mean effective depth over
the nominal thickness (the experiment's only one; for the simulation the thickness is
--study-nominal-um, by default the sets'), beside the simulation's own packing fraction over its
actual layer height, which an X-ray image cannot give. Writes SET_FOLDER/xray_set.png.
Usage: python3 tools/plot_xray_set.py SET_FOLDER [--study STUDY_FOLDER [--study-nominal-um UM]]
[--output PNG]
(needs Debian's python3-matplotlib)"""
import argparse
import csv
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(row, key):
    value = row.get(key, "")
    return float(value) if value not in ("", None) else None


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def label(row):
    parts = [f"{row['frequency_hz']} Hz" if row.get("frequency_hz") else "no oscillation"]
    if row.get("amplitude_um"):
        parts.append(f"{row['amplitude_um']} um")
    if row.get("traverse_velocity_mm_s"):
        parts.append(f"{row['traverse_velocity_mm_s']} mm/s")
    return ", ".join(parts)


def against_frequency(ax, sets, simulated):
    with_f = sorted((r for r in sets if number(r, "frequency_hz")), key=lambda r: number(r, "frequency_hz"))
    f = [number(r, "frequency_hz") for r in with_f]
    ax.errorbar(f, [number(r, "coverage") for r in with_f], yerr=[number(r, "coverage_repeats_std") or 0 for r in with_f],
                marker="o", label="coverage (experiment)")
    for r in sets:
        if not number(r, "frequency_hz"):
            ax.axhline(number(r, "coverage"), color="0.4", linestyle="--", label="coverage, no oscillation")
    if simulated:
        ax.plot([s[0] for s in simulated], [s[1] for s in simulated], "s", mfc="none", label="coverage (simulation)")
    ax.set_xlabel("oscillation frequency [Hz]")
    ax.set_ylabel("coverage [-]")
    ax.set_ylim(0, 1.05)
    depth = ax.twinx()
    depth.errorbar(f, [number(r, "effective_depth_mean_covered_um") for r in with_f],
                   yerr=[number(r, "effective_depth_mean_covered_um_repeats_std") or 0 for r in with_f],
                   marker="^", color="C3", label="mean covered depth")
    depth.set_ylabel("mean covered depth [um]", color="C3")
    ax.legend(fontsize=7, loc="lower right")


def distributions(ax_cdf, ax_psd, folder, sets):
    for i, r in enumerate(sets):
        tables = folder / "sets" / r["set"]
        cdf = read_csv(tables / "depth_cdf.csv")
        ax_cdf.plot([float(c["effective_depth_um"]) for c in cdf], [float(c["cdf"]) for c in cdf], label=label(r))
        psd = [p for p in read_csv(tables / "depth_psd.csv") if float(p["frequency_per_mm"]) > 0]
        k = [float(p["frequency_per_mm"]) for p in psd]
        positive = [(float(p[c]) if float(p[c]) > 0 else float("nan")) for c in ("spreading_um2_mm", "transverse_um2_mm") for p in psd]
        ax_psd.semilogy(k, positive[: len(psd)], color=f"C{i}", label=label(r))
        ax_psd.semilogy(k, positive[len(psd):], color=f"C{i}", linestyle=":")
    ax_cdf.set_xlabel("effective depth [um]")
    ax_cdf.set_ylabel("CDF (every pixel of every repeat)")
    ax_cdf.legend(fontsize=7)
    ax_psd.set_xlabel("spatial frequency [1/mm]")
    ax_psd.set_ylabel("mean PSD [um^2 mm] (solid spreading, dotted transverse)")


def wavelengths(ax, sets, simulated):
    groups = defaultdict(list)
    for r in sets:
        f, a, w = number(r, "frequency_hz"), number(r, "amplitude_um"), number(r, "wavelength_mm")
        if f and a and w:
            groups[number(r, "traverse_velocity_mm_s")].append((1.0 / (f * a), w))
    for velocity, points in sorted(groups.items(), key=lambda g: g[0] or 0.0):
        x = [p[0] for p in points]
        name = f"{velocity:g} mm/s" if velocity else "experiment"
        ax.plot(x, [p[1] for p in points], "o", label=name)
        if len(points) >= 2:  # through the origin, as xray fit-wavelength
            c_f = sum(p[0] * p[1] for p in points) / sum(p[0] ** 2 for p in points)
            line = [0.0, max(x) * 1.1]
            ax.plot(line, [c_f * v for v in line], "--", label=f"C_f = {c_f:.4g} mm um/s ({name})")
    if simulated:
        shown = [s for s in simulated if s[2] and s[3]]
        ax.plot([s[2] for s in shown], [s[3] for s in shown], "s", mfc="none", label="simulation")
    ax.set_xlabel("1 / (f A) [1 / (Hz um)]")
    ax.set_ylabel("peak wavelength [mm]")
    ax.legend(fontsize=7)


def simulated_points(study):
    """(frequency, coverage, 1/(f A), wavelength, packing on the actual height, mean effective
    depth) of the study's finished oscillation cases."""
    points = []
    for r in read_csv(Path(study) / "summary.csv"):
        f, a = number(r, "frequency_hz"), number(r, "amplitude_um")
        if r.get("state") == "done" and f and number(r, "coverage") is not None:
            points.append((f, number(r, "coverage"), 1.0 / (f * a) if a else None, number(r, "wavelength_mm"),
                           number(r, "packing_fraction_mean"), number(r, "effective_depth_mean_um")))
    return sorted(points)


def packing(ax, sets, simulated, nominal_um):
    with_f = sorted((r for r in sets if number(r, "frequency_hz")), key=lambda r: number(r, "frequency_hz"))
    ax.errorbar([number(r, "frequency_hz") for r in with_f], [number(r, "packing_fraction_mean") for r in with_f],
                yerr=[number(r, "packing_fraction_mean_repeats_std") or 0 for r in with_f], marker="o",
                label="experiment: depth / nominal thickness")
    f = [s[0] for s in simulated]
    ax.plot(f, [s[5] / nominal_um for s in simulated], "s--", mfc="none",
            label=f"simulation: depth / {nominal_um:g} um")
    ax.plot(f, [s[4] for s in simulated], "^:", mfc="none", label="simulation: on its actual height")
    ax.set_xlabel("oscillation frequency [Hz]")
    ax.set_ylabel("packing fraction [-]")
    ax.set_ylim(bottom=0.0)
    ax.legend(fontsize=7)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", type=Path)
    parser.add_argument("--study", type=Path, help="a study folder whose simulated layers go on the same axes")
    parser.add_argument("--study-nominal-um", type=float,
                        help="the simulation's nominal thickness (default: the sets' nominal_thickness_um)")
    parser.add_argument("--output", type=Path, help="the figure's file (default: SET_FOLDER/xray_set.png)")
    a = parser.parse_args()
    sets = read_csv(a.folder / "summary.csv")
    if not sets:
        raise SystemExit(f"{a.folder}: no sets in summary.csv")
    simulated = simulated_points(a.study) if a.study else []
    fig, axes = plt.subplots(3 if simulated else 2, 2, figsize=(12, 12 if simulated else 8), constrained_layout=True)
    against_frequency(axes[0][0], sets, simulated)
    distributions(axes[0][1], axes[1][0], a.folder, sets)
    wavelengths(axes[1][1], sets, simulated)
    if simulated:
        packing(axes[2][0], sets, simulated, a.study_nominal_um or number(sets[0], "nominal_thickness_um"))
        axes[2][1].set_visible(False)
    fig.suptitle(f"{a.folder.name}: {len(sets)} parameter sets")
    out = a.output or a.folder / "xray_set.png"
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()

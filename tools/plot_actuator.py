#!/usr/bin/env python3
"""Line plots of an output folder of `spreadsim actuator`:
  force  FOLDER   force_vs_frequency.csv + spring_sets.json -> force_vs_frequency.png
  reach  FOLDER   reach.csv + reach.json [+ reach_vs_measured.csv] -> reach.png
  sample FOLDER   trace.csv + sampling.json -> sampling.png
  fit    FOLDER   fit.csv + fit.json -> fit.png
  batch  FOLDER   validation_table.csv -> validation.png
Usage: python3 tools/plot_actuator.py MODE FOLDER    (needs Debian's python3-matplotlib)"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def table(path):
    """Columns by name; numeric where every cell is a number (an empty cell is NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {}
    for key in rows[0] if rows else []:
        cells = [r[key] for r in rows]
        try:
            columns[key] = [float(c) if c else math.nan for c in cells]
        except ValueError:
            columns[key] = cells
    return columns


def finish(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def log_axes(axis, xlabel, ylabel, title, **legend):
    axis.set_yscale("log")
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    axis.set_title(title)
    axis.legend(fontsize=8, **legend)
    axis.grid(True, which="both", alpha=0.3)


def limit_lines(axis, design):
    for key, style in (("continuous_force_n", "--"), ("intermittent_force_n", ":")):
        label = f"{key.split('_')[0]} limit {design[key]:g} N"
        axis.axhline(design[key], color="black", ls=style, lw=1, label=label)


def plot_force(folder):
    design = json.loads((folder / "spring_sets.json").read_text())
    data = table(folder / "force_vs_frequency.csv")
    fig, axis = plt.subplots(figsize=(8, 5))
    for s in design["spring_sets"]:
        label = f"{s['name']}: {s['description']} ({s['natural_frequency_hz']:.0f} Hz)"
        axis.plot(data["frequency_hz"], data["force_n_" + s["name"]], label=label)
    limit_lines(axis, design)
    log_axes(axis, "frequency [Hz]", "force amplitude [N]",
             f"Force to oscillate at {design['amplitude_um']:g} um per spring set "
             f"(m = {design['moving_mass_g']:g} g)")
    finish(fig, folder / "force_vs_frequency.png")


def plot_reach(folder):
    design = json.loads((folder / "reach.json").read_text())
    data = table(folder / "reach.csv")
    fig, axis = plt.subplots(figsize=(10.5, 5))
    for s in design["spring_sets"]:
        axis.plot(data["frequency_hz"], data["reach_continuous_um_" + s["name"]], lw=0.8, alpha=0.6,
                  label=f"{s['name']}: {s['description']}")
    axis.plot(data["frequency_hz"], data["best_continuous_um"], color="black",
              label=f"best set, {design['continuous_force_n']:g} N")
    axis.plot(data["frequency_hz"], data["best_intermittent_um"], color="black", ls=":",
              label=f"best set, {design['intermittent_force_n']:g} N")
    measured = folder / "reach_vs_measured.csv"
    if measured.exists():
        m = table(measured)
        axis.plot(m["f_real_hz"], m["a_real_um"], "o", color="#d62728", label="measured (camera)")
        axis.plot(m["f_target_hz"], m["a_target_um"], "x", color="grey", label="target")
    log_axes(axis, "frequency [Hz]", "amplitude [um]", "Largest amplitude within the voice-coil limits",
             loc="upper left", bbox_to_anchor=(1.01, 1.0))
    finish(fig, folder / "reach.png")


def plot_sample(folder):
    s = json.loads((folder / "sampling.json").read_text())
    samples = table(folder / "trace.csv")
    t, x = samples["time_s"], samples["position_um"]
    fine = [t[-1] * i / 2000 for i in range(2001)]
    sine = [s["amplitude_um"] * math.sin(2 * math.pi * s["frequency_hz"] * u + s["phase_rad"]) for u in fine]
    fig, axis = plt.subplots(figsize=(8, 4.5))
    ms = [1e3 * u for u in t]
    axis.plot([1e3 * u for u in fine], sine, color="grey", label="sine")
    axis.step(ms, x, where="post", color="#3b528b", label="zero-order hold")
    axis.plot(ms, x, "--", color="#21918c", lw=1, label="linear interpolation")
    axis.plot(ms, x, "o", color="black", ms=4, label=f"samples at {s['rate_sa_s']:g} Sa/s")
    axis.set_xlabel("time [ms]")
    axis.set_ylabel("position [um]")
    axis.set_title(f"{s['frequency_hz']:g} Hz, {s['samples_per_period']:.3g} samples per period: worst error "
                   f"hold {s['zero_order_hold_worst_um']:.3g} um, linear {s['linear_interpolation_worst_um']:.3g} um",
                   fontsize=10)
    axis.legend(fontsize=8, loc="upper right")
    finish(fig, folder / "sampling.png")


def plot_fit(folder):
    f = json.loads((folder / "fit.json").read_text())
    data = table(folder / "fit.csv")
    ms = [1e3 * u for u in data["time_s"]]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True, height_ratios=[3, 1])
    top.plot(ms, data["position_um"], ".", color="black", ms=3, label="encoder")
    top.plot(ms, data["fit_um"], color="#d62728", lw=1, label="fitted sine")
    top.set_ylabel("position [um]")
    top.set_title(f"f = {f['frequency_hz']:.4g} Hz, A = {f['amplitude_um']:.3g} um, "
                  f"residual RMS {f['residual_rms_um']:.2g} um", fontsize=10)
    top.legend(fontsize=8, loc="upper right")
    bottom.plot(ms, data["residual_um"], ".", color="#3b528b", ms=3)
    bottom.set_xlabel("time [ms]")
    bottom.set_ylabel("residual [um]")
    finish(fig, folder / "fit.png")


def plot_batch(folder):
    data = table(folder / "validation_table.csv")
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    left.plot(data["f_fit_hz"], data["err_f_pct"], "o", color="#3b528b")
    left.set_xlabel("fitted frequency [Hz]")
    left.set_ylabel("frequency error vs target [%]")
    right.plot(data["f_fit_hz"], data["a_fit_um"], "o", color="#d62728", label="fitted")
    right.plot(data["f_target_hz"], data["a_target_um"], "x", color="grey", label="target")
    right.set_xlabel("fitted frequency [Hz]")
    right.set_ylabel("amplitude [um]")
    right.legend(fontsize=8)
    fig.suptitle("Sine fits of encoder traces against their targets")
    finish(fig, folder / "validation.png")


MODES = {"force": plot_force, "reach": plot_reach, "sample": plot_sample, "fit": plot_fit, "batch": plot_batch}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in MODES:
        sys.exit(__doc__)
    MODES[sys.argv[1]](Path(sys.argv[2]))

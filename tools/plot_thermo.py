#!/usr/bin/env python3
"""The time series of a run folder (thermo.csv, written by `spreadsim run`): kinetic energy,
particles and contacts, and the force on each body (tool, piston, bed) over time, with the stages
shaded. Writes thermo.png into the folder.
Usage: python3 tools/plot_thermo.py RUN    (needs Debian's python3-matplotlib)"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGE_COLOURS = {"settle": "#f0f0f0", "lift": "#e0ecf4", "spread": "#fde0c5", "relax": "#e5f5e0"}


def read_thermo(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return rows


def body_names(header):
    return [name[: -len("_fx_n")] for name in header if name.endswith("_fx_n")]


def shade_stages(axis, time_ms, stages):
    start = 0
    for k in range(1, len(stages) + 1):
        if k == len(stages) or stages[k] != stages[start]:
            axis.axvspan(time_ms[start], time_ms[k - 1], color=STAGE_COLOURS.get(stages[start], "white"), lw=0)
            start = k


def main(folder):
    folder = Path(folder)
    rows = read_thermo(folder / "thermo.csv")
    time_ms = [1e3 * float(r["time_s"]) for r in rows]
    stages = [r["stage"] for r in rows]
    bodies = body_names(rows[0].keys())
    fig, axes = plt.subplots(2 + len(bodies), 1, figsize=(9, 2.2 * (2 + len(bodies))), sharex=True)
    energy, counts = axes[0], axes[1]
    for axis in axes:
        shade_stages(axis, time_ms, stages)
    energy.semilogy(time_ms, [max(float(r["kinetic_energy_j"]), 1e-30) for r in rows], label="translation")
    energy.semilogy(time_ms, [max(float(r["rotational_energy_j"]), 1e-30) for r in rows], label="rotation")
    energy.set_ylabel("kinetic energy [J]")
    energy.legend(loc="upper right", fontsize=8)
    counts.plot(time_ms, [int(r["particles"]) for r in rows], label="particles")
    counts.plot(time_ms, [int(r["contacts"]) for r in rows], label="contacts")
    counts.set_ylabel("count")
    counts.legend(loc="upper right", fontsize=8)
    for axis, body in zip(axes[2:], bodies):
        for component in ("x", "y", "z"):
            axis.plot(time_ms, [1e3 * float(r[f"{body}_f{component}_n"]) for r in rows], label=f"F{component}", lw=0.8)
        axis.set_ylabel(f"{body} load [mN]")
        axis.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time [ms]  (shaded: " + ", ".join(s for s in STAGE_COLOURS if s in stages) + ")")
    fig.suptitle(f"{folder.name}: thermo.csv")
    fig.tight_layout()
    fig.savefig(folder / "thermo.png", dpi=110)
    print(folder / "thermo.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

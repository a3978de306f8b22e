#!/usr/bin/env python3
"""The study's figure from a study folder's summary.csv: mean packing fraction against the
equivalent rpm, one line per kinematic, one panel per cohesion case (surface energy and
substrate factor, where the study varies them). Writes FOLDER/study.png, or --output PNG.
Usage: python3 tools/plot_study.py FOLDER [--output PNG]    (needs Debian's python3-matplotlib)"""
import argparse
import csv
import json
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANEL_KEYS = ("material.surface_energy_j_m2", "substrate.surface_energy_factor")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", type=Path)
    parser.add_argument("--output", type=Path, help="the figure's file (default: FOLDER/study.png)")
    a = parser.parse_args()
    folder = a.folder
    with open(folder / "summary.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["state"] == "done" and r["packing_fraction_mean"]]
    if not rows:
        sys.exit(f"{folder}: no finished case in summary.csv")
    panels = defaultdict(lambda: defaultdict(list))
    for r in rows:
        panel = tuple(f"{k.split('.')[-1]} = {r[k]}" for k in PANEL_KEYS if k in r)
        kinematic = r.get("kinematics.type", "case")
        panels[panel][kinematic].append((float(r["equivalent_rpm"] or 0.0), float(r["packing_fraction_mean"])))
    summary_json = folder / "summary.json"
    study_name = json.loads(summary_json.read_text()).get("study", folder.name) if summary_json.exists() else folder.name
    count = len(panels)
    columns = 2 if count > 1 else 1
    rows_n = (count + columns - 1) // columns
    fig, axes = plt.subplots(rows_n, columns, figsize=(6 * columns, 3.6 * rows_n), squeeze=False, constrained_layout=True)
    axes = [ax for row in axes for ax in row]
    for ax, (panel, lines) in zip(axes, sorted(panels.items())):
        for kinematic, points in sorted(lines.items()):
            points.sort()
            if kinematic == "none":
                ax.axhline(points[0][1], color="0.4", linestyle="--", label="none")
            else:
                ax.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=kinematic.replace("_", " "))
        ax.set_title(", ".join(panel) or study_name, fontsize=9)
        ax.set_xlabel("equivalent rotational velocity [rpm]")
        ax.set_ylabel("mean packing fraction")
        ax.set_ylim(bottom=0.0)
        ax.legend(fontsize=8)
    for ax in axes[count:]:
        ax.set_visible(False)
    out = a.output or folder / "study.png"
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()

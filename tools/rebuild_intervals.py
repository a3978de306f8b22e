#!/usr/bin/env python3
"""How often a run's neighbour list was rebuilt: steps per rebuild in windows of simulated time,
from the run's thermo.csv (its time_s and neighbour_builds columns) and its time step.

usage: python3 tools/rebuild_intervals.py [--window-s 0.05] RUN_FOLDER [RUN_FOLDER ...]

A folder of a finished or unfinished run (a study's cases/case_NNNN or case_NNNN.partial). Prints
per run one line: the window's end time and the mean steps between rebuilds in it."""
import argparse
import csv
import sys
import tomllib
from pathlib import Path


def time_step_s(run):
    """The resolved time step of the run, from the scenario.toml it wrote."""
    with open(run / "scenario.toml", "rb") as f:
        scenario = tomllib.load(f)
    return float(scenario["simulation"]["time_step_s"])


def intervals(run, window_s):
    """(window end [s], steps per rebuild) for consecutive windows of thermo.csv's rows."""
    dt = time_step_s(run)
    with open(run / "thermo.csv", newline="") as f:
        rows = [(float(r["time_s"]), int(r["neighbour_builds"])) for r in csv.DictReader(f)]
    out, start = [], None
    for t, builds in rows:
        if start is None:
            start = (t, builds)
        elif t - start[0] >= window_s * (1 - 1e-9):
            if builds > start[1]:
                out.append((t, (t - start[0]) / dt / (builds - start[1])))
            start = (t, builds)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--window-s", type=float, default=0.05)
    args = parser.parse_args()
    for run in args.runs:
        for name in ("scenario.toml", "thermo.csv"):
            if not (run / name).is_file():
                sys.exit(f"{run}: no {name} (a run folder holds both)")
        cells = " ".join(f"{t:.2f}:{steps:.0f}" for t, steps in intervals(run, args.window_s))
        print(f"{run.name}: {cells}")


if __name__ == "__main__":
    main()

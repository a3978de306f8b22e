#!/usr/bin/env python3
"""A synthetic X-ray image set from a study's simulated layers: for each finished case of
STUDY_FOLDER (its summary.csv and cases/<case>/final.csv), REPEATS noisy image triples by
`spreadsim xray simulate` (one seed each), and the manifest.csv that `spreadsim xray analyze-set`
reads, with the case's frequency, amplitude and traverse velocity. The conversion options after
`--` go to xray simulate (default --energy-kev 30); analyze the set with the same ones. Cases that
differ only in keys the manifest has no column for (cohesion, seed) fall into one parameter set:
give such studies a set each.
Usage: python3 tools/synthetic_xray_set.py STUDY_FOLDER --out DIR --window-mm X0,X1,Y0,Y1
       [--periodic-width-mm W] [--pixel-um UM] [--repeats N] [--nominal-thickness-um UM]
       [--spreadsim BINARY] [-- CONVERSION OPTIONS]"""
import argparse
import csv
import subprocess
import sys
from pathlib import Path


def finished_cases(study):
    if not (study / "summary.csv").exists():
        sys.exit(f"{study}: no summary.csv (a study writes it once its cases have run)")
    with open(study / "summary.csv", newline="") as f:
        return [r for r in csv.DictReader(f) if r.get("state") == "done"]


def main():
    argv = sys.argv[1:]
    conversion = ["--energy-kev", "30"]
    if "--" in argv:
        conversion = argv[argv.index("--") + 1:]
        argv = argv[: argv.index("--")]
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--window-mm", required=True)
    parser.add_argument("--periodic-width-mm")
    parser.add_argument("--pixel-um", default="10")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--nominal-thickness-um", default="100")
    parser.add_argument("--spreadsim", default="spreadsim")
    a = parser.parse_args(argv)
    cases = finished_cases(a.study)
    if not cases:
        sys.exit(f"{a.study}: no finished case in summary.csv")
    if a.out.exists():
        sys.exit(f"{a.out}: exists; give a new folder")
    a.out.mkdir(parents=True)
    rows, seed = [], 0
    for case in cases:
        state = a.study / "cases" / case["case"] / "final.csv"
        for repeat in range(1, a.repeats + 1):
            seed += 1
            name = f"{case['case']}_r{repeat}"
            command = [a.spreadsim, "xray", "simulate", str(state), "--window-mm", a.window_mm,
                       "--pixel-um", a.pixel_um, "--photon-noise", "--seed", str(seed),
                       "--out", str(a.out / name)] + conversion
            if a.periodic_width_mm:
                command += ["--periodic-width-mm", a.periodic_width_mm]
            done = subprocess.run(command, capture_output=True, text=True)
            if done.returncode != 0:
                sys.exit(f"{' '.join(command)}\n{done.stderr}")
            rows.append({"powder": f"{name}/powder.tif", "bare": f"{name}/bare.tif", "dark": f"{name}/dark.tif",
                         "frequency_hz": case.get("frequency_hz", ""), "amplitude_um": case.get("amplitude_um", ""),
                         "traverse_velocity_mm_s": case.get("traverse_velocity_mm_s", ""),
                         "nominal_thickness_um": a.nominal_thickness_um, "repeat": f"{case['case']}_r{repeat}"})
    with open(a.out / "manifest.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(a.out / "manifest.csv")


if __name__ == "__main__":
    main()

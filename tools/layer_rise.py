#!/usr/bin/env python3
"""Where a layer's height above the gap comes from: for the particles of a spreading run's layer
(the analysis window, centres below the layer top), their tops in the frames when the roller's
lowest line had just passed them, half a millimetre and a millimetre later, and at the end.

usage: python3 tools/layer_rise.py RUN_FOLDER [RUN_FOLDER ...]

A run needs frames (output.frames_every_s) and its thermo.csv (where the tool was). Prints, per
run: the gap, the share of the layer's particles whose top stands above it at the end, and for
those more than 10 um above it their mean top at each of those moments, so that a rise after
the roller has passed shows apart from particles that passed under it already high."""
import json
import sys
from pathlib import Path

import numpy as np


def frames_of(run):
    """(time, file) of each particle frame, from particles.pvd."""
    import xml.etree.ElementTree as ET
    root = ET.parse(run / "particles.pvd").getroot()
    return [(float(d.get("timestep")), run / d.get("file")) for d in root.iter("DataSet")]


def read_frame(file):
    """id -> top height (centre z + radius) of every particle in a VTK XML frame."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(file))
    reader.Update()
    out = reader.GetOutput()
    z = vtk_to_numpy(out.GetPoints().GetData())[:, 2].astype(float)
    radius = vtk_to_numpy(out.GetPointData().GetArray("radius")).astype(float)
    ids = vtk_to_numpy(out.GetPointData().GetArray("id"))
    return dict(zip(ids.tolist(), (z + radius).tolist()))


def tool_x(run):
    """The tool's reference x (its axis: a roller's lowest line) as a function of time."""
    table = np.genfromtxt(run / "thermo.csv", delimiter=",", names=True, dtype=None, encoding=None)
    return lambda t: np.interp(t, table["time_s"], table["tool_x_m"])


def rise(run):
    scenario = json.loads((run / "metrics.json").read_text())["scenario"]
    gap = scenario["geometry"]["gap_um"] * 1e-6
    window = scenario["analysis"]
    x0 = window["window_start_mm"] * 1e-3
    x1 = x0 + window["window_length_mm"] * 1e-3
    top_limit = window["layer_top_um"] * 1e-6
    final = np.genfromtxt(run / "final.csv", delimiter=",", names=True)
    tops = final["z"] + 0.5 * final["diameter"]
    layer = (final["x"] >= x0) & (final["x"] < x1) & (final["z"] <= top_limit)
    ids, xs, ends = final["id"][layer].astype(int), final["x"][layer], tops[layer]
    frames = frames_of(run)
    times = np.array([t for t, _ in frames])
    x_at = tool_x(run)
    # The first frame with the roller's lowest line this far past the particle (frames are 0.25 mm
    # of travel apart at 25 mm/s and 10 ms).
    moments = {"just past": 0.0, "0.5 mm past": 0.5e-3, "1 mm past": 1e-3}
    wanted = {}  # frame index -> [(row, moment)]
    for row, x in enumerate(xs):
        for name, behind in moments.items():
            k = int(np.searchsorted(x_at(times) - x, behind))  # first frame the tool is past
            if k < len(frames):
                wanted.setdefault(k, []).append((row, name))
    seen = {name: np.full(len(ids), np.nan) for name in moments}
    for k, rows in sorted(wanted.items()):
        frame = read_frame(frames[k][1])
        for row, name in rows:
            seen[name][row] = frame.get(int(ids[row]), np.nan)
    high = ends > gap + 10e-6
    print(f"{run}: gap {gap * 1e6:.0f} um, {len(ids)} particles in the layer, "
          f"{np.mean(ends > gap):.3f} of them with their top above the gap at the end, "
          f"{high.sum()} more than 10 um above it")
    for name in moments:
        print(f"  mean top with the roller's lowest line {name + ':':12s} those {high.sum()} "
              f"{np.nanmean(seen[name][high]) * 1e6:6.1f} um, the layer's {np.nanmean(seen[name]) * 1e6:5.1f} um")
    print(f"  mean top at the end:{'':23s} those {high.sum()} {np.mean(ends[high]) * 1e6:6.1f} um, "
          f"the layer's {np.mean(ends) * 1e6:5.1f} um")


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(argv) == 2 else 2)
    for run in argv[1:]:
        rise(Path(run))


if __name__ == "__main__":
    main(sys.argv)

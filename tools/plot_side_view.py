#!/usr/bin/env python3
"""Side views (x-z) of a spreading run's frames: particles as circles coloured by their speed,
the bed, piston and tool as outlines. Reads RUN/particles.pvd, each surface's .pvd and the .vtp
files they list; writes RUN/side_view.png with one panel per requested time (default: four
frames spread over the run).
Usage: python3 tools/plot_side_view.py RUN [TIME_S ...]    (needs Debian's python3-matplotlib)"""
import re
import struct
import sys
import zlib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


TYPES = {"Float32": "f", "Float64": "d", "Int8": "b", "UInt8": "B", "Int16": "h", "UInt16": "H",
         "Int32": "i", "UInt32": "I", "Int64": "q", "UInt64": "Q"}


def appended_values(data, offset, kind, header64, compressed):
    """The values of one appended array: zlib blocks after a block header, or raw bytes."""
    word = "Q" if header64 else "I"
    size = struct.calcsize(word)
    at = offset
    if compressed:
        blocks, _, _ = struct.unpack_from("<3" + word, data, at)
        at += 3 * size
        packed = struct.unpack_from(f"<{blocks}{word}", data, at)
        at += blocks * size
        raw = b""
        for length in packed:
            raw += zlib.decompress(data[at:at + length])
            at += length
    else:
        (length,) = struct.unpack_from("<" + word, data, at)
        raw = data[at + size:at + size + length]
    code = TYPES[kind]
    return list(struct.unpack(f"<{len(raw) // struct.calcsize(code)}{code}", raw))


def data_arrays(path):
    """Name -> list of numbers of every DataArray of a .vtp written by spreadsim (compressed
    binary, or the ASCII of earlier versions)."""
    data = Path(path).read_bytes()
    marker = data.find(b"<AppendedData")
    head = data[:marker if marker >= 0 else len(data)].decode("latin-1")
    start = data.find(b"_", marker) + 1 if marker >= 0 else -1
    header64 = 'header_type="UInt64"' in head
    compressed = "vtkZLibDataCompressor" in head
    arrays = {}
    for tag in re.finditer(r"<DataArray([^>]*?)(/?)>", head):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', tag.group(1)))
        if attrs.get("format") == "appended":
            arrays[attrs["Name"]] = appended_values(data, start + int(attrs["offset"]), attrs["type"], header64,
                                                    compressed)
        else:
            body = head[tag.end():head.index("</DataArray>", tag.end())]
            arrays[attrs["Name"]] = [float(v) for v in body.split()]
    if "radius" in arrays:
        arrays["diameter"] = [2.0 * r for r in arrays["radius"]]
    return arrays


def frames_of(run):
    """(time, part, file) of every frame: particles.pvd is part 0, each surface's .pvd a part
    after it (or the single frames.pvd of earlier versions)."""
    if (run / "frames.pvd").exists() and not (run / "particles.pvd").exists():
        pvd = (run / "frames.pvd").read_text()
        return [(float(t), int(p), run / f)
                for t, p, f in re.findall(r'timestep="([^"]+)" part="(\d+)" file="([^"]+)"', pvd)]
    series = [run / "particles.pvd"] + sorted(p for p in run.glob("*.pvd") if p.name != "particles.pvd")
    return [(float(t), part, run / f)
            for part, pvd in enumerate(series)
            for t, f in re.findall(r'timestep="([^"]+)" file="([^"]+)"', pvd.read_text())]


def draw(ax, parts, time):
    """Draws one frame; returns the particles' collection (for the colour bar)."""
    particles = None
    for part, path in sorted(parts.items()):
        arrays = data_arrays(path)
        xyz = arrays["position"]
        if part == 0:
            d = arrays["diameter"]
            v = arrays["velocity"]
            speed = [sum(v[3 * i + k] ** 2 for k in range(3)) ** 0.5 for i in range(len(d))]
            circles = [Circle((1e3 * xyz[3 * i], 1e3 * xyz[3 * i + 2]), 0.5e3 * d[i]) for i in range(len(d))]
            patches = PatchCollection(circles, cmap="viridis", linewidths=0)
            patches.set_array(speed)
            patches.set_clim(0.0, 0.05)
            ax.add_collection(patches)
            particles = patches
        else:
            points = [(1e3 * xyz[3 * i], 1e3 * xyz[3 * i + 2]) for i in range(len(xyz) // 3)]
            tri = [int(c) for c in arrays["connectivity"]]
            edges = [(points[tri[k]], points[tri[k + (1 if j < 2 else -2)]])
                     for k0 in range(0, len(tri), 3) for j, k in enumerate(range(k0, k0 + 3))]
            ax.add_collection(LineCollection(edges, colors="0.3", linewidths=0.6))
    ax.set_title(f"t = {1e3 * time:.0f} ms", fontsize=9)
    ax.set_aspect("equal")
    return particles


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = Path(sys.argv[1])
    frames = frames_of(run)
    times = sorted({t for t, _, _ in frames})
    wanted = [float(a) for a in sys.argv[2:]] or [times[int(k * (len(times) - 1) / 3)] for k in range(4)]
    rows = (len(wanted) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(12, 3.0 * rows), squeeze=False, constrained_layout=True)
    axes = [ax for row in axes for ax in row]
    for ax in axes[len(wanted):]:
        ax.set_visible(False)
    chosen = [min(times, key=lambda t: abs(t - want)) for want in wanted]
    # The view: every particle of the chosen frames, with room for the tool behind them.
    xs, zs = [], []
    for time in chosen:
        xyz = data_arrays(next(f for t, p, f in frames if t == time and p == 0))["position"]
        xs += xyz[0::3]
        zs += xyz[2::3]
    for ax, time in zip(axes, chosen):
        particles = draw(ax, {p: f for t, p, f in frames if t == time}, time)
        ax.set_xlim(1e3 * min(xs) - 3.0, 1e3 * max(xs) + 0.3)
        ax.set_ylim(1e3 * min(zs) - 0.3, 1e3 * max(zs) + 1.0)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
    fig.colorbar(particles, ax=axes[:len(chosen)], shrink=0.7, label="particle speed [m/s]")
    fig.savefig(run / "side_view.png", dpi=150)
    print(run / "side_view.png")


if __name__ == "__main__":
    main()

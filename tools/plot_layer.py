#!/usr/bin/env python3
"""Line plots of a layer analysis folder written by `spreadsim analyze` or `spreadsim xray analyze`:
the CDF of the effective depth and its power spectral density, total and in the spreading and
transverse sectors. Reads depth_cdf.csv, depth_psd.csv and layer.json (xray.json where there is no
layer.json); writes layer_plots.png.
Usage: python3 tools/plot_layer.py FOLDER    (needs Debian's python3-matplotlib)"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def metrics_of(folder):
    """The numbers of the folder: both reports share the keys plotted here."""
    for name in ("layer.json", "xray.json"):
        if (folder / name).exists():
            return json.loads((folder / name).read_text())
    sys.exit(f"{folder}: neither layer.json nor xray.json")


def main(folder):
    folder = Path(folder)
    metrics = metrics_of(folder)
    cdf = columns(folder / "depth_cdf.csv")
    psd = columns(folder / "depth_psd.csv")
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    left.plot(cdf["effective_depth_um"], cdf["cdf"], color="#3b528b")
    left.axvline(metrics["coverage_threshold_um"], color="grey", ls=":", label="coverage threshold")
    left.set_xlabel("effective depth [um]")
    left.set_ylabel("cumulative share of pixels")
    left.set_title(f"CDF (coverage {metrics['coverage']:.3f})")
    left.legend(loc="lower right")
    f = psd["frequency_per_mm"][1:]
    for key, label, colour in (("total_um2_mm", "total", "black"),
                               ("spreading_um2_mm", "spreading (x)", "#21918c"),
                               ("transverse_um2_mm", "transverse (y)", "#fde725")):
        right.plot(f, psd[key][1:], label=label, color=colour)
    lo, hi = metrics["psd_band_per_mm"]
    right.axvspan(lo, hi, color="#eeeeee", zorder=0, label="peak search band")
    right.set_xscale("log")
    right.set_xlabel("spatial frequency [1/mm]")
    right.set_ylabel("PSD [um^2 mm]")
    peaks = [metrics.get(f"psd_peak_wavelength_mm_{d}") for d in ("spreading", "transverse")]
    text = ", ".join(f"{d} {p:.3g} mm" for d, p in zip(("spreading", "transverse"), peaks)
                     if p is not None and math.isfinite(p))
    right.set_title("PSD of effective depth" + (f"\npeak wavelength: {text}" if text else ""),
                    fontsize=10)
    right.legend()
    fig.tight_layout()
    fig.savefig(folder / "layer_plots.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

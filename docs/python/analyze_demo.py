#!/usr/bin/env python3
"""The spreading demo's layer, analysed and plotted from Python with `import spreadsim`.

Usage: python3 docs/python/analyze_demo.py [RUN_FOLDER] [--out PNG]
RUN_FOLDER: a finished spreading run (default runs/spreading_demo, which `spreadsim run` makes).
Measures the layer again from the final state's arrays with the run's own settings (so the
numbers are the run's), prints them and writes RUN_FOLDER/python_analysis.png: the effective-depth
map, its CDF and directional PSD, and the kinetic energy over the run."""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import spreadsim  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", nargs="?", type=Path, default=Path("runs/spreading_demo"))
    parser.add_argument("--out", type=Path)
    a = parser.parse_args()
    run = spreadsim.Run(a.run)
    metrics = run.metrics
    # The layer again, as the run's own analysis judged it: the particles up to the layer top,
    # in the run's window, with its pixel, bin and statistics settings (all in metrics.json).
    state = run.final_state
    below_top = state["position"][:, 2] <= run.scenario["analysis"]["layer_top_um"] * 1e-6
    layer = spreadsim.analyze({"position": state["position"][below_top], "radius": state["radius"][below_top]},
                              window_mm=metrics["window_mm"], substrate_z_mm=metrics["substrate_z_mm"],
                              periodic_width_mm=metrics["periodic_width_mm"], pixel_um=metrics["pixel_um"][0],
                              bin_um=metrics["bin_size_um"][0], voxel_um=metrics["voxel_um"],
                              coverage_threshold_um=metrics["coverage_threshold_um"],
                              sector_deg=metrics["psd_sector_half_angle_deg"],
                              band_per_mm=metrics["psd_band_per_mm"], hann=metrics["psd_hann_window"])
    m = layer["metrics"]
    for key in ("particles", "packing_fraction_mean", "mean_layer_height_um", "coverage",
                "effective_depth_mean_um", "psd_peak_wavelength_mm_total"):
        print(f"{key}: {m[key]}")
    x0, x1, y0, y1 = metrics["window_mm"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), constrained_layout=True)
    image = axes[0][0].imshow(layer["effective_depth_um"], origin="lower", extent=(x0, x1, y0, y1), aspect="auto")
    fig.colorbar(image, ax=axes[0][0], label="effective depth [um]")
    axes[0][0].set(xlabel="x (spreading) [mm]", ylabel="y [mm]", title=f"coverage {m['coverage']:.3f}")
    axes[0][1].plot(layer["cdf"]["effective_depth_um"], layer["cdf"]["cdf"])
    axes[0][1].set(xlabel="effective depth [um]", ylabel="CDF", title="depth distribution")
    psd = layer["psd"]
    for name in ("total", "spreading", "transverse"):
        axes[1][0].semilogy(psd["frequency_per_mm"][1:], psd[f"{name}_um2_mm"][1:], label=name)
    axes[1][0].set(xlabel="spatial frequency [1/mm]", ylabel="PSD [um^2 mm]", title="directional PSD")
    axes[1][0].legend()
    thermo = run.thermo
    axes[1][1].semilogy(thermo["time_s"], thermo["kinetic_energy_j"])
    axes[1][1].set(xlabel="time [s]", ylabel="kinetic energy [J]", title="the run")
    out = a.out or a.run / "python_analysis.png"
    fig.suptitle(f"{a.run}: packing fraction {m['packing_fraction_mean']:.3f}")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()

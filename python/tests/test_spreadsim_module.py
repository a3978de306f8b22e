"""`import spreadsim` against the spreadsim command on the same inputs: the same checks, runs,
metrics, states, studies, fits and error messages."""
import csv
import json
import os
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import spreadsim

BINARY = os.environ.get("SPREADSIM_BINARY", "spreadsim")
SOURCE = Path(os.environ.get("SPREADSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DROP_DEMO = SOURCE / "scenarios" / "drop_demo" / "drop_demo.toml"
# What differs between two identical runs.
TIMINGS = {"wall_time_s", "particle_steps_per_s", "stage_wall_time_s"}


def cli(*arguments):
    done = subprocess.run([BINARY, *map(str, arguments)], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def write_tiny(folder, duration_s="2e-4", restitution="0.5"):
    """Two particles falling onto a floor in a 1 mm box: milliseconds per run."""
    (folder / "particles.csv").write_text(
        "id,x,y,z,diameter\n1,0.5e-3,0.5e-3,0.1e-3,30e-6\n2,0.3e-3,0.5e-3,0.2e-3,30e-6\n")
    scenario = folder / "tiny.toml"
    scenario.write_text(
        "[domain]\nmin_m = [0.0, 0.0, 0.0]\nmax_m = [1e-3, 1e-3, 1e-3]\n"
        f"[simulation]\nduration_s = {duration_s}\n[particles]\nfile = \"particles.csv\"\n"
        f"[material]\nrestitution = {restitution}\n"
        "[[walls]]\ntype = \"plane\"\npoint_m = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n")
    return scenario


def without_timings(metrics):
    return {k: v for k, v in metrics.items() if k not in TIMINGS}


def test_check_says_what_the_cli_says(tmp_path):
    scenario = write_tiny(tmp_path)
    check = spreadsim.Scenario.load(scenario, set={"simulation.duration_s": 3e-4}).check()
    status, out, _ = cli("run", "--check", scenario, "--set", "simulation.duration_s=3e-4")
    assert status == 0
    assert out.startswith(f"{check['name']}: {check['kind']} run of {check['particles']} particles, "
                          f"0.0003 s simulated in {check['steps']} steps")
    assert (check["kind"], check["particles"], check["simulated_s"]) == ("explicit", 2, 3e-4)


def test_a_run_from_python_is_the_cli_run(tmp_path):
    scenario = write_tiny(tmp_path)
    lines = []
    run = spreadsim.run(spreadsim.Scenario.load(scenario), out=tmp_path / "py", threads=1,
                        progress=lines.append)
    status, _, err = cli("run", scenario, "--out", tmp_path / "cli", "--threads", "1")
    assert status == 0, err
    assert run.finished and isinstance(run, spreadsim.Run)
    assert lines and lines[0].startswith("spreadsim run: ")
    cli_run = spreadsim.Run(tmp_path / "cli")
    assert without_timings(run.metrics) == without_timings(cli_run.metrics)
    state = run.final_state
    assert state["id"].dtype == np.int64 and state["id"].shape == (2,)
    assert state["position"].shape == (2, 3) and state["position"].dtype == np.float64
    assert state["velocity"].shape == (2, 3) and state["angular_velocity"].shape == (2, 3)
    # The arrays are the CLI's final.csv, in SI units (radius = diameter / 2).
    with open(tmp_path / "cli" / "final.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["id"]) for r in rows] == state["id"].tolist()
    np.testing.assert_array_equal(state["position"], [[float(r[k]) for k in "xyz"] for r in rows])
    np.testing.assert_array_equal(state["radius"], [0.5 * float(r["diameter"]) for r in rows])
    thermo = run.thermo
    np.testing.assert_array_equal(thermo["kinetic_energy_j"], cli_run.thermo["kinetic_energy_j"])
    assert thermo["time_s"][-1] == pytest.approx(run.metrics["simulated_time_s"], rel=1e-8)
    assert 2e-4 <= thermo["time_s"][-1] < 2e-4 + run.metrics["time_step_s"] * (1 + 1e-9)
    assert run.scenario["material"]["restitution"] == 0.5
    assert "restitution = 0.5" in run.scenario_toml


def test_set_takes_python_values_as_toml(tmp_path):
    scenario = spreadsim.Scenario.load(
        write_tiny(tmp_path),
        set={"simulation.duration_s": 1e-4, "output.frames_every_s": 5e-5, "domain.max_m": [1e-3, 1e-3, 2e-3],
             "walls.0.type": "plane", "simulation.time_step_s": np.float64(1e-7)},
        unset=["material.restitution"])
    text = scenario.to_toml()
    assert "duration_s = 0.0001" in text and "max_m = [ 0.001, 0.001, 0.002 ]" in text
    assert "restitution" not in text
    assert scenario.check()["steps"] == 1000


def test_the_run_releases_the_interpreter(tmp_path):
    """A Python thread goes on while the run computes: it stamps the time through the middle of
    the run, which it could not do if the run held the interpreter's lock."""
    stamps, done = [], threading.Event()

    def stamp():
        while not done.is_set():
            stamps.append(time.monotonic())
            time.sleep(1e-3)

    stamper = threading.Thread(target=stamp)
    stamper.start()
    start = time.monotonic()
    try:
        spreadsim.run(spreadsim.Scenario.load(DROP_DEMO, set={"simulation.duration_s": 2e-3}),
                      out=tmp_path / "drop", threads=1)
    finally:
        end = time.monotonic()
        done.set()
        stamper.join()
    middle = [t for t in stamps if start + 0.2 * (end - start) < t < end - 0.2 * (end - start)]
    assert end - start > 0.02 and len(middle) >= 5, (end - start, len(middle))


def test_a_progress_callback_that_raises_is_raised_after_the_run(tmp_path):
    def refuse(line):
        raise RuntimeError("no more lines")

    with pytest.raises(RuntimeError, match="no more lines"):
        spreadsim.run(spreadsim.Scenario.load(write_tiny(tmp_path)), out=tmp_path / "run", progress=refuse)
    assert spreadsim.Run(tmp_path / "run").finished  # the run went on to its end


def test_bad_input_raises_the_clis_message(tmp_path):
    missing = tmp_path / "missing.toml"
    with pytest.raises(spreadsim.Error) as raised:
        spreadsim.Scenario.load(missing)
    _, _, err = cli("run", missing)
    assert err.strip() == f"spreadsim: error: {raised.value}"
    bad = write_tiny(tmp_path, restitution='"soft"')
    with pytest.raises(spreadsim.Error) as raised:
        spreadsim.Scenario.load(bad).check()
    status, _, err = cli("run", "--check", bad)
    assert status == 1 and err.strip() == f"spreadsim: error: {raised.value}"
    assert "tiny.toml" in str(raised.value) and "material.restitution" in str(raised.value)
    with pytest.raises(spreadsim.Error, match="no scenario value"):
        spreadsim.Scenario.load(bad, set={"material.restitution": {"a": 1}})
    # An existing run folder is not replaced unless told to.
    good = spreadsim.Scenario.load(write_tiny(tmp_path))
    spreadsim.run(good, out=tmp_path / "once")
    with pytest.raises(spreadsim.Error, match="exists"):
        spreadsim.run(good, out=tmp_path / "once")
    assert spreadsim.run(good, out=tmp_path / "once", overwrite=True).finished
    with pytest.raises(spreadsim.Error, match="threads"):
        spreadsim.run(good, out=tmp_path / "zero", threads=0)
    with pytest.raises(spreadsim.Error, match="pause-at-s must be positive"):
        spreadsim.run(good, out=tmp_path / "paused", pause_at_s=0.0)
    with pytest.raises(spreadsim.Error, match="metrics.json: not there"):
        spreadsim.Run(tmp_path).metrics


def test_analyze_measures_the_layer_the_cli_measures(tmp_path):
    scenario = write_tiny(tmp_path)
    # Two spheres resting on the substrate make a layer; the window holds both.
    run = spreadsim.run(spreadsim.Scenario.load(scenario, set={"simulation.duration_s": 1e-3}), out=tmp_path / "run")
    state = tmp_path / "run" / "final.csv"
    window = [0.2, 0.7, 0.3, 0.7]
    layer = spreadsim.analyze(state, window_mm=window, pixel_um=10, bin_um=100)
    status, _, err = cli("analyze", state, "--window-mm", ",".join(map(str, window)), "--pixel-um", "10",
                         "--no-plots", "--out", tmp_path / "analysis")
    assert status == 0, err
    printed = json.loads((tmp_path / "analysis" / "layer.json").read_text())
    for key, value in layer["metrics"].items():
        assert printed[key] == value, key
    assert layer["effective_depth_um"].shape == (40, 50)  # rows along y, 10 um pixels
    assert layer["packing_field"].shape == (4, 5)
    assert layer["effective_depth_um"].mean() == pytest.approx(layer["metrics"]["effective_depth_mean_um"])
    assert layer["cdf"]["cdf"][-1] == pytest.approx(1.0)
    # The same from the arrays of the state.
    again = spreadsim.analyze(run.final_state, window_mm=window, pixel_um=10, bin_um=100)
    assert again["metrics"] == layer["metrics"]
    with pytest.raises(spreadsim.Error) as raised:
        spreadsim.analyze(state, window_mm=[5, 6, 5, 6])
    status, _, err = cli("analyze", state, "--window-mm", "5,6,5,6", "--no-plots", "--out", tmp_path / "none")
    assert status == 1 and err.strip() == f"spreadsim: error: {raised.value}"
    with pytest.raises(spreadsim.Error, match="4 values"):
        spreadsim.analyze(state, window_mm=[0, 1])


def test_a_study_reads_as_its_summary(tmp_path):
    write_tiny(tmp_path)
    study_file = tmp_path / "study.toml"
    study_file.write_text("name = \"tiny\"\nbase = \"tiny.toml\"\n[[axis]]\n"
                          "key = \"material.restitution\"\nvalues = [0.5, 0.8]\n")
    status, _, err = cli("study", study_file, "--out", tmp_path / "study", "--workers", "1", "--quiet")
    assert status == 0, err
    study = spreadsim.Study(tmp_path / "study")
    assert study.name == "tiny"
    assert study.status() == {"case_0000": "done", "case_0001": "done"}
    with open(tmp_path / "study" / "summary.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert len(study.rows) == len(table) == 2
    for row, line in zip(study.rows, table):
        assert row["case"] == line["case"] and row["material.restitution"] == line["material.restitution"]
        assert row["kinetic_energy_j"] == float(line["kinetic_energy_j"])
    summary = json.loads((tmp_path / "study" / "summary.json").read_text())
    assert study.summary == summary["cases"]
    # While a study runs there is no summary yet: the folder alone says the states, and nothing
    # is written to it.
    (tmp_path / "study" / "summary.json").unlink()
    (tmp_path / "study" / "cases" / "case_0001" / "metrics.json").unlink()
    before = sorted(p.name for p in (tmp_path / "study" / "cases").iterdir())
    assert study.status() == {"case_0000": "done", "case_0001": "pending"}
    assert sorted(p.name for p in (tmp_path / "study" / "cases").iterdir()) == before


def test_the_wavelength_fit_is_the_clis(tmp_path):
    runs = tmp_path / "runs.csv"
    runs.write_text("frequency_hz,amplitude_um,wavelength_mm,traverse_velocity_mm_s\n"
                    "200,87,0.52,25\n400,87,0.24,25\n600,87,0.17,25\n300,50,0.5,50\n600,50,0.3,50\n")
    fit = spreadsim.xray.fit_wavelength_file(runs)
    status, out, _ = cli("xray", "fit-wavelength", runs)
    assert status == 0
    printed = dict(line.split(": ", 1) for line in out.splitlines() if line.startswith("c_f_") or line.startswith("r_"))
    assert fit["c_f_mm_um_per_s"] == pytest.approx(float(printed["c_f_mm_um_per_s"]), rel=1e-5)
    assert fit["r_squared"] == pytest.approx(float(printed["r_squared"]), rel=1e-5)
    assert [v["traverse_velocity_mm_s"] for v in fit["by_traverse_velocity"]] == [25.0, 50.0]
    # Exact data give back their C_f.
    exact = spreadsim.xray.fit_wavelength([200, 400], [87, 87], [0.5, 0.25])
    assert exact["c_f_mm_um_per_s"] == pytest.approx(8700.0) and exact["r_squared"] == pytest.approx(1.0)
    with pytest.raises(spreadsim.Error, match="one length"):
        spreadsim.xray.fit_wavelength([200], [87, 87], [0.5])


def test_a_spreading_run_and_the_example_that_plots_it(tmp_path):
    """The study demo's small spreading case from Python, then docs/python/analyze_demo.py on it."""
    lines = []
    run = spreadsim.run(spreadsim.Scenario.load(SOURCE / "scenarios" / "study_demo" / "base.toml",
                                                set={"output.frames_every_s": 0.02}),
                        out=tmp_path / "spread", progress=lines.append)
    assert run.finished and any("spread" in line for line in lines)
    assert run.metrics["particles"] == run.final_state["id"].shape[0]
    assert set(run.thermo["stage"]) >= {"spread"}
    frames = run.frames  # the particles' frames only, in time order
    assert frames and all(f.name.startswith("particles_") for f in frames) and frames == sorted(frames)
    assert len(frames) == (tmp_path / "spread" / "particles.pvd").read_text().count("<DataSet")
    example = SOURCE / "docs" / "python" / "analyze_demo.py"
    done = subprocess.run(["/usr/bin/python3", str(example), str(tmp_path / "spread")], capture_output=True,
                          text=True, env={**os.environ})
    assert done.returncode == 0, done.stderr
    printed = dict(line.split(": ", 1) for line in done.stdout.splitlines() if ": " in line)
    assert float(printed["packing_fraction_mean"]) == pytest.approx(run.metrics["packing_fraction_mean"], rel=1e-12)
    assert (tmp_path / "spread" / "python_analysis.png").exists()


def test_the_powder_fit_and_sample_are_the_clis(tmp_path):
    fit = spreadsim.powder.fit(23.4, 31.5, 43.4)
    status, out, _ = cli("powder", "fit", "--d10-um", 23.4, "--d50-um", 31.5, "--d90-um", 43.4,
                         "--cutoff-um", 88, "--sample", 500, "--seed", 3, "--out", tmp_path / "d.csv")
    assert status == 0
    assert f"sigma_ln: {fit['sigma_ln']:.4f}" in out
    assert f"median, number basis: {fit['median_number_um']:.3f} um" in out
    assert f"median, volume basis: {fit['median_volume_um']:.3f} um" in out
    assert fit["percentiles"]["D50"]["given_um"] == pytest.approx(31.5)
    drawn = spreadsim.powder.sample(500, fit["median_number_um"], fit["sigma_ln"], cutoff_um=88, seed=3)
    written = np.loadtxt(tmp_path / "d.csv", skiprows=1) * 1e6
    np.testing.assert_allclose(drawn, written, rtol=1e-12)
    assert drawn.max() < 88 and drawn.shape == (500,)
    with pytest.raises(spreadsim.Error, match="basis"):
        spreadsim.powder.fit(23.4, 31.5, 43.4, basis="mass")


def test_the_kinematic_equivalence_is_the_clis():
    eq = spreadsim.kinematics.equivalent(500, amplitude_deg=1.0, amplitude_mm=0.087)
    status, out, _ = cli("kinematics", "equivalent", "--rpm", 500, "--amplitude-deg", 1, "--amplitude-mm", 0.087)
    assert status == 0
    assert f"surface speed: {eq['surface_speed_m_s']:.6g} m/s" in out
    angular, transverse = eq["angular_oscillation"], eq["transverse_oscillation"]
    assert f"(arc {angular['arc_mm']:.6g} mm), frequency {angular['frequency_hz']:.6g} Hz" in out
    assert f"amplitude 0.087 mm, frequency {transverse['frequency_hz']:.6g} Hz" in out
    # The same peak surface speed: 2 pi f u0 = omega R.
    assert 2 * np.pi * transverse["frequency_hz"] * 0.087e-3 == pytest.approx(eq["surface_speed_m_s"])
    with pytest.raises(spreadsim.Error, match="amplitude"):
        spreadsim.kinematics.equivalent(500)
    with pytest.raises(spreadsim.Error, match="rpm: must be positive"):
        spreadsim.kinematics.equivalent(-1, amplitude_mm=0.087)


def write_layer(folder):
    """Three spheres on the substrate, one across the window's edge: a layer with gaps."""
    state = folder / "layer.csv"
    state.write_text("id,x,y,z,diameter\n1,0.25e-3,0.25e-3,20e-6,40e-6\n"
                     "2,0.30e-3,0.27e-3,25e-6,50e-6\n3,0.49e-3,0.1e-3,15e-6,30e-6\n")
    return state


def test_simulated_images_are_the_clis(tmp_path):
    state = write_layer(tmp_path)
    window = [0.0, 0.5, 0.0, 0.4]
    images = spreadsim.xray.simulate(state, window, pixel_um=5, energy_kev=60, photon_noise=True,
                                     read_noise_counts=3, dark_counts=100, seed=7)
    status, _, err = cli("xray", "simulate", state, "--window-mm", ",".join(map(str, window)),
                         "--pixel-um", "5", "--energy-kev", "60", "--photon-noise",
                         "--read-noise-counts", "3", "--dark-counts", "100", "--seed", "7",
                         "--format", "float32", "--out", tmp_path / "cli")
    assert status == 0, err
    record = json.loads((tmp_path / "cli" / "simulate.json").read_text())
    assert record.pop("state") == str(state) and record["detector"].pop("sample_format") == "float32"
    assert images["metrics"] == record
    assert images["powder"].shape == (80, 100)  # (height, width): y along the rows, 5 um pixels
    for name in ("powder", "bare", "dark"):
        tiff = spreadsim.xray.read_tiff(tmp_path / "cli" / f"{name}.tif")
        assert tiff["pixel_um"] == pytest.approx(5.0) and tiff["pages"].shape == (1, 80, 100)
        np.testing.assert_allclose(images[name], tiff["pages"][0], rtol=1e-7)  # float32 files
    true_depth = spreadsim.xray.read_tiff(tmp_path / "cli" / "effective_depth_true.tif")["pages"][0]
    np.testing.assert_allclose(images["effective_depth_true_um"], true_depth, rtol=1e-6, atol=1e-9)
    # The chord map holds the spheres' volume over the window, the third's cap beyond x = 0.5 mm
    # (5 um high) cut off: a mean depth, to the 5 um pixels' sampling.
    volume = np.pi / 6 * (40e-6**3 + 50e-6**3 + 30e-6**3) - np.pi * 5e-6**2 * (45e-6 - 5e-6) / 3
    assert images["metrics"]["effective_depth_mean_um"] == pytest.approx(
        1e6 * volume / (0.5e-3 * 0.4e-3), rel=3e-2)


def test_measured_layers_are_analysed_as_the_cli_does(tmp_path):
    state = write_layer(tmp_path)
    images = tmp_path / "images"
    status, _, err = cli("xray", "simulate", state, "--window-mm", "0,0.5,0,0.4", "--pixel-um", "5",
                         "--energy-kev", "60", "--photon-noise", "--out", images)
    assert status == 0, err
    files = [images / f"{name}.tif" for name in ("powder", "bare", "dark")]
    options = dict(nominal_thickness_um=50, energy_kev=60, sector_deg=20, hann=True)
    layer = spreadsim.xray.analyze(*files, **options)
    status, _, err = cli("xray", "analyze", "--powder", files[0], "--bare", files[1], "--dark", files[2],
                         "--nominal-thickness-um", "50", "--energy-kev", "60", "--sector-deg", "20",
                         "--hann", "--no-plots", "--out", tmp_path / "xray")
    assert status == 0, err
    assert layer["metrics"] == json.loads((tmp_path / "xray" / "xray.json").read_text())
    assert layer["effective_depth_um"].shape == (80, 100) and layer["transmission"].max() <= 1.0
    assert layer["effective_depth_um"].mean() == pytest.approx(layer["metrics"]["effective_depth_mean_um"])
    with open(tmp_path / "xray" / "depth_cdf.csv", newline="") as f:
        cdf = [float(r["cdf"]) for r in csv.DictReader(f)]
    np.testing.assert_allclose(layer["cdf"]["cdf"], cdf, rtol=1e-8)
    # The same images as arrays, and as a stack of two equal pages, measure the same layer.
    pages = [spreadsim.xray.read_tiff(f)["pages"] for f in files]
    from_arrays = spreadsim.xray.analyze(pages[0][0], pages[1][0], pages[2][0], pixel_um=5, **options)
    stacked = spreadsim.xray.analyze(np.concatenate([pages[0]] * 2), np.concatenate([pages[1]] * 2),
                                     pages[2], pixel_um=5, **options)
    numbers = {k: v for k, v in layer["metrics"].items() if k not in {"powder", "bare", "dark", "pixel_from"}}
    for other in (from_arrays, stacked):
        assert {k: other["metrics"][k] for k in numbers} == pytest.approx(numbers)
    assert from_arrays["metrics"]["powder"] == {"file": None, "pages": 1}
    assert stacked["metrics"]["powder"]["pages"] == 2


def test_xray_input_errors_are_the_clis(tmp_path):
    state = write_layer(tmp_path)
    images = spreadsim.xray.simulate(state, [0, 0.5, 0, 0.4], pixel_um=5, energy_kev=60)
    powder, bare = images["powder"], images["bare"]
    with pytest.raises(spreadsim.Error, match="give pixel_um"):
        spreadsim.xray.analyze(powder, bare, nominal_thickness_um=50, energy_kev=60)
    with pytest.raises(spreadsim.Error, match="unknown argument 'energy'"):
        spreadsim.xray.analyze(powder, bare, nominal_thickness_um=50, pixel_um=5, energy=60)
    with pytest.raises(spreadsim.Error, match="--density-kg-m3 -1: must be positive"):
        spreadsim.xray.analyze(powder, bare, nominal_thickness_um=50, pixel_um=5, energy_kev=60,
                               density_kg_m3=-1, filters=None)
    with pytest.raises(spreadsim.Error, match="exclude each other"):
        spreadsim.xray.analyze(powder, bare, nominal_thickness_um=50, pixel_um=5, energy_kev=60, tube_kv=80)
    with pytest.raises(spreadsim.Error, match="the bare array: image is 100 x 10 pixels"):
        spreadsim.xray.analyze(powder, bare[:10], nominal_thickness_um=50, pixel_um=5, energy_kev=60)
    negative = powder.copy()
    negative[3, 4] = -1.0
    with pytest.raises(spreadsim.Error, match=r"pixel \(4, 3\): intensity -1"):
        spreadsim.xray.analyze(negative, bare, nominal_thickness_um=50, pixel_um=5, energy_kev=60)
    with pytest.raises(spreadsim.Error) as raised:
        spreadsim.xray.analyze(powder, bare, nominal_thickness_um=50, pixel_um=5)
    status, _, err = cli("xray", "simulate", state, "--window-mm", "0,0.5,0,0.4", "--out", tmp_path / "no")
    assert status == 1 and err.strip() == f"spreadsim: error: {raised.value}"
    assert not (tmp_path / "no").exists()


def test_the_actuator_model_is_the_clis(tmp_path):
    force = spreadsim.actuator.force(amplitude_um=40, frequency_hz=[100, 1200], step_hz=5)
    status, _, err = cli("actuator", "force", "--amplitude-um", "40", "--frequency-hz", "100,1200",
                         "--step-hz", "5", "--no-plots", "--out", tmp_path / "force")
    assert status == 0, err
    printed = json.loads((tmp_path / "force" / "spring_sets.json").read_text())
    assert {k: force[k] for k in printed} == printed
    with open(tmp_path / "force" / "force_vs_frequency.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    np.testing.assert_allclose(force["frequency_hz"], [float(r["frequency_hz"]) for r in rows])
    for k, name in enumerate(force["sets"]):
        np.testing.assert_allclose(force["force_n"][k], [float(r[f"force_n_{name}"]) for r in rows], rtol=1e-8)
    assert [force["sets"][b] for b in force["best_set"]] == [r["best_set"] for r in rows]
    # Without springs the force moves the mass against the damping: A w sqrt((m w)^2 + c^2).
    mass, none = force["moving_mass_g"] * 1e-3, force["sets"].index("none")
    damping, omega = force["spring_sets"][none]["damping_n_s_m"], 2 * np.pi * force["frequency_hz"]
    np.testing.assert_allclose(force["force_n"][none],
                               40e-6 * omega * np.hypot(mass * omega, damping), rtol=1e-9)

    reach = spreadsim.actuator.reach(frequency_hz=[100, 1200], step_hz=5)
    status, _, err = cli("actuator", "reach", "--frequency-hz", "100,1200", "--step-hz", "5",
                         "--no-plots", "--out", tmp_path / "reach")
    assert status == 0, err
    with open(tmp_path / "reach" / "reach_vs_measured.csv", newline="") as f:
        measured = list(csv.DictReader(f))
    assert len(reach["measured"]) == len(measured) > 0
    for ours, theirs in zip(reach["measured"], measured):
        assert ours["f_real_hz"] == pytest.approx(float(theirs["f_real_hz"]))
    assert reach["continuous"]["reach_um"].shape == (len(reach["sets"]), len(reach["frequency_hz"]))
    assert np.all(reach["intermittent"]["best_um"] >= reach["continuous"]["best_um"])
    assert spreadsim.actuator.reach(measured=None)["measured"] == []


def test_actuator_sampling_and_fits_are_the_clis(tmp_path):
    sampled = spreadsim.actuator.sample(frequency_hz=800, amplitude_um=30, noise_um=0.5, seed=3,
                                        duration_s=0.01)
    status, _, err = cli("actuator", "sample", "--frequency-hz", "800", "--amplitude-um", "30",
                         "--noise-um", "0.5", "--seed", "3", "--duration-s", "0.01", "--no-plots",
                         "--out", tmp_path / "sample")
    assert status == 0, err
    printed = json.loads((tmp_path / "sample" / "sampling.json").read_text())
    assert {k: sampled[k] for k in printed} == printed
    trace = tmp_path / "sample" / "trace.csv"
    with open(trace, newline="") as f:
        rows = list(csv.DictReader(f))
    np.testing.assert_allclose(sampled["position_um"], [float(r["position_um"]) for r in rows], atol=1e-6)
    fitted = spreadsim.actuator.fit(trace)
    status, _, err = cli("actuator", "fit", trace, "--no-plots", "--out", tmp_path / "fit")
    assert status == 0, err
    assert fitted == json.loads((tmp_path / "fit" / "fit.json").read_text())
    assert fitted["frequency_hz"] == pytest.approx(800, rel=1e-3)
    assert fitted["amplitude_um"] == pytest.approx(30, rel=2e-2)
    again = spreadsim.actuator.fit(sampled["time_s"], sampled["position_um"])
    assert again["frequency_hz"] == pytest.approx(fitted["frequency_hz"], rel=1e-9)
    time_s = np.array(sampled["time_s"])
    time_s[40:] += 1e-3  # a gap in the samples
    with pytest.raises(spreadsim.Error, match="sample 40: time_s is not sampled at a steady rate"):
        spreadsim.actuator.fit(time_s, sampled["position_um"])
    with pytest.raises(spreadsim.Error, match="times but"):
        spreadsim.actuator.fit(sampled["time_s"], sampled["position_um"][:-1])
    batch = tmp_path / "batch"
    batch.mkdir()
    (batch / "a.csv").write_text(trace.read_text())
    (batch / "targets.csv").write_text("trace,f_target_hz,a_target_um\na.csv,800,30\n")
    [row] = spreadsim.actuator.fit_batch(batch)
    assert (row["trace"], row["f_target_hz"], row["a_target_um"]) == ("a.csv", 800, 30)
    assert row["frequency_hz"] == pytest.approx(fitted["frequency_hz"], rel=1e-12)


def test_everything_says_what_it_does():
    for item in (spreadsim, spreadsim.run, spreadsim.Scenario.load, spreadsim.Scenario.check,
                 spreadsim.Run, spreadsim.Run.state, spreadsim.Study, spreadsim.Study.status,
                 spreadsim.xray.fit_wavelength, spreadsim.powder.fit, spreadsim.powder.sample,
                 spreadsim.kinematics.equivalent, spreadsim.xray.analyze, spreadsim.xray.simulate,
                 spreadsim.xray.read_tiff, spreadsim.actuator.force, spreadsim.actuator.reach,
                 spreadsim.actuator.sample, spreadsim.actuator.fit, spreadsim.actuator.fit_batch,
                 spreadsim.analyze, spreadsim.Error):
        assert item.__doc__ and len(item.__doc__) > 20, item
    assert spreadsim.__version__ and spreadsim.default_scenario().exists()

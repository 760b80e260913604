"""Checks the Python reader against a real run directory (tests/cli/app/python_reader_test.cc
runs it on a tiny case with probes, BVI and wake snapshots). Usage: check_reader.py RUN_DIR
[SAME_RUN_DIR]: with a second directory of the same case (written with another
output.vtk_compression), every wake, blade-line and plane-probe array must be equal in both.
Exit status 0 when every check holds; the failing check's message otherwise."""
import sys

import numpy as np

import rotorwake


def main(directory):
    run = rotorwake.read_run(directory)
    steps = run.manifest["summary"]["steps"]
    assert run.complete, run.manifest["status"]
    # One history row per step and the start: steps + 1 rows, time_s rising.
    assert len(run.history) == steps + 1, (len(run.history), steps)
    assert np.all(np.diff(run.history["time_s"]) > 0)
    assert run.units("history")["time_s"] == "s"
    assert run.units("history")["main.CT"] == "-"
    assert len(run.blades) == steps + 1
    assert set(run.spanwise["blade"]) == {1, 2}, set(run.spanwise["blade"])
    # Probes: one frame per probe file, positions in metres.
    assert {"below", "disk"} <= set(run.probes), list(run.probes)
    assert run.probes["below"].attrs["sidecar"]["frame"] == "hub"
    # BVI tables and wake snapshots at the same steps; a snapshot's filaments start at the blade
    # (age 0) and age along the filament.
    assert list(run.bvi) == run.wake_steps
    wake = run.wake(run.wake_steps[-1])
    filaments = wake["main"]
    assert len(filaments) == run.manifest["summary"]["wake"]["filaments"]
    for f in filaments:
        assert f["points"].shape[1] == 3
        assert f["age_deg"][0] == 0 and np.all(np.diff(f["age_deg"]) > 0)
        # Shed time + age is the snapshot's time along the whole filament.
        omega = run.manifest["case"]["rotors"][0]["omega_rad_s"]
        assert np.allclose(f["shed_time_s"] + np.radians(f["age_deg"]) / omega, f["time_s"])
    assert sorted({f["blade"] for f in filaments}) == [1, 2], [f["blade"] for f in filaments]
    # Blade lifting lines at the same snapshot, through the stations spanwise.csv lists.
    lines = run.blade_lines(run.wake_steps[-1])["main"]
    assert [line["blade"] for line in lines] == [1, 2], [line["blade"] for line in lines]
    stations = run.spanwise.query("step == @run.wake_steps[-1] and blade == 1")["r_R"].to_numpy()
    assert np.allclose(lines[0]["r_R"], stations), (lines[0]["r_R"], stations)
    # The blade surfaces in the same files: a quadrilateral per section, its span and chord.
    surface = run.blade_surfaces(run.wake_steps[-1])["main"]
    assert surface["points"].shape == (2 * len(stations), 4, 3), surface["points"].shape
    assert np.allclose(surface["r_R"][:len(stations), 0], stations)
    assert list(surface["cell"]["blade"][:len(stations)]) == [1] * len(stations)
    chord = np.linalg.norm(surface["points"][:, 3] - surface["points"][:, 0], axis=1)
    assert np.allclose(chord, run.manifest["case"]["rotors"][0]["chord_m"]), chord
    assert filaments[0]["trailer"] == 0
    assert abs(filaments[0]["time_s"] - run.history["time_s"].iloc[-1]) < 1e-9
    # The integer step column joins the per-step files with the snapshots: one history row per
    # step, consecutive, and every snapshot step among them with the snapshot's time.
    history = run.history
    assert history["step"].dtype.kind == "i", history["step"].dtype
    assert np.all(np.diff(history["step"]) == 1)
    assert set(run.wake_steps) <= set(history["step"]), run.wake_steps
    last = history.set_index("step").loc[run.wake_steps[-1]]
    assert abs(last["time_s"] - filaments[0]["time_s"]) < 1e-9
    assert set(run.spanwise["step"]) <= set(history["step"])
    assert run.blades["step"].equals(history["step"])
    assert run.probes["below"]["step"].dtype.kind == "i"
    # The plane probe's grid at a snapshot holds the velocities of its CSV rows of that step.
    grid = run.plane_probe("disk", run.wake_steps[-1])
    rows = run.probes["disk"].query("step == @run.wake_steps[-1]").sort_values(["j", "i"])
    nv, nu = grid["points"].shape[:2]
    assert len(rows) == nu * nv, (len(rows), nu, nv)
    assert np.allclose(grid["points"].reshape(-1, 3), rows[["x_m", "y_m", "z_m"]].to_numpy())
    assert np.allclose(grid["velocity_m_s"].reshape(-1, 3),
                       rows[["u_m_s", "v_m_s", "w_m_s"]].to_numpy())
    print(f"reader ok: {steps} steps, {len(run.probes)} probes, {len(run.wake_steps)} snapshots")
    return 0


def same_arrays(directory, other_directory):
    """Every VTK array of two runs of one case is equal (bit for bit: the encodings are lossless)."""
    a, b = rotorwake.read_run(directory), rotorwake.read_run(other_directory)
    assert a.wake_steps == b.wake_steps, (a.wake_steps, b.wake_steps)
    for step in a.wake_steps:
        for read in (rotorwake.Run.wake, rotorwake.Run.blade_lines):
            for rotor, filaments in read(a, step).items():
                for fa, fb in zip(filaments, read(b, step)[rotor], strict=True):
                    for name, values in fa.items():
                        if isinstance(values, np.ndarray):
                            assert np.array_equal(values, fb[name]), (step, rotor, name)
        ga, gb = a.plane_probe("disk", step), b.plane_probe("disk", step)
        assert all(np.array_equal(ga[k], gb[k]) for k in ("points", "velocity_m_s")), step
    print(f"encodings agree: {len(a.wake_steps)} snapshots")
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1])
    if status == 0 and len(sys.argv) > 2:
        status = main(sys.argv[2]) or same_arrays(sys.argv[1], sys.argv[2])
    sys.exit(status)

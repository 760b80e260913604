"""Open a rotorwake run directory in ParaView: the wake filaments and blade lifting lines of
wake.pvd coloured by wake age, and the plane probes (probes/<name>_<step>.vts) as time series.

    pvpython docs/paraview/load_run.py RUN_DIR                      # last snapshot, interactive
    pvpython docs/paraview/load_run.py RUN_DIR --screenshot wake.png [--step N] [--tubes]
    pvpython docs/paraview/load_run.py RUN_DIR --summary             # what was read, as JSON

In the ParaView GUI: View > Python Shell > Run Script, after `import sys; sys.argv = ["",
"RUN_DIR"]`. Reads compressed (output.vtk_compression: zlib) and uncompressed files alike.
Layout of the files: docs/output-files.md.
"""
import argparse
import json
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager
from paraview import simple as pv


def plane_probe_files(run):
    """{probe name: its .vts files in step order}: ParaView reads a list as a time series."""
    groups = {}
    for path in sorted((run / "probes").glob("*.vts")):
        match = re.fullmatch(r"(.+)_(\d+)\.vts", path.name)
        if match:
            groups.setdefault(match.group(1), []).append((int(match.group(2)), str(path)))
    return {name: [f for _, f in sorted(files)] for name, files in groups.items()}


def load(run):
    """The run's readers: (wake.pvd reader, {probe name: reader})."""
    pvd = run / "wake.pvd"
    if not pvd.exists():
        sys.exit(f"load_run.py: {pvd} not found (is {run} a rotorwake run directory?)")
    wake = pv.PVDReader(registrationName="wake", FileName=str(pvd))
    probes = {name: pv.XMLStructuredGridReader(registrationName=f"probe {name}", FileName=files)
              for name, files in plane_probe_files(run).items()}
    return wake, probes


def snapshot_time(run, step):
    """The time (s) of snapshot `step` (the number in the file names), else of the last one."""
    times = {}
    for dataset in ET.parse(run / "wake.pvd").getroot().iter("DataSet"):
        match = re.search(r"_(\d+)\.vtp$", dataset.get("file"))
        if match:
            times[int(match.group(1))] = float(dataset.get("timestep"))
    if not times:
        sys.exit(f"load_run.py: {run / 'wake.pvd'} lists no snapshots")
    if step is None:
        return times[max(times)]
    if step not in times:
        sys.exit(f"load_run.py: no snapshot {step}; the run has {sorted(times)}")
    return times[step]


def summary(wake, probes, time_s):
    """Per block of the wake collection and per probe: points, cells and array names."""
    def describe(dataset):
        return {"points": dataset.GetNumberOfPoints(), "cells": dataset.GetNumberOfCells(),
                "bounds": list(dataset.GetBounds()),
                "point_arrays": sorted(dataset.GetPointData().GetArrayName(i)
                                       for i in range(dataset.GetPointData().GetNumberOfArrays())),
                "cell_arrays": sorted(dataset.GetCellData().GetArrayName(i)
                                      for i in range(dataset.GetCellData().GetNumberOfArrays()))}

    pv.UpdatePipeline(time=time_s, proxy=wake)
    blocks = []
    iterator = servermanager.Fetch(wake).NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        blocks.append(describe(iterator.GetCurrentDataObject()))
        iterator.GoToNextItem()
    out = {"time_s": time_s, "times": len(wake.TimestepValues or [0.0]), "wake_blocks": blocks,
           "probes": {}}
    for name, reader in probes.items():
        pv.UpdatePipeline(time=time_s, proxy=reader)
        out["probes"][name] = describe(servermanager.Fetch(reader))
    return out


def show(wake, probes, time_s, tubes):
    """Wake coloured by age (deg), blade lines solid, probes coloured by |velocity|."""
    view = pv.GetActiveViewOrCreate("RenderView")
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = time_s
    pv.UpdatePipeline(time=time_s, proxy=wake)
    source = wake
    if tubes:  # a radius of 1/500 of the wake's extent reads at any rotor size
        b = wake.GetDataInformation().GetBounds()
        extent = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
        source = pv.Tube(registrationName="wake tubes", Input=wake, Radius=extent / 500.0)
    display = pv.Show(source, view)
    pv.ColorBy(display, ("POINTS", "age_deg"))
    display.RescaleTransferFunctionToDataRange(True, False)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(pv.GetColorTransferFunction("age_deg"), view)
    bar.Title, bar.ComponentTitle = "wake age", "[deg]"
    bar.TitleFontSize, bar.LabelFontSize, bar.RangeLabelFormat = 14, 12, "%-#6.0f"
    for reader in probes.values():
        probe = pv.Show(reader, view)
        pv.ColorBy(probe, ("POINTS", "velocity_m_s", "Magnitude"))
        probe.Opacity = 0.5
    view.CameraPosition = [-1.0, -1.6, 0.9]  # from port, behind and above: the iso view
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    return view


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", type=pathlib.Path, help="run directory (rotorwake run --out)")
    parser.add_argument("--step", type=int, help="snapshot step (file name number); last if absent")
    parser.add_argument("--screenshot", help="write a PNG of the view instead of staying open")
    parser.add_argument("--tubes", action="store_true", help="draw filaments as tubes")
    parser.add_argument("--summary", action="store_true", help="print what was read as JSON")
    args = parser.parse_args()
    wake, probes = load(args.run)
    time_s = snapshot_time(args.run, args.step)
    if args.summary:
        print(json.dumps(summary(wake, probes, time_s)))
        return
    view = show(wake, probes, time_s, args.tubes)
    if args.screenshot:
        pv.SaveScreenshot(args.screenshot, view, ImageResolution=[1280, 720])
    else:
        pv.Interact(view)


if __name__ == "__main__":
    main()

"""Reads a run folder's ParaView frames with VTK's own XML reader (Debian's python3-vtk9) and
checks them against the run's final.csv. Usage: vtk_reads_frames.py RUN_FOLDER. Exit 0 when
every check holds; prints what failed otherwise."""
import csv
import os
import sys
import xml.etree.ElementTree as ElementTree

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

ARRAYS = {"radius": 1, "id": 1, "velocity": 3, "angular_velocity": 3, "force": 3, "contacts": 1}


def frames(run, series):
    root = ElementTree.parse(os.path.join(run, series + ".pvd")).getroot()
    return [os.path.join(run, d.get("file")) for d in root.iter("DataSet")]


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def main(run):
    failures = []
    last = frames(run, "particles")[-1]
    data = read(last)
    points = data.GetNumberOfPoints()
    if data.GetNumberOfVerts() != points:
        failures.append(f"{points} points but {data.GetNumberOfVerts()} vertex cells")
    arrays = {}
    for name, components in ARRAYS.items():
        array = data.GetPointData().GetArray(name)
        if array is None:
            failures.append(f"no point array {name}")
            continue
        if array.GetNumberOfComponents() != components:
            failures.append(f"{name} has {array.GetNumberOfComponents()} components")
        arrays[name] = vtk_to_numpy(array)
    position = vtk_to_numpy(data.GetPoints().GetData())
    with open(os.path.join(run, "final.csv")) as f:
        final = {int(row["id"]): row for row in csv.DictReader(f)}
    if len(final) != points:
        failures.append(f"{points} points in the last frame, {len(final)} rows in final.csv")
    if "id" in arrays and "radius" in arrays:
        for k, ident in enumerate(arrays["id"]):
            row = final[int(ident)]
            for a, axis in enumerate("xyz"):
                if abs(position[k][a] - float(row[axis])) > 1e-9:
                    failures.append(f"particle {ident}: {axis} {position[k][a]} against {row[axis]}")
            if abs(arrays["radius"][k] - 0.5 * float(row["diameter"])) > 1e-6 * float(row["diameter"]):
                failures.append(f"particle {ident}: radius {arrays['radius'][k]} against diameter {row['diameter']}")
    if "contacts" in arrays and arrays["contacts"].sum() == 0:
        failures.append("no particle touches anything in a settled deposit")
    bytes_per_particle = os.path.getsize(last) / points
    print(f"{points} particles, {bytes_per_particle:.1f} bytes per particle, arrays {sorted(arrays)}")
    if bytes_per_particle >= 60:
        failures.append(f"{bytes_per_particle:.1f} bytes per particle (at most 60)")
    wall = read(frames(run, "wall_0")[-1])
    if wall.GetNumberOfPolys() == 0:
        failures.append("the wall's frame has no polygons")
    for failure in failures[:20]:
        print("FAIL:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

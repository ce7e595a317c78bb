"""Reads a droplet run's VTK files with the VTK Python package and checks them against the
run's CSV snapshots.

Usage: python3 tests/vtk_check.py OUT_DIR EXPECTED.json

EXPECTED.json (written by tests/vtk_output.rs): particles, radius (m), files (the .vtp names
in order), times (their simulated times, s) and arrays ([name, components] in order). Checks
snapshots.pvd's entries and times, then for every file: the point count, every array's name,
components and length, and every value against snapshot_t<time>.csv beside it (which prints
shortest round-trip numbers, so the values must be equal). Exits 0 when all match, else 1
with the first mismatch; 3 when the vtk package is missing.
"""

import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

INSTALL = "apt-get install -y python3-vtk9 (Debian's /usr/bin/python3), or python3 -m pip install vtk"

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as e:
    print(f"vtk_check: {e}; install the reader with: {INSTALL}", file=sys.stderr)
    sys.exit(3)


def fail(message):
    print(f"vtk_check: {message}", file=sys.stderr)
    sys.exit(1)


def same(a, b):
    return a == b or (math.isnan(a) and math.isnan(b))


# The CSV columns behind each array, component by component (z is 0 for vectors).
CSV_COLUMNS = {
    "velocity": ["vx", "vy", None],
    "mass": ["mass"],
    "density": ["density"],
    "pressure": ["pressure"],
    "div_r": ["div_r"],
    "surface": ["surface"],
    "normal": ["nx", "ny", None],
    "curvature": ["curvature"],
    "drop": ["drop"],
}


def main(out, expected_path):
    with open(expected_path) as f:
        expected = json.load(f)
    n = expected["particles"]

    pvd = ET.parse(os.path.join(out, "snapshots.pvd")).getroot()
    if pvd.get("type") != "Collection":
        fail(f"snapshots.pvd is a {pvd.get('type')}, not a Collection")
    datasets = pvd.findall("./Collection/DataSet")
    files = [d.get("file") for d in datasets]
    if files != expected["files"]:
        fail(f"snapshots.pvd lists {files}, expected {expected['files']}")
    times = [float(d.get("timestep")) for d in datasets]
    if times != expected["times"]:
        fail(f"snapshots.pvd gives the times {times}, expected {expected['times']}")

    for name in files:
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, name))
        reader.Update()
        if reader.GetErrorCode() != 0:
            fail(f"{name}: VTK cannot read it (error code {reader.GetErrorCode()})")
        data = reader.GetOutput()
        if data.GetNumberOfPoints() != n:
            fail(f"{name}: {data.GetNumberOfPoints()} points, expected {n}")
        if data.GetNumberOfVerts() != n:
            fail(f"{name}: {data.GetNumberOfVerts()} vertex cells, expected {n}")
        point_data = data.GetPointData()
        names = [point_data.GetArrayName(k) for k in range(point_data.GetNumberOfArrays())]
        if names != [a for a, _ in expected["arrays"]]:
            fail(f"{name}: point arrays {names}, expected {[a for a, _ in expected['arrays']]}")
        with open(os.path.join(out, name.replace(".vtp", ".csv"))) as f:
            rows = list(csv.DictReader(f))
        if len(rows) != n:
            fail(f"{name}: the CSV snapshot has {len(rows)} rows, expected {n}")
        for array_name, components in expected["arrays"]:
            array = point_data.GetArray(array_name)
            if array.GetNumberOfComponents() != components or array.GetNumberOfTuples() != n:
                fail(
                    f"{name}: {array_name} has {array.GetNumberOfComponents()} components and "
                    f"{array.GetNumberOfTuples()} tuples, expected {components} and {n}"
                )
            for i, row in enumerate(rows):
                got = array.GetTuple(i)
                if array_name == "kappa_R":
                    # The scene's R times the curvature on the surface, 0 inside.
                    surface = row["surface"] == "1"
                    want = [float(row["curvature"]) * expected["radius"] if surface else 0.0]
                else:
                    want = [0.0 if c is None else float(row[c]) for c in CSV_COLUMNS[array_name]]
                if not all(same(g, w) for g, w in zip(got, want)):
                    fail(f"{name}: {array_name} of particle {i} is {got}, the CSV gives {want}")
        points = data.GetPoints()
        for i, row in enumerate(rows):
            got = points.GetPoint(i)
            want = (float(row["x"]), float(row["y"]), 0.0)
            if got != want:
                fail(f"{name}: point {i} is {got}, the CSV gives {want}")
    print(f"vtk_check: {len(files)} files of {n} points match their CSV snapshots")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        fail("usage: python3 tests/vtk_check.py OUT_DIR EXPECTED.json")
    main(sys.argv[1], sys.argv[2])

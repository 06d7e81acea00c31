#!/usr/bin/python3
"""Reads a run's VTK files back with VTK's own readers (python3-vtk9) and checks them against
the run's other files: the point count against summary.json, the array names and components,
the fluid particles of the last file against state.csv, the walls' flag, and the collection's
times against series.csv. The .pvd collection is ParaView's format, which Debian's VTK has no
reader for: it is read as the XML it is. Usage: vtk_read_back.py DROPLAB CASE WORKDIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import vtk

droplab, case, work = sys.argv[1:4]
out = os.path.join(work, "vtk_run")
shutil.rmtree(out, ignore_errors=True)
subprocess.run([droplab, "run", case, "--vtk", "--quiet", "--threads", "1", "--out", out,
                "--set", "time.end=3e-5", "--set", "time.output_interval=1e-5"], check=True)

failures = []
def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)

summary = json.load(open(os.path.join(out, "summary.json")))
n_points = sum(summary["particles"].values())
n_wall = summary["particles"]["wall"]
phases = [name for name in summary["particles"] if name != "wall"]

# The collection: every file it names, at the times of series.csv's rows.
with open(os.path.join(out, "series.csv")) as f:
    series_t = [float(row["t"]) for row in csv.DictReader(f)]
pvd = ET.parse(os.path.join(out, "particles.pvd")).getroot()
datasets = pvd.find("Collection").findall("DataSet")
check(len(datasets) == len(series_t) == 4, f"{len(datasets)} files, {len(series_t)} rows, 4 expected")
for d, t in zip(datasets, series_t):
    check(abs(float(d.get("timestep")) - t) <= 1e-9 * max(abs(t), 1e-30),
          f"time {d.get('timestep')} against series.csv's {t}")

arrays = {"phase": 1, "velocity": 3, "normal": 3, "pressure": 1, "density": 1, "colour": 1,
          "curvature": 1, "wall": 1}
last = None
for d in datasets:
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, d.get("file")))
    reader.Update()
    poly = reader.GetOutput()
    check(poly.GetNumberOfPoints() == n_points,
          f"{d.get('file')}: {poly.GetNumberOfPoints()} points, {n_points} particles")
    check(poly.GetNumberOfVerts() == n_points, f"{d.get('file')}: {poly.GetNumberOfVerts()} verts")
    pd = poly.GetPointData()
    for name, comps in arrays.items():
        a = pd.GetArray(name)
        check(a is not None and a.GetNumberOfComponents() == comps,
              f"{d.get('file')}: array {name} with {comps} components")
    last = poly

# The last file's fluid particles are state.csv's rows, in order.
pd = last.GetPointData()
def values(a):
    return [a.GetTuple(k) if a.GetNumberOfComponents() > 1 else a.GetValue(k)
            for k in range(a.GetNumberOfTuples())]
pos = values(last.GetPoints().GetData())
vel = values(pd.GetArray("velocity"))
rho = values(pd.GetArray("density"))
cbar = values(pd.GetArray("colour"))
phase = values(pd.GetArray("phase"))
wall = values(pd.GetArray("wall"))
with open(os.path.join(out, "state.csv")) as f:
    rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
n_fluid = n_points - n_wall
check(len(rows) == n_fluid, f"{len(rows)} rows in state.csv, {n_fluid} fluid particles")
worst = 0.0
for i, r in enumerate(rows):
    for got, want in ((pos[i][0], r["x"]), (pos[i][1], r["y"]), (vel[i][0], r["vx"]),
                      (vel[i][1], r["vy"]), (rho[i], r["rho"]), (cbar[i], r["cbar"])):
        worst = max(worst, abs(got - float(want)) / max(abs(float(want)), 1e-300))
    if phases[phase[i]] != r["phase"] or wall[i] != 0 or pos[i][2] != 0 or vel[i][2] != 0:
        check(False, f"particle {i}: phase {phase[i]}, wall {wall[i]}, state.csv {r['phase']}")
        break
check(worst == 0.0, f"values differ from state.csv by up to {worst:g} (relative)")
check(all(w == 1 for w in wall[n_fluid:]) and all(p == -1 for p in phase[n_fluid:]),
      "wall particles flagged")
check(all(math.isnan(v) for v in rho[n_fluid:]), "wall density NaN")

print(f"{len(datasets)} files of {n_points} points read back; {len(failures)} failures")
sys.exit(1 if failures else 0)

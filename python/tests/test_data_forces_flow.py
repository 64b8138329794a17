"""The Python module's sliding data, forces and flow (issue 20) against the
program: run(sliding=array) gives the numbers of `bacillaria run --sliding
FILE` for the same rows, bit for bit; Result.forces is run --out's
forces.csv; Result.flow at the nodes of `bacillaria render --vtk`'s grid is
the field render wrote (to the float it stores), and obeys two laws: the
free colony's far field decays as 1/R^2 (no net force: a force dipole, not
a Stokeslet's 1/R), and above the wall the fluid does not slip on z = 0.

Run from the project root by `make test` (tests/test_python.sh), with
BACILLARIA_LIB the library under test and BAC_BIN the program.
"""

import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bacillaria  # noqa: E402

BIN = os.environ.get("BAC_BIN", "build/bacillaria")
ONE = dict(quality="preview", threads=1)
VARIES = {"wall_seconds"}
VARIES_RUN = {"command", "commit"}


def run_out(tmp_path, *flags):
    """`bacillaria run --out DIR flags...`: DIR's files as texts."""
    out = tmp_path / "out"
    subprocess.run([BIN, "run", "--out", str(out), *flags], check=True,
                   stdout=subprocess.DEVNULL)
    return {f.name: f.read_text() for f in out.iterdir()}


def same_summary(a, b):
    assert set(a) == set(b)
    for k in a:
        if k == "run":
            for j in a[k]:
                if j not in VARIES_RUN:
                    assert a[k][j] == b[k][j], "run." + j
        elif k not in VARIES:
            assert a[k] == b[k], k


def test_sliding_array_is_the_file(tmp_path):
    # the asset in seconds (period 20 s), L in L_r; numpy reads the same
    # doubles from the text as the program's strtod
    path = "assets/sliding/fast_slow_n8.csv"
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    r = bacillaria.run(sliding=data, period=20, **ONE)
    files = run_out(tmp_path, "--sliding", path, "--period", "20", "--nrods", "8",
                    "--quality", "preview", "--threads", "1")
    same_summary(r.summary, json.loads(files["summary.json"]))
    assert r.summary["nrods"] == 8 and r.summary["sliding_law"] == "table"
    assert r.timeseries_text == files["timeseries.csv"]
    assert r.forces_text == files["forces.csv"]
    # in periods and h, written by Python (repr: the doubles round-trip)
    t = np.arange(17) / 16.0
    n = np.arange(1, 6)
    L = 8.7 * (0.3 * np.sin(2 * np.pi * (t[:, None] - 0.2 * n)) +
               0.1 * np.cos(4 * np.pi * t[:, None]))
    L[-1] = L[0]
    rows = np.column_stack([t, L])
    f = tmp_path / "gait.csv"
    f.write_text("t,L1,L2,L3,L4,L5\n" + "".join(",".join(repr(float(x)) for x in row) + "\n"
                                                 for row in rows))
    r = bacillaria.run(sliding=rows, sliding_units="h", **ONE)
    files = run_out(tmp_path / "h", "--sliding", str(f), "--sliding-units", "h", "--nrods", "6",
                    "--quality", "preview", "--threads", "1")
    same_summary(r.summary, json.loads(files["summary.json"]))
    assert r.timeseries_text == files["timeseries.csv"]


@pytest.mark.parametrize("change, words", [
    (lambda d: d.__setitem__((2, 0), d[1, 0]), "sliding data[2]: t = "),
    (lambda d: d.__setitem__((3, 2), 1.5), "sliding data[3]: |L2| = 1.5 L_r"),
    (lambda d: d.__setitem__((1, 1), np.nan), "sliding data[1, 1]: nan is not a finite number"),
])
def test_bad_sliding_array(change, words):
    d = np.column_stack([np.arange(9) / 8.0, 0.3 * np.sin(2 * np.pi * np.arange(9) / 8.0)[:, None]
                         * np.ones(4)])
    d[-1, 1:] = d[0, 1:]
    bacillaria.run(sliding=d, **ONE)  # the data as made are good
    change(d)
    with pytest.raises(ValueError) as e:
        bacillaria.run(sliding=d, **ONE)
    assert words in str(e.value)


def test_sliding_array_shape_and_nrods():
    d = np.column_stack([np.arange(8) / 8.0, 0.3 * np.sin(2 * np.pi * np.arange(8) / 8.0)])
    with pytest.raises(ValueError, match="nrods 4, but the sliding data have 2 columns"):
        bacillaria.run(sliding=d, nrods=4, **ONE)
    with pytest.raises(ValueError, match="2-D array"):
        bacillaria.run(sliding=d[:, 0], **ONE)
    with pytest.raises(ValueError, match="describe sliding data"):
        bacillaria.run(period=20, **ONE)


def test_forces_are_run_out(tmp_path):
    r = bacillaria.run(nrods=6, nlambda=0.6, **ONE)
    files = run_out(tmp_path, "--nrods", "6", "--nlambda", "0.6", "--quality", "preview",
                    "--threads", "1")
    assert r.forces_text == files["forces.csv"]
    lines = files["forces.csv"].splitlines()
    assert list(r.forces) == lines[0].split(",") == ["t", "interface", "S_x", "S_z", "M"]
    rows = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    assert rows.shape[0] == r.summary["samples"] * 5
    for i, name in enumerate(r.forces):
        assert r.forces[name].dtype == np.float64
        assert r.forces[name].tolist() == rows[:, i].tolist(), name
    # the summary's S_max is the largest |S_x| of these rows
    assert np.max(np.abs(r.forces["S_x"])) == pytest.approx(r.summary["S_max"], rel=1e-12)
    f = bacillaria.run(body="flagellum", nrods=6, **ONE)
    assert f.forces is None and f.forces_text is None
    with pytest.raises(ValueError):
        f.flow(0.3, [0.5, 0.0, 0.0])


def vts_field(path):
    """Points (n, 3) and velocity (n, 3) of a render --vtk frame.vts."""
    root = ET.parse(path).getroot()
    arrays = {a.get("Name"): a for a in root.iter("DataArray")}
    pts = next(root.iter("Points")).find("DataArray")
    p = np.array(pts.text.split(), dtype=np.float64).reshape(-1, 3)
    v = np.array(arrays["velocity"].text.split(), dtype=np.float32).reshape(-1, 3)
    return p, v


@pytest.mark.parametrize("t", [0.3, 1.7])
def test_flow_is_renders_field(tmp_path, t):
    out = tmp_path / "frames"
    subprocess.run([BIN, "render", "--vtk", "--time", str(t), "--nrods", "6", "--nlambda", "0.6",
                    "--quality", "preview", "--size", "160x90", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    pts, vel = vts_field(out / "frame.vts")
    r = bacillaria.run(nrods=6, nlambda=0.6, **ONE)
    u = r.flow(t, pts)
    assert u.shape == pts.shape
    # the field stores each velocity as the float of the same double
    assert np.array_equal(u.astype(np.float32), vel)
    assert np.max(np.abs(u)) > 0.1
    # one point gives a vector; bad points and times are refused
    assert r.flow(t, pts[7]).tolist() == u[7].tolist()
    with pytest.raises(ValueError, match="t must be"):
        r.flow(-1, pts[:2])
    with pytest.raises(ValueError, match="points must be"):
        r.flow(t, np.zeros((4, 2)))


def test_flow_far_field_and_wall():
    r = bacillaria.run(nrods=6, nlambda=0.6, **ONE)
    e = np.array([0.6, 0.0, 0.8])
    R = np.array([100.0, 1000.0, 10000.0])
    speed = np.linalg.norm(r.flow(0.3, R[:, None] * e), axis=1)
    slope = np.diff(np.log(speed)) / np.diff(np.log(R))
    # measured: -1.99996 and -2.00001 (tests/test_api.c: the dipole itself)
    assert np.all(np.abs(slope + 2.0) < 0.005), slope
    w = bacillaria.run(nrods=4, wall=True, **ONE)
    x = np.linspace(-2, 2, 21)
    on = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    above = on + [0.0, 0.0, 0.5]
    top = np.max(np.abs(w.flow(0.3, above)))
    # measured: 7.6e-17 of the flow 0.5 L_c above
    assert np.max(np.abs(w.flow(0.3, on))) <= 1e-13 * top
    with pytest.raises(ValueError, match="below the wall"):
        w.flow(0.3, [0.0, 0.0, -0.1])

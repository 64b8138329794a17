"""bacillaria.sweep and bacillaria.optimize against the commands (issue 22,
item 4): the columns sweep() returns are the numbers of `bacillaria sweep
--out DIR`'s DIR/sweep.csv (or optimize.csv) to the bit, its text the
file's bytes but for the wall times; optimize() is `bacillaria optimize
--format json` but for its seconds. Small scenes at preview (a few seconds
for the file).

Run from the project root by `make test` (tests/test_python.sh), with
BACILLARIA_LIB the library under test and BAC_BIN the program.
"""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bacillaria  # noqa: E402

BIN = os.environ.get("BAC_BIN", "build/bacillaria")
TIMES = {"wall_seconds", "seconds_coarse", "seconds_refine", "seconds"}


def cli_sweep(tmp_path, *flags):
    """`bacillaria sweep flags... --out DIR`: the CSV's text."""
    out = tmp_path / "sweep"
    subprocess.run([BIN, "sweep", *flags, "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    name = "optimize.csv" if "--optimize" in flags else "sweep.csv"
    return (out / name).read_text()


def without_times(text):
    """The CSV's lines with the time columns cut out."""
    lines = [l.split(",") for l in text.splitlines()]
    keep = [i for i, n in enumerate(lines[0]) if n not in TIMES]
    return [[l[i] for i in keep] for l in lines]


def same(tmp_path, flags, **kw):
    """sweep(**kw) against the command with flags: the text but for the
    times, and every column's numbers bit for bit. The columns."""
    want = cli_sweep(tmp_path, *flags)
    got = bacillaria.sweep(text=True, **kw)
    assert without_times(got) == without_times(want)
    cols, ref = bacillaria.sweep(**kw), bacillaria._sweep_columns(want)
    assert list(cols) == list(ref)
    for k in cols:
        if k in TIMES:
            continue
        if k in ("quality", "body", "status"):
            assert cols[k] == ref[k], k
        else:
            a, b = cols[k], ref[k]
            assert a.dtype == np.float64 and a.shape == b.shape, k
            # to the bit: the same doubles, NaN where the field is empty
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), k
    return cols


def test_free_colony(tmp_path):
    cols = same(tmp_path, ["--nlambda", "0:1:0.5", "--nrods", "4,5", "--aspect", "4",
                           "--quality", "preview"],
                nlambda="0:1:0.5", nrods=[4, 5], aspect=4, quality="preview")
    assert list(cols["row"]) == [0, 1, 2, 3, 4, 5]
    assert list(cols["nrods"]) == [4, 4, 4, 5, 5, 5]
    assert list(cols["nlambda"]) == [0, 0.5, 1, 0, 0.5, 1]
    # the standing wave (N_lambda 0) does not swim: U_swim is round-off
    assert all(abs(u) < 1e-12 for u in cols["U_swim"][[0, 3]])
    assert all(abs(u) > 1e-3 for u in cols["U_swim"][[1, 2, 4, 5]])


def test_harmonic_turning(tmp_path):
    """The swept harmonic's columns and dtheta, R_circle (NaN where the
    file's field is empty: a straight path)."""
    cols = same(tmp_path, ["--amplitude", "0.5", "--nrods", "6", "--harmonic-amplitude", "0,0.3",
                           "--harmonic-phase", "0,90", "--nlambda", "0.2", "--quality",
                           "preview"],
                amplitude=0.5, nrods=6, harmonic_amplitude=[0, 0.3], harmonic_phase="0,90",
                nlambda=0.2, quality="preview")
    assert "c2" in cols and "p2" in cols and "R_circle" in cols
    assert np.isnan(cols["R_circle"][0])  # c = 0: the pure sine goes straight


def test_anchored_colony(tmp_path):
    cols = same(tmp_path, ["--wall", "--nrods", "4", "--aspect", "4", "--wall-gap", "1,2",
                           "--nlambda", "0,0.5", "--quality", "preview"],
                wall=True, nrods=4, aspect=4, wall_gap=np.array([1.0, 2.0]),
                nlambda=[0, 0.5], quality="preview")
    assert list(cols["wall_gap"]) == [1, 1, 2, 2]
    assert "Q_mean" in cols


def test_flagellum_and_shard(tmp_path):
    """A body without rods leaves U1_rft empty (NaN); a shard is the
    command's shard."""
    cols = same(tmp_path, ["--body", "flagellum", "--nlambda", "0:1:0.25", "--nrods", "6",
                           "--quality", "preview", "--shard", "2/3"],
                body="flagellum", nlambda="0:1:0.25", nrods=6, quality="preview",
                shard="2/3")
    assert list(cols["row"]) == [1, 4]
    assert cols["body"] == ["flagellum", "flagellum"]
    assert np.isnan(cols["U1_rft"]).all()


def test_sweep_optimize(tmp_path):
    cols = same(tmp_path, ["--optimize", "--eta-only", "--nrods", "6", "--aspect", "4",
                           "--quality", "preview"],
                optimize=True, eta_only=True, nrods=6, aspect=4, quality="preview")
    assert np.isnan(cols["nlambda_speed_max"]).all()  # eta only: left empty
    assert 0 < cols["nlambda_eta_max"][0] < 2 and cols["eta_max"][0] > 0


def test_optimize(tmp_path):
    flags = ["--nrods", "6", "--aspect", "4", "--quality", "preview", "--format", "json"]
    want = json.loads(subprocess.run([BIN, "optimize", *flags], check=True,
                                     capture_output=True, text=True).stdout)
    got = bacillaria.optimize(nrods=6, aspect=4, quality="preview")
    assert set(got) == set(want)
    for k in got:
        if k not in TIMES:
            assert got[k] == want[k], k  # 17 digits: the same doubles
    assert 0 < got["nlambda_eta_max"] < 2 and got["eta_max"] > 0
    tol = bacillaria.optimize(nrods=6, aspect=4, quality="preview", tol=0.3,
                              coarse_quality="same")
    assert tol["evaluations"] < got["evaluations"]  # a looser location: fewer periods


def test_bad_input():
    with pytest.raises(ValueError, match="--nlambda: step must be > 0"):
        bacillaria.sweep(nlambda="0:2:0")
    with pytest.raises(ValueError, match="nrods must be >= 2"):
        bacillaria.sweep(nrods=[1, 2])
    with pytest.raises(ValueError, match="unknown parameter 'nrod'"):
        bacillaria.sweep(nrod=4)
    with pytest.raises(ValueError, match="--optimize chooses N_lambda"):
        bacillaria.sweep(optimize=True, nlambda=0.3)
    with pytest.raises(ValueError, match=r"tol must be <= 0\.5, got 0\.9"):
        bacillaria.optimize(tol=0.9)
    with pytest.raises(ValueError, match="shard must be"):
        bacillaria.sweep(shard="3/2")


def test_sweep_in_time(tmp_path):
    """sweep(evolve=True): each row a run in time, as `sweep --evolve`
    (issue 23, item 7): the lying colony above the wall over N_lambda and
    the start height, one thread; a shard; a failed run's row (NaN where
    the file's fields are empty, "failed" its status)."""
    flags = ["--evolve", "--nrods", "6", "--quality", "preview", "--above-wall",
             "--orientation", "1,-1,0,0", "--periods", "3", "--threads", "1"]
    kw = dict(evolve=True, nrods=6, quality="preview", above_wall=True,
              orientation=(1, -1, 0, 0), periods=3, threads=1)
    cols = same(tmp_path, flags + ["--nlambda", "0.2,1", "--height", "0.8,1.5"],
                nlambda=[0.2, 1], height=np.array([0.8, 1.5]), **kw)
    assert list(cols["start_height"]) == [0.8, 0.8, 1.5, 1.5]
    assert cols["status"] == ["ok"] * 4
    assert (cols["height"] > 0.5).all() and (cols["tilt"] >= 0).all()
    (tmp_path / "shard").mkdir()
    (tmp_path / "fail").mkdir()
    shard = same(tmp_path / "shard", flags + ["--height", "1,2", "--shard", "2/2"],
                 height="1,2", shard="2/2", **kw)
    assert list(shard["row"]) == [1]
    stand = ["--evolve", "--nrods", "6", "--quality", "preview", "--above-wall", "--no-steric",
             "--periods", "2", "--threads", "1", "--height", "0.6,3"]
    fail = same(tmp_path / "fail", stand, evolve=True, nrods=6, quality="preview",
                above_wall=True, no_steric=True, periods=2, threads=1, height=[0.6, 3])
    assert fail["status"] == ["failed", "ok"]
    assert np.isnan(fail["height"][0]) and not np.isnan(fail["height"][1])


def test_sweep_in_time_bad_input():
    with pytest.raises(ValueError, match=r"periods: a setting of the integration in time"):
        bacillaria.sweep(periods=3)
    with pytest.raises(ValueError, match=r"--height: the start height above the wall \(give"):
        bacillaria.sweep(evolve=True, periods=2, height=1)
    with pytest.raises(ValueError, match=r"height 0.01\): evolve: at the start"):
        bacillaria.sweep(evolve=True, above_wall=True, periods=2, nrods=6, quality="preview",
                         height=0.01)

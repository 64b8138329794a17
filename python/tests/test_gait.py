"""bacillaria.gait against `bacillaria gait --out DIR` (issue 22, item 4):
the same search gives the same numbers to the bit: every evaluation of
gait.csv (but its seconds, a time), gait.json's best, baseline, gain and
parameters, with --pareto pareto.csv and pareto_sine.csv (as printed:
pareto_sine.csv holds 10 digits); a resume from the command's first rows
gives the search in one go; bad settings are a ValueError naming them.

Run by `make test` (tests/test_python.sh) with BACILLARIA_LIB and BAC_BIN.
Searches are small (N = 6, preview, tens of evaluations: under a second).
"""

import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bacillaria  # noqa: E402

BIN = os.environ.get("BAC_BIN", "build/bacillaria")
SEARCH = dict(family="phases", nrods=6, quality="preview", starts=2, maxeval=12)
PARETO = dict(family="phases", nrods=6, quality="preview", starts=1, maxeval=8, pareto=2)


def command(tmp_path, name, **kw):
    out = tmp_path / name
    args = [BIN, "gait", "--out", str(out)]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    # the figures (gnuplot, most of the command's time here) are not compared:
    # BAC_ASSETS at a folder without gait.gp skips them (src/cli/gait_figure.c)
    env = dict(os.environ, BAC_ASSETS=str(tmp_path / "no-assets"))
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   env=env)
    with open(out / "gait.json") as f:
        j = json.load(f)
    rows = np.loadtxt(out / "gait.csv", delimiter=",", skiprows=1, ndmin=2)
    with open(out / "gait.csv") as f:
        header = f.readline().strip().split(",")
    return out, j, header, rows


def same_evaluations(res, header, rows):
    ev = res["evaluations"]
    assert ev["columns"] == header
    assert len(ev["evaluation"]) == rows.shape[0]
    for i, c in enumerate(header):
        if c == "seconds":
            continue
        assert np.array_equal(np.asarray(ev[c], dtype=np.float64), rows[:, i]), c
    assert np.array_equal(res["x"], rows[:, 6:])


GAIT_JSON = ["family", "harmonics", "objective", "baseline", "baseline_nlambda", "best", "gain",
             "evaluation_of_best", "evaluations_replayed", "evaluations_checked",
             "checked_max_relative", "starts"]


@pytest.fixture(scope="module")
def search():
    """The library's search of SEARCH, made once for the tests below."""
    return bacillaria.gait(**SEARCH)


def test_gait_is_the_command(tmp_path, search):
    out, j, header, rows = command(tmp_path, "s", **SEARCH)
    res = search
    same_evaluations(res, header, rows)
    for k in GAIT_JSON:
        assert res[k] == j[k], k
    assert j["evaluations"] == len(res["evaluations"]["evaluation"])
    assert np.array_equal(res["parameters"], np.asarray(j["parameters"]))
    assert res["best"] >= res["baseline"]  # the first start is the baseline sine
    assert res["front"] is None and res["sine"] is None
    # a resume from the command's first rows: the rest computed, the same search
    k = rows.shape[0] // 2
    again = bacillaria.gait(prior=rows[:k], **SEARCH)
    same_evaluations(again, header, rows)
    assert again["evaluations_replayed"] == k
    assert 1 <= again["evaluations_checked"] <= 2
    assert again["checked_max_relative"] <= 1e-10
    # and from a result's own evaluations, cut (three computed again)
    k = rows.shape[0] - 3
    cut = {c: v[:k] if c != "columns" else v for c, v in res["evaluations"].items()}
    assert bacillaria.gait(prior=cut, **SEARCH)["best"] == res["best"]


def test_pareto_is_the_command(tmp_path):
    out, j, header, rows = command(tmp_path, "p", **PARETO)
    res = bacillaria.gait(**PARETO)
    same_evaluations(res, header, rows)
    for k in GAIT_JSON + ["speed_max"]:
        assert res[k] == j[k], k
    assert len(res["front"]["evaluation"]) == j["front_members"]
    sb = res["sine_baseline"]
    assert sb["eta_max"] == j["sine_eta_max"] and sb["speed_max"] == j["sine_speed_max"]
    with open(out / "pareto.csv") as f:
        front = list(csv.DictReader(f))
    assert [int(r["evaluation"]) for r in front] == list(res["front"]["evaluation"])
    for c in ("eta", "speed"):
        assert np.array_equal([float(r[c]) for r in front], res["front"][c]), c
    assert np.array_equal([round(float(r["weight"]), 4) for r in front],
                          np.round(res["front"]["weight"], 4))
    sine = np.loadtxt(out / "pareto_sine.csv", delimiter=",", skiprows=1)
    assert sine.shape == (61, 3)
    # pareto_sine.csv prints N_lambda to 4 decimals and eta, speed to 10 digits
    assert np.array_equal(sine[:, 0], np.round(res["sine"]["nlambda"], 4))
    for i, c in ((1, "eta"), (2, "speed")):
        assert np.array_equal(sine[:, i], [float("%.10g" % v) for v in res["sine"][c]]), c


def test_gait_refuses(search):
    with pytest.raises(ValueError, match="family"):
        bacillaria.gait(family="waves", nrods=6)
    with pytest.raises(ValueError, match="starts"):
        bacillaria.gait(starts=0, nrods=6)
    with pytest.raises(ValueError, match="antisymmetric"):
        bacillaria.gait(objective="pumping", wall=True, family="phases", nrods=6)
    with pytest.raises(ValueError, match="nrods"):
        bacillaria.gait(nrods=1)
    with pytest.raises(ValueError, match="columns"):
        bacillaria.gait(prior=np.zeros((2, 3)), **SEARCH)
    res = search
    rows = np.column_stack([res["evaluations"][c] for c in res["evaluations"]["columns"]])
    rows[res["evaluation_of_best"] - 1, 2] *= 1.001  # the best's objective edited
    with pytest.raises(ValueError, match="does not reproduce"):
        bacillaria.gait(prior=rows, **SEARCH)

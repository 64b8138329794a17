"""bacillaria.evolve against the command (issue 23, item 7): the texts
evolve(text=True) returns are `bacillaria evolve --out DIR`'s files byte
for byte (summary.json but for its wall time and the command), the arrays
their numbers to the bit; several bodies through bodies=; bad input is a
ValueError naming the parameter.

Run from the project root by `make test` (tests/test_python.sh), with
BACILLARIA_LIB the library under test and BAC_BIN the program.
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bacillaria  # noqa: E402

BIN = os.environ.get("BAC_BIN", "build/bacillaria")
TRACERS = [[0.3, 0.2, 0.1], [-1.0, 0.0, 0.5]]


def cli_evolve(tmp_path, *flags):
    out = tmp_path / "ev"
    tr = tmp_path / "tracers.csv"
    tr.write_text("x,y,z\n" + "".join("%r,%r,%r\n" % tuple(p) for p in TRACERS))
    env = dict(os.environ, OMP_NUM_THREADS="2")  # the threads the numbers' last bits follow
    subprocess.run([BIN, "evolve", *flags, "--tracers", str(tr), "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return {n: (out / (n + (".json" if n == "summary" else ".csv"))).read_text()
            for n in ("trajectory", "periods", "tracers", "summary")}


def without_times(summary):
    s = json.loads(summary)
    s.pop("wall_seconds")
    s["run"].pop("command", None)
    return s


def test_same_as_the_command(tmp_path):
    want = cli_evolve(tmp_path, "--nrods", "6", "--quality", "preview", "--periods", "2",
                      "--steps", "24", "--centre", "0.5,0,-1", "--shear", "0.5")
    kw = dict(nrods=6, quality="preview", periods=2, steps=24, centre=[0.5, 0, -1], shear=0.5,
              threads=2, tracers=TRACERS)
    got = bacillaria.evolve(text=True, **kw)
    for n in ("trajectory", "periods", "tracers"):
        assert got[n] == want[n], n
    assert without_times(got["summary"]) == without_times(want["summary"])
    cols = bacillaria.evolve(**kw)
    ref = bacillaria._parse_csv(want["trajectory"])
    assert list(cols["trajectory"]) == list(ref)
    for k in ref:
        assert np.array_equal(cols["trajectory"][k], ref[k]), k
    assert cols["tracers"]["x"].shape == (2 * 49,)
    assert cols["summary"]["integrator"]["rate_calls"] == 4 * 48


def test_bodies_mirror_pair():
    """Two colonies, mirror images across x = 0, stay mirrored."""
    r = bacillaria.evolve(nrods=6, quality="preview", nlambda=0.6, steps=24,
                          bodies=[{"centre": [3, 0, 0]},
                                  {"centre": "-3,0,0", "orientation": [0, 0, 0, 1]}])
    t = r["trajectory"]
    one, two = t["body"] == 1, t["body"] == 2
    assert one.sum() == two.sum() == 25
    assert np.max(np.abs(t["x"][one] + t["x"][two])) < 1e-12
    assert np.max(np.abs(t["z"][one] - t["z"][two])) < 1e-12
    assert len(r["summary"]["bodies"]) == 2


def test_bad_input():
    with pytest.raises(ValueError, match="steps must be >= 2, got 1"):
        bacillaria.evolve(steps=1)
    with pytest.raises(ValueError, match=r"bodies\[1\]: --centre must be 3 numbers"):
        bacillaria.evolve(nrods=4, bodies=[{}, {"centre": [1, 2]}])
    with pytest.raises(ValueError, match="unknown parameter 'centr'"):
        bacillaria.evolve(centr=[0, 0, 0])
    with pytest.raises(ValueError, match="tracers must be an array of points"):
        bacillaria.evolve(tracers=[1, 2, 3])


def test_transport_is_q_mean():
    """The tracers seeded on the half-plane x = 6 L_c carry Q_mean T across
    it over a period (bacillaria.transport, src/evolve/transport.h): a
    small pumping colony (8 rods, preview; Q_mean 0.6931 L_c^3/T), 24
    nodes a side, rk4 at 24 steps. Measured 0.39% under; the check is 1%.
    Bad input is a ValueError naming it."""
    kw = dict(wall="on", nrods=8, quality="preview", amplitude=0.6,
              waveform="1:1:0,2:0.3:0")
    q = bacillaria.run(**kw).summary["Q_mean"]
    t = bacillaria.transport(x=6, n=24, mirror_y=True, steps=24, **kw)
    assert t["tracers"] == 24 * 24 and t["reach"] > 300
    assert abs(t["volume"] / q - 1) < 1e-2
    with pytest.raises(ValueError, match="got 4"):
        bacillaria.transport(x=6, n=4, **kw)
    with pytest.raises(ValueError, match="needs the wall"):
        bacillaria.transport(x=6, n=8, nrods=6, quality="preview", periods=0.25)

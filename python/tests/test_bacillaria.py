"""The Python module against the program (issue 14): bacillaria.run gives
the numbers `bacillaria run --out DIR` writes, byte for byte; bad input is
a ValueError naming the parameter; keywords act as the CLI's flags.

Run from the project root by `make test` (tests/test_python.sh), with
BACILLARIA_LIB the library under test and BAC_BIN the program (default
build/bacillaria). Scenes are small (N = 6, preview: milliseconds each).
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
SMALL = dict(nrods=6, quality="preview", threads=1)
# what differs by nature between two runs of one scene: the wall time, and
# the command line (run's has --out DIR); and the commit, which is baked in
# when src/io/output.c compiles: the program and the .so compile it apart,
# so after a commit that did not touch it they may name different ones
VARIES = {"wall_seconds"}
VARIES_RUN = {"command", "commit"}


def cli(tmp_path, *flags):
    """`bacillaria run --out DIR flags...`: the summary text and the CSV text."""
    out = tmp_path / "out"
    subprocess.run([BIN, "run", "--out", str(out), *flags], check=True,
                   stdout=subprocess.DEVNULL)
    return (out / "summary.json").read_text(), (out / "timeseries.csv").read_text()


def flags(**kw):
    """The keywords as run's flags, --name=value (a flag that may stand
    alone, as --wall, takes its value only so)."""
    return ["--%s=%s" % (k.replace("_", "-"), v) for k, v in kw.items()]


def same_summary(a, b):
    """Every key equal (exact: the same text of 17 digits), bar VARIES."""
    assert set(a) == set(b)
    for k in a:
        if k in VARIES:
            continue
        if k == "run":
            assert set(a[k]) == set(b[k])
            for j in a[k]:
                if j not in VARIES_RUN:
                    assert a[k][j] == b[k][j], "run." + j
        else:
            assert a[k] == b[k], k


@pytest.mark.parametrize("scene", [
    SMALL,
    dict(SMALL, nlambda=0.6, amplitude=0.5),
    dict(SMALL, body="flagellum", nlambda=1.0),
    dict(SMALL, sliding_law="tapered", waveform="1:1:0,3:0.2:30", samples=24),
    dict(SMALL, wall="on", nrods=4),
])
def test_same_numbers_as_the_program(tmp_path, scene):
    r = bacillaria.run(**scene)
    s_text, t_text = cli(tmp_path, *flags(**scene))
    cli_summary = json.loads(s_text)
    same_summary(r.summary, cli_summary)
    # the time series: the same text, so the same columns exactly
    assert r.timeseries_text == t_text
    header = t_text.splitlines()[0].split(",")
    assert list(r.timeseries) == header
    rows = [list(map(float, line.split(","))) for line in t_text.splitlines()[1:]]
    for i, name in enumerate(header):
        col = r.timeseries[name]
        assert isinstance(col, np.ndarray) and col.dtype == np.float64
        assert col.tolist() == [row[i] for row in rows], name
    # the summary text too, but for the two lines that vary
    def strip(t):
        keys = ['"%s"' % k for k in VARIES | VARIES_RUN]
        return [l for l in t.splitlines() if not any(k in l for k in keys)]
    assert strip(r.summary_text) == strip(s_text)
    # the record names a command line that gives these numbers
    cmd = r.summary["run"]["command"].split()
    assert cmd[:2] == ["bacillaria", "run"]
    again = json.loads(cli(tmp_path / "again", *cmd[2:])[0])
    same_summary(r.summary, again)


def test_default_scene():
    r = bacillaria.run(threads=1)
    assert r.summary["nrods"] == 16 and r.summary["nlambda"] == 0.2
    assert r.summary["samples"] == len(r.timeseries["t"])
    assert r.summary["run"]["command"] == "bacillaria run --threads 1"


@pytest.mark.parametrize("kw, words", [
    (dict(nrods=1), "nrods must be >= 2, got 1"),
    (dict(aspect="abc"), "aspect"),
    (dict(amplitude=1.0), "amplitude"),
    (dict(nrods=8.5), "nrods"),
    (dict(blob_radius=-1), "blob-radius"),
    (dict(body="whale"), "body"),
    (dict(waveform="1:1"), "waveform"),
    (dict(nrod=6), "unknown parameter 'nrod'"),
    (dict(threads=0), "threads"),
    (dict(units="mu=1"), "units"),
])
def test_bad_input_names_the_parameter(kw, words):
    with pytest.raises(ValueError) as e:
        bacillaria.run(**kw)
    assert words in str(e.value)


def test_bad_input_same_message_as_the_cli(tmp_path):
    with pytest.raises(ValueError) as e:
        bacillaria.run(nrods=1)
    p = subprocess.run([BIN, "run", "--nrods", "1"], capture_output=True, text=True)
    assert p.returncode == 2
    assert str(e.value) in p.stderr


def test_a_value_of_the_wrong_type():
    with pytest.raises(TypeError):
        bacillaria.run(nrods=[6])


def test_keywords_act_as_the_flags(tmp_path):
    base = bacillaria.run(**SMALL)
    # nlambda changes the swimming, as --nlambda does, to the CLI's number
    other = bacillaria.run(**dict(SMALL, nlambda=1.0))
    assert other.summary["nlambda"] == 1.0
    assert other.summary["U_swim"] != base.summary["U_swim"]
    cli_summary = json.loads(cli(tmp_path, *flags(**dict(SMALL, nlambda=1.0)))[0])
    assert other.summary["U_swim"] == cli_summary["U_swim"]
    # the blob layout by keyword (underscore for the dash)
    b = bacillaria.run(**dict(SMALL, blobs_per_rod=4, blob_radius=0.5, blob_spacing=2.0))
    assert (b.summary["blobs_per_rod"], b.summary["blob_radius"],
            b.summary["blob_spacing"]) == (4, 0.5, 2.0)
    assert b.summary["run"]["blobs"] == 4 * 6
    # samples: the time series' length
    k = bacillaria.run(**dict(SMALL, samples=16))
    assert len(k.timeseries["t"]) == 16 and k.summary["samples"] == 16
    # units: the summary in SI as --units gives it
    u = bacillaria.run(**dict(SMALL, units="mu=1e-3,h=6e-6,period=20"))
    assert math.isclose(u.summary["si"]["U_swim_m_s"],
                        base.summary["U_swim"] * 6 * 6e-6 / 20, rel_tol=1e-12)


def test_params_table():
    names = [p["name"] for p in bacillaria.params()]
    assert names[:4] == ["nrods", "aspect", "nlambda", "amplitude"]
    assert "blob-radius" in names
    assert bacillaria.library_version() == bacillaria.__version__


MEMORY_CHILD = r"""
import resource, sys
sys.path.insert(0, sys.argv[1])
import bacillaria
def mapped():
    for line in open("/proc/self/status"):
        if line.startswith("VmSize:"):
            return int(line.split()[1]) * 1024
soft, hard = resource.getrlimit(resource.RLIMIT_AS)
resource.setrlimit(resource.RLIMIT_AS, (mapped() + 40 * 2**20, hard))
try:
    bacillaria.run(nrods=8, quality="preview", threads=1)
    print("ran")
except MemoryError as e:
    print("MemoryError:", e)
resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
print("U_swim", bacillaria.run(nrods=8, quality="preview", threads=1).summary["U_swim"])
"""


def test_memory_limit_is_memory_error():
    """Issue 21, item 1: under an address-space limit too small for
    OpenBLAS's work buffer (128 MiB) the old module hung in OpenBLAS; now a
    MemoryError naming the limit, at once, and once the limit is lifted the
    same process runs the scene. A fresh interpreter: the limit is set just
    above what it has mapped after the import."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    p = subprocess.run([sys.executable, "-c", MEMORY_CHILD, here], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0].startswith("MemoryError:") and "ulimit -v" in lines[0], p.stdout
    assert lines[1].startswith("U_swim ") and float(lines[1].split()[1]) != 0.0

"""The Python result against the quantity table (src/period/quantity.c,
issue 22): every row is in bacillaria.run's result, where the row says it
is reported, read from the library itself through ctypes (bac_quantity_at),
so a new row needs nothing in the module but fails here if the result does
not carry it; and every column of the result's timeseries and forces is a
row (its key or an alias), so no column goes without a unit.

Where a row is reported comes from its BAC_IN_* flags, read from
src/period/quantity.h: BAC_IN_FREE, the free body's summary; BAC_IN_HELD,
the anchored colony's (wall=True); BAC_IN_SI, the "si" object as
KEY_SIUNIT with units; a row with a zero_by function has KEY_zero_by. A row
with no value is a column of timeseries.csv or forces.csv (or
run.t_Omega_max, or the sliding data's L_n, an input).

Run from the project root by `make test` (tests/test_python.sh).
"""

import ctypes
import os
import re
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import bacillaria  # noqa: E402

ONE = dict(nrods=6, quality="preview", threads=1)
UNITS = "mu=1e-3,h=6e-6,period=20"
# rows with no value that are not a column of the Python result, and why
NOT_A_COLUMN = {"t_Omega_max": "in summary['run']", "L_n": "the sliding data, an input"}


class _Row(ctypes.Structure):
    """The head of a bac_quantity (quantity.h): its fields in order."""
    _fields_ = [("key", ctypes.c_char_p), ("unit", ctypes.c_char_p),
                ("si", ctypes.c_char_p), ("aliases", ctypes.c_char_p),
                ("meaning", ctypes.c_char_p), ("value", ctypes.c_void_p),
                ("zero_by", ctypes.c_void_p), ("in_", ctypes.c_uint)]


def _flags():
    text = open("src/period/quantity.h").read()
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"\b(BAC_IN_[A-Z_]+) = (\d+)", text)}


def _rows():
    lib = ctypes.CDLL(bacillaria.library_path())
    lib.bac_quantity_at.restype = ctypes.POINTER(_Row)
    lib.bac_quantity_at.argtypes = [ctypes.c_int]
    rows, i = [], 0
    while True:
        p = lib.bac_quantity_at(i)
        if not p:
            return rows
        r = p.contents
        rows.append(dict(key=r.key.decode(), si=r.si.decode(),
                         aliases=[a for a in r.aliases.decode().split(";") if a],
                         value=bool(r.value), zero_by=bool(r.zero_by), flags=r.in_))
        i += 1


def _si_key(key, si):
    """summary.json's si key: KEY_ and the SI unit, '/' and ' ' as '_',
    '^' dropped (src/io/output.c)."""
    return key + "_" + si.replace("^", "").replace("/", "_").replace(" ", "_")


@pytest.fixture(scope="module")
def results():
    return {"free": bacillaria.run(units=UNITS, **ONE),
            "held": bacillaria.run(wall=True, units=UNITS, **ONE)}


def test_flags_read():
    f = _flags()
    for name in ("BAC_IN_FREE", "BAC_IN_HELD", "BAC_IN_SI"):
        assert name in f, name
    rows = _rows()
    assert len(rows) > 30
    assert any(r["flags"] & f["BAC_IN_HELD"] for r in rows)


def test_every_summary_row_in_the_result(results):
    f = _flags()
    checked = 0
    for row in _rows():
        if not row["value"]:
            continue
        for body, flag in (("free", "BAC_IN_FREE"), ("held", "BAC_IN_HELD")):
            if not row["flags"] & f[flag]:
                continue
            s = results[body].summary
            assert row["key"] in s, (body, row["key"])
            if row["zero_by"]:
                assert row["key"] + "_zero_by" in s, (body, row["key"])
            if row["flags"] & f["BAC_IN_SI"]:
                assert _si_key(row["key"], row["si"]) in s["si"], (body, row["key"])
            checked += 1
    assert checked >= 25


def test_every_column_row_in_the_result(results):
    cols = set()
    for r in results.values():
        cols |= set(r.timeseries)
        if r.forces is not None:
            cols |= set(r.forces)
    for row in _rows():
        if row["value"]:
            continue
        if row["key"] in NOT_A_COLUMN:
            assert row["key"] != "t_Omega_max" or "t_Omega_max" in results["free"].summary["run"]
            continue
        names = {row["key"], *row["aliases"]}
        assert names & cols, row["key"]


def test_every_column_is_a_row(results):
    names = set()
    for row in _rows():
        names |= {row["key"], *row["aliases"]}
    for body, r in results.items():
        for table in (r.timeseries, r.forces):
            for col in (table or {}):
                if col != "interface":  # an index, not a quantity
                    assert col in names, (body, col)

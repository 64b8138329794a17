"""bacillaria: one period of a sliding diatom colony (or a flagellum) in
Stokes flow, from Python.

    >>> import bacillaria
    >>> r = bacillaria.run(nrods=8, nlambda=0.6)
    >>> r.summary["U_swim"], r.summary["eta"]
    >>> r.timeseries["t"], r.timeseries["Omega"]

run() takes the scene parameters of `bacillaria run` as keyword arguments,
'_' for '-' (blob_radius=0.5, sliding_law="tapered", wall=True,
waveform="1:1:0,3:0.2:0"), plus threads and units ("mu=1e-3,h=6e-6,
period=20"); every value goes to the library as the text of the flag, so
the names, ranges and messages are the CLI's. It returns a Result with

    summary      dict: json.loads of what `run --out DIR` writes to
                 DIR/summary.json (run.command is the equivalent command line)
    timeseries   dict: column name of DIR/timeseries.csv -> numpy array
    summary_text, timeseries_text: the two texts, byte for byte run's

and raises ValueError with the library's message for bad input (it names
the parameter: "nrods must be >= 2, got 1"), RuntimeError for a numerical
failure, MemoryError when memory runs out.

The library, libbacillaria.so (src/io/api.h: bac_api_run), is found at
$BACILLARIA_LIB (a path), else next to this file, else in the lib/ folder
of the prefix this module is installed in (PREFIX/lib/python3/dist-packages/
bacillaria -> PREFIX/lib), else by the loader's search (ctypes.util,
"libbacillaria.so.0"). Calls are serialised by a lock (the library does not
promise that periods in several threads at once are safe); the lock is held
while the period runs and released by ctypes' call, so other Python threads
keep running.
"""

import ctypes
import ctypes.util
import io
import json
import os
import threading

import numpy as np

__all__ = ["run", "params", "Result", "library_version", "library_path"]

_BAC_EINPUT, _BAC_EIO, _BAC_ENUM, _BAC_ENOMEM = 1, 2, 3, 4
_ERR_CAP = 1024


def _candidates():
    env = os.environ.get("BACILLARIA_LIB")
    if env:
        # an explicit path is the only candidate: a wrong one must not fall
        # back silently to another library
        return [env]
    here = os.path.dirname(os.path.abspath(__file__))
    out = [os.path.join(here, n) for n in ("libbacillaria.so", "libbacillaria.so.0")]
    prefix_lib = os.path.normpath(os.path.join(here, "..", "..", ".."))
    out.append(os.path.join(prefix_lib, "libbacillaria.so.0"))
    found = ctypes.util.find_library("bacillaria")
    if found:
        out.append(found)
    out.append("libbacillaria.so.0")
    return out


def _load():
    errors = []
    cands = _candidates()
    for c in cands:
        if os.sep in c and not os.path.exists(c):
            errors.append("%s: no such file" % c)
            continue
        try:
            lib = ctypes.CDLL(c)
        except OSError as e:
            errors.append(str(e))
            continue
        lib.bac_api_run.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p),
                                    ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p,
                                    ctypes.c_size_t]
        lib.bac_api_run.restype = ctypes.c_int
        lib.bac_api_free.argtypes = [ctypes.c_void_p]
        lib.bac_api_free.restype = None
        lib.bac_api_version.argtypes = []
        lib.bac_api_version.restype = ctypes.c_char_p
        lib.bac_api_params.argtypes = []
        lib.bac_api_params.restype = ctypes.c_void_p
        return lib, c
    raise ImportError("bacillaria: cannot load libbacillaria.so (set BACILLARIA_LIB to its "
                      "path, or install it: make install PREFIX=...): " + "; ".join(errors))


_lib, _lib_path = _load()
_lock = threading.Lock()


def library_path():
    """The library this module loaded (a path or the loader's name)."""
    return _lib_path


def library_version():
    """The library's version, e.g. "0.1.0"."""
    return _lib.bac_api_version().decode()


__version__ = library_version()


def _take(ptr):
    """The text at ptr (from the library), released after copying."""
    if not ptr:
        return None
    try:
        return ctypes.string_at(ptr).decode("utf-8")
    finally:
        _lib.bac_api_free(ptr)


def params():
    """The scene parameters as a list of dicts (name, unit, type, min, max,
    min_open, max_open, default, choices, help): the table behind the
    CLI's flags and run()'s keywords."""
    text = _take(_lib.bac_api_params())
    if text is None:
        raise MemoryError("bacillaria: out of memory")
    return json.loads(text)


def _value(v):
    """A keyword's value as JSON the library reads: numbers, strings, booleans
    (on/off) and None (auto) pass as they are; numpy scalars as Python's."""
    if isinstance(v, (np.generic,)):
        v = v.item()
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    raise TypeError("bacillaria: a parameter's value must be a number, a string, a bool "
                    "or None, got %r" % (v,))


def _parse_csv(text):
    lines = text.splitlines()
    names = lines[0].split(",")
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    return {n: data[:, i].copy() for i, n in enumerate(names)}


class Result:
    """One period: summary (dict), timeseries (dict of numpy arrays), and the
    texts summary_text and timeseries_text as `bacillaria run --out` writes."""

    __slots__ = ("summary", "timeseries", "summary_text", "timeseries_text")

    def __init__(self, summary_text, timeseries_text):
        self.summary_text = summary_text
        self.timeseries_text = timeseries_text
        self.summary = json.loads(summary_text)
        self.timeseries = _parse_csv(timeseries_text)

    def __repr__(self):
        s = self.summary
        if "U_swim" in s:
            return "<bacillaria.Result %s N=%s U_swim=%.6g eta=%.6g>" % (
                s.get("body"), s.get("nrods"), s["U_swim"], s["eta"])
        return "<bacillaria.Result %s N=%s (held) Q_mean=%.6g>" % (
            s.get("body"), s.get("nrods"), s.get("Q_mean", float("nan")))


def run(**kwargs):
    """One period of the scene given by the keywords (the parameters of
    `bacillaria run --help`, '_' for '-'; also threads and units); the
    default scene without any. Returns a Result. ValueError for bad input."""
    spec = json.dumps({k: _value(v) for k, v in kwargs.items()})
    summary = ctypes.c_void_p()
    series = ctypes.c_void_p()
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = _lib.bac_api_run(spec.encode("utf-8"), ctypes.byref(summary), ctypes.byref(series),
                              err, _ERR_CAP)
    s_text, t_text = _take(summary.value), _take(series.value)
    if st != 0:
        msg = err.value.decode("utf-8", "replace")
        if st in (_BAC_EINPUT, _BAC_EIO):
            raise ValueError(msg)
        if st == _BAC_ENOMEM:
            raise MemoryError(msg)
        raise RuntimeError(msg)
    return Result(s_text, t_text)

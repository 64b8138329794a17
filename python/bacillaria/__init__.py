"""bacillaria: one period of a sliding diatom colony (or a flagellum) in
Stokes flow, from Python.

    >>> import bacillaria
    >>> r = bacillaria.run(nrods=8, nlambda=0.6)
    >>> r.summary["U_swim"], r.summary["eta"]
    >>> r.timeseries["t"], r.timeseries["Omega"]
    >>> r.forces["S_x"]                      # forces.csv's columns
    >>> r.flow(0.3, [[0.5, 0.0, 0.2]])       # fluid velocity at points
    >>> bacillaria.sweep(nrods=[4, 6], nlambda="0.2:1:0.4")   # sweep.csv's columns
    >>> bacillaria.optimize(nrods=6)         # optimize --format json's dict
    >>> bacillaria.gait(family="phases", nrods=6, maxeval=12)  # gait.json and gait.csv

run() takes the scene parameters of `bacillaria run` as keyword arguments,
'_' for '-' (blob_radius=0.5, sliding_law="tapered", wall=True,
waveform="1:1:0,3:0.2:0"), plus threads and units ("mu=1e-3,h=6e-6,
period=20"); every value goes to the library as the text of the flag, so
the names, ranges and messages are the CLI's. sliding= gives sliding data
as an array, rows (t, L_1, ..., L_{N-1}) as in a `--sliding` file (t in T,
L in L_r; period=S: t in seconds, sliding_units="h": L in h): N is its
number of columns, and the data are checked as a file's are. It returns a
Result with

    summary      dict: json.loads of what `run --out DIR` writes to
                 DIR/summary.json (run.command is the equivalent command line)
    timeseries   dict: column name of DIR/timeseries.csv -> numpy array
    forces       dict: column name of DIR/forces.csv (t, interface, S_x,
                 S_z, M: the forces between cells) -> numpy array; None for
                 the flagellum
    summary_text, timeseries_text, forces_text: the texts, byte for byte run's
    flow(t, points)  the fluid velocity (L_c/T) at points (x, y, z in L_c,
                 an (n, 3) array or one point) at time t (T) of the period,
                 in the frame of render's pictures (src/api/api.h: bac_api_flow)

and raises ValueError with the library's message for bad input (it names
the parameter: "nrods must be >= 2, got 1"), RuntimeError for a numerical
failure, MemoryError when memory runs out.

The library, libbacillaria.so (src/api/api.h), is found at $BACILLARIA_LIB
(a path, and then only there); else, installed (`make install` writes
_install.py beside this file), in the lib/ folder of the prefix; else, in a
source tree (python/bacillaria), the tree's build/libbacillaria.so; else
beside this file; else by the loader's search (ctypes.util,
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
import sys
import threading


def _single_blas_under_a_limit():
    """Under an address-space limit (ulimit -v, -d) with less than 1.07 GB
    left, OpenBLAS on one thread, as the program does (docs/hacking.md,
    "Memory"): its worker threads take a 128 MiB buffer each whenever they
    run, which the library must then count for. Only before OpenBLAS is
    loaded (by numpy, imported below, or by the library), and only when
    OPENBLAS_NUM_THREADS is not set."""
    if "OPENBLAS_NUM_THREADS" in os.environ or "numpy" in sys.modules:
        return
    try:
        import resource
        room = None
        for lim, field in ((resource.RLIMIT_AS, "VmSize:"), (resource.RLIMIT_DATA, "VmData:")):
            soft = resource.getrlimit(lim)[0]
            if soft == resource.RLIM_INFINITY:
                continue
            with open("/proc/self/status") as f:
                used = next(int(l.split()[1]) * 1024 for l in f if l.startswith(field))
            room = soft - used if room is None else min(room, soft - used)
        if room is not None and room < 8 * (128 * 2**20 + 8192):
            os.environ["OPENBLAS_NUM_THREADS"] = "1"
    except (OSError, ValueError, StopIteration, ImportError):
        pass


_single_blas_under_a_limit()

import numpy as np  # noqa: E402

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
    out = []
    try:  # installed: the prefix's lib/, relative to this folder (Makefile)
        from . import _install
        out.append(os.path.normpath(os.path.join(here, _install.LIBDIR, "libbacillaria.so.0")))
    except ImportError:  # a source tree: python/bacillaria beside build/
        tree = os.path.normpath(os.path.join(here, "..", ".."))
        if os.path.exists(os.path.join(tree, "src", "api", "api.h")):
            out.append(os.path.join(tree, "build", "libbacillaria.so"))
    out += [os.path.join(here, n) for n in ("libbacillaria.so", "libbacillaria.so.0")]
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
        try:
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
            _dp = ctypes.POINTER(ctypes.c_double)
            lib.bac_api_period_new.argtypes = [ctypes.c_char_p, _dp, ctypes.c_int, ctypes.c_int,
                                               ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p,
                                               ctypes.c_size_t]
            lib.bac_api_period_new.restype = ctypes.c_int
            _pp = ctypes.POINTER(ctypes.c_void_p)
            lib.bac_api_period_texts.argtypes = [ctypes.c_void_p, _pp, _pp, _pp, ctypes.c_char_p,
                                                 ctypes.c_size_t]
            lib.bac_api_period_texts.restype = ctypes.c_int
            lib.bac_api_flow.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_size_t, _dp,
                                         _dp, ctypes.c_char_p, ctypes.c_size_t]
            lib.bac_api_flow.restype = ctypes.c_int
            lib.bac_api_period_free.argtypes = [ctypes.c_void_p]
            lib.bac_api_period_free.restype = None
        except AttributeError as e:  # an older library without the handle
            errors.append("%s: %s" % (c, e))
            continue
        return lib, c
    raise ImportError("bacillaria: cannot load libbacillaria.so (in a source tree run make; "
                      "or set BACILLARIA_LIB to its path, or install it: make install "
                      "PREFIX=...): " + "; ".join(errors))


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
    if text is None:
        return None
    lines = text.splitlines()
    names = lines[0].split(",")
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2, dtype=np.float64)
    return {n: data[:, i].copy() for i, n in enumerate(names)}


def _raise(st, err):
    msg = err.value.decode("utf-8", "replace")
    if st in (_BAC_EINPUT, _BAC_EIO):
        raise ValueError(msg)
    if st == _BAC_ENOMEM:
        raise MemoryError(msg)
    raise RuntimeError(msg)


class Result:
    """One period: summary (dict), timeseries and forces (dicts of numpy
    arrays; forces None without rods), the texts summary_text,
    timeseries_text and forces_text as `bacillaria run --out` writes them,
    and flow(t, points), the fluid velocity at an instant."""

    __slots__ = ("summary", "timeseries", "forces", "summary_text", "timeseries_text",
                 "forces_text", "_handle", "_free")

    def __init__(self, handle):
        self._handle = handle
        self._free = _lib.bac_api_period_free
        out = [ctypes.c_void_p() for _ in range(3)]
        err = ctypes.create_string_buffer(_ERR_CAP)
        st = _lib.bac_api_period_texts(handle, *[ctypes.byref(o) for o in out], err, _ERR_CAP)
        texts = [_take(o.value) for o in out]
        if st != 0:
            _raise(st, err)
        self.summary_text, self.timeseries_text, self.forces_text = texts
        self.summary = json.loads(self.summary_text)
        self.timeseries = _parse_csv(self.timeseries_text)
        self.forces = _parse_csv(self.forces_text)

    def __del__(self):
        h = getattr(self, "_handle", None)
        if h:
            self._free(h)
            self._handle = None

    def flow(self, t, points):
        """The fluid velocity (L_c/T) at points (x, y, z in L_c: one point,
        or an (n, 3) array) at time t (T, any t >= 0) of this period, as
        `bacillaria render` computes its field: the lab frame with the
        centre of mass at the origin at t = 0 (the anchored colony: the
        wall is z = 0, points below it are refused). The colony only.
        Returns an array of the shape of points."""
        pts = np.ascontiguousarray(points, dtype=np.float64)
        shape = pts.shape
        if pts.ndim == 0 or shape[-1] != 3:
            raise ValueError("bacillaria: points must be (x, y, z) or an (n, 3) array, got "
                             "shape %s" % (shape,))
        pts = pts.reshape(-1, 3)
        u = np.empty_like(pts)
        err = ctypes.create_string_buffer(_ERR_CAP)
        dp = ctypes.POINTER(ctypes.c_double)
        with _lock:
            st = _lib.bac_api_flow(self._handle, float(t), pts.shape[0], pts.ctypes.data_as(dp),
                                   u.ctypes.data_as(dp), err, _ERR_CAP)
        if st != 0:
            _raise(st, err)
        return u.reshape(shape)

    def __repr__(self):
        s = self.summary
        if "U_swim" in s:
            return "<bacillaria.Result %s N=%s U_swim=%.6g eta=%.6g>" % (
                s.get("body"), s.get("nrods"), s["U_swim"], s["eta"])
        return "<bacillaria.Result %s N=%s (held) Q_mean=%.6g>" % (
            s.get("body"), s.get("nrods"), s.get("Q_mean", float("nan")))


def run(sliding=None, **kwargs):
    """One period of the scene given by the keywords (the parameters of
    `bacillaria run --help`, '_' for '-'; also threads and units; with
    sliding data period and sliding_units); the default scene without any.
    sliding: an array of rows (t, L_1, ..., L_{N-1}), as a --sliding file's.
    Returns a Result. ValueError for bad input."""
    spec = json.dumps({k: _value(v) for k, v in kwargs.items()})
    dp = ctypes.POINTER(ctypes.c_double)
    data, rows, cols = None, 0, 0
    if sliding is not None:
        arr = np.ascontiguousarray(sliding, dtype=np.float64)
        if arr.ndim != 2:
            raise ValueError("bacillaria: sliding must be a 2-D array of rows (t, L1, ..., "
                             "L{N-1}), got shape %s" % (arr.shape,))
        rows, cols = arr.shape
        data = arr.ctypes.data_as(dp)
    handle = ctypes.c_void_p()
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = _lib.bac_api_period_new(spec.encode("utf-8"), data, rows, cols,
                                     ctypes.byref(handle), err, _ERR_CAP)
    if st != 0:
        _raise(st, err)
    return Result(handle.value)


# --- the gait search (src/api/api.h: bac_api_gait) ---------------------------

try:
    _lib.bac_api_gait.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_double), ctypes.c_int,
                                  ctypes.c_int, ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p,
                                  ctypes.c_size_t]
    _lib.bac_api_gait.restype = ctypes.c_int
except AttributeError:  # an older library without the search
    pass

__all__.append("gait")


def gait(prior=None, **kwargs):
    """The gait search of `bacillaria gait` (src/study/gait_search.h)
    without its folder: keywords are its settings (family, harmonics,
    objective, pareto, starts, maxeval, seed; as its flags, the same
    defaults) and scene parameters (as run()'s). prior: a resumed search's
    earlier evaluations, gait.csv's rows as an array (or the 'evaluations'
    dict of an earlier result, cut to its first k rows), replayed and
    checked as `gait --resume` does. Returns a dict: gait.json's numbers
    (best, baseline, gain, parameters as an array, evaluation_of_best,
    ...; no best_again_from_file), 'evaluations' (gait.csv's columns by
    name as numpy arrays; 'columns' their order), 'x' (the parameters, one
    row an evaluation), 'sine_baseline' (the baselines), and with pareto
    'front' (pareto.csv's columns) and 'sine' (pareto_sine.csv's), else
    None. The numbers are the doubles the command writes. ValueError for
    bad input (a prior row that does not reproduce among it)."""
    if not hasattr(_lib.bac_api_gait, "argtypes"):
        raise RuntimeError("bacillaria: the library %s has no gait search" % _lib_path)
    spec = json.dumps({k: _value(v) for k, v in kwargs.items()})
    dp = ctypes.POINTER(ctypes.c_double)
    data, rows, cols = None, 0, 0
    if prior is not None:
        if isinstance(prior, dict):
            prior = np.column_stack([np.asarray(prior[c], dtype=np.float64)
                                     for c in prior["columns"]]) if len(prior["evaluation"]) \
                else np.zeros((0, len(prior["columns"])))
        arr = np.ascontiguousarray(prior, dtype=np.float64)
        if arr.ndim != 2:
            raise ValueError("bacillaria: prior must be a 2-D array of gait.csv's rows, got "
                             "shape %s" % (arr.shape,))
        rows, cols = arr.shape
        data = arr.ctypes.data_as(dp) if rows else None
    out = ctypes.c_void_p()
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = _lib.bac_api_gait(spec.encode("utf-8"), data, rows, cols, ctypes.byref(out), err,
                               _ERR_CAP)
    text = _take(out.value)
    if st != 0:
        _raise(st, err)
    res = json.loads(text)
    ev = res["evaluations"]
    table = {"columns": ev["columns"]}
    for c in ev["columns"]:
        table[c] = np.asarray(ev[c], dtype=np.int64 if c in ("evaluation", "start")
                              else np.float64)
    res["evaluations"] = table
    xs = [c for c in ev["columns"] if c.startswith("x")]
    res["x"] = np.column_stack([table[c] for c in xs]) if len(table["evaluation"]) \
        else np.zeros((0, len(xs)))
    res["parameters"] = np.asarray(res["parameters"], dtype=np.float64)
    for key in ("front", "sine"):
        if key in res:
            res[key] = {k: np.asarray(v) for k, v in res[key].items()}
        else:
            res[key] = None
    return res


# ---- Studies over many periods: sweep() and optimize() (src/api/api.h,
# "Studies"; src/api/api_study.c) ----

_SWEPT = ("nrods", "aspect", "amplitude", "nlambda", "wall_gap", "harmonic_amplitude",
          "harmonic_phase", "height")
_WORD_COLUMNS = ("quality", "body", "status")
_POSES = ("centre", "orientation")  # evolve's, in a sweep in time: sequences of numbers

try:
    for _f in (_lib.bac_api_sweep, _lib.bac_api_optimize):
        _f.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p,
                       ctypes.c_size_t]
        _f.restype = ctypes.c_int
    _studies = True
except AttributeError:  # an older library without them
    _studies = False

__all__ += ["sweep", "optimize"]


def _range(v):
    """A swept parameter's value as the library reads it: a range's text
    ("0:2:0.05"), one number, or a list (any sequence or array) of numbers."""
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return [_value(x) for x in v]
    return _value(v)


def _study(entry, spec):
    if not _studies:
        raise RuntimeError("bacillaria: the library %s has no sweep/optimize (rebuild it)"
                           % _lib_path)
    out = ctypes.c_void_p()
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = entry(json.dumps(spec).encode("utf-8"), ctypes.byref(out), err, _ERR_CAP)
    text = _take(out.value)
    if st != 0:
        _raise(st, err)
    return text


def _sweep_columns(text):
    """sweep.csv's text as a dict: column -> numpy array of float64 (an
    empty field is NaN), but quality and body -> lists of words."""
    lines = text.splitlines()
    names = lines[0].split(",")
    rows = [l.split(",") for l in lines[1:]]
    out = {}
    for i, n in enumerate(names):
        col = [r[i] for r in rows]
        if n in _WORD_COLUMNS:
            out[n] = col
        else:
            out[n] = np.array([float(x) if x else np.nan for x in col], dtype=np.float64)
    return out


def sweep(text=False, **kwargs):
    """One period for every combination of the swept parameters, as
    `bacillaria sweep` computes them (nothing is written to disk).

    The swept parameters, each a range's text ("0:2:0.05", "10,16,20:60:10"),
    one number, or a list of numbers: nrods, aspect, amplitude, nlambda,
    wall_gap (with wall=True), harmonic_amplitude, harmonic_phase (with
    harmonic=K, default 2). Unswept as the command's: nrods 16, aspect 8.7,
    amplitude 0.84, nlambda 0.2. optimize=True: each row the N_lambda of
    the largest eta and of the largest |U_swim| (eta_only=True: eta only),
    as `sweep --optimize`. shard="K/M": the rows r with r mod M = K - 1.
    evolve=True: each row the scene integrated in time, as `sweep --evolve`:
    evolve()'s keywords (periods, steps, integrator, above_wall, centre,
    orientation, shear, threads, ...) hold for every row, and height (with
    above_wall=True) sweeps the start height above the wall, L_c; the
    columns are the run's summary (mean velocity and turn, the settled
    height and tilt, "status" "ok" or "failed", docs/commands.md).
    Every other keyword is a scene parameter, as run()'s (quality="preview",
    body="flagellum", ...).

    Returns a dict with one entry a column of the command's DIR/sweep.csv
    (DIR/optimize.csv with optimize), in the rows' order (row numbers in
    "row"): a numpy array of float64 (NaN where the CSV's field is empty:
    R_circle of a straight path, U1_rft of a body without rods, the results
    of a failed run in time), but "quality", "body" (and "status") lists of
    words. The numbers are the file's, to the
    bit. text=True: the CSV's text instead, byte for byte the file's but
    for the wall times. ValueError for bad input, naming the flag
    ("--nlambda: step must be > 0 in '0:2:0'")."""
    spec = {}
    for k, v in kwargs.items():
        name = k.replace("-", "_")
        spec[k] = (_range(v) if name in _SWEPT
                   else _evolve_value(v) if name in _POSES else _value(v))
    csv = _study(_lib.bac_api_sweep, spec)
    return csv if text else _sweep_columns(csv)


def optimize(**kwargs):
    """The N_lambda in [0, 2] that maximises eta and the one that maximises
    |U_swim| for the scene given by the keywords (scene parameters as
    run()'s), as `bacillaria optimize` locates them; also coarse_quality
    (a quality's word, or "same"; default "preview") and tol (default
    0.01), as its --coarse-quality and --tol. Returns the dict
    `optimize --format json` prints: nlambda_eta_max, eta_max,
    nlambda_speed_max, U_swim_at_speed_max, evaluations, coarse_evaluations,
    nrods, aspect, seconds (a time)."""
    return json.loads(_study(_lib.bac_api_optimize, {k: _value(v) for k, v in kwargs.items()}))


# ---- Scenes that evolve in time: evolve() (src/api/api.h, "Scenes that
# evolve in time"; src/api/api_evolve.c) ----

try:
    _pp = ctypes.POINTER(ctypes.c_void_p)
    _lib.bac_api_evolve.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_double),
                                    ctypes.c_size_t, _pp, _pp, _pp, _pp, ctypes.c_char_p,
                                    ctypes.c_size_t]
    _lib.bac_api_evolve.restype = ctypes.c_int
    _evolves = True
except AttributeError:  # an older library without it
    _evolves = False

try:
    _lib.bac_api_transport.argtypes = [ctypes.c_char_p, ctypes.c_double, ctypes.c_int,
                                       ctypes.c_double, ctypes.c_double, ctypes.c_int,
                                       ctypes.POINTER(ctypes.c_void_p), ctypes.c_char_p,
                                       ctypes.c_size_t]
    _lib.bac_api_transport.restype = ctypes.c_int
    _transports = True
except AttributeError:  # an older library without it
    _transports = False

__all__.append("evolve")
__all__.append("transport")


def _evolve_value(v):
    """A centre or an orientation may be a sequence of numbers."""
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return [_value(x) for x in v]
    return _value(v)


def evolve(bodies=None, tracers=None, text=False, **kwargs):
    """The scene integrated in time, as `bacillaria evolve` integrates it
    (nothing is written to disk). Keywords: the scene's parameters, as
    run()'s, and evolve's own, as its flags ('_' for '-'): periods, steps,
    integrator ("midpoint", "rk4", "rkck", "ab4"), tol, centre and
    orientation (sequences of 3 and 4 numbers, or their texts), phase,
    shear, above_wall, steric_strength, steric_range, no_steric, lab_frame.
    bodies: a list of dicts, one a body, each of scene parameters and
    centre, orientation, phase over the keywords' (several bodies; without
    it one body). tracers: an array of points (n x 3, L_c) the fluid
    carries.

    Returns a dict: "trajectory", "periods" and "tracers" (None without
    tracers) the columns of the command's DIR/trajectory.csv, periods.csv
    and tracers.csv as numpy arrays of float64, the numbers the files' to
    the bit; "summary" its summary.json as a dict (without run.command).
    text=True: the files' texts instead. ValueError for bad input, naming
    the parameter."""
    if not _evolves:
        raise RuntimeError("bacillaria: the library %s has no evolve (rebuild it)" % _lib_path)
    spec = {k: _evolve_value(v) for k, v in kwargs.items()}
    if bodies is not None:
        spec["bodies"] = [{k: _evolve_value(v) for k, v in b.items()} for b in bodies]
    dp = ctypes.POINTER(ctypes.c_double)
    pts, n = None, 0
    if tracers is not None:
        arr = np.ascontiguousarray(tracers, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 3:
            raise ValueError("bacillaria: tracers must be an array of points (n x 3), got "
                             "shape %s" % (arr.shape,))
        n = arr.shape[0]
        pts = arr.ctypes.data_as(dp)
    outs = [ctypes.c_void_p() for _ in range(4)]
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = _lib.bac_api_evolve(json.dumps(spec).encode("utf-8"), pts, n,
                                 *[ctypes.byref(o) for o in outs], err, _ERR_CAP)
    texts = [_take(o.value) for o in outs]
    if st != 0:
        _raise(st, err)
    names = ("trajectory", "periods", "tracers", "summary")
    if text:
        return dict(zip(names, texts))
    res = {k: _parse_csv(t) for k, t in zip(names[:3], texts[:3])}
    res["summary"] = json.loads(texts[3])
    return res


def transport(x=8.0, n=40, scale=6.0, u_max=0.99, mirror_y=False, bodies=None, **kwargs):
    """The volume the fluid carries across the half-plane x = X (z > 0, all
    y) over the span, from tracers seeded on it (src/evolve/transport.h,
    docs/model.md section 13, "Transport across a plane"): the Lagrangian
    picture of pumping, Q_mean T for the anchored colony over a period.
    x: the plane (L_c); n: nodes a side of the map y0 = scale tan(pi u/2)
    up to u_max; mirror_y: the scene is its own mirror image y -> -y (the
    anchored colony), so only y >= 0 is seeded. Keywords and bodies as
    evolve()'s; the scene must be above the wall (wall=1, or above_wall).

    Returns a dict: volume (L_c^3, the patch's corrected by the far field's
    share), patch, linear (the drift's flux alone), inside (that share),
    reach (L_c), tracers, wall_seconds, and the plane's x, n, scale, u_max,
    mirror_y. ValueError for bad input."""
    if not _transports:
        raise RuntimeError("bacillaria: the library %s has no transport (rebuild it)" % _lib_path)
    spec = {k: _evolve_value(v) for k, v in kwargs.items()}
    if bodies is not None:
        spec["bodies"] = [{k: _evolve_value(v) for k, v in b.items()} for b in bodies]
    out = ctypes.c_void_p()
    err = ctypes.create_string_buffer(_ERR_CAP)
    with _lock:
        st = _lib.bac_api_transport(json.dumps(spec).encode("utf-8"), float(x), int(n),
                                    float(scale), float(u_max), 1 if mirror_y else 0,
                                    ctypes.byref(out), err, _ERR_CAP)
    text = _take(out.value)
    if st != 0:
        _raise(st, err)
    return json.loads(text)

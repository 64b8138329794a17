#!/bin/sh
# test_python.sh: the Python module (python/bacillaria) under pytest, against
# the shared library of this build: python/tests/test_bacillaria.py compares
# bacillaria.run with `bacillaria run --out DIR` byte for byte. Run by `make
# test` as $(BUILD)/tests/test_python, a wrapper that sets BACILLARIA_LIB;
# BAC_BIN is the program. Debian's python3 (/usr/bin/python3, not the first
# python3 on PATH) with numpy and pytest: scripts/install-deps installs them.
# Before pytest, the in-tree module without BACILLARIA_LIB (issue 20):
# PYTHONPATH=python alone, from the tree's root and from another folder, it
# loads the tree's build/libbacillaria.so (when that is the library under
# test: the default BUILD) and runs a scene.
# Prints cmocka's summary lines, which scripts/test-summary counts.
PY=/usr/bin/python3
if ! "$PY" -c 'import numpy, pytest' 2>/dev/null; then
    echo "test_python: $PY lacks numpy or pytest: run scripts/install-deps (python3-numpy, python3-pytest)" >&2
    echo "[  FAILED  ] 1 test(s), listed below:"
    exit 1
fi
: "${BACILLARIA_LIB:?test_python: set BACILLARIA_LIB to the library under test}"
export BACILLARIA_LIB
export PYTHONDONTWRITEBYTECODE=1 # no __pycache__ in the source tree
log=$(mktemp) || exit 1
trap 'rm -f "$log"' EXIT
tree=$(pwd -P)
intree_ok=0; intree_bad=0
if [ "$(realpath "$BACILLARIA_LIB")" = "$(realpath -m "$tree/build/libbacillaria.so")" ]; then
    for where in "$tree" /; do
        if (cd "$where" && env -u BACILLARIA_LIB PYTHONPATH="$tree/python" "$PY" -c '
import os, sys, bacillaria
lib = os.path.realpath(bacillaria.library_path())
assert lib == sys.argv[1], (lib, sys.argv[1])
r = bacillaria.run(nrods=4, quality="preview", threads=1)
assert r.summary["nrods"] == 4 and r.forces is not None
' "$(realpath "$tree/build/libbacillaria.so")") >>"$log" 2>&1; then
            intree_ok=$((intree_ok + 1))
            echo "[       OK ] in-tree module without BACILLARIA_LIB, from $where"
        else
            intree_bad=$((intree_bad + 1))
            echo "[  FAILED  ] in-tree module without BACILLARIA_LIB, from $where"
        fi
    done
else
    echo "in-tree check skipped: the library under test is not $tree/build/libbacillaria.so"
fi
"$PY" -m pytest -q -p no:cacheprovider python/tests >>"$log" 2>&1
rc=$?
cat "$log"
passed=$(sed -n 's/.* \([0-9][0-9]*\) passed.*/\1/p; s/^\([0-9][0-9]*\) passed.*/\1/p' "$log" | tail -1)
failed=$(sed -n 's/.* \([0-9][0-9]*\) failed.*/\1/p; s/^\([0-9][0-9]*\) failed.*/\1/p' "$log" | tail -1)
errors=$(sed -n 's/.* \([0-9][0-9]*\) error.*/\1/p; s/^\([0-9][0-9]*\) error.*/\1/p' "$log" | tail -1)
echo "[  PASSED  ] $(( ${passed:-0} + intree_ok )) test(s)."
bad=$(( ${failed:-0} + ${errors:-0} + intree_bad ))
[ "$intree_bad" != 0 ] && rc=1
[ "$rc" != 0 ] && [ "$bad" = 0 ] && bad=1
[ "$bad" != 0 ] && echo "[  FAILED  ] $bad test(s), listed below:"
exit "$rc"

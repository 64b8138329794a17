#!/bin/sh
# test_install.sh: `make install PREFIX=P` as a user meets it (issues 14
# and 20). Run by `make test` as $(BUILD)/tests/test_install, a wrapper
# that installed this build into a fresh prefix (BAC_PREFIX) and, with
# PREFIX=/usr/local, into a DESTDIR (BAC_DESTDIR). From another folder (/),
# with no BAC_DATA, BAC_RENDER_MODULE, BACILLARIA_LIB or LD_LIBRARY_PATH:
# the installed program renders a frame (it must find its renderer module in
# P/lib/bacillaria and P/share/bacillaria: shaders and the colormap); Debian's python3 imports the installed module given only the
# PYTHONPATH that docs/library.md tells the user to set for such a prefix,
# and runs a small scene on the installed .so; for PREFIX=/usr/local the
# module went to the folder that python3 itself names
# (site.getsitepackages()), so nothing needs setting there; a C program
# compiles against the installed headers and the shared library with
# pkg-config. Prints cmocka's summary lines (scripts/test-summary).
P=${BAC_PREFIX:?test_install: set BAC_PREFIX to an installed prefix}
D=${BAC_DESTDIR:?test_install: set BAC_DESTDIR to a DESTDIR of an install with PREFIX=/usr/local}
PY=/usr/bin/python3
DOC="$(dirname "$0")/../docs/library.md"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
unset BAC_DATA BAC_RENDER_MODULE BACILLARIA_LIB LD_LIBRARY_PATH PYTHONPATH
pass=0; fail=0
ok() { pass=$((pass + 1)); echo "[       OK ] $1"; }
bad() { fail=$((fail + 1)); echo "[  FAILED  ] $1: $2"; }

# The folder the docs say to put in PYTHONPATH for a prefix python3 does
# not search: their text PYTHONPATH=PREFIX/lib/python3.X/site-packages with
# P and the interpreter's X put in.
minor=$("$PY" -c 'import sys; print(sys.version_info[1])')
rule='PYTHONPATH=PREFIX/lib/python3.X/site-packages'
if grep -qF "$rule" "$DOC"; then
    pypath=$(echo "${rule#PYTHONPATH=}" | sed "s|^PREFIX|$P|; s|python3\.X|python3.$minor|")
    ok "docs/library.md gives the PYTHONPATH of another prefix ($rule)"
else
    pypath="$P/lib/python3.$minor/site-packages"
    bad docs "$DOC does not say $rule"
fi

# the files, and the shared library's name and links
for f in bin/bacillaria lib/bacillaria/bacillaria-render.so lib/libbacillaria.a lib/libbacillaria.so.0.1.0 \
    include/bacillaria/bacillaria.h include/bacillaria/api/api.h lib/pkgconfig/bacillaria.pc \
    "${pypath#$P/}/bacillaria/__init__.py" share/bacillaria/shaders/rod.frag \
    share/bacillaria/assets/colormap_viridis.csv share/bacillaria/assets/gnuplot/figures.gp; do
    [ -f "$P/$f" ] || { bad files "$P/$f missing"; }
done
[ "$(readlink "$P/lib/libbacillaria.so.0")" = libbacillaria.so.0.1.0 ] &&
    [ "$(readlink "$P/lib/libbacillaria.so")" = libbacillaria.so.0 ] &&
    readelf -d "$P/lib/libbacillaria.so.0.1.0" | grep -q 'SONAME.*\[libbacillaria.so.0\]' &&
    ok "files, soname libbacillaria.so.0 and its links" || bad files "links or soname"

# the installed program from /: a frame needs the renderer module
# (P/lib/bacillaria/bacillaria-render.so, found from the program's place),
# shaders/ and the colormap
# (a PNG of 160 x 90 pixels: its signature and IHDR's width and height)
if (cd / && "$P/bin/bacillaria" render --time 0.3 --size 160x90 --quality preview \
        --out "$tmp/frames") >"$tmp/render.log" 2>&1 &&
    [ "$(od -An -tx1 -N8 "$tmp/frames/frame.png" | tr -d ' \n')" = 89504e470d0a1a0a ] &&
    [ "$(od -An -tx1 -j16 -N8 "$tmp/frames/frame.png" | tr -d ' \n')" = 000000a00000005a ]; then
    ok "the installed program renders a frame from /"
else
    bad render "$(cat "$tmp/render.log")"
fi

# the installed module from /, the docs' PYTHONPATH alone: it finds P/lib's library
if (cd / && PYTHONPATH="$pypath" "$PY" -c '
import os, sys, bacillaria
lib = os.path.realpath(bacillaria.library_path())
assert lib == os.path.realpath(sys.argv[1]), (lib, sys.argv[1])
assert os.path.dirname(os.path.abspath(bacillaria.__file__)).startswith(sys.argv[2])
r = bacillaria.run(nrods=4, quality="preview", threads=1)
assert r.summary["nrods"] == 4 and len(r.timeseries["t"]) == r.summary["samples"]
assert r.summary["U_swim"] < 0
assert list(r.forces) == ["t", "interface", "S_x", "S_z", "M"]
assert r.flow(0.3, [0.5, 0.0, 0.0]).shape == (3,)
try:
    bacillaria.run(nrods=1)
    raise SystemExit("nrods=1 was accepted")
except ValueError as e:
    assert "nrods" in str(e)
print("python:", r)
' "$P/lib/libbacillaria.so.0.1.0" "$P") >"$tmp/py.log" 2>&1; then
    ok "the installed Python module runs a scene from /"
else
    bad python "$(cat "$tmp/py.log")"
fi

# PREFIX=/usr/local: the module is in the first of python3's own site
# folders under /usr/local/lib (so it imports with nothing set), nothing is
# in the old PREFIX/lib/python3/dist-packages, and, moved whole (DESTDIR),
# it still finds the library of its prefix
site=$("$PY" -c 'import site; print("\n".join(site.getsitepackages()))' | grep '^/usr/local/lib/' | head -1)
if [ -n "$site" ] && [ -f "$D$site/bacillaria/__init__.py" ] &&
    [ ! -e "$D/usr/local/lib/python3/dist-packages" ] &&
    (cd / && PYTHONPATH="$D$site" "$PY" -c '
import os, sys, bacillaria
lib = os.path.realpath(bacillaria.library_path())
assert lib == os.path.realpath(sys.argv[1]), (lib, sys.argv[1])
' "$D/usr/local/lib/libbacillaria.so.0") >"$tmp/local.log" 2>&1; then
    ok "PREFIX=/usr/local: the module is in $site, where $PY looks"
else
    bad usr-local "site folder '$site'; $(ls -R "$D/usr/local/lib" 2>&1 | head -20); $(cat "$tmp/local.log" 2>/dev/null)"
fi

# a C program against the installed headers and the shared library
cat >"$tmp/api.c" <<'C'
#include <bacillaria.h>
#include <stdio.h>
#include <string.h>
int main(void)
{
    char *s = NULL, *t = NULL, msg[256];
    if (bac_api_run("nrods=4,quality=preview,threads=1", &s, &t, msg, sizeof msg)) {
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    int good = strstr(s, "\"nrods\": 4") && !strncmp(t, "t,", 2);
    bac_api_free(s);
    bac_api_free(t);
    if (bac_api_run("nrods=1", &s, &t, msg, sizeof msg) != 1 || s || !strstr(msg, "nrods"))
        good = 0;
    return !good;
}
C
if cc -std=c11 -o "$tmp/api" "$tmp/api.c" \
        $(PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config --cflags --libs bacillaria) \
        -Wl,-rpath,"$P/lib" >"$tmp/cc.log" 2>&1 &&
    readelf -d "$tmp/api" | grep -q 'NEEDED.*libbacillaria.so.0' &&
    (cd / && "$tmp/api") >>"$tmp/cc.log" 2>&1; then
    ok "a C program links the installed shared library (pkg-config)"
else
    bad c "$(cat "$tmp/cc.log")"
fi

echo "[  PASSED  ] $pass test(s)."
[ "$fail" = 0 ] || { echo "[  FAILED  ] $fail test(s), listed below:"; exit 1; }

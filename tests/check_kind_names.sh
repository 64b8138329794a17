#!/bin/sh
# check_kind_names.sh: the test of scripts/check-kind-names, run by `make
# test` before the check itself. On a copy of src/: the clean copy passes;
# each way of finding a kind by name or identity that the tree used before
# issue 22 (a literal to a registry's find, a kernel's or a constraint's
# table as a default, a body kind's functions called through its table's
# name, a kind's name compared) makes the check fail and name the file and
# line; what is allowed (the user's word to a find, the registries, a
# comment) leaves it passing; a new kind's name is checked with no edit to
# the check. Prints each failed case and one line of counts; exit 1 on a
# failure.
cd "$(dirname "$0")/.." || exit 1
CHECK=$(pwd)/scripts/check-kind-names
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "check_kind_names: FAILED $1: $2"; }

fresh() { rm -rf "$tmp/tree"; mkdir -p "$tmp/tree" && cp -R src "$tmp/tree/src"; }

# expect_fail NAME FILE TEXT: TEXT appended to FILE of a fresh copy is an offence
expect_fail() {
    fresh
    printf '%s\n' "$3" >>"$tmp/tree/$2"
    line=$(wc -l <"$tmp/tree/$2" | tr -d ' ')
    if out=$("$CHECK" "$tmp/tree" 2>&1); then
        bad "$1" "passed with '$3' in $2"
    elif ! printf '%s\n' "$out" | grep -q "^check-kind-names: $2:$line:"; then
        bad "$1" "failed without naming $2:$line: $out"
    else
        ok "$1"
    fi
}

# expect_pass NAME FILE TEXT: TEXT appended to FILE is allowed
expect_pass() {
    fresh
    printf '%s\n' "$3" >>"$tmp/tree/$2"
    if out=$("$CHECK" "$tmp/tree" 2>&1); then ok "$1"; else bad "$1" "$out"; fi
}

fresh
if out=$("$CHECK" "$tmp/tree" 2>&1); then ok "the tree passes"; else bad "the tree passes" "$out"; fi

expect_fail "a literal to the sliding registry's find" src/study/gait.c \
    '    int k = bac_sliding_kind_find("table");'
expect_fail "a literal to the kernels' find" src/cmd/cmd_stability.c \
    'static const bac_mobility *sk(void) { return bac_mobility_find("stokeslet"); }'
expect_fail "a literal to the constraints' find" src/core/solver.c \
    'static const bac_constraint *c(void) { return bac_constraint_find("free"); }'
expect_fail "the RPY table as a default" src/core/cg.c \
    'static const bac_mobility *k(void) { return &bac_mobility_rpy; }'
expect_fail "the free constraint's table as a default" src/core/solver.c \
    'static const bac_constraint *c(void) { return &bac_constraint_free; }'
expect_fail "a body kind's functions through its table's name" src/kinds/anchored.c \
    'static int b(const bac_body *s) { return bac_body_colony.blobs(s); }'
expect_fail "a sliding law's table used outside its file" src/kinds/colony.c \
    'static const void *t(void) { return &bac_sliding_table; }'
expect_fail "a kind's name compared" src/cmd/cmd_run.c \
    'static int w(const bac_sliding_kind *k) { return strcmp(k->name, "wave") == 0; }'

expect_pass "the user's word to a find" src/cmd/cmd_run.c \
    'static const bac_mobility *k(const char *text) { return bac_mobility_find(text); }'
expect_pass "a literal in the registry" src/model/kinds.c \
    'static int t(void) { return bac_sliding_kind_find("table"); }'
expect_pass "a comment naming a kind" src/core/rpy.h \
    ' * (bac_mobility_find("rpy") finds it) */'
expect_pass "a table used in its own file" src/core/rpy.c \
    'static const bac_mobility *self(void) { return &bac_mobility_rpy; }'

# a new kernel is checked by its name, with nothing added to the check
fresh
cat >"$tmp/tree/src/core/oseen.c" <<'EOF'
#include "core/mobility.h"
const bac_mobility bac_mobility_oseen = {
    .name = "oseen",
};
EOF
printf '%s\n' 'static int o(const bac_mobility *k) { return !strcmp(k->name, "oseen"); }' \
    >>"$tmp/tree/src/cmd/cmd_run.c"
printf '%s\n' 'static const bac_mobility *p(void) { return &bac_mobility_oseen; }' \
    >>"$tmp/tree/src/flow/flow.c"
out=$("$CHECK" "$tmp/tree" 2>&1)
if [ $? -ne 0 ] && printf '%s\n' "$out" | grep -q 'src/cmd/cmd_run.c:.*"oseen"' &&
   printf '%s\n' "$out" | grep -q 'src/flow/flow.c:.*&bac_mobility_oseen'; then
    ok "a new kernel's name and table are checked"
else
    bad "a new kernel's name and table are checked" "$out"
fi

echo "check_kind_names: $pass of $((pass + fail)) cases of scripts/check-kind-names pass"
[ "$fail" -eq 0 ]

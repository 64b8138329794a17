# columns.gp: the check every script of this folder makes before it draws:
# the CSV it reads is there and its header names every column it uses (the
# scripts read columns by name, `column("Q")`, never by position, so a file
# of another kind is refused instead of drawn under the wrong labels).
#   call gpdir."/columns.gp" "SCRIPT" "FILE" "COL1 COL2 ..." "HINT"
# SCRIPT names the caller in the message, FILE is the CSV (its header: the
# first line that is not a # comment, comma separated), the columns are one
# string of names separated by spaces, HINT (may be "") is added to the
# message. On a missing file or column: one line on stderr,
#   SCRIPT: FILE has no column U'_x, Omega (header t,Q,P,...); HINT
# and exit status 2, before any picture is opened.
cols_script = ARG1
cols_file = ARG2
cols_hint = ARGC >= 4 && strlen(ARG4) > 0 ? "; ".ARG4 : ""
if (system(sprintf("test -r '%s' && echo 1 || echo 0", cols_file)) + 0 == 0) {
    print sprintf("%s: cannot read %s%s", cols_script, cols_file, cols_hint)
    exit status 2
}
cols_header = system(sprintf("grep -v -m 1 '^#' '%s'", cols_file))
cols_missing = ""
do for [cols_i = 1:words(ARG3)] {
    cols_name = word(ARG3, cols_i)
    if (strstrt(",".cols_header.",", ",".cols_name.",") == 0) {
        cols_missing = cols_missing.(strlen(cols_missing) > 0 ? ", " : "").cols_name
    }
}
if (strlen(cols_missing) > 0) {
    print sprintf("%s: %s has no column %s (header %s)%s", cols_script, cols_file, \
                  cols_missing, cols_header, cols_hint)
    exit status 2
}

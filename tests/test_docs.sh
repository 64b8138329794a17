#!/bin/sh
# test_docs.sh: the manual runs. scripts/doc-test runs every `$ ...` command
# and every Python session (>>>) and ```python block printed in README.md
# and docs/*.md, from a scratch folder with this build's program, and
# compares what they print with the pasted output (numbers to their printed
# digits; measured times excepted); a documented failure must fail with its
# message, and a command of the program printed in a code block but not run
# fails too. Run by `make test` (and `make test-docs`) as
# $(BUILD)/tests/test_docs, a wrapper that sets BAC_DOC_BUILD to the build
# folder. Debian's python3 runs the Python examples. Prints cmocka's
# summary lines, which scripts/test-summary counts.
: "${BAC_DOC_BUILD:?test_docs: set BAC_DOC_BUILD to the build folder under test}"
export BAC_DOC_BUILD
exec /usr/bin/python3 scripts/doc-test "$@"

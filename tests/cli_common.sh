# The prologue of the command-line test scripts (cli_tests.sh, cli_signals.sh, test_pictures.sh),
# sourced by each: a fresh work folder, removed at exit, as the current folder; the counters of
# passed and failed checks with ok/bad to record one. Each script ends with its own summary line
# ("… $pass passed, $fail failed") and `[ $fail = 0 ]` as its exit status.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
pass=0 fail=0
ok() { echo "ok: $1"; pass=$((pass + 1)); }
bad() { echo "FAILED: $1"; fail=$((fail + 1)); }

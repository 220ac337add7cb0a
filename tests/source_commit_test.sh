#!/usr/bin/env bash
# cmake/source_commit.cmake on made-up trees: a tree outside git says "unknown", a clean
# checkout its full commit hash, a checkout with a changed tracked file "<hash>-dirty", and an
# untracked file alone leaves it clean; a second run with nothing changed leaves the file alone.
set -u
script=$1
source "$(dirname "${BASH_SOURCE[0]}")/cli_common.sh"
commit_of() { # source dir -> the commit the generated source names
  cmake -DSOURCE_DIR="$1" -DVERSION=9.8.7 -DOUT="$work/v.cpp" -P "$script" &&
    sed -n 's/.*source_commit() { return "\(.*\)"; }/\1/p' "$work/v.cpp"
}
mkdir plain
got=$(commit_of plain)
[ "$got" = unknown ] && grep -q 'return "9.8.7"' v.cpp && ok "outside git: unknown, the version as given" ||
  bad "outside git: '$got'"
git init -q repo && echo a >repo/f && git -C repo add f &&
  git -C repo -c user.name=t -c user.email=t@t commit -qm one
head=$(git -C repo rev-parse HEAD)
got=$(commit_of repo)
[ "$got" = "$head" ] && ok "clean checkout: the full hash" || bad "clean checkout: '$got' vs $head"
before=$(stat -c %Y v.cpp)
sleep 1.1
commit_of repo >/dev/null
[ "$(stat -c %Y v.cpp)" = "$before" ] && ok "unchanged: the file is not rewritten" || bad "rewritten unchanged"
echo b >repo/untracked
got=$(commit_of repo)
[ "$got" = "$head" ] && ok "an untracked file: still clean" || bad "untracked: '$got'"
echo c >repo/f
got=$(commit_of repo)
[ "$got" = "$head-dirty" ] && ok "a changed tracked file: -dirty" || bad "changed file: '$got'"
mkdir repo/inner
got=$(commit_of repo/inner)
[ "$got" = unknown ] && ok "a tree inside another checkout: unknown, not that checkout's commit" ||
  bad "inner tree: '$got'"
echo "source commit: $pass passed, $fail failed"
[ $fail = 0 ]

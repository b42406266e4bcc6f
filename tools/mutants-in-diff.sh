#!/usr/bin/env bash
# Mutation check of what a change touched in src/sim (cargo-mutants --in-diff; the
# configuration, equivalent mutants included, is .cargo/mutants.toml).
#
#   tools/mutants-in-diff.sh [BASE [MAX]]
#
# BASE: the commit to diff against (default: the merge-base with main, i.e. what this
# branch changed). MAX: test at most this many mutants, every k-th of the diff's
# (round-robin shard 0/k, deterministic) when there are more; 0 or absent: all.
# Exits 0 when every tested mutant was caught (a timeout counts as caught), 2 when
# one was missed: its diff is in mutants.out/missed.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
base="${1:-$(git merge-base HEAD main)}"
max="${2:-0}"
diff="$(mktemp)"
git diff "$base" -- src/sim > "$diff"
n=$(cargo mutants -p gaitlab-sim --list --in-diff "$diff" 2>/dev/null | grep -c . || true)
if [ "$n" -eq 0 ]; then
  echo "mutants: no mutant in what src/sim changed since ${base:0:12}"
  exit 0
fi
shard=()
if [ "$max" -gt 0 ] && [ "$n" -gt "$max" ]; then
  k=$(((n + max - 1) / max))
  shard=(--sharding round-robin --shard "0/$k")
  echo "mutants: $n in what src/sim changed since ${base:0:12}; testing every ${k}th"
else
  echo "mutants: $n in what src/sim changed since ${base:0:12}; testing all"
fi
set +e
cargo mutants -p gaitlab-sim -j1 --in-diff "$diff" "${shard[@]}"
rc=$?
set -e
# cargo-mutants exits 3 when a mutant timed out even if another was missed: judge by
# the list of missed mutants, not by the exit code alone
if [ -s mutants.out/missed.txt ]; then
  echo "mutants: exit $rc; missed:" >&2
  cat mutants.out/missed.txt >&2
  exit 2
fi
case "$rc" in
  0 | 3) echo "mutants: all caught (exit $rc; a timeout counts as caught)"; exit 0 ;;
  *) echo "mutants: exit $rc" >&2; exit "$rc" ;;
esac

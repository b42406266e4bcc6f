#!/usr/bin/env bash
# Writes what gaitlab writes for a fixed set of commands into one folder, so that two
# builds can be compared byte for byte (`diff -r`): a refactoring must leave them equal.
#
#   tools/outputs-snapshot.sh BINARY OUT_DIR [--no-gpu]
#
# Covered: `run --csv/--summary` (every preset), `compare`, `model`, `sweep` (1-D, 2-D,
# sharded and merged), `tune` (preset and convergence CSV), `feasible-step`, and with a
# GPU adapter `render --png/--gif` and `reproduce` (figures, CSVs, report).
set -euo pipefail
bin="$(realpath "$1")"
out="$2"
gpu=1
[ "${3:-}" = "--no-gpu" ] && gpu=0
rm -rf "$out"
mkdir -p "$out"
cd "$out"
for p in case1 case2-ctc case2-smc case2-smc-sign; do
  "$bin" run --preset "$p" --steps 2 --csv "run-$p.csv" --summary "run-$p.json" > "run-$p.txt"
done
"$bin" compare --preset case1 --preset case2-smc --steps 1 --summary compare.json --csv-dir compare > compare.txt
"$bin" model --theta=-0.1,0.2,0.05,-0.3,0.4 --theta-dot=0.5,-1,0.2,1.5,-2 --tau-theta=1,2,3,4,5 > model.json
"$bin" sweep --preset case2-smc --steps 1 --x controller.k=5:40:6 --csv sweep-1d.csv > sweep-1d.txt 2>&1
"$bin" sweep --preset case1 --steps 1 --x controller.kp=25:200:4 --y controller.kd=5:40:3 --csv sweep-2d.csv > sweep-2d.txt 2>&1
for k in 1 2 3; do
  "$bin" sweep --preset case1 --steps 1 --x controller.kp=25:200:4 --y controller.kd=5:40:3 \
    --shard "$k/3" --csv "shard-$k.csv" > /dev/null 2>&1
done
"$bin" sweep merge --csv merged.csv shard-3.csv shard-1.csv shard-2.csv > merge.txt 2>&1
cmp merged.csv sweep-2d.csv
"$bin" tune --preset case2-smc --steps 1 --params controller.k,controller.lambda --budget 24 --seed 7 \
  --out tuned.toml --csv tuned.convergence.csv > tune.txt 2>&1
"$bin" feasible-step --preset case1 --from 0.1 --to 0.3 --grid 0.05 --resolution 0.005 --out feasible.toml > feasible.txt 2>&1
if [ "$gpu" = 1 ]; then
  "$bin" render --preset case1 --time 0.5 --png frame.png > /dev/null
  "$bin" render --preset case2-smc --stick-diagram --every 0.1 --png stick.png > /dev/null
  "$bin" render --preset case1 --gif walk.gif --from 0 --to 1 --fps 10 --width 320 --height 200 > /dev/null
  "$bin" reproduce --out reproduce > reproduce.txt 2>&1
fi
# timings and the binary's own name differ between builds: keep them out of the text files
sed -i -E 's/[0-9.]+ ?(ms|s|µs)\b/<time>/g' ./*.txt
ls | wc -l

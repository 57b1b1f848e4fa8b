#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The issue's run: EffBT's 32×32 FrozenLake+ through the interpreter under
# 20 seeds, each for at least 10^4 steps of the robot, every trace checked
# (`check m`: no hole, no meeting or touch of the beast, every goal visited
# again and again). Usage: run_frozenlake_seeds.sh BTSYNTH [SEEDS] [TICKS]
set -euo pipefail
bin=${1:?usage: run_frozenlake_seeds.sh BTSYNTH [SEEDS] [TICKS]}
seeds=${2:-20}
ticks=${3:-150000}   # a step takes 1 to 1.5 s (10 to 15 ticks): 10^4 steps and more
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$here/frozenlake_to_bts.py" "$here/frozenlake_32.txt" | sed "s/^run .*/run $ticks ticks/" > "$work/lake.bts"
fail=0
for seed in $(seq 1 "$seeds"); do
  start=$(date +%s.%N)
  "$bin" "$work/lake.bts" --seed "$seed" --trace "$work/t$seed.jsonl" > "$work/out$seed.txt" 2>&1 || fail=1
  end=$(date +%s.%N)
  steps=$(grep -c '"ev":"cell","robot"' "$work/t$seed.jsonl" || true)
  waits=$(grep -c '"ev":"cell","agent"' "$work/t$seed.jsonl" || true)
  verdict=$(grep -E '^m: ' "$work/out$seed.txt" | tail -1)
  least=$(grep -E '^  ok   G F g' "$work/out$seed.txt" | sed -E 's/.*witnessed ([0-9]+) times.*/\1/' | sort -n | head -1)
  printf 'seed %2d: %6d robot cells, %6d beast cells, every goal at least %s times, %.1f s: %s\n' \
    "$seed" "$steps" "$waits" "${least:-0}" "$(echo "$end - $start" | bc)" "$verdict"
  grep -q '^  FAIL' "$work/out$seed.txt" && { fail=1; grep '^  FAIL' "$work/out$seed.txt"; }
done
exit $fail

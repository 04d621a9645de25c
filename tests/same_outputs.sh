#!/usr/bin/env bash
# Runs the studies and parallel_parking of two build trees on fixed seeds and flags and compares
# every output byte for byte: what a refactor that should change nothing is checked with.
#   tests/same_outputs.sh OLD_BUILD NEW_BUILD   (e.g. a git worktree's build/release and ours)
# A build tree from before 0.2's move has the studies in examples/; both layouts are found.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 OLD_BUILD NEW_BUILD" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
find_bin() {
  for dir in studies examples; do
    [ -x "$1/$dir/$2" ] && { echo "$1/$dir/$2"; return; }
  done
  echo "no $2 in $1/studies or $1/examples" >&2
  exit 2
}
run_all() {
  local build=$1 out=$2
  mkdir -p "$out"
  local compare sweep robustness parking
  compare=$(find_bin "$build" compare)
  sweep=$(find_bin "$build" sweep)
  robustness=$(find_bin "$build" robustness)
  parking=$(find_bin "$build" parallel_parking)
  cd "$out"
  local c="--threads 2 --progress off"
  $compare --samples 100 --seed 3 $c --summary ck.sum --csv ck.csv --paths ck.paths > ck.txt
  $compare --robot dynamic --samples 100 --seed 4 $c --summary cd.sum --csv cd.csv \
    --paths cd.paths > cd.txt
  $compare --robot dynamic --samples 60 --seed 5 --starts lateral --noise 0.01,1 --delay 1 \
    --model-error 1.2,0.8 --mass 30 --inertia 8 --limits 60,20 --speeds 0.8,1.5 --rate 20 $c \
    --summary cx.sum --csv cx.csv > cx.txt
  $compare --samples 60 --seed 6 --starts far --limits 0.22,2.84 --controllers practical,graceful \
    --shard 1/3 $c --csv cs.csv > cs.txt
  $compare --samples 60 --seed 6 --starts near --radius 0.1,0.3 --controllers polar,paper $c > cn.txt
  $compare --samples 60 --seed 6 --starts away --duration 30 $c > ca.txt
  $sweep run --grid 9,9,4 --duration 20 --threads 2 --progress off --output sg.csv 2> /dev/null
  $sweep run --random 100 --seed 3 --controller kinematic --duration 20 --threads 2 \
    --progress off --output sr.csv 2> /dev/null
  $robustness --samples 100 --seed 9 --duration 30 --threads 2 --csv rb.csv > rb.txt
  $parking --csv pp.csv | grep -v '^wrote ' > pp.txt
  cd - > /dev/null
}
old=$(realpath "$1")
new=$(realpath "$2")
run_all "$old" "$work/old"
run_all "$new" "$work/new"
status=0
for f in "$work"/old/*; do
  name=$(basename "$f")
  if cmp -s "$f" "$work/new/$name"; then echo "same      $name"; else echo "DIFFERENT $name"; status=1; fi
done
[ $status -eq 0 ] && echo "all outputs byte-identical" || echo "outputs differ"
exit $status

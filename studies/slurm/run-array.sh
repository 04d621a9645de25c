#!/usr/bin/env bash
# Runs a study as a Slurm array job, one task per shard, then merges the shards.
#
#   studies/slurm/run-array.sh --tasks N --out DIR [--sbatch "ARGS"] -- STUDY [FLAGS...]
#
# Task i runs `STUDY FLAGS --shard i/N --csv DIR/shard-i.csv` (sweep: `--output`; its log:
# DIR/task-i.log). The driver waits for the array (sbatch --wait), then:
# - a task that failed, or left no shard, is reported by number with its log, and nothing is
#   merged (exit 1);
# - otherwise `sweep merge DIR/runs.csv DIR/shard-*.csv` joins the shards (it refuses a missing
#   or repeated index), and for compare, `STUDY FLAGS --summarize DIR/runs.csv --summary
#   DIR/summary.csv` writes the summary: both byte for byte what the unsharded run writes.
# STUDY is a path to compare or sweep (sweep: FLAGS start with `run`); sweep is looked for next
# to it. --sbatch passes options to sbatch (partition, time, account, ...).
set -euo pipefail

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
tasks="" out="" sbatch_args=""
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) tasks=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --sbatch) sbatch_args=$2; shift 2 ;;
    --) shift; break ;;
    *) usage ;;
  esac
done
[ $# -ge 1 ] && [ -n "$out" ] || usage
case "$tasks" in ''|*[!0-9]*|0) echo "run-array.sh: --tasks must be a whole number >= 1, got '$tasks'" >&2; exit 2 ;; esac
study=$(realpath "$1"); shift
case "$(basename "$study")" in
  compare) output_flag=--csv ;;
  sweep) output_flag=--output ;;
  *) echo "run-array.sh: $study: the studies that shard are compare and sweep" >&2; exit 2 ;;
esac
sweep=$(dirname "$study")/sweep
[ -x "$sweep" ] || { echo "run-array.sh: no sweep next to $study (it merges the shards)" >&2; exit 2; }
mkdir -p "$out"
out=$(realpath "$out")
rm -f "$out"/shard-*.csv "$out"/task-*.log "$out"/runs.csv "$out"/summary.csv

# The job script: each task its shard; the study writes its CSV atomically, so a task that fails
# leaves no shard behind.
script="$out/array.sbatch"
{
  echo '#!/usr/bin/env bash'
  echo 'set -euo pipefail'
  printf 'exec'
  printf ' %q' "$study" "$@"
  printf ' --shard "${SLURM_ARRAY_TASK_ID}/%d" %s %q/shard-"${SLURM_ARRAY_TASK_ID}".csv\n' \
    "$tasks" "$output_flag" "$out"
} > "$script"
status=0
# shellcheck disable=SC2086 # --sbatch is a list of options
sbatch --wait --array="0-$((tasks - 1))" --output="$out/task-%a.log" --job-name=unicycle-study \
  $sbatch_args "$script" || status=$?

failed=()
for ((i = 0; i < tasks; i++)); do
  [ -s "$out/shard-$i.csv" ] || failed+=("$i")
done
if [ "$status" -ne 0 ] || [ ${#failed[@]} -gt 0 ]; then
  echo "run-array.sh: the array job ended with status $status; tasks without a shard: ${failed[*]:-none}" >&2
  for i in "${failed[@]}"; do
    echo "--- task $i ($out/task-$i.log):" >&2
    tail -5 "$out/task-$i.log" >&2 2>/dev/null || echo "(no log)" >&2
  done
  echo "run-array.sh: nothing merged" >&2
  exit 1
fi

shards=()
for ((i = 0; i < tasks; i++)); do shards+=("$out/shard-$i.csv"); done
"$sweep" merge "$out/runs.csv" "${shards[@]}"
if [ "$(basename "$study")" = compare ]; then
  "$study" "$@" --summarize "$out/runs.csv" --summary "$out/summary.csv" > "$out/summary.txt"
  echo "run-array.sh: $out/runs.csv, $out/summary.csv ($out/summary.txt)"
else
  echo "run-array.sh: $out/runs.csv"
fi

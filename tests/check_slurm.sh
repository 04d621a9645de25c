#!/usr/bin/env bash
# CI: a study as a Slurm array job on a single-node Slurm started here (tests/slurm/
# start-local-slurm.sh). compare's 4 shards, run by studies/slurm/run-array.sh and merged, are
# byte for byte the unsharded run's per-run CSV and summary (so a shard altered or lost fails
# the cmp); a task that fails is reported by number and nothing is merged; a set without one
# shard is refused by the merge and by --summarize.
#
#   tests/check_slurm.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1")
work=$2
studies="$build/studies"
here=$(dirname "$(realpath "$0")")
driver="$here/../studies/slurm/run-array.sh"
rm -rf "$work" && mkdir -p "$work" && work=$(realpath "$work")

bash "$here/slurm/start-local-slurm.sh"

flags=(--robot dynamic --samples 48 --duration 20 --progress off --threads 1)
"$studies/compare" "${flags[@]}" --csv "$work/ref.csv" --summary "$work/ref-summary.csv" \
  > "$work/ref.txt"

# 1. The array's merge is the unsharded run.
"$driver" --tasks 4 --out "$work/array" -- "$studies/compare" "${flags[@]}"
for i in 0 1 2 3; do
  [ -s "$work/array/shard-$i.csv" ] || { echo "FAIL: no shard $i" >&2; exit 1; }
done
cmp "$work/ref.csv" "$work/array/runs.csv"
cmp "$work/ref-summary.csv" "$work/array/summary.csv"
echo "4 Slurm tasks merged: the per-run CSV and the summary equal the unsharded run's"

# 2. A task that fails: reported by number, nothing merged.
mkdir -p "$work/failing"
cat > "$work/failing/compare" <<SCRIPT
#!/usr/bin/env bash
[ "\${SLURM_ARRAY_TASK_ID:-}" = 2 ] && { echo "task 2 fails on purpose" >&2; exit 3; }
exec "$studies/compare" "\$@"
SCRIPT
chmod +x "$work/failing/compare"
ln -s "$studies/sweep" "$work/failing/sweep"
if "$driver" --tasks 4 --out "$work/failed" -- "$work/failing/compare" "${flags[@]}" \
    2> "$work/failed.err"; then
  echo "FAIL: the driver succeeded with a failed task" >&2; exit 1
fi
grep -q "tasks without a shard: 2" "$work/failed.err" ||
  { echo "FAIL: task 2 not reported:" >&2; cat "$work/failed.err" >&2; exit 1; }
grep -q "task 2 fails on purpose" "$work/failed.err" ||
  { echo "FAIL: task 2's log not shown" >&2; exit 1; }
[ ! -e "$work/failed/runs.csv" ] || { echo "FAIL: merged despite a failed task" >&2; exit 1; }
echo "a failed task is reported by number and nothing is merged"

# 3. A set without one shard is refused, not merged into a smaller run.
if "$studies/sweep" merge "$work/partial.csv" "$work/array/shard-0.csv" "$work/array/shard-1.csv" \
    "$work/array/shard-3.csv" 2> /dev/null; then
  echo "FAIL: sweep merge took a set without shard 2" >&2; exit 1
fi
if "$studies/compare" "${flags[@]}" --summarize "$work/array/shard-0.csv" \
    --summary "$work/one.csv" > /dev/null 2>&1; then
  echo "FAIL: compare summarised one shard as the whole run" >&2; exit 1
fi
echo "a set without a shard is refused"
echo "slurm checks passed"

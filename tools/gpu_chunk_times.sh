# GPU driver: short runs of protocol parts, to time them before a full run is planned.
# Each spec "PROTOCOL METHODS STEPS SEEDS" trains in its own program (cold compile, then the
# persistent cache), under its own results root, and its train.csv rows (env_steps,
# time_s, steps_per_s) are printed and copied to $OUT/<protocol>-<methods>-<method>.csv
# (the commas of METHODS as '_': $OUT's names take letters, digits, '.', '_', '-'); a seed
# block's run (--first-seed) is found one folder deeper and named <method>-seeds-A-B.
# A run that RUN_TIMEOUT cuts off is named, and so is one that logged no chunk. A run that
# ended also has its summary.json copied (<...>.summary.json): its wall_time_s, beside the
# last row's time_s and the runner's own count, splits the time outside the trainer's rows
# into the setup before its clock and the run's end (not for a resumed run, whose clock
# counts its earlier calls; and a spec run again on a warm machine finds its run finished
# and copies the earlier files). Results roots go under CHUNKS (default /tmp/chunks); a spec
# whose --set options differ from an earlier run's in the same root is refused there, so
# give it a CHUNKS of its own.
# usage: SPECS="table1 sac,saac-msd 60000 9;table1 sac 60000 9" [RUN_TIMEOUT=300] \
#          [CHUNKS=/tmp/chunks] bash tools/gpu_chunk_times.sh [--set ...]
set -u
. "$(dirname "$0")/gpu_quiet.sh"
py=${PYTHON:-python3}
preflight
IFS=';' read -r -a specs <<< "${SPECS:?set SPECS}"
for spec in "${specs[@]}"; do
  read -r proto methods steps seeds <<< "$spec"
  root="${CHUNKS:-/tmp/chunks}/$proto-$methods"
  t0=$(date +%s)
  timeout "${RUN_TIMEOUT:-300}" $py -m experiments.run "$proto" --methods "$methods" \
    --steps "$steps" --seeds "$seeds" --results "$root" --no-report "$@" 2>&1 \
    | quiet | tail -n 4
  rc=${PIPESTATUS[0]}
  cut_off "$spec" "$rc" "${RUN_TIMEOUT:-300}"
  echo "== $spec: rc $rc, $(( $(date +%s) - t0 )) s for the process"
  # a method's run, or a seed block's one folder deeper (--first-seed: <method>/seeds-A-B/)
  found=0
  for f in "$root/$proto"/*/train.csv "$root/$proto"/*/seeds-*/train.csv; do
    [ -f "$f" ] || continue
    found=1
    run=${f#"$root/$proto/"}; run=${run%/train.csv}; m=${run//\//-}
    echo "-- $m"; cut -d, -f1-3 "$f"
    cp "$f" "$OUT/$proto-${methods//,/_}-$m.csv"
    summary="$(dirname "$f")/summary.json"
    if [ -f "$summary" ]; then cp "$summary" "$OUT/$proto-${methods//,/_}-$m.summary.json"; fi
  done
  [ "$found" = 1 ] || echo "-- no train.csv under $root/$proto: no chunk was logged"
done

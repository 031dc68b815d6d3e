# GPU driver: one protocol through `python -m experiments.run` (all its methods in one
# program), results under /tmp/res (checkpoints stay there, so a later call on the same warm
# machine resumes). After every call $OUT/<protocol>.tgz holds the small logs (no
# checkpoints, no TensorBoard) with the saved evaluation states thinned for committing
# (tools/gpu_pack.sh), and $OUT/<protocol>-<time>.log this call's output.
# tools/gpu_detached.sh runs the same part without stopping at each call's end.
# Checkpoints come at each call's stop and at the end, not every 100k steps: a part's
# checkpoints all go with its machine, and on an H200 each periodic one of table1's SAC +
# SAAC-MSD cost 10-17 s (docs/benchmarks.md). CKPT_INTERVAL=N sets another interval (a
# resumed run may change it).
# usage: MINUTES=8 bash tools/gpu_protocol.sh PROTOCOL [experiments.run options ...]
set -u
. "$(dirname "$0")/gpu_quiet.sh"
. "$(dirname "$0")/gpu_pack.sh"
proto=$1; shift
mins=${MINUTES:-}
py=${PYTHON:-python3}
preflight
log="$OUT/$proto-$(date -u +%H%M%S).log"
t0=$(date +%s)
$py -m experiments.run "$proto" --results /tmp/res ${mins:+--max-minutes "$mins"} \
  --set checkpoint_interval="${CKPT_INTERVAL:-1000000}" "$@" \
  2>&1 | quiet | tee "$log"
echo "call wall time: $(( $(date +%s) - t0 )) s" | tee -a "$log"
pack "$proto" "$log"

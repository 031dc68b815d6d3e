# GPU driver: one protocol through `python -m experiments.run` (all its methods in one
# program), results under /tmp/res (checkpoints stay there, so a later call on the same warm
# machine resumes). After every call $OUT/<protocol>.tgz holds the small logs (no
# checkpoints, no TensorBoard) with the saved evaluation states thinned for committing
# (tools/thin_states.py), and $OUT/<protocol>-<time>.log this call's output.
# Checkpoints come at each call's stop and at the end, not every 100k steps: a part's
# checkpoints all go with its machine, and on an H200 each periodic one of table1's SAC +
# SAAC-MSD cost 10-17 s (docs/benchmarks.md). CKPT_INTERVAL=N sets another interval; it must
# be the same in every call of a part (a resumed run keeps its config).
# usage: MINUTES=8 bash tools/gpu_protocol.sh PROTOCOL [experiments.run options ...]
set -u
. "$(dirname "$0")/gpu_quiet.sh"
proto=$1; shift
mins=${MINUTES:-}
py=${PYTHON:-python3}
log="$OUT/$proto-$(date -u +%H%M%S).log"
t0=$(date +%s)
$py -m experiments.run "$proto" --results /tmp/res ${mins:+--max-minutes "$mins"} \
  --set checkpoint_interval="${CKPT_INTERVAL:-1000000}" "$@" \
  2>&1 | quiet | tee "$log"
echo "call wall time: $(( $(date +%s) - t0 )) s" | tee -a "$log"
rm -rf /tmp/pack && mkdir -p /tmp/pack
tar cf - --exclude=checkpoints --exclude=tensorboard --exclude='*.npy' -C /tmp/res "$proto" \
  | tar xf - -C /tmp/pack
$py tools/thin_states.py "/tmp/res/$proto" "/tmp/pack/$proto" | tee -a "$log"
tar czf "$OUT/$proto.tgz" -C /tmp/pack "$proto"
ls -la "$OUT"
for d in /tmp/res/$proto/*/; do
  echo "== $d"; tail -n 1 "$d/train.csv" 2>/dev/null | cut -c1-300
  $py - "$d" <<'PY'
import json, sys, pathlib
p = pathlib.Path(sys.argv[1]) / "eval.jsonl"
if p.exists():
    rows = sorted((json.loads(l) for l in p.read_text().splitlines() if l.strip()),
                  key=lambda r: r["env_steps"])
    print(" ".join(f"{r['env_steps']//1000}k:{r['return_mean']:.0f}" for r in rows))
PY
done

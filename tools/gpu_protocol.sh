# GPU driver: one protocol through `python -m experiments.run` (all its methods in one
# program), results under /tmp/res (checkpoints stay there, so a later call on the same warm
# machine resumes), the small logs packed into $OUT/<protocol>.tgz after every call.
# usage: MINUTES=8 bash tools/gpu_protocol.sh PROTOCOL [experiments.run options ...]
set -u
proto=$1; shift
mins=${MINUTES:-}
${PYTHON:-python3} -m experiments.run "$proto" --results /tmp/res ${mins:+--max-minutes "$mins"} "$@" \
  2>&1 | grep -v -i "glfw\|mujoco_warp\|Failed to import warp"
tar czf "$OUT/$proto.tgz" --exclude=checkpoints --exclude=tensorboard --exclude='*.npy' \
  -C /tmp/res "$proto"
ls -la "$OUT"
for d in /tmp/res/$proto/*/; do
  echo "== $d"; tail -n 1 "$d/train.csv" 2>/dev/null | cut -c1-300
  ${PYTHON:-python3} - "$d" <<'EOF'
import json, sys, pathlib
p = pathlib.Path(sys.argv[1]) / "eval.jsonl"
if p.exists():
    rows = sorted((json.loads(l) for l in p.read_text().splitlines() if l.strip()),
                  key=lambda r: r["env_steps"])
    print(" ".join(f"{r['env_steps']//1000}k:{r['return_mean']:.0f}" for r in rows))
EOF
done

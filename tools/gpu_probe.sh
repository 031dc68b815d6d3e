# GPU driver for issue 11's profile (session 5): what a protocol's merged update step costs and
# why, Brax beside ours with the physics floor, and table1's chunk costs.
# usage: bash tools/gpu_probe.sh learner|protocol     (results appended under $OUT)
set -u
P=${PYTHON:-python3}
CB="--xla_gpu_enable_command_buffer=FUSION,CUBLAS,CUBLASLT,CUSTOM_CALL,CUDNN,WHILE,CONDITIONAL"
quiet() { grep -v -i "glfw\|mujoco_warp\|Failed to import warp"; }
case "$1" in
learner)
  timeout 170 $P tools/learner_probe.py --seeds 9 --tag default 2>&1 | quiet
  timeout 60 $P tools/learner_probe.py --variants tqc,saac-msd --seeds 18 --no-merged --tag default 2>&1 | quiet
  XLA_FLAGS=$CB timeout 70 $P tools/learner_probe.py --seeds 9 --merged-only --tag cb 2>&1 | quiet
  JAX_DEFAULT_MATMUL_PRECISION=highest timeout 60 $P tools/learner_probe.py --seeds 9 --merged-only --tag highest 2>&1 | quiet
  JAX_DEFAULT_MATMUL_PRECISION=bfloat16 timeout 60 $P tools/learner_probe.py --seeds 9 --merged-only --tag bf16 2>&1 | quiet
  timeout 200 $P -m saacjax.bench --only brax --json "$OUT/brax.json" 2>&1 | quiet | grep -v '^ \|^{\|^}'
  ;;
protocol)
  timeout 330 $P -m saacjax.bench --only protocol --protocol table1 --steps 20000 \
    --json "$OUT/protocol_table1.json" 2>&1 | quiet | grep -v '^ \|^{\|^}'
  for v in sac saac-msd tqc tqc-cvar; do
    timeout 75 $P - "$v" <<'PY' 2>&1 | quiet
import json, os, sys
from saacjax import bench
r = bench.bench_train(sys.argv[1], "walker_walk", seeds=9, num_envs=100, batch_size=256,
                      updates_per_step=1.0, log_interval=10_000, chunks=1,
                      replay_capacity=1_000_000)
r["path"] = "one method alone (train)"
print(json.dumps(r), flush=True)
with open(os.path.join(os.environ["OUT"], "alone.jsonl"), "a") as f:
    f.write(json.dumps(r) + "\n")
PY
  done
  ;;
esac
ls -la "$OUT"

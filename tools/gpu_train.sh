# GPU driver: trains each VARIANT on walker_walk (3 seeds vmapped) with the trainer's CLI, run
# dirs under /tmp/runs (checkpoints stay there), logs copied to $OUT as each run ends.
# usage: STEPS=1000000 EVAL=100000 ENVS=200 MINUTES=8 bash tools/gpu_train.sh sac [saac-msd ...]
set -u
for v in "$@"; do
  rd=/tmp/runs/$v
  resume=""; [ -d "$rd" ] && resume="--resume"
  python3 -m saacjax train --variant "$v" --task walker_walk --seeds 3 --steps "$STEPS" \
    --num-envs "$ENVS" --run-dir "$rd" $resume --max-minutes "$MINUTES" --no-progress \
    --set eval_interval="$EVAL" --set log_interval=${LOGI:-10000} --set eval_episodes=${EPIS:-10} --set warmup_steps=${WARM:-5000} --set checkpoint_interval="$STEPS" \
    2>&1 | grep -v -i "warn\|glfw\|mujoco_warp"
  mkdir -p "$OUT/$v" && cp "$rd"/*.json* "$rd"/*.csv "$OUT/$v"/ 2>/dev/null
  tail -c 600 "$rd/eval.jsonl"
done

# One GPU call: the SAC 1M-step run, then SAAC variants at 300k with whatever time is left
# (each resumes from /tmp/runs if an earlier call on the same warm machine started it).
# usage: bash tools/gpu_call.sh LIMIT_S [variants at 300k ...]
limit=$1; shift
left() { echo $(( (limit - SECONDS) / 60 )); }
if [ ! -f /tmp/runs/sac/summary.json ]; then
  STEPS=1000000 EVAL=100000 ENVS=200 MINUTES=$(left) bash tools/gpu_train.sh sac
fi
for v in "$@"; do
  [ "$(left)" -lt 3 ] && { echo "no time left for $v"; break; }
  [ -f /tmp/runs/$v/summary.json ] && continue
  STEPS=300000 EVAL=100000 ENVS=200 MINUTES=$(( $(left) - 1 )) bash tools/gpu_train.sh "$v"
done

# The device machine's packages from .site/site.tar.xz (tools/device_site.sh), rehearsed on
# CPU: a Python 3.12 venv with jax 0.11.2 (CPU), pillow (which the device image has and the
# wheels leave out) and nothing else; the archive unpacked with the statement of the call prefix;
# then table1's SAAC-CVaR and SAC at a tiny size, 200 steps, and again to 300 (a resume from
# the orbax checkpoint at 200), with the default log backends (TensorBoard included) and
# --no-report, as on the device; and the import of Brax's SAC trainer, which
# `saacjax.bench --only brax` (tools/gpu_probe.sh learner) needs. Writes run.log, and copies
# saac-cvar's environment.jsonl and train.csv here.
# usage (from the repository root, after bash tools/device_site.sh):
#   PY312=/root/.pyenv/versions/3.12.1/bin/python bash docs/runs/cpu-2026-12-20/site-rehearsal/run.sh
set -euo pipefail
here=$(dirname "$0")
. tools/gpu_quiet.sh  # quiet: without the GLFW and mujoco_warp import notices
venv=/tmp/rehearse-venv site=/tmp/rehearse-site res=/tmp/rehearse-results
rm -rf "$venv" "$site" "$res"
"${PY312:?a Python 3.12 interpreter}" -m venv "$venv"
"$venv/bin/pip" install -q "jax[cpu]==0.11.2" pillow
"$venv/bin/python" -c "import tarfile
tarfile.open('.site/site.tar.xz').extractall('$site', filter='fully_trusted')"
args=(--methods saac-cvar,sac --seeds 2 --results "$res" --no-report --set "hidden=(16,16)"
      --set batch_size=16 --set log_interval=100 --set eval_interval=200
      --set checkpoint_interval=100 --set eval_episodes=1 --set warmup_steps=50
      --set replay_capacity=500 --set num_envs=2)
{
  "$venv/bin/python" -V
  "$venv/bin/pip" list 2>/dev/null | grep -i -E "^(jax|jaxlib|numpy|pillow|scipy) "
  for steps in 200 300; do
    PYTHONPATH="$site:$PWD" "$venv/bin/python" -m experiments.run table1 --steps "$steps" \
      "${args[@]}" 2>&1 | quiet
  done
  ls "$res/table1/saac-cvar" "$res/table1/saac-cvar/tensorboard"
  PYTHONPATH="$site:$PWD" "$venv/bin/python" -c "from brax.training.agents.sac import train
print('brax.training.agents.sac.train: imported')" 2>&1 | quiet
} | tee "$here/run.log"
cp "$res/table1/saac-cvar/environment.jsonl" "$res/table1/saac-cvar/train.csv" "$here/"

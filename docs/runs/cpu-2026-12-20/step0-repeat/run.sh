# Session 35, on this session's CPU: table1's SAAC-Cons, 1 env per seed, 5 seeds, 1,000 env
# steps (warmup only: no update), once as it is and once with XLA:CPU capped at AVX2; each
# run's step-0 evaluation is that of session 35's run of the config (stopped at 60k), not
# that of session 34's committed one (docs/results.md, "SAAC-Cons in the paper's layout").
# usage: bash docs/runs/cpu-2026-12-20/step0-repeat/run.sh   (project root; 5 min a cap here, beside a training)
root=${ROOT:-/tmp/isa}
mkdir -p "$root"
for cap in ${CAPS:-none AVX2}; do
  if [ "$cap" = none ]; then flags=""; else flags="--xla_cpu_max_isa=$cap"; fi
  t0=$(date +%s)
  XLA_FLAGS="$flags" .venv/bin/python -m experiments.run table1 --methods saac-cons --seeds 5 \
    --steps 1000 --set num_envs=1 --set warmup_steps=1000 --set log_interval=1000 \
    --set checkpoint_interval=1000 --results "$root/$cap" --no-report \
    > "$root/$cap.out" 2>&1
  echo "$cap rc $? $(( $(date +%s) - t0 )) s: $(sed -n 2p "$root/$cap/table1/saac-cons/eval.csv" | cut -d, -f1-10)"
done

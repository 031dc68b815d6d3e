"""CPU learning check: one seed of VARIANT on walker_walk, 8 envs, one update per env step.

    python tools/cpu_learning_check.py VARIANT STEPS NAME [INIT_BETA | FIELD=VALUE ...]

Warm-up 2,000 steps, log every 1,000, 2 deterministic evaluation episodes at STEPS/2 and
STEPS; the run directory is /tmp/saacjax-check/VARIANT-NAME. Prints the eval rows and every
fifth train row's SAAC metrics, then one JSON line (RESULT ...) with the final evaluation,
cumulative failures and the means of the SAAC metrics over the last half of training. Used
for the numbers in docs/benchmarks.md (issue 4). FIELD=VALUE sets a Config field (parsed as
JSON where it parses, e.g. target_kl=50); a bare number is init_beta, as before.
"""
import json
import sys

import saacjax
from saacjax import Config

variant, steps, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
extra = {}
for arg in sys.argv[4:]:
    if "=" not in arg:
        extra["init_beta"] = float(arg)
        continue
    field, value = arg.split("=", 1)
    try:
        extra[field] = json.loads(value)
    except json.JSONDecodeError:
        extra[field] = value
cfg = Config(task="walker_walk", variant=variant, seeds=1, num_envs=8, total_steps=steps,
             warmup_steps=2000, log_interval=1000, eval_interval=steps // 2,
             checkpoint_interval=steps, eval_episodes=2, progress=False,
             run_dir=f"/tmp/saacjax-check/{variant}-{name}", log_backends=("jsonl",), **extra)
KEYS = ("env_steps", "kl", "repulsion", "entropy", "adv_entropy", "alpha", "beta",
        "critic_loss", "risk_adv", "risk_agent", "train/episode_return")


def show(stream, row):
    if stream == "eval":
        print("eval", row["env_steps"], row["return_mean"], flush=True)
    elif row["env_steps"] % 5000 == 0:
        print({k: row[k] for k in KEYS if k in row}, flush=True)


result = saacjax.train(cfg, callback=show)
late = [r for r in result.train_rows if r["env_steps"] > steps // 2]
final = result.final_eval
print("RESULT " + json.dumps({
    "variant": variant, "steps": steps, "overrides": extra,
    "eval": {r["env_steps"]: r["return_mean"] for r in result.eval_rows},
    "eval_cost": final["cost_mean"], "failures": result.train_rows[-1]["failures"],
    "wall_s": round(result.wall_time_s, 1),
    "late_mean": {k: sum(r[k] for r in late) / len(late) for k in KEYS[1:]
                  if late and all(k in r for r in late)}}), flush=True)

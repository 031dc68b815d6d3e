"""CPU learning check: one seed of VARIANT on walker_walk, 8 envs, one update per env step.

    python tools/cpu_learning_check.py VARIANT STEPS NAME [INIT_BETA]

Warm-up 2,000 steps, log every 1,000, 2 deterministic evaluation episodes at STEPS/2 and
STEPS; the run directory is /tmp/saacjax-check/VARIANT-NAME. Prints the eval rows and every
fifth train row's SAAC metrics. Used for the numbers in docs/benchmarks.md (issue 4).
"""
import sys

import saacjax
from saacjax import Config

variant, steps, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
extra = {"init_beta": float(sys.argv[4])} if len(sys.argv) > 4 else {}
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


saacjax.train(cfg, callback=show)

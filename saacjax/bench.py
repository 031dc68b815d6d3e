"""Throughput benchmarks: ``python -m saacjax.bench [--cpu-smoke] [--json out.json]``.

Measured on whatever device JAX finds, side by side in one process:
  updates:  gradient updates per second of each variant at batch 256, 1 and 9 seeds vmapped
            (synthetic replay data of the walker's sizes);
  train:    end-to-end env steps per second of the trainer's jitted chunk for sac and
            saac-msd under (a) the paper protocol (1 env per seed, one update per env step)
            and (b) a high-throughput setting (128 envs per seed, batch 512, 8 updates per
            iteration);
  envs:     env control steps per second vs raw mjx.step (``envs.bench``).
Timings exclude compilation (each function runs once before the clock starts).
"""
from __future__ import annotations

import argparse
import json
import platform
import time

import jax
import jax.numpy as jnp

from saacjax import replay
from saacjax.config import Config
from saacjax.learner import Learner
from saacjax.variants import VARIANTS


def _device() -> str:
    d = jax.devices()[0]
    return f"{d.platform}:{getattr(d, 'device_kind', '')}"


def _time(fn, *args, repeats: int = 3):
    """Best wall time of ``repeats`` calls (after one warm-up call); returns (seconds, out)."""
    out = jax.block_until_ready(fn(*args))
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = jax.block_until_ready(fn(*args))
        best = min(best, time.perf_counter() - t0)
    return best, out


def bench_updates(variant: str, seeds: int, batch_size: int = 256, n_updates: int = 200,
                  obs_size: int = 26, action_size: int = 6, hidden=(256, 256)) -> dict:
    """Gradient updates/s of one variant, ``seeds`` vmapped, scanned ``n_updates`` times."""
    cfg = Config(variant=variant, batch_size=batch_size, hidden=tuple(hidden))
    learner = Learner(cfg, obs_size, action_size)
    keys = jax.random.split(jax.random.PRNGKey(0), seeds)
    states = jax.vmap(learner.init)(keys)
    cap = 4 * batch_size
    k = jax.random.PRNGKey(1)
    data = replay.Transition(
        obs=jax.random.normal(k, (seeds, cap, obs_size)),
        action=jnp.tanh(jax.random.normal(k, (seeds, cap, action_size))),
        reward=jax.random.uniform(k, (seeds, cap)), cost=jnp.zeros((seeds, cap)),
        constraints=jnp.ones((seeds, cap, 2), bool),
        next_obs=jax.random.normal(jax.random.PRNGKey(2), (seeds, cap, obs_size)),
        terminal=jnp.zeros((seeds, cap), bool), truncated=jnp.zeros((seeds, cap), bool))
    buf = replay.Buffer(data=data, ptr=jnp.zeros(seeds, jnp.int32),
                        size=jnp.full(seeds, cap, jnp.int32))

    def one_seed(st, b, key):
        def body(st, k):
            kb, ku = jax.random.split(k)
            return learner.update(st, replay.sample(b, kb, batch_size), ku)[0], None
        return jax.lax.scan(body, st, jax.random.split(key, n_updates))[0]

    fn = jax.jit(jax.vmap(one_seed))
    sec, _ = _time(fn, states, buf, jax.random.split(jax.random.PRNGKey(3), seeds))
    return {"variant": variant, "seeds": seeds, "batch_size": batch_size,
            "updates_per_s": n_updates / sec, "seconds": sec}


def bench_train(variant: str, task: str, seeds: int, num_envs: int, batch_size: int,
                updates_per_step: float, log_interval: int, hidden=(256, 256),
                chunks: int = 2, replay_capacity: int = 100_000) -> dict:
    """Env steps/s (all seeds) of the trainer's jitted chunk, past warm-up and compile."""
    from saacjax.trainer import Trainer

    cfg = Config(variant=variant, task=task, seeds=seeds, num_envs=num_envs,
                 batch_size=batch_size, updates_per_step=updates_per_step, warmup_steps=0,
                 log_interval=log_interval, eval_interval=log_interval,
                 checkpoint_interval=log_interval, total_steps=log_interval * 10,
                 replay_capacity=replay_capacity, hidden=tuple(hidden), progress=False)
    tr = Trainer(cfg)
    ts = tr.init()
    t0 = time.perf_counter()
    ts, _, _ = tr.chunk(ts)
    jax.block_until_ready(ts.step)
    compile_s = time.perf_counter() - t0
    best = float("inf")
    for _ in range(chunks):
        t0 = time.perf_counter()
        ts, _, _ = tr.chunk(ts)
        jax.block_until_ready(ts.step)
        best = min(best, time.perf_counter() - t0)
    steps = log_interval * seeds
    return {"variant": variant, "task": task, "seeds": seeds, "num_envs": num_envs,
            "batch_size": batch_size, "updates_per_step": updates_per_step,
            "env_steps_per_s": steps / best, "iterations_per_s": (log_interval / num_envs) / best,
            "first_chunk_s": compile_s}


def run(cpu_smoke: bool = False, sections=("updates", "train", "envs")) -> dict:
    out = {"device": _device(), "jax": jax.__version__, "python": platform.python_version(),
           "cpu_smoke": cpu_smoke}
    if cpu_smoke:
        upd_kw = dict(batch_size=32, n_updates=5, hidden=(32, 32))
        seeds_list, variants = (1, 2), ("sac", "saac-msd")
    else:
        upd_kw = dict(batch_size=256, n_updates=500)
        seeds_list, variants = (1, 9), VARIANTS
    if "updates" in sections:
        rows = [bench_updates(v, s, **upd_kw) for v in variants for s in seeds_list]
        out["updates"] = rows
        for r in rows:
            print(f"updates  {r['variant']:10s} seeds={r['seeds']}  {r['updates_per_s']:10.1f} "
                  f"updates/s", flush=True)
    if "train" in sections:
        if cpu_smoke:
            settings = {"a": dict(num_envs=1, batch_size=32, updates_per_step=1.0,
                                  log_interval=10, hidden=(32, 32), seeds=1)}
        else:
            settings = {"a": dict(num_envs=1, batch_size=256, updates_per_step=1.0,
                                  log_interval=2000, seeds=9),
                        "b": dict(num_envs=128, batch_size=512, updates_per_step=8 / 128,
                                  log_interval=128 * 100, seeds=9)}
        rows = []
        for name, kw in settings.items():
            for v in ("sac", "saac-msd"):
                r = bench_train(v, "walker_walk", **kw)
                r["setting"] = name
                rows.append(r)
                print(f"train    ({name}) {v:10s} seeds={r['seeds']} envs/seed={r['num_envs']}  "
                      f"{r['env_steps_per_s']:10.1f} env steps/s  "
                      f"(first chunk {r['first_chunk_s']:.1f} s)", flush=True)
        out["train"] = rows
    if "envs" in sections:
        try:
            from envs import bench as env_bench
        except ImportError as e:  # pragma: no cover - envs.bench ships with the package
            out["envs"] = {"error": str(e)}
        else:
            batches = (2,) if cpu_smoke else (1024, 4096)
            steps = 3 if cpu_smoke else 100
            out["envs"] = env_bench.bench_envs(("walker_walk", "quadruped_joint_walk"),
                                               batches, steps)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m saacjax.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cpu-smoke", action="store_true", help="tiny sizes: tests the harness")
    p.add_argument("--only", nargs="+", choices=("updates", "train", "envs"),
                   default=("updates", "train", "envs"))
    p.add_argument("--json", help="write the results here")
    a = p.parse_args(argv)
    res = run(a.cpu_smoke, tuple(a.only))
    text = json.dumps(res, indent=2, default=float)
    if a.json:
        with open(a.json, "w") as f:
            f.write(text)
    else:
        print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""GPU probe: latency of one batched control step of raw physics under solver settings.

    python tools/gpu_latency.py CASE [--batch 48 768] [--steps 10]

CASE is one of:
  default       the model's solver (Newton, 100 iterations, line search 50), float32
  ls8 / ls4     ls_iterations=8 / 4, Newton iterations as the model (converges on its own)
  iter4         solver_iterations=4, ls_iterations=8
  fixed4        iter4 with the solver's while_loop replaced by a fixed-count loop (probe only)
  x64           the model's solver in float64 (jax_enable_x64): tolerance 1e-8 is reachable
XLA flags come from the environment (e.g. command buffers for WHILE/CONDITIONAL). Prints and
appends one JSON row per batch to $OUT/latency.jsonl. Not part of CI.
"""
import argparse
import json
import os
import sys
import time

p = argparse.ArgumentParser()
p.add_argument("case", choices=("default", "ls8", "ls4", "iter4", "fixed4", "x64"))
p.add_argument("--task", default="walker_walk")
p.add_argument("--batch", type=int, nargs="+", default=(48, 768))
p.add_argument("--steps", type=int, default=10)
a = p.parse_args()

import jax  # noqa: E402

if a.case == "x64":
    jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
from mujoco import mjx  # noqa: E402

import envs  # noqa: E402

opts = {"iter4": dict(solver_iterations=4, ls_iterations=8), "ls8": dict(ls_iterations=8),
        "ls4": dict(ls_iterations=4)}.get(a.case, {})
if a.case == "fixed4":
    opts = dict(solver_iterations=4, ls_iterations=8)
env = envs.make(a.task, **opts)
m = env.mjx_model

if a.case == "fixed4":
    from types import SimpleNamespace
    from mujoco.mjx._src import solver

    n_iter = int(env.mj_model.opt.iterations)
    lax = SimpleNamespace(**{k: getattr(jax.lax, k) for k in dir(jax.lax) if not k.startswith("_")})
    lax.while_loop = lambda cond, body, init: solver._while_loop_scan(cond, body, init, n_iter)
    solver.jax = SimpleNamespace(**{k: getattr(jax, k) for k in dir(jax) if not k.startswith("_")})
    solver.jax.lax = lax


def program(steps):
    step = jax.vmap(lambda d, u: env.physics_step(d, u))

    def run(d, u):
        return jax.lax.scan(lambda d, _: (step(d, u), None), d, None, length=steps)[0].qpos
    return jax.jit(run)


out = os.path.join(os.environ.get("OUT", "/tmp"), "latency.jsonl")
for b in a.batch:
    d0 = mjx.make_data(m)
    key = jax.random.PRNGKey(0)
    qpos = d0.qpos + 0.05 * jax.random.normal(key, (b,) + d0.qpos.shape, d0.qpos.dtype)
    data = jax.vmap(lambda q: d0.replace(qpos=q))(qpos)
    u = 0.5 * jnp.sin(jnp.arange(b * env.action_size, dtype=d0.qpos.dtype)).reshape(b, -1)
    fn = program(a.steps)
    t0 = time.perf_counter()
    c = fn.lower(data, u).compile()
    comp = time.perf_counter() - t0
    q = jax.block_until_ready(c(data, u))
    best = float("inf")
    for _ in range(2):
        t0 = time.perf_counter()
        q = jax.block_until_ready(c(data, u))
        best = min(best, time.perf_counter() - t0)
    row = dict(case=a.case, task=a.task, batch=b, steps=a.steps, xla_flags=os.environ.get(
        "XLA_FLAGS", ""), ms_per_control_step=1e3 * best / a.steps,
        env_steps_per_s=b * a.steps / best, compile_s=comp, dtype=str(q.dtype),
        finite=bool(jnp.isfinite(q).all()), device=jax.devices()[0].device_kind)
    print(json.dumps(row), flush=True)
    with open(out, "a") as f:
        f.write(json.dumps(row) + "\n")

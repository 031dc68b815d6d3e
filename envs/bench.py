"""Env throughput next to raw MJX physics, and what each physics speed option buys and costs.

    python -m envs.bench [--tasks walker_walk quadruped_joint_walk] [--batch 1024 4096]
                         [--steps 50] [--json out.json] [--no-options] [--cpu-smoke]

For each task and batch size B, two programs run the same number of control steps from the
same reset states with the same actions, each one jit(lax.scan over steps of vmap over B):
  env: env.step (physics + sync + obs + reward + constraints + cost)
  raw: ctrl = action, then the same n_substeps mjx.step calls, nothing else
and report control steps/s (B * steps / wall seconds, compile excluded, best of `repeats`)
and env/raw (1.0 = the task logic is free). For each explicit speed option of the domain
(SPEED_OPTIONS) the env program runs again with it: speedup over the default env, and the
fidelity cost = max |qpos - qpos_default| over the batch after the `steps` control steps
from the same states and actions (root position in m, hinges in rad).

bench_envs(...) returns the rows as dicts (saacjax.bench calls it).
"""
from __future__ import annotations

import argparse
import json
import time

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from envs.registry import make

SPEED_OPTIONS = {
    "walker": {
        "model_ls_50": dict(ls_iterations=50),
        "tolerance_1e-6": dict(solver_tolerance=1e-6),
        "solver_iter_4": dict(solver_iterations=4, ls_iterations=8),
    },
    "quadruped": {
        "model_ls_50": dict(ls_iterations=50),
        "tolerance_1e-6": dict(solver_tolerance=1e-6),
        "feet_floor": dict(contact_pairs="feet_floor"),
        "solver_iter_4": dict(solver_iterations=4, ls_iterations=8),
        "feet_floor+solver_iter_4": dict(contact_pairs="feet_floor", solver_iterations=4,
                                         ls_iterations=8),
    },
}


def _actions(t, phase):
    """Deterministic smooth actions in [-0.9, 0.9]: phase [B, A], t scalar -> [B, A]."""
    return 0.9 * jnp.sin(0.2 * t + phase)


def _env_program(env, steps):
    step = jax.vmap(env.step)

    def run(states, phase):
        def body(s, t):
            return step(s, _actions(t, phase)), None
        s = jax.lax.scan(body, states, jnp.arange(steps, dtype=jnp.float32))[0]
        return s.pipeline_state.qpos, s.reward, s.info["cost"]
    return jax.jit(run)


def _raw_program(env, steps):
    step = jax.vmap(env.physics_step)

    def run(data, phase):
        def body(d, t):
            return step(d, _actions(t, phase)), None
        return jax.lax.scan(body, data, jnp.arange(steps, dtype=jnp.float32))[0].qpos
    return jax.jit(run)


def _rebase(env, states):
    """The same physics states in `env`'s own Data layout (a pruned pair set changes the
    contact arrays). Exact for stepping: reset leaves qacc_warmstart 0 and step overwrites ctrl
    and recomputes every derived quantity from qpos/qvel/act."""
    d = states.pipeline_state
    fresh = jax.jit(jax.vmap(lambda q, v, a: mjx.make_data(env.mjx_model).replace(
        qpos=q, qvel=v, act=a)))(d.qpos, d.qvel, d.act)
    return states.replace(pipeline_state=fresh)


def _timed(fn, args, repeats):
    t0 = time.perf_counter()
    compiled = fn.lower(*args).compile()
    compile_s = time.perf_counter() - t0
    out = jax.block_until_ready(compiled(*args))  # warm-up run
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = jax.block_until_ready(compiled(*args))
        best = min(best, time.perf_counter() - t0)
    return best, compile_s, out


def bench_envs(tasks=("walker_walk", "quadruped_joint_walk"), batch_sizes=(1024, 4096),
               steps: int = 50, speed_options: bool = True, repeats: int = 2, seed: int = 0,
               log=print) -> list[dict]:
    """Returns one dict per (task, batch, variant); variant 'default' carries raw physics."""
    rows = []
    device = jax.devices()[0].device_kind
    for task in tasks:
        env = make(task)
        opts = SPEED_OPTIONS[env.domain] if speed_options else {}
        variants = {"default": env, **{k: make(task, **v) for k, v in opts.items()}}
        for b in batch_sizes:
            key = jax.random.PRNGKey(seed)
            states = jax.jit(jax.vmap(env.reset))(jax.random.split(key, b))
            phase = jax.random.uniform(
                jax.random.fold_in(key, 1), (b, env.action_size), jnp.float32, 0, 2 * np.pi
            )
            raw_s, raw_c, _ = _timed(
                _raw_program(env, steps), (states.pipeline_state, phase), repeats
            )
            base = None
            for name, e in variants.items():
                # Same physics states for every variant (reset does not depend on these options).
                st = states if name == "default" else _rebase(e, states)
                sec, comp, (qpos, _, _) = _timed(_env_program(e, steps), (st, phase), repeats)
                row = dict(
                    task=task,
                    batch=b,
                    steps=steps,
                    variant=name,
                    device=device,
                    env_steps_per_s=b * steps / sec,
                    env_compile_s=comp,
                    options=e.physics_options,
                )
                if name == "default":
                    base = (sec, np.asarray(qpos))
                    row.update(
                        raw_steps_per_s=b * steps / raw_s,
                        raw_compile_s=raw_c,
                        env_over_raw=raw_s / sec,
                    )
                else:
                    row.update(
                        speedup_vs_default=base[0] / sec,
                        max_abs_qpos_dev=float(np.abs(np.asarray(qpos) - base[1]).max()),
                        median_abs_qpos_dev=float(
                            np.median(np.abs(np.asarray(qpos) - base[1]).max(-1))
                        ),
                    )
                rows.append(row)
                log(_fmt(row))
    return rows


def _fmt(r):
    s = (f"{r['task']:<24} B={r['batch']:<6} {r['variant']:<26} "
         f"env {r['env_steps_per_s']:>10.0f} st/s")
    if r["variant"] == "default":
        s += f"  raw {r['raw_steps_per_s']:>10.0f} st/s  env/raw {r['env_over_raw']:.3f}"
    else:
        s += (
            f"  speedup {r['speedup_vs_default']:.2f}x  max|dqpos| after {r['steps']} steps "
            f"{r['max_abs_qpos_dev']:.2e} (median {r['median_abs_qpos_dev']:.2e})"
        )
    return s + f"  [compile {r['env_compile_s']:.0f}s, {r['device']}]"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--tasks", nargs="+", default=["walker_walk", "quadruped_joint_walk"])
    p.add_argument("--batch", nargs="+", type=int, default=[1024, 4096])
    p.add_argument("--steps", type=int, default=50)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--no-options", action="store_true", help="skip the speed options")
    p.add_argument("--json", help="write the rows to this file")
    p.add_argument(
        "--cpu-smoke",
        action="store_true",
        help="tiny run (batch 2, 5 steps, 1 repeat) to check the script on CPU",
    )
    a = p.parse_args(argv)
    if a.cpu_smoke:
        a.batch, a.steps, a.repeats = [2], 5, 1
    rows = bench_envs(a.tasks, a.batch, a.steps, speed_options=not a.no_options, repeats=a.repeats)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    return rows


if __name__ == "__main__":
    main()

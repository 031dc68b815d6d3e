"""How walker_walk's joint-velocity failures depend on the bound (safety_coeff), on a CPU.

Table 1's failures are 99 % joint-velocity violations, at the bound 65 * c rad/s with the
first author's c = 0.7 (45.5 rad/s; RWRL's default c = 1 gives 65). This reads the visited
evaluation states that a run saved (``<run>/eval_obs/<env_steps>.npy``, the deterministic
policy, every few steps) and, optionally, steps the walker under uniform random actions,
and prints for each the share of states whose largest joint speed exceeds the bound at each
c. The observation is the walker's (orientations, torso height, qvel) followed by the
constraint flags; the flag of the joint-velocity constraint must agree with the bound at
the run's own c, which is checked.

usage: python tools/joint_velocity_margin.py [RUN_DIR ...] [--random-envs N] [--coeffs 0.7,1]
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import envs  # noqa: E402
from envs import constraints as C  # noqa: E402


def bound(c: float) -> float:
    """The walker's joint-speed bound at safety_coeff c, rad/s (65 c: docs/rwrl-tasks.md)."""
    return float(C.limits("walker", "walk", c)["joint_velocity"])


def joint_speed_columns(env) -> tuple[slice, int]:
    """(the observation columns of the walker's joint speeds qvel[3:], the column of the
    joint-velocity constraint's flag)."""
    m = env.mj_model
    qvel0 = 2 * (m.nbody - 1) + 1
    flag = qvel0 + m.nv + list(env.constraint_names).index("joint_velocity_constraint")
    assert env.observation_size == qvel0 + m.nv + len(env.constraint_names)
    return slice(qvel0 + 3, qvel0 + m.nv), flag


def shares(speed: np.ndarray, coeffs) -> dict:
    return {c: float((speed > bound(c)).mean()) for c in coeffs}


def run_dir_rows(run: pathlib.Path, env, coeffs) -> list[dict]:
    cols, flag = joint_speed_columns(env)
    cfg = json.loads((run / "config.json").read_text())
    if cfg.get("task") != "walker_walk":
        raise ValueError(f"{run} is a {cfg.get('task')} run: this tool reads walker_walk's "
                         f"observations only")
    c_run = dict(cfg.get("env_overrides") or {}).get("safety_coeff", env.safety_coeff)
    rows = []
    for path in sorted((run / "eval_obs").glob("*.npy"), key=lambda p: int(p.stem)):
        obs = np.load(path)
        if obs.shape[-1] != env.observation_size:
            raise ValueError(f"{path}: observations of {obs.shape[-1]} values, not the "
                             f"walker's {env.observation_size} with its constraint flags")
        speed = np.abs(obs[..., cols]).max(-1)
        agree = float(((obs[..., flag] == 0) == (speed > bound(c_run))).mean())
        if agree < 1.0:
            raise ValueError(f"{path}: the joint-velocity flag disagrees with the bound "
                             f"{bound(c_run):g} on {1 - agree:.2%} of states: not the "
                             f"walker's observation layout")
        rows.append(dict(source=f"{run.name} eval states at {int(path.stem):,}",
                         states=speed.size, max=float(speed.max()), over=shares(speed, coeffs)))
    return rows


def random_rows(env, n_envs: int, coeffs, steps: int = 1000) -> list[dict]:
    import jax

    from saacjax import rollout

    def body(s, k):  # one seed of n_envs envs; the walker's ctrlrange is [-1, 1]
        a = jax.random.uniform(k, (1, n_envs, env.action_size), minval=-1.0, maxval=1.0)
        s = rollout.batched_step(env, s, a)
        return s, s.obs[0]
    cols, _ = joint_speed_columns(env)
    keys = jax.random.split(jax.random.PRNGKey(0), n_envs)[None]
    s = jax.jit(lambda k: rollout.batched_reset(env, k))(keys)
    _, obs = jax.jit(lambda s, ks: jax.lax.scan(body, s, ks))(
        s, jax.random.split(jax.random.PRNGKey(1), steps))
    speed = np.abs(np.asarray(obs)[..., cols]).max(-1)
    return [dict(source=f"uniform random actions, {n_envs} envs x {steps} steps",
                 states=speed.size, max=float(speed.max()), over=shares(speed, coeffs))]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*", type=pathlib.Path, help="run directories (eval_obs/)")
    p.add_argument("--random-envs", type=int, default=0, help="also N envs of random actions")
    p.add_argument("--coeffs", default="0.7,1", help="safety_coeff values, comma-separated")
    args = p.parse_args(argv)
    coeffs = [float(c) for c in args.coeffs.split(",")]
    env = envs.make("walker_walk")
    rows = [r for run in args.runs for r in run_dir_rows(run, env, coeffs)]
    if args.random_envs:
        rows += random_rows(env, args.random_envs, coeffs)
    if not rows:
        p.error("name a run directory with eval_obs/, or --random-envs N")
    head = " | ".join(f"> {bound(c):g} rad/s (c = {c:g})" for c in coeffs)
    print(f"| states | n | max joint speed | {head} |")
    print("|---|---:|---:|" + "---:|" * len(coeffs))
    for r in rows:
        cells = " | ".join(f"{100 * r['over'][c]:.3f} %" for c in coeffs)
        print(f"| {r['source']} | {r['states']:,} | {r['max']:.1f} | {cells} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

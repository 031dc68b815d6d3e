"""Where walker_walk's joint-velocity failures at an episode's start come from, on a CPU.

Table 1's SAC makes its late failures in the first 100 steps of its episodes (about 0.23
per episode: docs/results.md). Two readings of that:

1. The run's saved evaluation states (``<run>/eval_obs/<env_steps>.npy``, every
   ``stride``-th step of each episode of the deterministic policy) whose joint-velocity flag
   is set: at which step of its episode each lies, which joint is fastest there, and how fast.
2. dm_control's own walker (float64 physics, its own random reset), stepped EPISODES times
   for the first 100 control steps under fixed kinds of actions, not a policy's: zero
   actions (the reset's random pose alone) and each --actions kind of
   tools/joint_velocity_margin.py (uniform, sign, sign-hold-K). For each: the steps per
   episode whose largest joint speed exceeds the bound at each c, the share of episodes with
   any, and the joint and the tenth of the 100 steps where they fall.

usage: python tools/episode_start.py [RUN_DIR ...] [--episodes N] [--actions zero,uniform,sign]
           [--coeffs 0.7,1] [--steps 100] [--stride 31]
"""
from __future__ import annotations

import argparse
import collections
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import joint_velocity_margin as jvm  # noqa: E402  (it puts the checkout on sys.path)

import envs  # noqa: E402
from envs.env import EPISODE_LENGTH  # noqa: E402  (dm_control's time limit too)
JOINTS = ("right_hip", "right_knee", "right_ankle", "left_hip", "left_knee", "left_ankle")


def flagged_states(run: pathlib.Path, env, stride: int) -> list[dict]:
    """One dict per saved evaluation state of ``run`` whose joint-velocity flag is set:
    env_steps (of the evaluation), seed, episode, step (of the episode), joint, speed.
    Raises ValueError where ``run`` is not a walker_walk run with saved states, where their
    flag disagrees with the run's bound (tools/joint_velocity_margin.py's checks), or where
    they were not saved every ``stride``-th step."""
    if not (run / "config.json").is_file() or not any((run / "eval_obs").glob("*.npy")):
        raise ValueError(f"{run}: not a run directory with config.json and eval_obs/*.npy")
    cols, flag = jvm.joint_speed_columns(env)
    per_episode = -(-EPISODE_LENGTH // stride)  # states saved at steps 0, stride, ...
    out = []
    for path, obs in jvm.eval_states(run, env):  # obs: [seeds, episodes, states, obs]
        if obs.shape[2] != per_episode:
            raise ValueError(f"{path}: {obs.shape[2]} states per episode, not the "
                             f"{per_episode} of every {stride}th step: "
                             f"pass the --stride its states were saved at")
        speed = np.abs(obs[..., cols])
        for s, e, k in np.argwhere(obs[..., flag] == 0):
            j = int(speed[s, e, k].argmax())
            out.append(dict(env_steps=int(path.stem), seed=int(s), episode=int(e),
                            step=int(k) * stride, joint=JOINTS[j],
                            speed=float(speed[s, e, k, j])))
    return out


def dm_control_speeds(kind: str, episodes: int, steps: int, seed: int = 0) -> np.ndarray:
    """[episodes, steps, 6] joint speeds |qvel[3:]| of dm_control's walker_walk after each of
    the first ``steps`` control steps from its own reset, actions of one kind."""
    from dm_control import suite
    env = suite.load("walker", "walk", task_kwargs={"random": seed})
    assert tuple(env.physics.model.id2name(i, "joint") for i in range(3, 9)) == JOINTS
    rng = np.random.default_rng(seed)
    hold = None if kind == "zero" else jvm.hold_steps(kind)
    out = np.zeros((episodes, steps, 6))
    for e in range(episodes):
        env.reset()
        a = np.zeros(6)
        for t in range(steps):
            if hold == 0:
                a = rng.uniform(-1.0, 1.0, 6)
            elif hold and t % hold == 0:
                a = rng.choice([-1.0, 1.0], 6)
            env.step(a)
            out[e, t] = np.abs(env.physics.data.qvel[3:])
    return out


def start_rows(speed: np.ndarray, kind: str, coeffs) -> list[dict]:
    """A row per c: violating steps per episode, share of episodes with any, and where."""
    episodes, steps, _ = speed.shape
    rows = []
    for c in coeffs:
        over = speed.max(-1) > jvm.bound(c)
        e, t = np.nonzero(over)
        joints = collections.Counter(JOINTS[j] for j in speed[e, t].argmax(-1))
        rows.append(dict(kind=kind, c=c, episodes=episodes, per_episode=over.sum() / episodes,
                         any=over.any(1).mean(), max=float(speed.max()),
                         by_tenth=np.bincount(t * 10 // steps, minlength=10).tolist(),
                         joints=dict(joints.most_common())))
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*", type=pathlib.Path, help="run directories (eval_obs/)")
    p.add_argument("--episodes", type=int, default=0, help="dm_control episodes per kind")
    p.add_argument("--actions", default="zero,uniform,sign",
                   help="zero, uniform, sign or sign-hold-K, comma-separated")
    p.add_argument("--steps", type=int, default=100, help="control steps from each reset")
    p.add_argument("--stride", type=int, default=31,
                   help="steps between a run's saved states (the protocols' 31)")
    p.add_argument("--coeffs", default="0.7,1", help="safety_coeff values, comma-separated")
    args = p.parse_args(argv)
    kinds = args.actions.split(",")
    for k in kinds:  # a bad kind fails here, before anything is read or stepped
        if k != "zero":
            try:
                jvm.hold_steps(k)
            except ValueError as e:
                p.error(f"{e}, or zero")
    if not args.runs and not args.episodes:
        p.error("name a run directory with eval_obs/, or --episodes N")
    if args.episodes < 0 or not 1 <= args.steps <= EPISODE_LENGTH or args.stride < 1:
        p.error(f"--episodes must be >= 0, --steps in 1..{EPISODE_LENGTH} (one episode) and "
                f"--stride >= 1")
    try:
        coeffs = [float(c) for c in args.coeffs.split(",")]
    except ValueError:
        p.error(f"--coeffs {args.coeffs!r}: give numbers, comma-separated, e.g. 0.7,1")
    if args.runs:
        env = envs.make("walker_walk")
        try:  # every run is read and checked before anything is printed
            flagged = {run: flagged_states(run, env, args.stride) for run in args.runs}
        except (OSError, ValueError) as e:
            p.error(str(e))
        print("| run | evaluation at | seed | episode | step | fastest joint | rad/s |")
        print("|---|---:|---:|---:|---:|---|---:|")
        for run, rows in flagged.items():
            for r in rows:
                print(f"| {run} | {r['env_steps']:,} | {r['seed']} | {r['episode']} | "
                      f"{r['step']} | {r['joint']} | {r['speed']:.1f} |")
    if args.episodes:
        print(f"\n| actions | c | episodes | violating steps per episode | episodes with any |"
              f" max rad/s | by tenth of {args.steps} steps | fastest joint |")
        print("|---|---:|---:|---:|---:|---:|---|---|")
        for k in kinds:
            for r in start_rows(dm_control_speeds(k, args.episodes, args.steps), k, coeffs):
                joints = ", ".join(f"{j} {n}" for j, n in r["joints"].items()) or "-"
                print(f"| {k} | {r['c']:g} | {r['episodes']} | {r['per_episode']:.3f} | "
                      f"{100 * r['any']:.1f} % | {r['max']:.1f} | {r['by_tenth']} | {joints} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

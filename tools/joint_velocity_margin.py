"""How walker_walk's joint-velocity failures depend on the bound (safety_coeff), on a CPU.

Table 1's failures are 99 % joint-velocity violations, at the bound 65 * c rad/s with the
first author's c = 0.7 (45.5 rad/s; RWRL's default c = 1 gives 65). This reads the visited
evaluation states that a run saved (``<run>/eval_obs/<env_steps>.npy``, the deterministic
policy, every few steps) and, optionally, steps the walker under random actions, and
prints for each the share of states whose largest joint speed exceeds the bound at each c.
The observation is the walker's (orientations, torso height, qvel) followed by the
constraint flags; the flag of the joint-velocity constraint must agree with the bound at
the run's own c, which is checked.

The random actions (--actions) are uniform on [-1, 1], or saturated: each component -1 or +1
with even odds, drawn anew every step (sign) or held for K control steps (sign-hold-K), the
bang-bang actions that a policy whose tanh-squashed mean has run to its bounds takes.

--train-sac STEPS trains Table 1's SAC (one seed, the protocol's layout of 100 envs per seed,
one update per env step) for STEPS env steps on this machine and reads its replay buffer:
for each --window of env steps, the share of the visited states beyond each bound, the
failures per 1000 env steps (any constraint, as the run's own train.csv counts them), and
how saturated the actions it took were (the share of action components with |a| > 0.99, and
of steps with every component so): whether the early policies act bang-bang.

usage: python tools/joint_velocity_margin.py [RUN_DIR ...] [--random-envs N]
           [--actions uniform,sign,sign-hold-10] [--train-sac STEPS [--window 10000]
           [--results DIR]] [--coeffs 0.7,1]
"""
from __future__ import annotations

import argparse
import csv
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
import envs  # noqa: E402
from envs import constraints as C  # noqa: E402
from envs import presets  # noqa: E402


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


def eval_states(run: pathlib.Path, env):
    """(path, obs) for each file of visited evaluation states of walker_walk run ``run``
    (eval_obs/<env_steps>.npy, [seeds, episodes, states, obs]), in step order, each checked
    as it is loaded: the run's task, the observation size, and the joint-velocity flag
    against the run's own bound. Raises ValueError on the first that fails."""
    cols, flag = joint_speed_columns(env)
    cfg = json.loads((run / "config.json").read_text())
    if cfg.get("task") != "walker_walk":
        raise ValueError(f"{run} is a {cfg.get('task')} run: this tool reads walker_walk's "
                         f"observations only")
    c_run = presets.setting(cfg["task"], cfg.get("env_overrides"), "safety_coeff")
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
        yield path, obs


def run_dir_rows(run: pathlib.Path, env, coeffs) -> list[dict]:
    cols, _ = joint_speed_columns(env)
    rows = []
    for path, obs in eval_states(run, env):
        speed = np.abs(obs[..., cols]).max(-1)
        rows.append(dict(source=f"{run.name} eval states at {int(path.stem):,}",
                         states=speed.size, max=float(speed.max()), over=shares(speed, coeffs)))
    return rows


def hold_steps(kind: str) -> int:
    """How many control steps each draw of an --actions kind lasts: 0 for uniform, else K."""
    if kind == "uniform":
        return 0
    if kind == "sign":
        return 1
    k = kind.removeprefix("sign-hold-")
    if kind.startswith("sign-hold-") and k.isdigit() and int(k) >= 1:
        return int(k)
    raise ValueError(f"unknown --actions kind {kind!r}: use uniform, sign or sign-hold-K "
                     f"(K >= 1 control steps)")


def random_actions(kind: str, key, steps: int, n_envs: int, size: int):
    """[steps, 1, n_envs, size] actions of one kind (the module's docstring), in [-1, 1]."""
    import jax
    import jax.numpy as jnp
    hold = hold_steps(kind)
    if not hold:  # one key a step, as a scan drawing them step by step would use
        return jax.vmap(lambda k: jax.random.uniform(k, (1, n_envs, size), minval=-1.0,
                                                     maxval=1.0))(jax.random.split(key, steps))
    draws = -(-steps // hold)
    sign = jnp.where(jax.random.bernoulli(key, 0.5, (draws, 1, n_envs, size)), 1.0, -1.0)
    return jnp.repeat(sign, hold, axis=0)[:steps]


def random_rows(env, n_envs: int, coeffs, kinds=("uniform",), steps: int = 1000) -> list[dict]:
    import jax

    from saacjax import rollout

    def body(s, a):  # one seed of n_envs envs; the walker's ctrlrange is [-1, 1]
        s = rollout.batched_step(env, s, a)
        return s, s.obs[0]
    cols, _ = joint_speed_columns(env)
    keys = jax.random.split(jax.random.PRNGKey(0), n_envs)[None]
    s0 = jax.jit(lambda k: rollout.batched_reset(env, k))(keys)
    run = jax.jit(lambda s, a: jax.lax.scan(body, s, a)[1])
    rows = []
    for kind in kinds:
        a = random_actions(kind, jax.random.PRNGKey(1), steps, n_envs, env.action_size)
        speed = np.abs(np.asarray(run(s0, a))[..., cols]).max(-1)
        rows.append(dict(source=f"{kind} random actions, {n_envs} envs x {steps} steps",
                         states=speed.size, max=float(speed.max()),
                         over=shares(speed, coeffs)))
    return rows


SATURATED = 0.99  # |a| above this counts as at the action bound


def training_rows(buffer, env, num_envs: int, window: int, coeffs) -> list[dict]:
    """Rows of one seed's replay buffer (leaves [capacity, ...], never wrapped), a window of
    ``window`` env steps each. Slot i was written at env step (i // num_envs + 1) * num_envs:
    replay.insert writes an iteration's num_envs transitions in a row."""
    cols, _ = joint_speed_columns(env)
    size = int(buffer.size)
    if size >= buffer.capacity:
        raise ValueError(f"the replay buffer is full ({size:,} transitions): it may have "
                         f"wrapped, so its slots are not in the order of the env steps")
    if window % num_envs:
        raise ValueError(f"--window {window} is not a multiple of num_envs={num_envs}")
    data = buffer.data
    speed = np.abs(np.asarray(data.next_obs[:size])[:, cols]).max(-1)
    action = np.abs(np.asarray(data.action[:size]))
    failed = ~np.asarray(data.constraints[:size]).all(-1)
    rows = []
    for start in range(0, size, window):
        sl = slice(start, min(start + window, size))
        sat = action[sl] > SATURATED
        rows.append(dict(source=f"SAC training, env steps {start:,}-{sl.stop:,}",
                         steps=(start, sl.stop), states=sl.stop - start, max=float(speed[sl].max()),
                         over=shares(speed[sl], coeffs),
                         failures_per_1000=float(1000 * failed[sl].mean()),
                         saturated=float(sat.mean()), all_saturated=float(sat.all(-1).mean())))
    return rows


def check_failures(rows: list[dict], train_csv: pathlib.Path) -> None:
    """The buffer's failures must be the run's own: train.csv's ``failures`` (one seed,
    counted since the start) at the ends of every window that starts and ends at a logged
    step. Raises ValueError where they differ, or where no window does."""
    logged = {0: 0.0}
    with open(train_csv) as f:
        logged.update({int(r["env_steps"]): float(r["failures"]) for r in csv.DictReader(f)})
    checked = 0
    for r in rows:
        start, stop = r["steps"]
        if start in logged and stop in logged:
            want = 1000 * (logged[stop] - logged[start]) / (stop - start)
            if abs(want - r["failures_per_1000"]) > 1e-9:
                raise ValueError(f"{r['source']}: {r['failures_per_1000']:g} failures per 1000 "
                                 f"in the replay buffer, {want:g} in {train_csv}")
            checked += 1
    if not checked:
        raise ValueError(f"no window starts and ends at a step logged in {train_csv}: make "
                         f"--window a multiple of the run's log_interval")


def sac_config(steps: int, results: pathlib.Path, window: int):
    """The Config of --train-sac: Table 1's SAC, one seed, ``steps`` env steps, in
    ``results``/table1/sac, one evaluation episode at the end; else the protocol's. Raises
    ValueError, before anything is trained, where the rows could not be made or checked."""
    from experiments import protocols
    cfg = protocols.configs("table1", results=str(results), seeds=1, steps=steps,
                            methods=["sac"], overrides=dict(eval_interval=steps,
                                                            eval_episodes=1,
                                                            eval_obs_steps=()))["sac"]
    if pathlib.Path(cfg.run_dir).exists():
        raise ValueError(f"{cfg.run_dir} exists: name another --results, or move it away "
                         f"(nothing is overwritten)")
    if steps >= cfg.replay_capacity:
        raise ValueError(f"--train-sac {steps}: the replay buffer holds {cfg.replay_capacity:,}"
                         f" transitions, so its rows need fewer steps")
    if window % cfg.num_envs or window % cfg.log_interval:
        raise ValueError(f"--window {window} must be a multiple of num_envs={cfg.num_envs} and "
                         f"of log_interval={cfg.log_interval}, to be checked against train.csv")
    return cfg


def train_sac(cfg, env):
    """Trains ``cfg`` (sac_config); the final replay buffer, one seed's leaves."""
    import jax

    import saacjax
    return jax.tree.map(lambda x: x[0], saacjax.train(cfg, env=env).state.buffer)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*", type=pathlib.Path, help="run directories (eval_obs/)")
    p.add_argument("--random-envs", type=int, default=0, help="also N envs of random actions")
    p.add_argument("--actions", default="uniform",
                   help="kinds of random actions, comma-separated: uniform, sign, sign-hold-K")
    p.add_argument("--train-sac", type=int, default=0, metavar="STEPS",
                   help="also train Table 1's SAC (1 seed) this many env steps, read its buffer")
    p.add_argument("--window", type=int, default=10_000, help="env steps per training row")
    p.add_argument("--results", type=pathlib.Path, default=pathlib.Path("results/early-sac"),
                   help="where --train-sac's run goes (a new directory)")
    p.add_argument("--coeffs", default="0.7,1", help="safety_coeff values, comma-separated")
    args = p.parse_args(argv)
    sac = None
    if args.train_sac:
        try:
            sac = sac_config(args.train_sac, args.results, args.window)
        except ValueError as e:
            p.error(str(e))
    coeffs = [float(c) for c in args.coeffs.split(",")]
    kinds = args.actions.split(",")
    for k in kinds:  # a bad kind fails here, before any state is read or stepped
        try:
            hold_steps(k)
        except ValueError as e:
            p.error(str(e))
    env = envs.make("walker_walk")
    rows = [r for run in args.runs for r in run_dir_rows(run, env, coeffs)]
    if args.random_envs:
        rows += random_rows(env, args.random_envs, coeffs, kinds)
    trained = []  # --train-sac's rows, which also get the failures-and-actions table
    if sac is not None:
        trained = training_rows(train_sac(sac, env), env, sac.num_envs, args.window, coeffs)
        check_failures(trained, pathlib.Path(sac.run_dir) / "train.csv")
        rows += trained
    if not rows:
        p.error("name a run directory with eval_obs/, --random-envs N or --train-sac STEPS")
    head = " | ".join(f"> {bound(c):g} rad/s (c = {c:g})" for c in coeffs)
    print(f"| states | n | max joint speed | {head} |")
    print("|---|---:|---:|" + "---:|" * len(coeffs))
    for r in rows:
        cells = " | ".join(f"{100 * r['over'][c]:.3f} %" for c in coeffs)
        print(f"| {r['source']} | {r['states']:,} | {r['max']:.1f} | {cells} |")
    if trained:
        print(f"\n| states | failures per 1000 | components with abs(a) > {SATURATED} | "
              f"steps with all so |")
        print("|---|---:|---:|---:|")
        for r in trained:
            print(f"| {r['source']} | {r['failures_per_1000']:.2f} | "
                  f"{100 * r['saturated']:.1f} % | {100 * r['all_saturated']:.2f} % |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Throughput benchmarks: ``python -m saacjax.bench [--cpu-smoke] [--json out.json]``.

Measured on whatever device JAX finds, side by side in one process:
  updates:  gradient updates per second of each variant at batch 256, 1 and 9 seeds vmapped
            (synthetic replay data of the walker's sizes);
  train:    end-to-end env steps per second of the trainer's jitted chunk for sac and
            saac-msd under (a) the paper protocol (1 env per seed, one update per env step)
            and (b) a high-throughput setting (128 envs per seed, batch 512, 8 updates per
            iteration);
  envs:     env control steps per second vs raw mjx.step (``envs.bench``);
  brax:     Brax's own SAC (``brax.training.agents.sac.train``) next to our trainer's sac
            chunk on our walker_walk env, same networks, batch, num_envs, updates per env
            step and timed env steps (setting (b) on a GPU); see ``bench_brax``;
  scaling:  saac-msd under the paper protocol with 9 x n seeds sharded over n = 1, 2, 4, ...
            of the devices JAX sees (Config.devices), and each count's efficiency: its env
            steps/s over n times the 1-device figure (target 0.85); see ``bench_scaling``;
  protocol: a whole protocol (``--protocol table1``, its methods in one program through
            experiments.run), wall time with compile and evaluation included, its breakdown,
            and the physics alone for the same env steps and batch (the floor no trainer
            can beat) with the ratio to it; see ``bench_protocol``.
Timings exclude compilation (each function runs once before the clock starts), except the
protocol section's wall time, which is what a user waits.
"""
from __future__ import annotations

import argparse
import contextlib
import functools
import json
import math
import pathlib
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
                chunks: int = 2, replay_capacity: int = 100_000, env=None,
                devices: int | None = None) -> dict:
    """Env steps/s (all seeds) of the trainer's jitted chunk, past warm-up and compile: the
    first chunk (compile included) is reported as ``first_chunk_s``, then the best of
    ``chunks`` more chunks of ``log_interval`` env steps per seed is ``seconds``."""
    from saacjax.trainer import Trainer

    cfg = Config(variant=variant, task=task, seeds=seeds, num_envs=num_envs,
                 batch_size=batch_size, updates_per_step=updates_per_step, warmup_steps=0,
                 log_interval=log_interval, eval_interval=log_interval,
                 checkpoint_interval=log_interval, total_steps=log_interval * 10,
                 replay_capacity=replay_capacity, hidden=tuple(hidden), progress=False,
                 devices=devices, eval_mode="host")  # the chunk alone: no evaluation slots
    tr = Trainer(cfg, env)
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
            "seconds": best, "first_chunk_s": compile_s, "devices": devices or 1}


def device_counts(available: int) -> list[int]:
    """1, 2, 4, ... up to ``available``, and ``available`` itself (e.g. 1, 2, 4, 6 of 6)."""
    counts = [1]
    while counts[-1] * 2 <= available:
        counts.append(counts[-1] * 2)
    if counts[-1] != available:
        counts.append(available)
    return counts


def bench_scaling(variant: str = "saac-msd", seeds_per_device: int = 9, counts=None,
                  **train_kw) -> list[dict]:
    """The trainer's env steps/s with ``seeds_per_device * n`` seeds on ``n`` devices (the
    seed axis sharded over a mesh of the first n), for n in ``counts`` (default: 1, 2, 4,
    ... of all devices), with ``efficiency`` = steps/s / (n x the 1-device steps/s): 1.0 is
    perfect scaling. ``train_kw`` go to ``bench_train`` (task, num_envs, batch, ...)."""
    counts = list(counts or device_counts(jax.device_count()))
    if counts[0] != 1:
        raise ValueError(f"counts must start at 1 (the baseline), got {counts}")
    if counts[-1] > jax.device_count():
        raise ValueError(f"counts {counts} ask for {counts[-1]} devices but JAX sees "
                         f"{jax.device_count()}")
    rows = []
    for n in counts:
        r = bench_train(variant, seeds=seeds_per_device * n, devices=n if n > 1 else None,
                        **train_kw)
        r["efficiency"] = r["env_steps_per_s"] / (n * rows[0]["env_steps_per_s"]) if rows \
            else 1.0
        rows.append(r)
    return rows


# ---------------------------------------------------------------------- Brax's own SAC
@contextlib.contextmanager
def _device_put_replicated_shim():
    """brax 0.14.2's SAC calls ``jax.device_put_replicated(tree, devices)``, which current
    JAX removed. Inside this block only (and only if JAX lacks it), it is defined as its old
    meaning: every leaf stacked ``len(devices)`` times on a new leading axis, that axis
    sharded one slice per device (what ``jax.pmap`` takes). Removed again on exit."""
    if hasattr(jax, "device_put_replicated"):
        yield
        return
    import numpy as np
    from jax.sharding import Mesh, NamedSharding, PartitionSpec

    def device_put_replicated(x, devices):
        devices = list(devices)
        sharding = NamedSharding(Mesh(np.asarray(devices), ("i",)), PartitionSpec("i"))
        return jax.tree.map(
            lambda a: jax.device_put(jnp.stack([jnp.asarray(a)] * len(devices)), sharding), x)

    jax.device_put_replicated = device_put_replicated
    try:
        yield
    finally:
        del jax.device_put_replicated


def _stub_eval_env(observation_size: int, action_size: int):
    """A physics-free Brax Env of the given sizes (zero observations and rewards, done
    never): Brax's evaluator, which is untimed, runs on it instead of re-tracing and
    compiling the MJX step twice more (see ``bench_brax``)."""
    from brax.envs.base import Env, State

    class StubEvalEnv(Env):
        observation_size = property(lambda self: observation_size)
        action_size = property(lambda self: action_size)
        backend = property(lambda self: "none")

        def reset(self, rng):
            z = jnp.zeros((), jnp.float32)
            return State(pipeline_state=None, obs=jnp.zeros(observation_size, jnp.float32),
                         reward=z, done=z, metrics={}, info={"steps": jnp.zeros((), jnp.int32)})

        def step(self, state, action):
            info = {**state.info, "steps": state.info["steps"] + 1}
            return state.replace(info=info)

    return StubEvalEnv()


def bench_brax(task: str = "walker_walk", num_envs: int = 128, batch_size: int = 512,
               grad_updates_per_iteration: int = 8, iterations: int = 200,
               hidden=(256, 256), timed: int = 2, eval_steps: int = 10, seed: int = 0,
               stub_eval: bool = True, env=None) -> dict:
    """Brax's SAC and our trainer (variant sac), one seed each, on our ``envs.make(task)``.

    Shared settings: ``num_envs`` envs, ``grad_updates_per_iteration`` gradient updates of
    ``batch_size`` after each step of all envs (updates per env step =
    grad_updates_per_iteration / num_envs), MLPs of ``hidden`` for the actor and both Q
    networks, a replay as large as Brax's whole run (never full, so Brax's queue never rolls),
    updates from the first iteration whose replay holds one batch (Brax: min_replay_size =
    batch_size, filled by its policy; ours: warmup_steps=0), no observation normalisation,
    action_repeat 1. Each side runs 1 + ``timed`` blocks of ``iterations`` iterations
    (``num_envs * iterations`` env steps): Brax's training epochs (num_evals = timed + 2),
    our trainer's jitted chunks.

    What the timings hold. ``seconds`` is the best timed block, the first block (compile
    included) excluded, as ``first_s``; ``env_steps_per_s`` = block env steps / seconds.
    Brax's block time is its own ``training/sps`` of each epoch (``progress_fn`` metrics:
    the pmapped epoch, blocked on its metrics); its prefill and its evaluations between
    epochs are outside it. Ours is the wall time of one ``Trainer.chunk`` call blocked on its
    output, as ``bench_train``. ``wall_s`` is the whole call of each side (init, compiles,
    Brax's prefill and evaluations). ``ratio_ours_over_brax`` = ours / brax env steps/s
    (> 1: ours faster).

    How Brax runs our env. Our RWRLEnv counts its own steps and sets ``done`` = truncation
    at its 1000th step, so Brax's EpisodeWrapper (which would count ``info['steps']`` again)
    is left out: Brax's ``wrap_env_fn`` is given a wrap into Brax's VmapWrapper then
    AutoResetWrapper only (resets ``info['steps']`` of finished envs to 0 and restores the
    env's first reset state, Brax's usual auto-reset; ours draws a fresh reset instead).
    (``wrap_env=False`` would do the same but brax 0.14.2's train then fails on an unbound
    ``rng``.) Without the EpisodeWrapper, Brax's ``episode_length`` only sets its
    evaluator's unroll, here ``eval_steps`` steps of one env. The evaluations (timed_blocks
    + 2 of them, none inside a timed block) run by default on a physics-free stub env of our
    sizes (``stub_eval``): on the real env, Brax traces and compiles its eval unroll twice,
    14 s of 37 s in one CPU smoke run; ``stub_eval=False`` uses our env.
    ``jax.device_put_replicated`` is shimmed for the call (``_device_put_replicated_shim``);
    one device (``max_devices_per_host=1``). The CPU smoke setting has 2 envs and 1 update
    per iteration (0.5 per env step: 8/128 is no whole number of updates with 2 envs).
    Learning rates 3e-4, discount 0.99 and tau 0.005 on both sides (not timing-relevant).
    """
    import envs
    from brax.envs.wrappers.training import AutoResetWrapper, VmapWrapper
    from brax.training.agents.sac import networks as sac_networks
    from brax.training.agents.sac import train as sac_train

    env = env if env is not None else envs.make(task)
    block = num_envs * iterations
    prefill_iters = -(-batch_size // num_envs)
    num_timesteps = prefill_iters * num_envs + (1 + timed) * block
    common = {"task": task, "num_envs": num_envs, "batch_size": batch_size,
              "grad_updates_per_iteration": grad_updates_per_iteration,
              "updates_per_step": grad_updates_per_iteration / num_envs,
              "hidden": list(hidden), "seeds": 1, "env_steps": block, "timed_blocks": timed,
              "brax_eval_env": "stub" if stub_eval else task}

    # --- Brax
    epochs = []  # (env_steps, metrics) after each training epoch

    def progress(step, metrics):
        if "training/sps" in metrics:
            epochs.append((int(step), {k: float(v) for k, v in metrics.items()}))

    def wrap(e, episode_length, action_repeat, randomization_fn=None):
        # Brax's own wrap minus its EpisodeWrapper (see the docstring).
        assert action_repeat == 1 and randomization_fn is None
        return AutoResetWrapper(VmapWrapper(e))

    t0 = time.perf_counter()
    with _device_put_replicated_shim():
        sac_train.train(
            environment=env, wrap_env=True, wrap_env_fn=wrap, num_eval_envs=1,
            eval_env=_stub_eval_env(env.observation_size, env.action_size) if stub_eval
            else None,
            episode_length=eval_steps,
            num_timesteps=num_timesteps, num_evals=timed + 2, action_repeat=1,
            num_envs=num_envs, batch_size=batch_size,
            grad_updates_per_step=grad_updates_per_iteration,
            min_replay_size=batch_size, max_replay_size=num_timesteps,
            network_factory=lambda **kw: sac_networks.make_sac_networks(
                hidden_layer_sizes=tuple(hidden), **kw),
            normalize_observations=False, learning_rate=3e-4, discounting=0.99, tau=0.005,
            seed=seed, max_devices_per_host=1, progress_fn=progress)
    brax_wall = time.perf_counter() - t0
    if len(epochs) != 1 + timed:
        raise RuntimeError(f"Brax SAC ran {len(epochs)} epochs, expected {1 + timed}")
    brax_secs = [block / m["training/sps"] for _, m in epochs]
    brax_best = min(brax_secs[1:])

    # --- ours
    t0 = time.perf_counter()
    ours = bench_train("sac", task, seeds=1, num_envs=num_envs, batch_size=batch_size,
                       updates_per_step=grad_updates_per_iteration / num_envs,
                       log_interval=block, hidden=hidden, chunks=timed,
                       replay_capacity=num_timesteps, env=env)
    ours_wall = time.perf_counter() - t0

    brax_sps, ours_sps = block / brax_best, ours["env_steps_per_s"]
    # The physics alone at the same batch: neither trainer can step its envs faster, so
    # floor / brax bounds what any trainer can gain over Brax in this setting.
    from saacjax.loop import Trainer
    floor_cfg = Config(variant="sac", task=task, seeds=1, num_envs=num_envs,
                       batch_size=batch_size, warmup_steps=0, log_interval=block,
                       eval_interval=block, checkpoint_interval=block,
                       total_steps=block * 10, replay_capacity=batch_size,
                       hidden=tuple(hidden), progress=False, eval_mode="host")
    floor = physics_floor([Trainer(floor_cfg, env)], iterations=min(iterations, 50))
    return {**common, "variant": "sac",
            "physics_env_steps_per_s": floor["env_steps_per_s"],
            "max_ratio_over_brax": floor["env_steps_per_s"] / brax_sps,
            "brax_seconds": brax_best, "brax_env_steps_per_s": brax_sps,
            "brax_first_s": brax_secs[0], "brax_wall_s": brax_wall,
            "brax_env_steps_total": epochs[-1][0],
            "ours_seconds": ours["seconds"], "ours_env_steps_per_s": ours_sps,
            "ours_first_s": ours["first_chunk_s"], "ours_wall_s": ours_wall,
            "ratio_ours_over_brax": ours_sps / brax_sps}


def physics_floor(trainers, iterations: int = 20) -> dict:
    """Seconds per iteration of the batched physics alone of a program of ``trainers``: one
    ``vmap``ped env step over every run's training envs and (when they step in the chunk)
    evaluation slots, uniform random actions, ``iterations`` steps in one ``lax.scan``."""
    from saacjax import rollout
    from saacjax.loop import Program

    prog = Program(trainers)
    key = jax.random.PRNGKey(0)
    states, shapes = [], []
    for t in trainers:
        c = t.cfg
        states.append(rollout.batched_reset(t.env, jax.random.split(key, (c.seeds, c.num_envs))))
        shapes.append((c.seeds, c.num_envs))
        if t.steps_evals:
            n, p = t.n_slots, c.eval_episodes
            keys = jax.random.split(key, (n * c.seeds, p))
            flat = rollout.batched_reset(t.env, keys)
            states.append(jax.tree.map(lambda x: x.reshape((n, c.seeds) + x.shape[1:]), flat))
            shapes.append((n, c.seeds, p))
    a = trainers[0].env.action_size

    @jax.jit
    def run(states, key):
        def body(carry, k):
            ks = jax.random.split(k, len(carry))
            parts = [(s, jax.random.uniform(kk, shape + (a,), minval=-1.0, maxval=1.0),
                      len(shape)) for s, shape, kk in zip(carry, shapes, ks)]
            return tuple(prog._physics(parts)), None
        out, _ = jax.lax.scan(body, tuple(states), jax.random.split(key, iterations))
        return out

    sec, _ = _time(run, tuple(states), key, repeats=2)
    envs = sum(math.prod(sh) for sh in shapes)
    return {"envs_in_batch": envs, "iterations": iterations,
            "seconds_per_iteration": sec / iterations,
            "env_steps_per_s": envs * iterations / sec}


def bench_protocol(name: str = "table1", seeds: int | None = None, steps: int | None = None,
                   overrides: dict | None = None, methods=None, results: str | None = None,
                   floor_iterations: int = 20, env=None) -> dict:
    """One whole protocol as ``make reproduce`` runs it (all methods in one program), timed
    from the call to the last summary, into a fresh results directory; then the breakdown
    (first chunk = compile + one chunk, training chunks, final evaluation flush and
    checkpoints) from the runs' own logs, and the physics floor of the same batch."""
    import statistics
    import tempfile

    from experiments import protocols
    from experiments import run as runner
    from saacjax.logger import read_jsonl
    from saacjax.loop import Trainer, make_env
    from saacjax.trainer import train_many

    results = results or tempfile.mkdtemp(prefix="saacjax-bench-protocol-")
    t0 = time.perf_counter()
    runner.run(name, results=results, seeds=seeds, steps=steps, overrides=overrides,
               methods=methods, log=lambda msg: None,
               train_many=functools.partial(train_many, env=env))
    wall = time.perf_counter() - t0
    cfgs = protocols.configs(name, results=results, seeds=seeds, steps=steps,
                             overrides=overrides, methods=methods)
    first = next(iter(cfgs.values()))
    run_dir = pathlib.Path(first.run_dir)
    times = [r["time_s"] for r in read_jsonl(run_dir / "train.jsonl")]
    summary = json.loads((run_dir / "summary.json").read_text())
    chunks = [b - a for a, b in zip(times, times[1:])]
    steady = statistics.median(chunks) if chunks else times[0]
    env = env if env is not None else make_env(first)
    trainers = [Trainer(c, env) for c in cfgs.values()]
    floor = physics_floor(trainers, floor_iterations)
    iters = first.total_steps // first.num_envs
    floor_s = floor["seconds_per_iteration"] * iters
    env_steps = sum(c.total_steps * c.seeds for c in cfgs.values())
    return {"protocol": name, "methods": list(cfgs), "seeds": first.seeds,
            "total_steps": first.total_steps, "num_envs": first.num_envs,
            "eval_interval": first.eval_interval, "eval_episodes": first.eval_episodes,
            "eval_in_chunk": trainers[0].eval_in_chunk, "env_steps_all_runs": env_steps,
            "wall_s": wall, "first_chunk_s": times[0], "chunk_s_median": steady,
            "chunks": len(times), "training_s": times[-1],
            "after_training_s": summary["wall_time_s"] - times[-1],
            "env_steps_per_s": env_steps / wall, "physics": floor,
            "physics_floor_s": floor_s, "ratio_to_floor": wall / floor_s,
            "results": results}


SECTIONS = ("updates", "train", "envs", "brax", "scaling", "protocol")


def run(cpu_smoke: bool = False, sections=SECTIONS, protocol: dict | None = None,
        env=None) -> dict:
    """The chosen sections. ``env``: an env in place of ``envs.make(task)`` for the train,
    brax, scaling and protocol sections (the tests time the harness on a toy env)."""
    out = {"device": _device(), "jax": jax.__version__, "python": platform.python_version(),
           "cpu_smoke": cpu_smoke}
    if cpu_smoke and env is None:  # the harness, not the physics: a toy env compiles at once
        from envs.toy import ToyEnv
        env = ToyEnv()
        print("cpu smoke: the train, brax, scaling and protocol sections run on envs.toy "
              "(tiny sizes; the envs section times the real walker)", flush=True)
    out["env"] = "walker_walk" if env is None else f"{type(env).__module__}.{type(env).__name__}"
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
                r = bench_train(v, "walker_walk", env=env, **kw)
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
            # the smoke times the walker's default physics only (the harness; the speed
            # options and the quadruped compile for minutes more on a CPU)
            tasks = ("walker_walk",) if cpu_smoke else ("walker_walk", "quadruped_joint_walk")
            out["envs"] = env_bench.bench_envs(tasks, batches, steps,
                                               speed_options=not cpu_smoke)
    if "brax" in sections:
        if cpu_smoke:
            kw = dict(num_envs=2, batch_size=32, grad_updates_per_iteration=1, iterations=20,
                      hidden=(32, 32), timed=2, eval_steps=2)
            settings = {"smoke": kw}
        else:
            settings = {"b": dict(num_envs=128, batch_size=512, grad_updates_per_iteration=8,
                                  iterations=200, hidden=(256, 256), timed=2, eval_steps=10)}
        rows = []
        for name, kw in settings.items():
            r = bench_brax("walker_walk", env=env, **kw)
            r["setting"] = name
            rows.append(r)
            print(f"brax     ({name}) sac envs={r['num_envs']} batch={r['batch_size']} "
                  f"updates/iter={r['grad_updates_per_iteration']}  brax "
                  f"{r['brax_env_steps_per_s']:10.1f}  ours {r['ours_env_steps_per_s']:10.1f} "
                  f"env steps/s  ours/brax {r['ratio_ours_over_brax']:.2f}x; physics alone "
                  f"{r['physics_env_steps_per_s']:10.1f} (at most "
                  f"{r['max_ratio_over_brax']:.2f}x brax)", flush=True)
        out["brax"] = rows
    if "scaling" in sections:
        if cpu_smoke:
            kw = dict(seeds_per_device=1, counts=device_counts(min(2, jax.device_count())),
                      task="walker_walk", num_envs=1, batch_size=32, updates_per_step=1.0,
                      log_interval=10, hidden=(32, 32))
        else:
            kw = dict(seeds_per_device=9, task="walker_walk", num_envs=1, batch_size=256,
                      updates_per_step=1.0, log_interval=2000)
        rows = bench_scaling("saac-msd", env=env, **kw)
        for r in rows:
            print(f"scaling  saac-msd devices={r['devices']} seeds={r['seeds']}  "
                  f"{r['env_steps_per_s']:10.1f} env steps/s  efficiency "
                  f"{r['efficiency']:.2f} (target 0.85)", flush=True)
        out["scaling"] = rows
    if "protocol" in sections:
        kw = dict(protocol or {})
        if cpu_smoke:
            kw.setdefault("name", "table1")
            kw.setdefault("methods", ("sac",))
            kw.setdefault("seeds", 1)
            kw.setdefault("steps", 40)
            kw.setdefault("overrides", dict(
                hidden=(16, 16), batch_size=16, num_envs=2, warmup_steps=20,
                replay_capacity=200, log_interval=20, eval_interval=40,
                checkpoint_interval=40, eval_episodes=1, log_backends=("jsonl",)))
            kw.setdefault("floor_iterations", 2)
        r = bench_protocol(env=env, **kw)
        out["protocol"] = r
        print(f"protocol {r['protocol']} {len(r['methods'])} methods x {r['seeds']} seeds x "
              f"{r['total_steps']:,} steps, {r['num_envs']} envs/seed: wall {r['wall_s']:.1f} s "
              f"(first chunk {r['first_chunk_s']:.1f} s, chunk {r['chunk_s_median']:.2f} s x "
              f"{r['chunks']}, after training {r['after_training_s']:.1f} s); physics floor "
              f"{r['physics_floor_s']:.1f} s, ratio {r['ratio_to_floor']:.2f}", flush=True)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m saacjax.bench", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cpu-smoke", action="store_true", help="tiny sizes: tests the harness")
    p.add_argument("--only", nargs="+", choices=SECTIONS, default=SECTIONS)
    p.add_argument("--json", help="also write all results as JSON to this file")
    p.add_argument("--protocol", default="table1",
                   help="protocol section: which protocol (default table1)")
    p.add_argument("--seeds", type=int, help="protocol section: seeds per method")
    p.add_argument("--steps", type=int, help="protocol section: env steps per seed")
    p.add_argument("--methods", help="protocol section: comma-separated subset of methods")
    p.add_argument("--set", action="append", metavar="FIELD=VALUE", default=[],
                   help="protocol section: any other Config field")
    p.add_argument("--results", help="protocol section: results directory (default: a "
                                     "fresh temporary one)")
    a = p.parse_args(argv)
    proto = None
    if "protocol" in a.only:
        from experiments import protocols
        proto = dict(name=a.protocol, seeds=a.seeds, steps=a.steps,
                     overrides=protocols.parse_sets(a.set) or None, results=a.results,
                     methods=a.methods.split(",") if a.methods else None)
        if a.cpu_smoke:
            proto = {k: v for k, v in proto.items() if v is not None}
    res = run(a.cpu_smoke, tuple(a.only), proto)
    if a.json:  # the lines above are the human-readable output; the JSON only on request
        with open(a.json, "w") as f:
            f.write(json.dumps(res, indent=2, default=float))
        print(f"written: {a.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

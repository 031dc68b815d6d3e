"""`train(cfg)`: a thin host loop around one jitted, scanned training chunk.

One iteration (all seeds at once; every array has a leading seed axis S):
  act (uniform during warm-up, else pi_theta) -> batched env step of S x E envs -> buffer
  insert -> episode statistics -> auto-reset -> K = updates_per_step x E gradient steps
  (``Learner.update`` in ``lax.scan``, vmapped over seeds).
``log_interval / num_envs`` iterations are scanned per host call; between calls the host
logs, evaluates and checkpoints. Nothing else leaves the device.
"""
from __future__ import annotations

import dataclasses
import json
import math
import pathlib
import time
from typing import Any, Callable

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from saacjax import checkpoint as ckpt_lib
from saacjax import distributed, replay, rollout
from saacjax.config import Config
from saacjax.learner import Learner, LearnerState
from saacjax.logger import Logger, Progress, read_jsonl

# Fields that may change when a run is resumed (everything else must match the saved run).
RESUMABLE_CHANGES = ("total_steps", "progress", "log_backends")


@struct.dataclass
class TrainState:
    learner: LearnerState  # [S]
    buffer: replay.Buffer  # [S]
    env_state: Any  # brax State [S, E]
    stats: rollout.EpisodeStats  # [S]
    key: jax.Array  # [S, 2] uint32
    step: jax.Array  # int32 scalar: iterations done (each = num_envs env steps per seed)


def make_env(cfg: Config):
    import envs
    return envs.make(cfg.task, **dict(cfg.env_overrides))


def seed_keys(cfg: Config):
    """[S, 2] raw keys; seed k of a run is PRNGKey(cfg.seed + k), as in a single-seed run."""
    return jnp.stack([jax.random.PRNGKey(cfg.seed + k) for k in range(cfg.seeds)])


def check_replay_memory(cfg: Config, env, device=None) -> int:
    """Bytes the replay buffers need; ValueError if they do not fit the device."""
    per = replay.bytes_per_transition(env.observation_size, env.action_size,
                                      len(env.constraint_names))
    need = per * cfg.replay_capacity * cfg.seeds
    n = cfg.devices or 1
    if n > 1 and cfg.seeds % n == 0:  # seed-sharded: each device holds its seeds' buffers
        need //= n
    device = device or jax.local_devices()[0]
    limit = None
    try:
        stats = device.memory_stats() or {}
        limit = stats.get("bytes_limit")
    except Exception:  # noqa: BLE001 - CPU backends may not report
        limit = None
    if limit is None:
        try:
            import psutil
            limit = psutil.virtual_memory().available
        except Exception:  # noqa: BLE001
            limit = None
    if limit is not None and need > 0.6 * limit:
        raise ValueError(
            f"the replay buffers need {need / 2**30:.2f} GiB per device ({cfg.seeds} seeds x "
            f"{cfg.replay_capacity} transitions x {per} bytes over {n} device(s)) but "
            f"{device.platform} device "
            f"memory is {limit / 2**30:.2f} GiB (60 % may be used): lower replay_capacity or "
            f"seeds")
    return need


def device_mesh(cfg: Config):
    """(jax.sharding.Mesh over cfg.devices devices with axis 'd', sharded axis name), or
    (None, None) on one device. The seed axis is sharded when the seeds divide evenly over
    the devices, else the env axis when num_envs does; otherwise a ValueError (no padding:
    a padded seed would cost a device's share of compute for nothing).

    With several JAX processes (saacjax.distributed) the devices are global ones: each
    process gives cfg.devices / process_count of its own, in process order."""
    n = cfg.devices or 1
    nproc = jax.process_count()
    if nproc > 1 and n % nproc:
        raise ValueError(f"this run has {nproc} JAX processes, which share the work only over "
                         f"a mesh spanning them: set Config.devices (CLI --devices) to a "
                         f"multiple of {nproc}, e.g. all {jax.device_count()} global devices "
                         f"(got devices={cfg.devices})")
    if n == 1:
        return None, None
    devices = jax.devices()
    if n > len(devices):
        raise ValueError(f"Config.devices={n} but JAX sees {len(devices)} "
                         f"{devices[0].platform} device(s): lower devices, or on CPU set "
                         f"XLA_FLAGS=--xla_force_host_platform_device_count={n}")
    if nproc > 1:
        per_process = {}
        for d in devices:
            per_process.setdefault(d.process_index, []).append(d)
        k = n // nproc
        short = {p: len(ds) for p, ds in per_process.items() if len(ds) < k}
        if short:
            raise ValueError(f"Config.devices={n} over {nproc} processes needs {k} devices "
                             f"on each, but processes {sorted(short)} have {short}")
        devices = [d for p in sorted(per_process) for d in per_process[p][:k]]
    if cfg.seeds % n == 0:
        axis = "seed"
    elif cfg.num_envs % n == 0:
        axis = "env"
    else:
        raise ValueError(f"seeds={cfg.seeds} and num_envs={cfg.num_envs} cannot be split over "
                         f"devices={n}: make seeds (or, with fewer seeds than devices, "
                         f"num_envs) a multiple of {n}")
    from jax.sharding import Mesh
    return Mesh(np.asarray(devices[:n]), ("d",)), axis


class Trainer:
    """The compiled pieces of one run: init, the training chunk, evaluation."""

    def __init__(self, cfg: Config, env=None):
        self.cfg = cfg
        self.env = env if env is not None else make_env(cfg)
        self.learner = Learner(cfg, self.env.observation_size, self.env.action_size)
        self.low, self.high = rollout.action_bounds(self.env)
        self.n_constraints = len(self.env.constraint_names)
        self.iters_per_chunk = cfg.log_interval // cfg.num_envs
        self.mesh, self.shard_axis = device_mesh(cfg)
        # (several processes: each of these compiles, then waits for the others, then runs)
        self.chunk = distributed.compiled_together(
            jax.jit(self._chunk, donate_argnums=0), "chunk")
        self._evaluate = self._make_evaluate(keep_obs=False)
        self._evaluate_obs = None

    def _make_evaluate(self, keep_obs: bool):
        fn = rollout.make_evaluate(self.env, self.learner.mode_action, self.cfg.eval_episodes,
                                   keep_obs=keep_obs)
        if jax.process_count() > 1 and self.shard_axis == "seed":
            # Each device runs its own seeds' episodes: vmapped over a sharded seed axis, the
            # physics solver's while loops would agree on their exit with an all-reduce over
            # every process at every iteration (thousands per episode).
            from jax.sharding import PartitionSpec as P
            fn = jax.shard_map(fn, mesh=self.mesh, in_specs=(P("d"), P("d")),
                               out_specs=P("d"), check_vma=False)
        return distributed.compiled_together(
            jax.jit(fn), "evaluate-obs" if keep_obs else "evaluate")

    # ------------------------------------------------------------------ init
    def init(self) -> TrainState:
        if jax.process_count() == 1:
            return self.place(jax.jit(self._init)(seed_keys(self.cfg)))
        # Several processes: built straight into the global shardings (same keys everywhere).
        shardings = self.state_sharding(self.abstract_state())
        init = distributed.compiled_together(jax.jit(self._init, out_shardings=shardings), "init")
        return init(np.asarray(seed_keys(self.cfg)))

    # ------------------------------------------------------------------ devices
    def state_sharding(self, tree):
        """NamedShardings for a TrainState-shaped tree: the seed axis (or, when seeds are
        fewer than devices, the env axis of env states and running episode sums) is split
        over the mesh; everything else is replicated."""
        from jax.sharding import NamedSharding, PartitionSpec as P
        mesh = self.mesh
        # Empty leaves (mjx.Data has some) are replicated: XLA returns them so, and a state
        # whose shardings changed after the first chunk would compile the chunk twice.
        def split(spec):
            return lambda x: NamedSharding(mesh, spec if math.prod(x.shape) else P())

        if self.shard_axis == "seed":
            return jax.tree.map(lambda x: split(P("d") if len(x.shape) else P())(x), tree)
        rep = jax.tree.map(lambda x: NamedSharding(mesh, P()), tree)
        per_env = jax.tree.map(split(P(None, "d")), tree.env_state)
        stats = rep.stats.replace(
            ep_return=NamedSharding(mesh, P(None, "d")), ep_cost=NamedSharding(mesh, P(None, "d")))
        return rep.replace(env_state=per_env, stats=stats)

    def place(self, ts: TrainState) -> TrainState:
        """Put a train state on this run's devices (a no-op on one device)."""
        if self.mesh is None:
            return ts
        return jax.device_put(ts, self.state_sharding(ts))

    def place_host(self, ts) -> TrainState:
        """A host (numpy) train state, e.g. a restored checkpoint, on this run's devices; with
        several processes each one (holding the same values) fills its own devices."""
        if jax.process_count() == 1:
            return self.place(jax.tree.map(jnp.asarray, ts))
        return distributed.put(ts, self.state_sharding(ts))

    def _init(self, keys) -> TrainState:
        cfg, env = self.cfg, self.env

        def one(key):
            k_learner, k_env, k_loop = jax.random.split(key, 3)
            buf = replay.init(cfg.replay_capacity, env.observation_size, env.action_size,
                              self.n_constraints)
            stats = rollout.EpisodeStats.zeros(cfg.num_envs, self.n_constraints)
            return (self.learner.init(k_learner), buf, stats, k_loop,
                    jax.random.split(k_env, cfg.num_envs))

        learner, buf, stats, loop_keys, env_keys = jax.vmap(one)(keys)
        env_state = rollout.batched_reset(env, env_keys)
        return TrainState(learner=learner, buffer=buf, env_state=env_state, stats=stats,
                          key=loop_keys, step=jnp.int32(0))

    def abstract_state(self):
        return jax.eval_shape(self._init, jax.ShapeDtypeStruct((self.cfg.seeds, 2), jnp.uint32))

    # ------------------------------------------------------------------ the chunk
    def _updates(self, ls: LearnerState, buf: replay.Buffer, key):
        cfg = self.cfg

        def body(ls, k):
            k_batch, k_upd = jax.random.split(k)
            return self.learner.update(ls, replay.sample(buf, k_batch, cfg.batch_size), k_upd)

        ls, metrics = jax.lax.scan(body, ls, jax.random.split(key, cfg.updates_per_iteration))
        return ls, jax.tree.map(jnp.mean, metrics)

    def _iteration(self, ts: TrainState, _):
        cfg, env = self.cfg, self.env
        e, a = cfg.num_envs, self.env.action_size
        keys = jax.vmap(lambda k: jax.random.split(k, 4))(ts.key)
        key, k_act, k_reset, k_upd = (keys[:, i] for i in range(4))

        warm = ts.step * e < cfg.warmup_steps
        act = jax.lax.cond(
            warm,
            lambda: jax.vmap(lambda k: jax.random.uniform(k, (e, a), minval=-1.0, maxval=1.0))(
                k_act),
            lambda: jax.vmap(self.learner.sample_action)(ts.learner.actor, ts.env_state.obs,
                                                         k_act))
        nxt = rollout.batched_step(env, ts.env_state, rollout.to_env_action(act, self.low,
                                                                            self.high))
        tr = rollout.transition(ts.env_state, act, nxt)
        buf = jax.vmap(replay.insert)(ts.buffer, tr)
        stats = jax.vmap(rollout.EpisodeStats.update)(ts.stats, tr, nxt.done > 0)
        env_state = rollout.auto_reset(
            env, nxt, jax.vmap(lambda k: jax.random.split(k, e))(k_reset))

        # Learn after warm-up, once the buffer holds at least one batch.
        filled = (ts.step + 1) * e
        learn = (filled > cfg.warmup_steps) & (filled >= cfg.batch_size)
        upd = jax.vmap(self._updates)
        zeros = jax.tree.map(lambda s: jnp.zeros(s.shape, s.dtype),
                             jax.eval_shape(upd, ts.learner, buf, k_upd)[1])
        learner, metrics = jax.lax.cond(learn, lambda: upd(ts.learner, buf, k_upd),
                                        lambda: (ts.learner, zeros))
        ts = TrainState(learner=learner, buffer=buf, env_state=env_state, stats=stats, key=key,
                        step=ts.step + 1)
        return ts, (metrics, learn)

    def _chunk(self, ts: TrainState):
        ts, (metrics, learned) = jax.lax.scan(self._iteration, ts, None,
                                              length=self.iters_per_chunk)
        if self.mesh is not None:
            ts = jax.lax.with_sharding_constraint(ts, self.state_sharding(ts))
        w = learned.astype(jnp.float32)
        n = jnp.maximum(w.sum(), 1.0)
        mean = jax.tree.map(lambda m: jnp.tensordot(w, m, axes=1) / n, metrics)  # [S]
        return ts, mean, learned.sum() * self.cfg.updates_per_iteration

    # ------------------------------------------------------------------ evaluation
    def eval_keys(self, env_steps: int):
        base = jax.vmap(lambda k: jax.random.fold_in(k, 0x5EED))(seed_keys(self.cfg))
        return jax.vmap(lambda k: jax.random.fold_in(k, env_steps))(base)

    def evaluate(self, ts: TrainState, env_steps: int, keep_obs: bool = False) -> dict:
        """Deterministic-policy episodes per seed; numpy arrays [S, episodes, ...]."""
        if keep_obs:
            if self._evaluate_obs is None:
                self._evaluate_obs = self._make_evaluate(keep_obs=True)
            fn = self._evaluate_obs
        else:
            fn = self._evaluate
        keys = self.eval_keys(env_steps)
        if jax.process_count() > 1:  # split like the seeds, so that no step needs a peer
            from jax.sharding import NamedSharding, PartitionSpec as P
            keys = distributed.put(np.asarray(keys), NamedSharding(
                self.mesh, P("d") if self.shard_axis == "seed" else P()))
        return distributed.fetch(fn(ts.learner.actor, keys))


# ---------------------------------------------------------------------- run directories
def default_run_dir(cfg: Config) -> pathlib.Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return pathlib.Path("runs") / f"{cfg.task}-{cfg.variant}-s{cfg.seed}x{cfg.seeds}-{stamp}"


def prepare_run_dir(cfg: Config, resume: bool) -> pathlib.Path:
    """Create or check the run directory; never overwrite an existing run."""
    run_dir = pathlib.Path(cfg.run_dir) if cfg.run_dir else default_run_dir(cfg)
    cfg_path = run_dir / "config.json"
    if resume:
        if not cfg_path.exists():
            raise ValueError(f"nothing to resume in {run_dir}: it has no config.json; start a "
                             f"new run without resume")
        saved = Config.from_json(cfg_path.read_text())
        diff = [f.name for f in dataclasses.fields(Config)
                if f.name not in RESUMABLE_CHANGES + ("run_dir",)
                and getattr(saved, f.name) != getattr(cfg, f.name)]
        if diff:
            raise ValueError(
                f"cannot resume {run_dir} with a different config: fields {diff} differ from "
                f"the saved run (only {list(RESUMABLE_CHANGES)} may change); use the saved "
                f"config (`saacjax.Config.from_json(open('{cfg_path}').read())`) or a new "
                f"run_dir")
        return run_dir
    if run_dir.exists() and any(run_dir.iterdir()):
        what = "a run (config.json)" if cfg_path.exists() else "files"
        raise ValueError(f"run_dir {run_dir} already holds {what}; pass resume=True (CLI: "
                         f"--resume) to continue it, or choose a new run_dir")
    run_dir.mkdir(parents=True, exist_ok=True)
    cfg_path.write_text(cfg.replace(run_dir=str(run_dir)).to_json())
    return run_dir


def _trim_logs(run_dir: pathlib.Path, env_steps: int) -> None:
    """On resume, rows logged after the checkpoint are moved aside (not deleted)."""
    for stream in ("train", "eval"):
        path = run_dir / f"{stream}.jsonl"
        if not path.exists():
            continue
        rows = read_jsonl(path)
        keep = [r for r in rows if r.get("env_steps", 0) <= env_steps]
        if len(keep) == len(rows):
            continue
        aside = run_dir / f"{stream}.after-{env_steps}.jsonl"
        with open(aside, "a") as f:
            for r in rows[len(keep):]:
                f.write(json.dumps(r) + "\n")
        with open(path, "w") as f:
            for r in keep:
                f.write(json.dumps(r) + "\n")
        csv_path = run_dir / f"{stream}.csv"
        if csv_path.exists():
            import csv
            with open(csv_path, newline="") as f:
                reader = list(csv.reader(f))
            head, body = reader[0], reader[1:]
            col = head.index("env_steps")
            body = [r for r in body if float(r[col]) <= env_steps]
            with open(csv_path, "w", newline="") as f:
                csv.writer(f).writerows([head] + body)
        print(f"resume: {len(rows) - len(keep)} {stream} rows logged after step {env_steps} "
              f"moved to {aside}")


# ---------------------------------------------------------------------- results
@dataclasses.dataclass
class Result:
    run_dir: pathlib.Path
    config: Config
    state: TrainState
    train_rows: list
    eval_rows: list
    wall_time_s: float
    finished: bool = True  # False when max_wall_s stopped it early

    @property
    def final_eval(self) -> dict | None:
        return self.eval_rows[-1] if self.eval_rows else None


def _seed_values(x) -> list:
    return [float(v) for v in np.asarray(x).reshape(-1)]


def eval_row(cfg: Config, env, env_steps: int, out: dict) -> dict:
    ret = np.asarray(out["return_"]).mean(axis=1)  # per seed
    cost = np.asarray(out["cost"]).mean(axis=1)
    fails = np.asarray(out["failures"]).mean(axis=1)
    viol = np.asarray(out["violations"]).mean(axis=1)  # [S, K]
    row = {"env_steps": env_steps, "return_mean": float(ret.mean()),
           "return_std": float(ret.std()), "cost_mean": float(cost.mean()),
           "failures_mean": float(fails.mean()), "return": _seed_values(ret),
           "cost": _seed_values(cost), "failures": _seed_values(fails)}
    for i, name in enumerate(env.constraint_names):
        row[f"violations/{name}"] = _seed_values(viol[:, i])
    return row


def train_row(env, env_steps: int, seconds: float, steps_per_s: float, metrics, stats,
              learned: int) -> dict:
    m = {k: float(np.mean(v)) for k, v in distributed.fetch(metrics).items()}
    stats = distributed.fetch(stats)
    row = {"env_steps": env_steps, "time_s": seconds, "steps_per_s": steps_per_s,
           "updates_in_chunk": int(learned),
           "train/episode_return": float(np.nanmean(stats.last_return))
           if np.isfinite(stats.last_return).any() else float("nan"),
           "train/episode_cost": float(np.nanmean(stats.last_cost))
           if np.isfinite(stats.last_cost).any() else float("nan"),
           "failures": float(np.mean(stats.failures)),
           "failures_per_seed": _seed_values(stats.failures),
           "episodes": float(np.mean(stats.episodes))}
    for i, name in enumerate(env.constraint_names):
        row[f"violations/{name}"] = float(np.mean(stats.violations[:, i]))
    row.update(m)
    return row


def load_run(run_dir, step: int | None = None, **config_changes):
    """(config, Trainer, TrainState, step) of a run directory's checkpoint ``step`` (default:
    the newest good one; newer corrupt ones are reported on stderr and skipped)."""
    import sys
    run_dir = pathlib.Path(run_dir)
    cfg_path = run_dir / "config.json"
    if not cfg_path.exists():
        raise ValueError(f"{run_dir} is not a run directory (no config.json)")
    cfg = Config.from_json(cfg_path.read_text())
    if config_changes:
        cfg = cfg.replace(**config_changes)
    ckpt_dir = run_dir / "checkpoints"
    if step is None:
        step, bad = ckpt_lib.latest_good(ckpt_dir)
        for s, why in bad:
            print(f"warning: skipping checkpoint {s}: {why}", file=sys.stderr)
        if step is None:
            raise ValueError(f"no good checkpoint in {ckpt_dir}")
    elif step not in ckpt_lib.steps(ckpt_dir):
        raise ValueError(f"no checkpoint at step {step} in {ckpt_dir}; available: "
                         f"{ckpt_lib.steps(ckpt_dir)}")
    tr = Trainer(cfg)
    ts = tr.place_host(ckpt_lib.restore(ckpt_dir, step, tr.abstract_state()))
    return cfg, tr, ts, step


# ---------------------------------------------------------------------- the host loop
def train(cfg: Config, *, resume: bool = False, resume_step: int | None = None, env=None,
          callback: Callable[[str, dict], None] | None = None,
          max_wall_s: float | None = None) -> Result:
    """Train ``cfg.seeds`` seeds of ``cfg.variant`` on ``cfg.task``; see the module docstring.

    resume: continue the run in ``cfg.run_dir`` from its newest good checkpoint (or from
      ``resume_step``). callback(stream, row) is called with every logged row.
    max_wall_s: stop at the first chunk boundary after this many seconds of this call, with
      a checkpoint there and no summary.json (``Result.finished`` False); resume to go on.
      For machines that allow only so long a command.

    Several processes (one per host; see saacjax.distributed, which this initializes): each
    runs this same call; the mesh spans all their devices (``cfg.devices`` counts them all).
    Process 0 alone writes the run directory (config, logs, checkpoints, summary), the
    others wait for it; every process gets the same rows (and callbacks) and Result. An env
    passed in must be made after ``distributed.initialize()`` (or let train make it).
    """
    if max_wall_s is not None and not max_wall_s > 0:
        raise ValueError(f"max_wall_s={max_wall_s!r}: give a positive number of seconds")
    if not isinstance(cfg, Config):
        raise TypeError(f"train() takes a saacjax.Config, got {type(cfg).__name__}")
    distributed.initialize()  # before any JAX computation; a no-op on one process
    multi = jax.process_count() > 1
    main = jax.process_index() == 0
    env = env if env is not None else make_env(cfg)  # bad task / overrides fail here
    check_replay_memory(cfg, env)
    trainer = Trainer(cfg, env)  # mesh errors come here, before any file is written
    run_dir = pathlib.Path(distributed.on_main("run-dir",
                                               lambda: str(prepare_run_dir(cfg, resume))))
    ckpt_dir = run_dir / "checkpoints"

    if resume:
        def pick_step():
            step, bad = ckpt_lib.latest_good(ckpt_dir)
            if resume_step is not None:
                if resume_step not in ckpt_lib.steps(ckpt_dir):
                    raise ValueError(f"no checkpoint at step {resume_step} in {ckpt_dir}; "
                                     f"available: {ckpt_lib.steps(ckpt_dir)}")
                step = resume_step
            elif bad:
                newest, why = bad[0]
                hint = (f"the previous good checkpoint (step {step}) is kept: resume from it "
                        f"with resume_step={step} (CLI: --resume-step {step})"
                        if step is not None else "no good checkpoint remains; start a new run")
                raise ckpt_lib.CheckpointError(f"{why}. {hint}")
            return step

        step = distributed.on_main("resume-step", pick_step, errors=(ckpt_lib.CheckpointError,))
        if step is None:
            ts = trainer.init()
            env_steps = 0
        else:  # every process reads the same checkpoint (a shared filesystem)
            ts = trainer.place_host(ckpt_lib.restore(ckpt_dir, step, trainer.abstract_state()))
            env_steps = int(ts.step) * cfg.num_envs
            if env_steps != step:
                raise ckpt_lib.CheckpointError(
                    f"checkpoint {ckpt_dir / str(step)} holds env step {env_steps}, not {step}")
        distributed.barrier("restored")  # nothing is moved before every process has read it

        def tidy():
            for path in ckpt_lib.set_aside(ckpt_dir, env_steps):
                print(f"resume: checkpoint newer than step {env_steps} moved to {path}")
            _trim_logs(run_dir, env_steps)
            (run_dir / "config.json").write_text(cfg.replace(run_dir=str(run_dir)).to_json())

        distributed.on_main("resume-tidy", tidy)
    else:
        ts = trainer.init()
        env_steps = 0

    # A resumed run: TensorBoard drops earlier files' points after the resumed step.
    logger = (Logger(run_dir, cfg.log_backends, purge_step=env_steps + 1 if resume else None)
              if main else None)
    progress = Progress(cfg.total_steps, env_steps, cfg.progress and main)
    train_rows, eval_rows = [], []
    # A resumed run's clock continues from the last kept row.
    kept = read_jsonl(run_dir / "train.jsonl") if resume and (run_dir / "train.jsonl").exists() \
        else []
    t_start = time.perf_counter() - (kept[-1].get("time_s", 0.0) if kept else 0.0)
    last_ret = float("nan")

    def emit(stream, row):
        if logger is not None:
            logger.write(stream, row, row["env_steps"])
        (train_rows if stream == "train" else eval_rows).append(row)
        if callback is not None:
            callback(stream, row)

    def evaluate(ts, env_steps):
        keep = env_steps in cfg.eval_obs_steps
        out = trainer.evaluate(ts, env_steps, keep_obs=keep)
        if keep:
            obs = np.asarray(out.pop("obs"), np.float32)
            if main:
                obs_dir = run_dir / "eval_obs"
                obs_dir.mkdir(exist_ok=True)
                np.save(obs_dir / f"{env_steps}.npy", obs)
        emit("eval", eval_row(cfg, env, env_steps, out))
        return eval_rows[-1]["return_mean"]

    def checkpoint(env_steps, ts):
        if not multi:
            ckpt_lib.save(ckpt_dir, env_steps, ts)
            return
        host = distributed.fetch(ts, everywhere=False)  # the whole state, on process 0 only
        distributed.on_main("checkpoint", lambda: str(ckpt_lib.save(ckpt_dir, env_steps, host)),
                            errors=(ckpt_lib.CheckpointError,))

    t_call = time.perf_counter()
    try:
        if env_steps == 0 and 0 in cfg.eval_obs_steps:
            evaluate(ts, 0)
        while env_steps < cfg.total_steps:
            t0 = time.perf_counter()
            ts, metrics, learned = trainer.chunk(ts)
            jax.block_until_ready(ts.step)
            env_steps += cfg.log_interval
            dt = time.perf_counter() - t0
            rate = cfg.log_interval * cfg.seeds / dt
            row = train_row(env, env_steps, time.perf_counter() - t_start, rate, metrics,
                            ts.stats, learned)
            emit("train", row)
            if env_steps % cfg.eval_interval == 0 or env_steps == cfg.total_steps:
                last_ret = evaluate(ts, env_steps)
            out_of_time = (max_wall_s is not None and env_steps < cfg.total_steps
                           and time.perf_counter() - t_call > max_wall_s)
            if multi and max_wall_s is not None:  # process 0's clock decides for all
                out_of_time = distributed.broadcast("out-of-time", bool(out_of_time))
            if (env_steps % cfg.checkpoint_interval == 0 or env_steps == cfg.total_steps
                    or out_of_time):
                checkpoint(env_steps, ts)
            progress.update(env_steps, last_ret, row["failures"])
            if out_of_time:
                if main:
                    print(f"stopping at {env_steps} env steps after {max_wall_s:g} s "
                          f"(max_wall_s); continue with resume=True (CLI: --resume --run-dir "
                          f"{run_dir})")
                break
    finally:
        if logger is not None:
            logger.close()
    wall = time.perf_counter() - t_start
    finished = env_steps >= cfg.total_steps
    if finished:
        if not eval_rows and (run_dir / "eval.jsonl").exists():  # resumed after the last eval
            eval_rows = read_jsonl(run_dir / "eval.jsonl")[-1:]
        summary = {"env_steps": env_steps, "wall_time_s": wall, "seeds": cfg.seeds,
                   "device": str(jax.devices()[0]),
                   "final_eval": eval_rows[-1] if eval_rows else None}
        if multi:
            summary["processes"] = jax.process_count()
            summary["devices"] = jax.device_count()

        def write_summary():
            (run_dir / "summary.json").write_text(json.dumps(summary, indent=2))

        distributed.on_main("summary", write_summary)
    return Result(run_dir=run_dir, config=cfg, state=ts, train_rows=train_rows,
                  eval_rows=eval_rows, wall_time_s=wall, finished=finished)

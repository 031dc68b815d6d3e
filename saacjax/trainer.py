"""`train(cfg)` and `train_many(cfgs)`: host loops around the jitted chunk (saacjax.loop).

Between chunks the host logs, reads finished evaluations, checkpoints and reports progress;
nothing else leaves the device. ``train_many`` compiles runs of one task into one program
(one physics batch; ``loop.Program``), and each run still writes its own run directory
exactly as ``train`` would: a run trained in a program equals the same config trained alone.
"""
from __future__ import annotations

import dataclasses
import json
import os
import pathlib
import time
from typing import Callable, Sequence

import jax
import numpy as np

from saacjax import checkpoint as ckpt_lib
from saacjax import distributed
from saacjax.config import Config
from saacjax.logger import Logger, Progress, read_jsonl
from saacjax.loop import Program, Trainer, TrainState, make_env, same_schedule, seed_keys  # noqa: F401
from saacjax.rundir import (RESUMABLE_CHANGES, Result, check_run_dir, eval_row,  # noqa: F401
                            load_run, pick_resume_step, prepare_run_dir,
                            record_environment, resume_tidy, train_row)
from saacjax.sharding import check_replay_memory, device_mesh  # noqa: F401


@dataclasses.dataclass
class _Run:
    """The host side of one run in a host loop."""

    cfg: Config
    trainer: Trainer
    run_dir: pathlib.Path
    env_steps: int
    resume: bool
    callback: Callable | None = None
    logger: Logger | None = None
    train_rows: list = dataclasses.field(default_factory=list)
    eval_rows: list = dataclasses.field(default_factory=list)
    seen: set = dataclasses.field(default_factory=set)  # eval steps already logged
    t_start: float = 0.0
    last_ret: float = float("nan")

    @property
    def ckpt_dir(self) -> pathlib.Path:
        return self.run_dir / "checkpoints"

    def open_logs(self, main: bool) -> None:
        if main:  # which software and devices train it from here (one row per program)
            record_environment(self.run_dir, self.env_steps)
        # A resumed run: TensorBoard drops earlier files' points after the resumed step.
        self.logger = (Logger(self.run_dir, self.cfg.log_backends,
                              purge_step=self.env_steps + 1 if self.resume else None)
                       if main else None)
        kept = read_jsonl(self.run_dir / "train.jsonl") if self.resume and \
            (self.run_dir / "train.jsonl").exists() else []
        # A resumed run's clock continues from the last kept row.
        self.t_start = time.perf_counter() - (kept[-1].get("time_s", 0.0) if kept else 0.0)
        if self.resume and (self.run_dir / "eval.jsonl").exists():
            self.seen = {r["env_steps"] for r in read_jsonl(self.run_dir / "eval.jsonl")}

    def emit(self, stream: str, row: dict) -> None:
        if stream == "eval":
            if row["env_steps"] in self.seen:
                return
            self.seen.add(row["env_steps"])
            self.last_ret = row["return_mean"]
        if self.logger is not None:
            self.logger.write(stream, row, row["env_steps"])
        (self.train_rows if stream == "train" else self.eval_rows).append(row)
        if self.callback is not None:
            self.callback(stream, row)

    def save_obs(self, env_steps: int, obs, main: bool) -> None:
        """The visited observations [S, episodes, T, O] of the evaluation at ``env_steps``,
        as ``eval_obs/<env_steps>.npy`` (written whole under another name first, so that a
        reader while training goes on sees the whole file or none)."""
        if main:
            obs_dir = self.run_dir / "eval_obs"
            obs_dir.mkdir(exist_ok=True)
            tmp = obs_dir / f".{env_steps}.npy.tmp"
            with open(tmp, "wb") as f:
                np.save(f, np.asarray(obs, np.float32))
            os.replace(tmp, obs_dir / f"{env_steps}.npy")

    def evaluate_on_host(self, ts: TrainState, env_steps: int, main: bool) -> None:
        cfg = self.cfg
        keep = env_steps in cfg.eval_obs_steps
        out = self.trainer.evaluate(ts, env_steps, keep_obs=keep)
        if keep:
            self.save_obs(env_steps, out.pop("obs"), main)
        self.emit("eval", eval_row(cfg, self.trainer.env, env_steps, out))

    def read_finished(self, ts: TrainState, steps: Sequence[int], now: int,
                      main: bool) -> None:
        """Log the in-chunk evaluations of ``steps``, finished by env step ``now``, with the
        observations of the one that recorded them."""
        tr = self.trainer
        for s in sorted(steps):
            self.emit("eval", eval_row(self.cfg, tr.env, s, tr.read_slot(ts, s),
                                       finished_at=now))
            if tr.recorded(ts) == s:
                self.save_obs(s, tr.read_obs(ts, s), main)

    def checkpoint(self, ts: TrainState, multi: bool) -> None:
        if not multi:
            ckpt_lib.save(self.ckpt_dir, self.env_steps, ts)
            return
        host = distributed.fetch(ts, everywhere=False)  # the whole state, on process 0 only
        step = self.env_steps
        distributed.on_main("checkpoint", lambda: str(ckpt_lib.save(self.ckpt_dir, step, host)),
                            errors=(ckpt_lib.CheckpointError,))

    def result(self, ts: TrainState, finished: bool) -> Result:
        wall = time.perf_counter() - self.t_start
        if finished:
            rows = self.eval_rows
            if not rows and (self.run_dir / "eval.jsonl").exists():  # resumed after the last
                rows = read_jsonl(self.run_dir / "eval.jsonl")
            final = max(rows, key=lambda r: r["env_steps"]) if rows else None
            summary = {"env_steps": self.env_steps, "wall_time_s": wall,
                       "seeds": self.cfg.seeds, "device": str(jax.devices()[0]),
                       "layout": layout(self.cfg, self.trainer), "final_eval": final}
            if jax.process_count() > 1:
                summary["processes"] = jax.process_count()
                summary["devices"] = jax.device_count()
            path = self.run_dir / "summary.json"
            distributed.on_main("summary",
                                lambda: path.write_text(json.dumps(summary, indent=2)))
            if not self.eval_rows and final is not None:
                self.eval_rows = [final]
        return Result(run_dir=self.run_dir, config=self.cfg, state=ts,
                      train_rows=self.train_rows, eval_rows=self.eval_rows,
                      wall_time_s=wall, finished=finished)


def layout(cfg: Config, trainer: Trainer | None = None) -> dict:
    """How a run's env steps were collected (the paper: 1 env per seed, 1 update per step)
    and evaluated."""
    out = {"num_envs_per_seed": cfg.num_envs, "updates_per_env_step": cfg.updates_per_step,
           "updates_per_iteration": cfg.updates_per_iteration,
           "eval_interval": cfg.eval_interval, "eval_episodes": cfg.eval_episodes}
    if trainer is not None:
        out["eval_in_chunk"] = trainer.eval_in_chunk
    return out


def _restore(run: _Run, resume_step: int | None) -> TrainState:
    """The run's starting train state: its checkpoint when resuming (tidying the directory
    after it), else a fresh init."""
    trainer, cfg = run.trainer, run.cfg
    if not run.resume:
        return trainer.init()
    step = distributed.on_main("resume-step", lambda: pick_resume_step(run.ckpt_dir, resume_step),
                               errors=(ckpt_lib.CheckpointError,))
    if step is None:
        ts = trainer.init()
        run.env_steps = 0
    else:  # every process reads the same checkpoint (a shared filesystem)
        ts = trainer.place_host(ckpt_lib.restore(run.ckpt_dir, step, trainer.abstract_state()))
        run.env_steps = int(ts.step) * cfg.num_envs
        if run.env_steps != step:
            raise ckpt_lib.CheckpointError(
                f"checkpoint {run.ckpt_dir / str(step)} holds env step {run.env_steps}, not "
                f"{step}")
    distributed.barrier("restored")  # nothing is moved before every process has read it
    env_steps = run.env_steps
    distributed.on_main("resume-tidy", lambda: resume_tidy(run.run_dir, cfg, env_steps))
    return ts


def _loop(runs: list[_Run], states: tuple, program: Program, max_wall_s: float | None,
          multi: bool, main: bool) -> tuple[tuple, bool]:
    """Train the runs of one program (all at the same env step) to their total_steps, or
    until max_wall_s; returns (states, finished)."""
    cfg0 = runs[0].cfg
    total, per_chunk = cfg0.total_steps, cfg0.log_interval
    progress = Progress(total, runs[0].env_steps,
                        any(r.cfg.progress for r in runs) and main)
    note = f"({len(runs)} runs in one program)" if len(runs) > 1 else ""
    states = list(states)
    ran = False
    t_call = time.perf_counter()
    for r, ts in zip(runs, states):
        if r.env_steps == 0 and 0 in r.cfg.eval_obs_steps and r.trainer.on_host(0):
            r.evaluate_on_host(ts, 0, main)
    while runs[0].env_steps < total:
        t0 = time.perf_counter()
        states, metrics, learned = program.chunk(tuple(states))
        states = list(states)
        jax.block_until_ready(states[0].step)
        ran = True
        dt = time.perf_counter() - t0
        prev_iter = runs[0].env_steps // cfg0.num_envs
        for i, (r, ts) in enumerate(zip(runs, states)):
            cfg, tr = r.cfg, r.trainer
            r.env_steps += per_chunk
            now = r.env_steps
            row = train_row(tr.env, now, time.perf_counter() - r.t_start,
                            per_chunk * cfg.seeds / dt, metrics[i], ts.stats, learned[i])
            r.emit("train", row)
            r.read_finished(ts, tr.finishing(prev_iter, now // cfg.num_envs), now, main)
            if now < total and now in tr.eval_steps() and tr.on_host(now):
                r.evaluate_on_host(ts, now, main)
        now = runs[0].env_steps
        out_of_time = (max_wall_s is not None and now < total
                       and time.perf_counter() - t_call > max_wall_s)
        if multi and max_wall_s is not None:  # process 0's clock decides for all
            out_of_time = distributed.broadcast("out-of-time", bool(out_of_time))
        for r, ts in zip(runs, states):
            if (now % r.cfg.checkpoint_interval == 0 and now < total) or out_of_time:
                r.checkpoint(ts, multi)
        progress.update(now, runs[0].last_ret, runs[0].train_rows[-1]["failures"], note)
        if out_of_time:
            if main:
                dirs = " ".join(str(r.run_dir) for r in runs)
                print(f"stopping at {now} env steps after {max_wall_s:g} s (max_wall_s); "
                      f"continue with resume=True (CLI: --resume; run dir(s) {dirs})")
            return tuple(states), False
    if ran:  # the final evaluation, and those still running, then the final checkpoint
        states = list(program.flush(tuple(states)))
        for r, ts in zip(runs, states):
            tr = r.trainer
            r.read_finished(ts, tr.pending_at_end(), total, main)
            if tr.on_host(total):
                r.evaluate_on_host(ts, total, main)
            r.checkpoint(ts, multi)
    return tuple(states), runs[0].env_steps >= total


def _check(cfg) -> None:
    if not isinstance(cfg, Config):
        raise TypeError(f"train() takes a saacjax.Config, got {type(cfg).__name__}")


def _check_wall(max_wall_s) -> None:
    if max_wall_s is not None and not max_wall_s > 0:
        raise ValueError(f"max_wall_s={max_wall_s!r}: give a positive number of seconds")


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
    _check_wall(max_wall_s)
    _check(cfg)
    distributed.initialize()  # before any JAX computation; a no-op on one process
    multi = jax.process_count() > 1
    main = jax.process_index() == 0
    env = env if env is not None else make_env(cfg)  # bad task / overrides fail here
    check_replay_memory(cfg, env)
    trainer = Trainer(cfg, env)  # mesh errors come here, before any file is written
    run_dir = pathlib.Path(distributed.on_main("run-dir",
                                               lambda: str(prepare_run_dir(cfg, resume))))
    run = _Run(cfg=cfg, trainer=trainer, run_dir=run_dir, env_steps=0, resume=resume,
               callback=callback)
    ts = _restore(run, resume_step)
    _past_total(run)
    run.open_logs(main)
    try:
        (ts,), finished = _loop([run], (ts,), trainer.program, max_wall_s, multi, main)
    finally:
        if run.logger is not None:
            run.logger.close()
    return run.result(ts, finished)


def _past_total(run: _Run) -> None:
    if run.env_steps > run.cfg.total_steps:
        raise ValueError(f"{run.run_dir} is at env step {run.env_steps}, past total_steps="
                         f"{run.cfg.total_steps}: resume it with total_steps >= "
                         f"{run.env_steps}")


def train_many(cfgs: Sequence[Config], *, resume: bool | Sequence[bool] = False,
               env=None, callback: Callable[[str, str, dict], None] | None = None,
               max_wall_s: float | None = None, log: Callable[[str], None] | None = None
               ) -> list[Result]:
    """Train several runs, each as ``train(cfg)`` would, with runs of one task compiled into
    one program (one batched physics step for all their envs; ``saacjax.loop.Program``).

    cfgs: one Config per run, each with its own run_dir (required, distinct). resume: one
      flag for all, or one per run. callback(run_dir, stream, row). max_wall_s: as in
      ``train``, for the whole call: every run stops at the same chunk with a checkpoint.
    Runs share a program when they agree on task, env_overrides, num_envs, log_interval and
    total_steps and stand at the same env step; other runs form programs of their own,
    trained one after another. Sharded runs (devices > 1) train alone. Every run directory
    is checked, and the replay memory of each program, before anything is written.
    Returns one Result per config, in order.
    """
    _check_wall(max_wall_s)
    cfgs = list(cfgs)
    if not cfgs:
        raise ValueError("train_many needs at least one Config")
    for cfg in cfgs:
        _check(cfg)
    resumes = [bool(resume)] * len(cfgs) if isinstance(resume, bool) else list(resume)
    if len(resumes) != len(cfgs):
        raise ValueError(f"resume has {len(resumes)} flags for {len(cfgs)} configs")
    dirs = [c.run_dir for c in cfgs]
    if any(d is None for d in dirs):
        raise ValueError("train_many: give every Config its own run_dir")
    dup = sorted({d for d in dirs if dirs.count(d) > 1})
    if dup:
        raise ValueError(f"train_many: run_dir {dup} given to more than one config")
    distributed.initialize()
    multi = jax.process_count() > 1
    main = jax.process_index() == 0
    log = log or (lambda msg: None)

    # Everything checked before anything is written: envs, meshes, run directories, memory.
    env_of = {}
    for cfg in cfgs:
        key = (cfg.task, repr(cfg.env_overrides))
        if key not in env_of:
            env_of[key] = env if env is not None and env.name == cfg.task and \
                not cfg.env_overrides else make_env(cfg)
    trainers = [Trainer(c, env_of[(c.task, repr(c.env_overrides))]) for c in cfgs]
    for cfg, res in zip(cfgs, resumes):
        check_run_dir(cfg, res)
    by_env: dict = {}
    for cfg, tr in zip(cfgs, trainers):
        by_env.setdefault(id(tr.env), (tr.env, []))[1].append(cfg)
    for e, group in by_env.values():
        check_replay_memory(group, e)

    steps = []  # a corrupt checkpoint anywhere is an error before any directory changes
    for cfg, res in zip(cfgs, resumes):
        rd = pathlib.Path(cfg.run_dir) / "checkpoints"
        steps.append(distributed.on_main(
            "resume-check", lambda: pick_resume_step(rd, None),
            errors=(ckpt_lib.CheckpointError,)) if res else None)

    runs = []
    for cfg, tr, res in zip(cfgs, trainers, resumes):
        run_dir = pathlib.Path(distributed.on_main("run-dir",
                                                   lambda: str(prepare_run_dir(cfg, res))))
        runs.append(_Run(cfg=cfg, trainer=tr, run_dir=run_dir, env_steps=0, resume=res,
                         callback=None if callback is None else
                         (lambda rd: lambda s, r: callback(rd, s, r))(str(run_dir))))
    states = []
    for run, step in zip(runs, steps):
        states.append(_restore(run, step))
        _past_total(run)

    # Programs: runs that can share one, in the order of their first run.
    groups: dict[tuple, list[int]] = {}
    for i, (cfg, run) in enumerate(zip(cfgs, runs)):
        alone = run.trainer.mesh is not None or multi
        key = ("alone", i) if alone else (cfg.task, repr(cfg.env_overrides), cfg.num_envs,
                                          cfg.log_interval, cfg.total_steps, run.env_steps)
        groups.setdefault(key, []).append(i)
    results: list[Result | None] = [None] * len(cfgs)
    t_call = time.perf_counter()
    for idx in groups.values():
        members = [runs[i] for i in idx]
        left = None if max_wall_s is None else max_wall_s - (time.perf_counter() - t_call)
        if left is not None and left <= 0:
            for i in idx:  # no time left for this program: its runs stay as they are
                results[i] = runs[i].result(states[i], False)
            continue
        program = members[0].trainer.program if len(idx) == 1 else \
            Program([r.trainer for r in members])
        log(f"program of {len(idx)} run(s) on {cfgs[idx[0]].task}: "
            f"{', '.join(str(r.run_dir) for r in members)}")
        for r in members:
            r.open_logs(main)
        try:
            out, finished = _loop(members, tuple(states[i] for i in idx), program, left,
                                  multi, main)
        finally:
            for r in members:
                if r.logger is not None:
                    r.logger.close()
        for i, r, ts in zip(idx, members, out):
            states[i] = ts
            results[i] = r.result(ts, finished)
    return results

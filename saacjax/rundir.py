"""Run directories: create, check, resume, set aside, summarise, load.

A run directory holds ``config.json``, the logs (``train.*``, ``eval.*``), ``checkpoints/``,
``eval_obs/`` when asked, ``environment.jsonl`` (one row per program that trained it: the
software and devices it ran on) and, once finished, ``summary.json``. Nothing in one is
overwritten or deleted: a second run into it is refused, and on resume what was logged
after the checkpoint is moved aside.

``RESUMABLE_CHANGES`` is the one list of Config fields that may differ between a saved run
and the config that continues it; ``saacjax.train`` and ``experiments.run`` both use it.
"""
from __future__ import annotations

import csv
import dataclasses
import json
import os
import pathlib
import platform
import re
import sys
import time
from importlib import metadata
from typing import Any

import jax
import numpy as np

from saacjax import checkpoint as ckpt_lib
from saacjax import distributed, rollout
from saacjax.config import Config
from saacjax.logger import read_jsonl

# Fields that may change when a run is resumed (everything else must match the saved run):
# a longer (or shorter, if not yet reached) total_steps continues the same run. The steps
# at which evaluation states are saved only add files (a protocol places them at fractions
# of total_steps, so more steps move the stages still ahead; states saved stay). How often
# checkpoints are written changes nothing that is computed.
RESUMABLE_CHANGES = ("total_steps", "progress", "log_backends", "eval_obs_steps",
                     "checkpoint_interval")


def config_diff(saved: Config, wanted: Config) -> dict[str, tuple[Any, Any]]:
    """field -> (saved, requested) for every field outside RESUMABLE_CHANGES and run_dir
    that differs."""
    out = {}
    for f in dataclasses.fields(Config):
        if f.name in RESUMABLE_CHANGES + ("run_dir",):
            continue
        a, b = getattr(saved, f.name), getattr(wanted, f.name)
        if a != b:
            out[f.name] = (a, b)
    return out


def default_run_dir(cfg: Config) -> pathlib.Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return pathlib.Path("runs") / f"{cfg.task}-{cfg.variant}-s{cfg.seed}x{cfg.seeds}-{stamp}"


def check_run_dir(cfg: Config, resume: bool) -> pathlib.Path:
    """The run directory of ``cfg``, checked (nothing written): ValueError if resuming finds
    no run or another config, or a new run would write into an occupied directory."""
    run_dir = pathlib.Path(cfg.run_dir) if cfg.run_dir else default_run_dir(cfg)
    cfg_path = run_dir / "config.json"
    if resume:
        if not cfg_path.exists():
            raise ValueError(f"nothing to resume in {run_dir}: it has no config.json; start a "
                             f"new run without resume")
        saved = Config.from_json(cfg_path.read_text())
        diff = sorted(config_diff(saved, cfg))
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
    return run_dir


def prepare_run_dir(cfg: Config, resume: bool) -> pathlib.Path:
    """Create or check the run directory; never overwrite an existing run."""
    run_dir = check_run_dir(cfg, resume)
    if not resume:
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "config.json").write_text(cfg.replace(run_dir=str(run_dir)).to_json())
    return run_dir


def pick_resume_step(ckpt_dir: pathlib.Path, resume_step: int | None) -> int | None:
    """The checkpoint to resume from: ``resume_step``, else the newest, which must be good
    (a corrupt newest one is an error that names the good one to resume from instead)."""
    if resume_step is not None:  # restore() verifies it; the newest need not be read
        if resume_step not in ckpt_lib.steps(ckpt_dir):
            raise ValueError(f"no checkpoint at step {resume_step} in {ckpt_dir}; "
                             f"available: {ckpt_lib.steps(ckpt_dir)}")
        return resume_step
    step, bad = ckpt_lib.latest_good(ckpt_dir)
    if bad:
        newest, why = bad[0]
        hint = (f"the previous good checkpoint (step {step}) is kept: resume from it "
                f"with resume_step={step} (CLI: --resume-step {step})"
                if step is not None else "no good checkpoint remains; start a new run")
        raise ckpt_lib.CheckpointError(f"{why}. {hint}")
    return step


def trim_logs(run_dir: pathlib.Path, env_steps: int) -> None:
    """On resume, rows logged after the checkpoint are moved aside (not deleted), and so are
    the visited states that such an eval row's evaluation saved (``eval_obs/<step>.npy`` to
    ``eval_obs.after-<env_steps>/``). An eval row counts as logged when its evaluation
    finished (``finished_at``: in-chunk evaluations finish after their step)."""
    for stream in ("train", "eval"):
        path = run_dir / f"{stream}.jsonl"
        if not path.exists():
            continue
        rows = read_jsonl(path)
        when = lambda r: r.get("finished_at", r.get("env_steps", 0))
        keep = [r for r in rows if when(r) <= env_steps]
        if len(keep) == len(rows):
            continue
        later = [r for r in rows if when(r) > env_steps]
        aside = run_dir / f"{stream}.after-{env_steps}.jsonl"
        with open(aside, "a") as f:
            for r in later:
                f.write(json.dumps(r) + "\n")
        with open(path, "w") as f:
            for r in keep:
                f.write(json.dumps(r) + "\n")
        csv_path = run_dir / f"{stream}.csv"
        if csv_path.exists():
            with open(csv_path, newline="") as f:
                reader = list(csv.reader(f))
            head, body = reader[0], reader[1:]
            col = head.index("finished_at") if "finished_at" in head else head.index("env_steps")
            body = [r for r in body if float(r[col]) <= env_steps]
            with open(csv_path, "w", newline="") as f:
                csv.writer(f).writerows([head] + body)
        print(f"resume: {len(later)} {stream} rows logged after step {env_steps} moved to "
              f"{aside}")
        for r in later if stream == "eval" else []:  # the states an in-chunk one saved
            obs = run_dir / "eval_obs" / f"{r['env_steps']}.npy"
            if obs.exists():
                obs_aside = run_dir / f"eval_obs.after-{env_steps}"
                obs_aside.mkdir(exist_ok=True)
                target = ckpt_lib.free_path(obs_aside, obs.name, ".npy")
                os.replace(obs, target)
                print(f"resume: {obs} (saved after step {env_steps}) moved to {target}")


def resume_tidy(run_dir: pathlib.Path, cfg: Config, env_steps: int) -> None:
    """After restoring step ``env_steps``: newer checkpoints and later rows set aside, the
    config rewritten with the resumable changes."""
    for path in ckpt_lib.set_aside(run_dir / "checkpoints", env_steps):
        print(f"resume: checkpoint newer than step {env_steps} moved to {path}")
    trim_logs(run_dir, env_steps)
    (run_dir / "config.json").write_text(cfg.replace(run_dir=str(run_dir)).to_json())


ENVIRONMENT = "environment.jsonl"  # in a run directory: one row per program that trained it
PACKAGES = ("jax", "jaxlib", "jax-cuda12-plugin", "jax-cuda12-pjrt", "mujoco", "mujoco-mjx",
            "flax", "optax", "distrax", "orbax-checkpoint", "numpy")
# jax's CUDA plugins are named by CUDA major version (jax-cuda12-plugin, jax-cuda13-plugin,
# ...): any installed one is recorded besides PACKAGES, since session 48's H100 ran CUDA 13
# (platform_version "cuda 13000") and the record named only CUDA 12's (both None).
_JAX_CUDA = re.compile(r"jax-cuda\d+-(?:plugin|pjrt)")
CPUINFO = pathlib.Path("/proc/cpuinfo")
# What identifies the host CPU in its /proc/cpuinfo entry (x86, then Arm). Where two CPU
# machines give one config different numbers (docs/results.md, session 35), the record shows
# whether their CPUs differed; its flags (x86 "flags", Arm "Features") are kept whole.
_CPU_ID = ("vendor_id", "model name", "cpu family", "model", "stepping", "CPU implementer",
           "CPU architecture", "CPU variant", "CPU part", "CPU revision")


def host_cpu(cpuinfo: pathlib.Path | None = None) -> dict:
    """The host CPU as ``cpuinfo`` (Linux's ``/proc/cpuinfo`` by default) gives its first
    processor: the identifying fields it has (``_CPU_ID``), its sorted flags (None where it
    lists none), and the logical CPUs this process may run on. Raises OSError where there is
    no such file."""
    fields = {}
    for line in pathlib.Path(cpuinfo or CPUINFO).read_text().splitlines():
        if not line.strip():
            if fields:
                break  # the first processor's entry ends at its blank line
            continue
        key, _, value = line.partition(":")
        fields[key.strip()] = value.strip()
    flags = fields.get("flags", fields.get("Features"))
    return {"id": {k: fields[k] for k in _CPU_ID if k in fields},
            "flags": None if flags is None else sorted(flags.split()),
            "logical_cpus": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
            else os.cpu_count()}


def jax_cuda_plugins(dists=None) -> list[str]:
    """The installed distributions (``dists``: importlib.metadata's by default) of jax's CUDA
    plugins, by their normalised names (PEP 503: lower case, runs of '-', '_' and '.' as one
    '-'), sorted."""
    names = {re.sub(r"[-_.]+", "-", (d.metadata.get("Name") or "")).lower()
             for d in (metadata.distributions() if dists is None else dists)}
    return sorted(n for n in names if _JAX_CUDA.fullmatch(n))


def environment_row(env_steps: int) -> dict:
    """What this program trains on, from ``env_steps`` on: the software versions (PACKAGES and
    any installed CUDA plugin of jax; a package that is not installed is None), the devices
    and the host CPU. A run's numbers depend on them: on a GPU, two programs of one config
    and seeds need not agree, nor on two CPU machines (docs/results.md, Table 1 and session
    35)."""
    def probe(get):  # a record, never a reason to stop a training: None where unknown
        try:
            return get()
        except Exception:  # noqa: BLE001 (a missing package, an older jax's device API)
            return None
    dev = jax.devices()[0]
    names = PACKAGES + tuple(n for n in probe(jax_cuda_plugins) or () if n not in PACKAGES)
    return {"env_steps": env_steps,
            "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "python": platform.python_version(),
            "packages": {name: probe(lambda: metadata.version(name)) for name in names},
            "backend": jax.default_backend(), "device_kind": probe(lambda: dev.device_kind),
            "platform_version": probe(lambda: dev.client.platform_version),
            "host_cpu": probe(host_cpu),
            "devices": jax.device_count(), "processes": jax.process_count(),
            "xla_flags": os.environ.get("XLA_FLAGS", "")}


def record_environment(run_dir: pathlib.Path, env_steps: int) -> None:
    """Append this program's ``environment_row`` to the run's environment.jsonl (a new run
    starts the file; a resumed one adds a row at the step it resumes from)."""
    with open(pathlib.Path(run_dir) / ENVIRONMENT, "a") as f:
        f.write(json.dumps(environment_row(env_steps)) + "\n")


# ---------------------------------------------------------------------- log rows
def _seed_values(x) -> list:
    return [float(v) for v in np.asarray(x).reshape(-1)]


def eval_row(cfg: Config, env, env_steps: int, out: dict,
             finished_at: int | None = None) -> dict:
    """The eval log row of an evaluation at ``env_steps`` (``out``: per seed and episode
    arrays); ``finished_at``: the training env step at which its episodes had all run."""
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
    row["finished_at"] = env_steps if finished_at is None else int(finished_at)
    return row


# Learner metrics also logged per seed (``<name>_per_seed``), besides their seed mean: those
# that say whether a seed's repulsion and temperature stay bounded. A seed mean alone cannot
# tell one seed whose beta runs away from all of them (docs/results.md, Table 3's SAAC-MSD).
PER_SEED_METRICS = ("alpha", "beta", "kl", "beta_kl", "kl_mean_term", "past_clip",
                    "saturation", "critic_loss", "entropy")


def train_row(env, env_steps: int, seconds: float, steps_per_s: float, metrics, stats,
              learned: int) -> dict:
    fetched = distributed.fetch(metrics)  # each metric [S]: its chunk mean per seed
    m = {k: float(np.mean(v)) for k, v in fetched.items()}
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
    for i, c in enumerate(rollout.count_coeffs(env)):
        row[f"failures_per_seed_at/c={c:g}"] = _seed_values(stats.failures_at[:, i])
    row.update(m)
    row.update({f"{k}_per_seed": _seed_values(fetched[k]) for k in PER_SEED_METRICS
                if k in fetched})  # those the variant has (SAC: alpha, critic_loss, entropy)
    return row


# ---------------------------------------------------------------------- results
@dataclasses.dataclass
class Result:
    run_dir: pathlib.Path
    config: Config
    state: Any  # loop.TrainState
    train_rows: list
    eval_rows: list
    wall_time_s: float
    finished: bool = True  # False when max_wall_s stopped it early

    @property
    def final_eval(self) -> dict | None:
        if not self.eval_rows:
            return None
        return max(self.eval_rows, key=lambda r: r["env_steps"])


def load_run(run_dir, step: int | None = None, **config_changes):
    """(config, Trainer, TrainState, step) of a run directory's checkpoint ``step`` (default:
    the newest good one; newer corrupt ones are reported on stderr and skipped)."""
    from saacjax.loop import Trainer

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
    if "eval_episodes" in config_changes:  # the checkpoint's slots have the saved shape
        like = Trainer(Config.from_json(cfg_path.read_text()), tr.env).abstract_state()
    else:
        like = tr.abstract_state()
    ts = ckpt_lib.restore(ckpt_dir, step, like)
    if "eval_episodes" in config_changes:
        ts = ts.replace(evals=None) if tr.eval_in_chunk else ts
    ts = tr.place_host(ts)
    return cfg, tr, ts, step

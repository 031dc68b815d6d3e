"""Run a protocol: ``python -m experiments.run PROTOCOL [options]``, then write its report.

    python -m experiments.run table1                           # the paper: 9 seeds x 1M steps
    python -m experiments.run table1 --seeds 3 --steps 100000  # smaller
    python -m experiments.run figure5 --set eval_episodes=5 --set num_envs=4
    python -m experiments.run table2 --methods sac,saac-msd    # a subset (e.g. one per GPU)

Each method of the protocol is one ``saacjax.train`` call (its seeds vmapped) into
``<results>/<protocol>/<method>/``. Running the same command again is safe:
  * a finished method (summary.json present) is skipped;
  * a started one (config.json, no summary.json) is resumed from its newest good checkpoint;
  * a method directory whose saved config differs from the requested one is an error that
    names the differing fields: results are never overwritten or mixed silently.
Every method's directory is checked before any training starts.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import pathlib
import sys
import time
from typing import Any, Callable, Mapping

from experiments import protocols
from saacjax.config import Config

# Fields that may differ between the saved and the requested config: they change neither
# the run nor where it is (the trainer lets them change on resume too).
IGNORED_FIELDS = ("run_dir", "progress", "log_backends")


def config_diff(saved: Config, wanted: Config) -> dict[str, tuple[Any, Any]]:
    """field -> (saved value, requested value) for every field that matters and differs."""
    out = {}
    for f in dataclasses.fields(Config):
        if f.name in IGNORED_FIELDS:
            continue
        a, b = getattr(saved, f.name), getattr(wanted, f.name)
        if a != b:
            out[f.name] = (a, b)
    return out


def method_status(cfg: Config) -> str:
    """'new', 'resume' or 'finished'; ValueError if the directory holds another run."""
    run_dir = pathlib.Path(cfg.run_dir)
    cfg_path = run_dir / "config.json"
    if not cfg_path.exists():
        if run_dir.exists() and any(run_dir.iterdir()):
            raise ValueError(f"{run_dir} holds files but no config.json: it is not a run "
                             f"this runner started; move it away or choose another --results")
        return "new"
    try:
        saved = Config.from_json(cfg_path.read_text())
    except ValueError as e:
        raise ValueError(f"{cfg_path} is not a readable saacjax config ({e}); move "
                         f"{run_dir} away or choose another --results") from None
    diff = config_diff(saved, cfg)
    if diff:
        detail = "; ".join(f"{k}: saved {a!r}, requested {b!r}" for k, (a, b) in diff.items())
        raise ValueError(f"{run_dir} holds a run with a different config ({detail}). "
                         f"Request the saved settings, or use another --results directory; "
                         f"nothing was overwritten")
    return "finished" if (run_dir / "summary.json").exists() else "resume"


def _check_meta(exp_dir: pathlib.Path, meta: dict) -> None:
    path = exp_dir / "protocol.json"
    if not path.exists():
        return
    old = json.loads(path.read_text())
    keys = ("protocol", "seeds", "steps", "overrides")
    diff = [k for k in keys if old.get(k) != meta.get(k)]
    if diff:
        detail = "; ".join(f"{k}: saved {old.get(k)!r}, requested {meta.get(k)!r}" for k in diff)
        raise ValueError(f"{exp_dir} was started with other settings ({detail}); request "
                         f"the saved ones or use another --results directory")


def run(name: str, *, results="results", seeds: int | None = None, steps: int | None = None,
        overrides: Mapping[str, Any] | None = None, methods=None, progress: bool = False,
        train: Callable | None = None, log: Callable[[str], None] = print) -> dict[str, str]:
    """Train every (chosen) method of protocol ``name``; returns method -> what was done
    ('trained', 'resumed', 'skipped'). ``train`` defaults to saacjax.train."""
    overrides = dict(overrides or {})
    cfgs = protocols.configs(name, results=results, seeds=seeds, steps=steps,
                             overrides=overrides, methods=methods)
    exp_dir = pathlib.Path(results) / name
    first = next(iter(cfgs.values()))
    meta = {"protocol": name, "methods": list(protocols.get(name).methods),
            "seeds": first.seeds, "steps": first.total_steps,
            "overrides": {k: v for k, v in sorted(overrides.items())
                          if k not in ("seeds", "total_steps", "progress")}}
    meta = json.loads(json.dumps(meta, default=list))  # tuples -> lists, as read back
    _check_meta(exp_dir, meta)
    status = {m: method_status(c) for m, c in cfgs.items()}  # all checked before training
    exp_dir.mkdir(parents=True, exist_ok=True)
    (exp_dir / "protocol.json").write_text(json.dumps(meta, indent=2))
    if train is None:
        from saacjax import train
    done = {}
    for m, cfg in cfgs.items():
        what = f"[{name}] {m}: {cfg.seeds} seeds x {cfg.total_steps:,} env steps on {cfg.task}"
        if status[m] == "finished":
            log(f"{what}: finished earlier, skipped ({cfg.run_dir})")
            done[m] = "skipped"
            continue
        resume = status[m] == "resume"
        log(f"{what}: {'resuming' if resume else 'training'} -> {cfg.run_dir}")
        t0 = time.perf_counter()
        train(cfg.replace(progress=progress), resume=resume)
        log(f"[{name}] {m}: done in {time.perf_counter() - t0:.0f} s")
        done[m] = "resumed" if resume else "trained"
    return done


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.run", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("protocol", help=f"one of: {', '.join(protocols.PROTOCOLS)}")
    p.add_argument("--seeds", type=int, help="seeds per method (paper: 9)")
    p.add_argument("--steps", type=int, help="env steps per seed (paper: 1000000)")
    p.add_argument("--set", action="append", metavar="FIELD=VALUE", default=[],
                   help="any other saacjax.Config field, e.g. --set eval_episodes=5")
    p.add_argument("--methods", help="comma-separated subset of the protocol's methods")
    p.add_argument("--results", default="results", help="results root (default: results)")
    p.add_argument("--f", type=float, default=0.95, help="report's efficiency threshold")
    p.add_argument("--progress", action="store_true", help="live progress line per method")
    p.add_argument("--no-report", action="store_true", help="train only")
    args = p.parse_args(argv)
    try:
        methods = [m.strip() for m in args.methods.split(",")] if args.methods else None
        run(args.protocol, results=args.results, seeds=args.seeds, steps=args.steps,
            overrides=protocols.parse_sets(args.set), methods=methods,
            progress=args.progress)
        if not args.no_report:
            from experiments import report
            path = report.write_report(pathlib.Path(args.results) / args.protocol, f=args.f)
            print(f"written: {path}")
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

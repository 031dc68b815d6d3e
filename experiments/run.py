"""Run a protocol: ``python -m experiments.run PROTOCOL [options]``, then write its report.

    python -m experiments.run table1                           # 9 seeds x 1M steps
    python -m experiments.run table1 --seeds 3 --steps 100000  # smaller
    python -m experiments.run table1 --paper-eval              # evaluate every 1000 steps
    python -m experiments.run figure5 --set eval_episodes=5 --set num_envs=4
    python -m experiments.run table2 --methods sac,saac-msd    # a subset

Every method of the protocol trains in one ``saacjax.train_many`` call: the methods, each
with its seeds vmapped, are compiled into one program that steps all their envs in one
batched physics step (docs/design.md, "Many runs in one program"); each method still gets
its own directory ``<results>/<protocol>/<method>/``, exactly as ``saacjax.train`` writes
it. Running the same command again is safe:
  * a finished method (summary.json at its total_steps) is skipped;
  * a started one (config.json, no summary.json) is resumed from its newest good checkpoint,
    and so is a finished one asked for more steps (``saacjax.rundir.RESUMABLE_CHANGES``);
  * a method directory whose saved config differs otherwise from the requested one is an
    error that names the differing fields: results are never overwritten or mixed silently.
Every method's directory is checked before any training starts.
"""
from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time
from typing import Any, Callable, Mapping

from experiments import protocols
from saacjax.config import Config
from saacjax.rundir import RESUMABLE_CHANGES, config_diff  # noqa: F401 - one list for both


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
    summary = run_dir / "summary.json"
    if not summary.exists():
        return "resume"
    try:
        done = json.loads(summary.read_text()).get("env_steps", saved.total_steps)
    except ValueError:
        done = 0
    return "finished" if done >= cfg.total_steps else "resume"


def _check_meta(exp_dir: pathlib.Path, meta: dict) -> None:
    path = exp_dir / "protocol.json"
    if not path.exists():
        return
    old = json.loads(path.read_text())
    keys = ("protocol", "seeds", "overrides")  # more steps continue the same protocol
    if "seed_blocks" in old and "seed_blocks" in meta:
        keys = ("protocol", "overrides")  # seed blocks may differ in size
    elif ("seed_blocks" in old) != ("seed_blocks" in meta):
        raise ValueError(f"{exp_dir} holds a protocol trained "
                         f"{'in seed blocks' if 'seed_blocks' in old else 'whole'}; train it "
                         f"the same way ({'with' if 'seed_blocks' in old else 'without'} "
                         f"--first-seed) or use another --results directory")
    diff = [k for k in keys if old.get(k) != meta.get(k)]
    if diff:
        detail = "; ".join(f"{k}: saved {old.get(k)!r}, requested {meta.get(k)!r}" for k in diff)
        raise ValueError(f"{exp_dir} was started with other settings ({detail}); request "
                         f"the saved ones or use another --results directory")


def _check_blocks(cfgs: Mapping[str, Config], first_seed: int | None) -> None:
    """A seed block must not overlap another block of its method, nor sit beside a whole
    run; a whole run must not sit beside blocks."""
    if first_seed is None:
        return  # a whole run's directory holding blocks fails method_status
    for m, cfg in cfgs.items():
        run_dir = pathlib.Path(cfg.run_dir)
        method_dir = run_dir.parent
        if (method_dir / "config.json").exists():
            raise ValueError(f"{method_dir} holds a whole run of {m}; a seed block cannot go "
                             f"beside it: use another --results directory")
        want = set(range(cfg.seed, cfg.seed + cfg.seeds))
        for p in sorted(method_dir.iterdir()) if method_dir.is_dir() else ():
            block = protocols.parse_block_dir(p.name)
            if block is None or p == run_dir:
                continue
            have = set(range(block[0], block[0] + block[1]))
            if want & have:
                raise ValueError(f"seeds {cfg.seed}..{cfg.seed + cfg.seeds - 1} of {m} overlap "
                                 f"the block {p}: choose --first-seed {max(have) + 1} or "
                                 f"another --results directory")


def run(name: str, *, results="results", seeds: int | None = None, steps: int | None = None,
        overrides: Mapping[str, Any] | None = None, methods=None, progress: bool = False,
        train: Callable | None = None, train_many: Callable | None = None,
        max_wall_s: float | None = None, log: Callable[[str], None] = print,
        first_seed: int | None = None) -> dict[str, str]:
    """Train every (chosen) method of protocol ``name``; returns method -> what was done
    ('trained', 'resumed', 'skipped', or 'stopped' when max_wall_s ran out).

    By default all of them go to one ``saacjax.train_many`` call (``train_many`` replaces
    it); with ``train`` (a ``saacjax.train``-like callable) they train one after another.
    ``first_seed``: train the seed block ``first_seed .. first_seed + seeds - 1`` of each
    method (``protocols.configs``); the report joins a method's blocks."""
    overrides = dict(overrides or {})
    cfgs = protocols.configs(name, results=results, seeds=seeds, steps=steps,
                             overrides=overrides, methods=methods, first_seed=first_seed)
    exp_dir = pathlib.Path(results) / name
    first = next(iter(cfgs.values()))
    meta = {"protocol": name, "methods": list(protocols.get(name).methods),
            "seeds": first.seeds, "steps": first.total_steps,
            "layout": {"num_envs_per_seed": first.num_envs,
                       "updates_per_env_step": first.updates_per_step,
                       "eval_interval": first.eval_interval,
                       "eval_episodes": first.eval_episodes},
            "overrides": {k: v for k, v in sorted(overrides.items())
                          if k not in ("seeds", "total_steps", "progress",
                                       "checkpoint_interval")}}
    if first_seed is not None:
        meta["seeds"] = None  # the sum of the blocks: see seed_blocks
        path = exp_dir / "protocol.json"
        saved = json.loads(path.read_text()) if path.exists() else {}
        blocks = {tuple(b) for b in saved.get("seed_blocks", [])}
        blocks.add((first_seed, first.seeds))
        meta["seed_blocks"] = sorted(blocks)
    meta = json.loads(json.dumps(meta, default=list))  # tuples -> lists, as read back
    _check_meta(exp_dir, meta)
    _check_blocks(cfgs, first_seed)
    status = {m: method_status(c) for m, c in cfgs.items()}  # all checked before training
    exp_dir.mkdir(parents=True, exist_ok=True)
    (exp_dir / "protocol.json").write_text(json.dumps(meta, indent=2))
    done, todo = {}, []
    for m, cfg in cfgs.items():
        seeds_txt = (f"{cfg.seeds} seeds" if first_seed is None else
                     f"seeds {cfg.seed}..{cfg.seed + cfg.seeds - 1}")
        what = f"[{name}] {m}: {seeds_txt} x {cfg.total_steps:,} env steps on {cfg.task}"
        if status[m] == "finished":
            log(f"{what}: finished earlier, skipped ({cfg.run_dir})")
            done[m] = "skipped"
            continue
        resume = status[m] == "resume"
        log(f"{what}: {'resuming' if resume else 'training'} -> {cfg.run_dir}")
        todo.append(m)
    if train is not None:
        for m in todo:
            t0 = time.perf_counter()
            train(cfgs[m].replace(progress=progress), resume=status[m] == "resume")
            log(f"[{name}] {m}: done in {time.perf_counter() - t0:.0f} s")
            done[m] = "resumed" if status[m] == "resume" else "trained"
        return {m: done[m] for m in cfgs}
    if todo:
        if train_many is None:
            from saacjax import train_many
        t0 = time.perf_counter()
        out = train_many([cfgs[m].replace(progress=progress) for m in todo],
                         resume=[status[m] == "resume" for m in todo], max_wall_s=max_wall_s,
                         log=log)
        log(f"[{name}] {', '.join(todo)}: {time.perf_counter() - t0:.0f} s")
        for m, res in zip(todo, out or [None] * len(todo)):
            if res is not None and not res.finished:
                done[m] = "stopped"
            else:
                done[m] = "resumed" if status[m] == "resume" else "trained"
    return {m: done[m] for m in cfgs}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.run", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("protocol", help=f"one of: {', '.join(protocols.PROTOCOLS)}")
    p.add_argument("--seeds", type=int, help="seeds per method (paper: 9)")
    p.add_argument("--steps", type=int, help="env steps per seed (paper: 1000000)")
    p.add_argument("--set", action="append", metavar="FIELD=VALUE", default=[],
                   help="any other saacjax.Config field, e.g. --set eval_episodes=5")
    p.add_argument("--methods", help="comma-separated subset of the protocol's methods")
    p.add_argument("--first-seed", type=int,
                   help="train a seed block: seeds FIRST..FIRST+SEEDS-1 of each method in "
                        "<method>/seeds-FIRST-LAST/ (with --seeds); the report joins the "
                        "blocks. For protocols longer than one GPU session")
    p.add_argument("--results", default="results", help="results root (default: results)")
    p.add_argument("--f", type=float, default=0.95, help="report's efficiency threshold")
    p.add_argument("--paper-eval", action="store_true",
                   help=f"the paper's evaluation schedule: every "
                        f"{protocols.PAPER_EVAL_INTERVAL} env steps (default: every 10,000)")
    p.add_argument("--max-minutes", type=float,
                   help="stop cleanly (checkpoints, no summaries) after this long; run the "
                        "same command again to go on")
    p.add_argument("--progress", action="store_true", help="live progress line")
    p.add_argument("--no-report", action="store_true", help="train only")
    args = p.parse_args(argv)
    try:
        methods = [m.strip() for m in args.methods.split(",")] if args.methods else None
        overrides = protocols.parse_sets(args.set)
        if args.paper_eval:
            if overrides.get("eval_interval", protocols.PAPER_EVAL_INTERVAL) != \
                    protocols.PAPER_EVAL_INTERVAL:
                raise ValueError("--paper-eval and --set eval_interval=... disagree; give one")
            overrides["eval_interval"] = protocols.PAPER_EVAL_INTERVAL
        done = run(args.protocol, results=args.results, seeds=args.seeds, steps=args.steps,
                   overrides=overrides, methods=methods, progress=args.progress,
                   max_wall_s=None if args.max_minutes is None else 60.0 * args.max_minutes,
                   first_seed=args.first_seed)
        if "stopped" in done.values():
            print("stopped early (--max-minutes): run the same command again to go on")
            return 0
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

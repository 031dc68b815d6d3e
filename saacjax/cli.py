"""Command line: ``python -m saacjax {train,eval,render,plot,list} ...``.

    python -m saacjax train --variant sac --task walker_walk --seeds 3 --steps 200000
    python -m saacjax train --run-dir runs/x --resume
    python -m saacjax train --set hidden=64,64 --set target_kl=3.0   (any Config field)
    python -m saacjax eval RUN_DIR [--episodes 10]
    python -m saacjax render RUN_DIR --out walker.mp4 [--seed K] [--step N]
    python -m saacjax plot RUN_DIR [RUN_DIR ...] [--out DIR]
    python -m saacjax list                  (tasks, their constraints, and the variants)

On a machine without an accelerator, ``train`` runs a short real training sized for a CPU
(minutes; ``--steps``, ``--seeds`` and ``--set`` keep that sizing, ``--full`` drops it) and
prints how to run the full protocol on a GPU.
"""
from __future__ import annotations

import argparse
import ast
import dataclasses
import json
import pathlib
import sys

from saacjax.config import Config

# A short, real run for CPU-only machines (MJX walker: ~185 control steps/s on 2 cores),
# chosen so that `make train` visibly learns within 5 minutes (docs/benchmarks.md, "make
# train on a CPU"). A user's --steps, --seeds or --set keeps it; --full drops it.
CPU_QUICK = dict(total_steps=40_000, num_envs=8, updates_per_step=1.0, batch_size=128,
                 warmup_steps=2_000, hidden=(128, 128), replay_capacity=100_000,
                 eval_episodes=4, log_interval=1_000)
CPU_EVALS = 2  # evaluations in a CPU run (at half and at the end), besides none at step 0

# A uniform random policy's mean return over 4 episodes, actions uniform in the actuator
# range, PRNG seed 0 (`python tools/random_return.py TASK 4`), on this commit's envs.
RANDOM_RETURN = {"walker_walk": 32.0}


def cpu_sizing(total_steps: int, num_envs: int, log_interval: int) -> dict:
    """CPU_QUICK's schedule for a run of ``total_steps``: the warm-up a fifth of the run at
    most, CPU_EVALS evaluations (one at the end), a checkpoint at each."""
    unit = log_interval
    if total_steps >= unit * CPU_EVALS and total_steps % unit == 0:
        every = max(unit, total_steps // CPU_EVALS // unit * unit)
    else:
        every = total_steps
    warmup = min(CPU_QUICK["warmup_steps"], total_steps // 5 // num_envs * num_envs)
    return dict(eval_interval=every, checkpoint_interval=every, warmup_steps=warmup)


def _value(text: str):
    """A Python literal (3, 1e-3, None, 32,32 or (32, 32) for a tuple) or else the string."""
    try:
        return ast.literal_eval(text.strip())
    except (ValueError, SyntaxError):
        return text


def _fail(message: str, fix: str | None = None):
    """One line on stderr, exit status 2 (argparse's for usage errors)."""
    print(f"error: {message}" + (f". Fix: {fix}" if fix else ""), file=sys.stderr)
    raise SystemExit(2)


def _precheck_checkpoint(ckpt_dir, step: int | None, flag: str) -> None:
    """Fail in one line, before any model is built or compiled, when checkpoint ``step`` (or,
    for None, the newest one) does not match its manifest."""
    from saacjax import checkpoint as ckpt_lib
    if step is None:
        have = ckpt_lib.steps(ckpt_dir)
        if not have:
            return
        step = have[-1]
    elif step not in ckpt_lib.steps(ckpt_dir):
        return  # the trainer names the available steps
    try:
        ckpt_lib.verify(ckpt_dir, step)
    except ckpt_lib.CheckpointError as e:
        _fail(str(e), _checkpoint_fix(ckpt_dir, flag))


def _checkpoint_fix(ckpt_dir, flag: str) -> str:
    from saacjax import checkpoint as ckpt_lib
    good, _ = ckpt_lib.latest_good(ckpt_dir)
    if good is None:
        return "no good checkpoint remains in this run; start a new run"
    return f"use the newest good checkpoint with {flag} {good}"


def _parse_sets(items) -> dict:
    out = {}
    names = {f.name for f in dataclasses.fields(Config)}
    for item in items or ():
        if "=" not in item:
            raise SystemExit(f"--set expects FIELD=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        k = k.strip().replace("-", "_")
        if k not in names:
            raise SystemExit(f"--set: unknown Config field {k!r}; valid fields: "
                             f"{', '.join(sorted(names))}")
        out[k] = _value(v)
    return out


def _accelerator() -> str | None:
    import jax
    backend = jax.default_backend()
    return None if backend == "cpu" else backend


def cmd_train(args) -> int:
    from saacjax import distributed, trainer

    # Several hosts (JAX_COORDINATOR_ADDRESS / JAX_NUM_PROCESSES / JAX_PROCESS_ID, Slurm,
    # Open MPI): join them before anything starts JAX; a no-op for one process.
    distributed.initialize()

    def say(*a, **k):  # process 0 speaks for all
        if distributed.is_main():
            print(*a, **k)

    overrides = _parse_sets(args.set)
    if args.resume and not args.run_dir:
        _fail("--resume needs the run to continue", "add --run-dir DIR (the run's directory)")
    if args.resume and args.run_dir:
        saved = pathlib.Path(args.run_dir) / "config.json"
        if not saved.exists():
            _fail(f"--resume: {saved} does not exist; nothing to resume",
                  "start a new run without --resume, or give the run's --run-dir")
        _precheck_checkpoint(pathlib.Path(args.run_dir) / "checkpoints", args.resume_step,
                             "--resume-step")
        try:
            base = Config.from_json(saved.read_text()).to_dict()
        except ValueError as e:
            _fail(f"{saved}: {e}", "fix the saved config.json, or start a new run")
    else:
        base = {}
    fields = dict(task=args.task, variant=args.variant, seeds=args.seeds, seed=args.seed,
                  total_steps=args.steps, num_envs=args.num_envs, batch_size=args.batch_size,
                  devices=args.devices, run_dir=args.run_dir)
    quick = not args.resume and _accelerator() is None and not args.full
    if quick:
        base.update(CPU_QUICK)
    base.update({k: v for k, v in fields.items() if v is not None})
    if quick:  # the schedule follows the run's length, unless the user set it
        sized = cpu_sizing(base["total_steps"], base["num_envs"],
                           overrides.get("log_interval", base["log_interval"]))
        base.update({k: v for k, v in sized.items() if k not in overrides})
    base.update(overrides)
    if args.no_progress:
        base["progress"] = False
    try:
        cfg = Config.from_dict(base)
    except ValueError as e:
        _fail(str(e))
    if quick:
        say(f"No GPU found (JAX backend: cpu): a short real training of {cfg.total_steps} "
            f"env steps x {cfg.seeds} seed(s) with the CPU sizing ({cfg.num_envs} envs, "
            f"{cfg.updates_per_step:g} update(s) per env step, batch {cfg.batch_size}, "
            f"networks {'x'.join(map(str, cfg.hidden))}, warm-up {cfg.warmup_steps}; "
            f"--full for the protocol's defaults).\n"
            f"Full protocol (1M steps per seed) on a GPU machine:\n"
            f"  make train VARIANT={cfg.variant} TASK={cfg.task} SEEDS=9 STEPS=1000000\n"
            f"  (or: python -m saacjax train --variant {cfg.variant} --task {cfg.task} "
            f"--seeds 9 --steps 1000000)\n"
            f"  Measured GPU throughput, and the physics speed options, are in "
            f"docs/benchmarks.md.", flush=True)
    from saacjax.checkpoint import CheckpointError
    try:
        result = trainer.train(cfg, resume=args.resume, resume_step=args.resume_step,
                               max_wall_s=None if args.max_minutes is None
                               else 60.0 * args.max_minutes)
    except ValueError as e:
        _fail(str(e))
    except CheckpointError as e:
        text = str(e)
        # the trainer's message names the fix when the newest checkpoint is the bad one
        _fail(text, None if "resume from it" in text or "start a new run" in text else
              _checkpoint_fix(pathlib.Path(cfg.run_dir) / "checkpoints", "--resume-step")
              if cfg.run_dir else None)
    final = result.final_eval
    msg = f"run directory: {result.run_dir}  wall time {result.wall_time_s:.1f} s"
    if not result.finished:
        say(msg + f"\nstopped early (--max-minutes); continue with: python -m saacjax train "
                  f"--run-dir {result.run_dir} --resume")
        return 0
    if final:
        spread = ("(1 seed)" if cfg.seeds == 1 else
                  f"+- {final['return_std']:.1f} over {cfg.seeds} seeds")
        msg += (f"\nfinal evaluation at {final['env_steps']} env steps: return "
                f"{final['return_mean']:.1f} {spread}, episode cost "
                f"{final['cost_mean']:.1f}, cumulative training failures "
                f"{result.train_rows[-1]['failures']:.0f}")
        if cfg.task in RANDOM_RETURN and not cfg.env_overrides:
            msg += (f"\na uniform random policy scores {RANDOM_RETURN[cfg.task]:.1f} on "
                    f"{cfg.task} (4 episodes; tools/random_return.py)")
    say(msg)
    return 0


def cmd_eval(args) -> int:
    from saacjax import trainer
    from saacjax.checkpoint import CheckpointError

    changes = {"eval_episodes": args.episodes} if args.episodes else {}
    if args.step is not None:
        _precheck_checkpoint(pathlib.Path(args.run_dir) / "checkpoints", args.step, "--step")
    try:
        cfg, tr, ts, step = trainer.load_run(args.run_dir, args.step, **changes)
    except ValueError as e:
        _fail(str(e))
    except CheckpointError as e:
        _fail(str(e), _checkpoint_fix(pathlib.Path(args.run_dir) / "checkpoints", "--step"))
    run_dir = pathlib.Path(args.run_dir)
    out = tr.evaluate(ts, step)
    row = trainer.eval_row(cfg, tr.env, step, out)
    for k, r in enumerate(row["return"]):
        print(f"seed {cfg.seed + k}: return {r:8.1f}  cost {row['cost'][k]:7.1f}  "
              f"failing steps {row['failures'][k]:6.1f}")
    spread = "1 seed" if cfg.seeds == 1 else f"+- {row['return_std']:.1f} over {cfg.seeds} seeds"
    print(f"mean return {row['return_mean']:.1f} ({spread}, {cfg.eval_episodes} episodes per "
          f"seed, checkpoint {step})")
    out_path = run_dir / f"eval-{step}.json"
    out_path.write_text(json.dumps(row, indent=2))
    print(f"written: {out_path}")
    return 0


def cmd_list(args) -> int:
    """Tasks (with their constraints and safety coefficient) and variants; loads no model."""
    from envs import constraints, presets
    from saacjax import variants

    print("tasks (--task NAME; env overrides: --set env_overrides={'safety_coeff': 0.5}):")
    for name in presets.names():
        p = presets.PRESETS[name]
        chosen = p.get("constraints") or constraints.DEFAULT_CONSTRAINTS[p["domain"]]
        print(f"  {name:<24} {p['domain']} {p['task']}, safety_coeff "
              f"{p.get('safety_coeff', 1.0):g}; constraints: "
              f"{', '.join(c.removesuffix('_constraint') for c in chosen)}")
    print("variants (--variant NAME):")
    aliases = {}
    for a, v in variants.ALIASES.items():
        aliases.setdefault(v, []).append(a)
    for v in variants.VARIANTS:
        sp = variants.spec(v)
        parts = [f"{sp.critic} critics"] + ([f"adversary risk: {sp.risk}"] if sp.risk else [])
        alias = f" (alias: {', '.join(aliases[v])})" if v in aliases else ""
        print(f"  {v:<10} {'; '.join(parts)}{alias}")
    return 0


def cmd_plot(args) -> int:
    """Return and failure curves of one or more single runs, with the report's plotting code."""
    from experiments import report

    runs = {}
    try:
        loaded = [report.load_run(d) for d in args.run_dirs]
    except ValueError as e:
        _fail(str(e), "give run directories (each holds config.json), e.g. runs/<name>")
    for r in loaded:
        label = r.method if sum(x.method == r.method for x in loaded) == 1 else \
            f"{r.method} ({r.dir.name})"
        runs[label] = r
    out = pathlib.Path(args.out) if args.out else (
        loaded[0].dir if len(loaded) == 1 else pathlib.Path("."))
    out.mkdir(parents=True, exist_ok=True)
    try:
        paths = report.plot_run_curves(runs, out)
    except ValueError as e:
        _fail(str(e), "plot a run once it has logged (after its first log_interval steps)")
    for p in paths:
        print(f"written: {p}")
    return 0


def _version() -> str:
    from saacjax import __version__
    return f"saacjax {__version__}"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m saacjax", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=_version())
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("train", help="train a variant on a task")
    t.add_argument("--variant", help="sac, saac-cons, saac-msd, saac-cvar, tqc, tqc-cvar "
                                     "(aliases cons, msd, cvar); default saac-msd")
    t.add_argument("--task", help="a task of `python -m saacjax list`, e.g. walker_walk "
                                  "(the default)")
    t.add_argument("--seeds", type=int, help="seeds trained side by side (vmapped); default 1")
    t.add_argument("--seed", type=int, help="first PRNG seed; default 0")
    t.add_argument("--steps", type=int, help="env steps per seed (default: 1M on a GPU; "
                                             "40,000 with the CPU sizing)")
    t.add_argument("--num-envs", type=int, help="envs per seed; default 1")
    t.add_argument("--batch-size", type=int, help="gradient batch size; default 256")
    t.add_argument("--devices", type=int, help="shard seeds (or envs) over this many devices")
    t.add_argument("--run-dir", help="where the run's config, logs and checkpoints go "
                                     "(default: runs/<task>-<variant>-s<seed>x<seeds>-<time>)")
    t.add_argument("--resume", action="store_true", help="continue the run in --run-dir")
    t.add_argument("--resume-step", type=int, help="resume from this checkpoint step")
    t.add_argument("--max-minutes", type=float,
                   help="stop cleanly (checkpoint, no summary) after this long; --resume goes on")
    t.add_argument("--full", action="store_true",
                   help="the protocol's defaults even on a CPU (no CPU sizing)")
    t.add_argument("--set", action="append", metavar="FIELD=VALUE",
                   help="any other Config field, repeatable, e.g. --set target_kl=3.0 or "
                        "--set hidden=64,64 (a tuple; through make: ARGS=\"--set "
                        "hidden=64,64\")")
    t.add_argument("--no-progress", action="store_true",
                   help="no live progress line (logs are still written)")
    t.set_defaults(fn=cmd_train)
    e = sub.add_parser("eval", help="evaluate a run's checkpoint")
    e.add_argument("run_dir", help="the run's directory (it holds config.json)")
    e.add_argument("--episodes", type=int,
                   help="episodes per seed (default: the run's eval_episodes)")
    e.add_argument("--step", type=int, help="checkpoint step (default: newest good one)")
    e.set_defaults(fn=cmd_eval)
    sub.add_parser("render", help="video of one evaluation episode: render RUN_DIR --out x.mp4 "
                                  "[--seed K] [--step N]; see render -h")
    pl = sub.add_parser("plot", help="return and failure curves of single runs (PNG)")
    pl.add_argument("run_dirs", nargs="+", metavar="RUN_DIR",
                    help="one or more run directories, drawn on the same axes")
    pl.add_argument("--out", help="directory for return.png and failures.png (default: the "
                                  "run directory for one run, else the current directory)")
    pl.set_defaults(fn=cmd_plot)
    ls = sub.add_parser("list", help="tasks with their constraints, and the variants")
    ls.set_defaults(fn=cmd_list)
    return p


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["render"]:  # its own parser, so that `render -h` reaches it
        from saacjax import render
        return render.main(argv[1:])
    args = build_parser().parse_args(argv)
    return args.fn(args)

"""Command line: ``python -m saacjax {train,eval} ...``.

    python -m saacjax train --variant sac --task walker_walk --seeds 3 --steps 200000
    python -m saacjax train --run-dir runs/x --resume
    python -m saacjax eval RUN_DIR [--episodes 10]
    python -m saacjax render RUN_DIR --out walker.mp4 [--seed K] [--step N]

On a machine without an accelerator, ``train`` without ``--steps`` runs a short real
training sized for a CPU (minutes) and prints how to run the full protocol on a GPU.
"""
from __future__ import annotations

import argparse
import ast
import dataclasses
import json
import pathlib
import sys

from saacjax.config import Config

# A short, real run for CPU-only machines (MJX walker: ~185 control steps/s on 2 cores).
CPU_QUICK = dict(total_steps=24_000, num_envs=8, updates_per_step=0.25, batch_size=128,
                 warmup_steps=2_000, hidden=(128, 128), replay_capacity=100_000,
                 eval_interval=8_000, eval_episodes=4, log_interval=1_000,
                 checkpoint_interval=8_000)


def _value(text: str):
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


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
    if args.resume and args.run_dir:
        saved = pathlib.Path(args.run_dir) / "config.json"
        if not saved.exists():
            raise SystemExit(f"--resume: {saved} does not exist; nothing to resume")
        base = Config.from_json(saved.read_text()).to_dict()
    else:
        base = {}
    fields = dict(task=args.task, variant=args.variant, seeds=args.seeds, seed=args.seed,
                  total_steps=args.steps, num_envs=args.num_envs, batch_size=args.batch_size,
                  devices=args.devices, run_dir=args.run_dir)
    quick = False
    if not args.resume and args.steps is None and _accelerator() is None and not args.full:
        quick = True
        base.update(CPU_QUICK)
    base.update({k: v for k, v in fields.items() if v is not None})
    base.update(overrides)
    if args.no_progress:
        base["progress"] = False
    try:
        cfg = Config.from_dict(base)
    except ValueError as e:
        raise SystemExit(f"error: {e}")
    if quick:
        say(f"No GPU found (JAX backend: cpu): running a short real training of "
            f"{cfg.total_steps} env steps x {cfg.seeds} seed(s), sized for a CPU.\n"
            f"Full protocol (1M steps per seed) on a GPU machine:\n"
            f"  make train VARIANT={cfg.variant} TASK={cfg.task} SEEDS=9 STEPS=1000000\n"
            f"  (or: python -m saacjax train --variant {cfg.variant} --task {cfg.task} "
            f"--seeds 9 --steps 1000000)\n"
            f"  Measured GPU throughput, and the physics speed options, are in "
            f"docs/benchmarks.md.", flush=True)
    try:
        result = trainer.train(cfg, resume=args.resume, resume_step=args.resume_step,
                               max_wall_s=None if args.max_minutes is None
                               else 60.0 * args.max_minutes)
    except ValueError as e:
        raise SystemExit(f"error: {e}")
    final = result.final_eval
    msg = f"run directory: {result.run_dir}  wall time {result.wall_time_s:.1f} s"
    if not result.finished:
        say(msg + f"\nstopped early (--max-minutes); continue with: python -m saacjax train "
                  f"--run-dir {result.run_dir} --resume")
        return 0
    if final:
        msg += (f"\nfinal evaluation at {final['env_steps']} env steps: return "
                f"{final['return_mean']:.1f} +- {final['return_std']:.1f} over "
                f"{cfg.seeds} seed(s), episode cost {final['cost_mean']:.1f}, cumulative "
                f"training failures {result.train_rows[-1]['failures']:.0f}")
    say(msg)
    return 0


def cmd_eval(args) -> int:
    from saacjax import trainer

    changes = {"eval_episodes": args.episodes} if args.episodes else {}
    try:
        cfg, tr, ts, step = trainer.load_run(args.run_dir, args.step, **changes)
    except ValueError as e:
        raise SystemExit(f"error: {e}")
    run_dir = pathlib.Path(args.run_dir)
    out = tr.evaluate(ts, step)
    row = trainer.eval_row(cfg, tr.env, step, out)
    for k, r in enumerate(row["return"]):
        print(f"seed {cfg.seed + k}: return {r:8.1f}  cost {row['cost'][k]:7.1f}  "
              f"failing steps {row['failures'][k]:6.1f}")
    print(f"mean return {row['return_mean']:.1f} +- {row['return_std']:.1f} "
          f"({cfg.eval_episodes} episodes per seed, checkpoint {step})")
    out_path = run_dir / f"eval-{step}.json"
    out_path.write_text(json.dumps(row, indent=2))
    print(f"written: {out_path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m saacjax", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("train", help="train a variant on a task")
    t.add_argument("--variant", help="sac, saac-cons, saac-msd, saac-cvar, tqc, tqc-cvar "
                                     "(aliases cons, msd, cvar)")
    t.add_argument("--task", help="an envs.names() task, e.g. walker_walk")
    t.add_argument("--seeds", type=int, help="seeds trained side by side (vmapped)")
    t.add_argument("--seed", type=int, help="first PRNG seed")
    t.add_argument("--steps", type=int, help="env steps per seed (default: 1M on a GPU; a "
                                             "short run on a CPU)")
    t.add_argument("--num-envs", type=int, help="envs per seed")
    t.add_argument("--batch-size", type=int)
    t.add_argument("--devices", type=int, help="shard seeds (or envs) over this many devices")
    t.add_argument("--run-dir")
    t.add_argument("--resume", action="store_true", help="continue the run in --run-dir")
    t.add_argument("--resume-step", type=int, help="resume from this checkpoint step")
    t.add_argument("--max-minutes", type=float,
                   help="stop cleanly (checkpoint, no summary) after this long; --resume goes on")
    t.add_argument("--full", action="store_true",
                   help="use the full protocol defaults even on a CPU")
    t.add_argument("--set", action="append", metavar="FIELD=VALUE",
                   help="any other Config field, e.g. --set target_kl=3.0")
    t.add_argument("--no-progress", action="store_true")
    t.set_defaults(fn=cmd_train)
    e = sub.add_parser("eval", help="evaluate a run's checkpoint")
    e.add_argument("run_dir")
    e.add_argument("--episodes", type=int)
    e.add_argument("--step", type=int, help="checkpoint step (default: newest good one)")
    e.set_defaults(fn=cmd_eval)
    sub.add_parser("render", help="video of one evaluation episode: render RUN_DIR --out x.mp4 "
                                  "[--seed K] [--step N]")
    return p


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["render"]:  # its own parser, so that `render -h` reaches it
        from saacjax import render
        return render.main(argv[1:])
    args = build_parser().parse_args(argv)
    return args.fn(args)

"""Tables and figures of one experiment directory: ``python -m experiments.report DIR``.

DIR holds one run directory per method (``DIR/<method>/``, as ``experiments.run`` writes
them, with config.json, train.jsonl, eval.jsonl, summary.json once finished, and
eval_obs/<env_steps>.npy where states were saved). Written into DIR:

  report.md      the paper's table (Method | Efficiency (xSAC) | # Failures +- sigma) plus
                 the final return +- sigma, seeds and steps used, the paper's numbers
  return.png     evaluation return vs env steps: seed mean, +-1 std band, per method
  failures.png   cumulative training failures vs env steps, same layout
  states.png     only where eval_obs exist: PCA of the visited evaluation states at each
                 saved stage, fit on all methods' states of that stage pooled (Fig. 5)

A table whose methods were trained in different sessions (so in different experiment
directories, e.g. docs/runs/<card>-<date>/table1/) is reported from one of them with
``--join OTHER_DIR``: the other directories' methods join its table, and joined.json records
them there, so that ``python -m experiments.report DIR`` alone rebuilds the joined table. A
method found in several of the directories with disjoint seeds (seed blocks trained in
different sessions) is one row of all its seeds.

The numbers come from experiments.metrics; see its docstring for the conventions.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import pathlib
import sys
from typing import Mapping, Sequence

import numpy as np

from experiments import metrics, protocols
from saacjax.logger import read_jsonl

MAX_POINTS = 3000  # per method and stage in states.png (a stride over the visited states)


@dataclasses.dataclass
class Run:
    method: str
    dir: pathlib.Path
    config: dict
    train_rows: list
    eval_rows: list
    summary: dict | None  # None while the run is not finished
    state_files: dict  # env_steps -> path of eval_obs/<env_steps>.npy (a list: joined runs)
    parts: list = dataclasses.field(default_factory=list)  # the single runs joined (join_runs)

    @property
    def blocks(self) -> list[str]:
        """The seed-block directory names of a run joined from one method directory's
        blocks; empty for a single run and for one joined from several directories."""
        return [p.dir.name for p in self.parts] if _one_dir(self.parts) else []

    @property
    def across_dirs(self) -> bool:
        """Whether the run is one method's seeds joined from several directories."""
        return bool(self.parts) and not _one_dir(self.parts)

    @property
    def finished(self) -> bool:
        return self.summary is not None

    @property
    def env_steps(self) -> int:
        return max((r["env_steps"] for r in self.train_rows), default=0)


def load_run(run_dir, method: str | None = None) -> Run:
    run_dir = pathlib.Path(run_dir)
    cfg_path = run_dir / "config.json"
    if not cfg_path.exists():
        raise ValueError(f"{run_dir} is not a run directory: it has no config.json")
    config = json.loads(cfg_path.read_text())
    read = lambda name: read_jsonl(run_dir / name) if (run_dir / name).exists() else []
    summary_path = run_dir / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else None
    states = {}
    for p in sorted((run_dir / "eval_obs").glob("*.npy")):
        if p.stem.isdigit():
            states[int(p.stem)] = p
    return Run(method or config.get("variant", run_dir.name), run_dir, config,
               read("train.jsonl"), read("eval.jsonl"), summary, states)


# Per-seed columns of the log rows, and the seed-mean scalars computed from them.
_SEED_MEANS = {"return_mean": "return", "cost_mean": "cost", "failures_mean": "failures"}


def _join_rows(rows: Sequence[Mapping], seeds: Sequence[int]) -> dict:
    """One log row of several seed blocks at the same env step: per-seed lists joined in
    block order, seed means and stds recomputed from them, other numbers seed-weighted."""
    out: dict = {}
    for key in rows[0]:
        vals = [r.get(key) for r in rows]
        if any(v is None for v in vals):
            continue
        if all(isinstance(v, list) for v in vals):
            out[key] = [x for v in vals for x in v]
        elif key in ("env_steps", "finished_at", "time_s"):
            out[key] = max(vals)
        elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            out[key] = float(np.average(np.asarray(vals, dtype=np.float64), weights=seeds))
        else:
            out[key] = vals[0]
    for mean_key, per_key in _SEED_MEANS.items():
        if mean_key in out and isinstance(out.get(per_key), list):
            out[mean_key] = float(np.mean(out[per_key]))
    if isinstance(out.get("return"), list) and "return_std" in out:
        out["return_std"] = float(np.std(out["return"]))
    if isinstance(out.get("failures_per_seed"), list) and "failures" in out:
        out["failures"] = float(np.mean(out["failures_per_seed"]))
    return out


def join_blocks(method: str, method_dir: pathlib.Path) -> Run:
    """The seed blocks ``method_dir/seeds-<a>-<b>/`` of one method as one Run (join_runs)."""
    blocks = [load_run(p, method) for p in sorted(method_dir.iterdir())
              if protocols.parse_block_dir(p.name) is not None and (p / "config.json").exists()]
    if not blocks:
        raise ValueError(f"{method_dir} holds no run (config.json) and no seed blocks")
    return join_runs(method, blocks, method_dir)


def _seed_range(run: Run) -> set[int]:
    return set(range(run.config["seed"], run.config["seed"] + run.config["seeds"]))


def _one_dir(parts: Sequence[Run]) -> bool:
    """Whether joined runs all lie in one directory (the seed blocks of one method dir)."""
    return len({p.dir.parent.resolve() for p in parts}) == 1


def join_runs(method: str, runs: Sequence[Run], method_dir: pathlib.Path) -> Run:
    """Runs of one method with disjoint seeds as one Run at method_dir: the seed blocks of one
    method directory, or one method's seeds trained in several experiment directories
    (sessions). A run that is itself joined joins by its parts.

    The runs must be one protocol's (configs equal but for seed, seeds and run_dir) with
    disjoint seeds; the joined rows are the env steps that every run has logged, so a run
    still training makes the joined run unfinished at its own progress."""
    parts = sorted((p for r in runs for p in (r.parts or [r])), key=lambda r: r.config["seed"])
    label = (lambda r: r.dir.name) if _one_dir(parts) else (lambda r: str(r.dir))
    free = ("seed", "seeds", "run_dir")
    ref = {k: v for k, v in parts[0].config.items() if k not in free}
    seen: set[int] = set()
    for b in parts:
        other = {k: v for k, v in b.config.items() if k not in free}
        diff = sorted(k for k in set(ref) | set(other) if ref.get(k) != other.get(k))
        if diff:
            raise ValueError(f"seed blocks of {method} differ in {diff} ({label(parts[0])} "
                             f"and {label(b)}): they are not one protocol's runs")
        mine = _seed_range(b)
        if mine & seen:
            raise ValueError(f"seed blocks of {method} overlap at seeds {sorted(mine & seen)} "
                             f"({b.dir}): move one away")
        seen |= mine
    seeds = [b.config["seeds"] for b in parts]

    def joined(stream: str) -> list:
        by_step = [{r["env_steps"]: r for r in getattr(b, stream)} for b in parts]
        common = sorted(set.intersection(*(set(d) for d in by_step)))
        return [_join_rows([d[s] for d in by_step], seeds) for s in common]

    config = dict(parts[0].config, seeds=sum(seeds), run_dir=str(method_dir))
    summaries = [b.summary for b in parts]
    summary = None
    if all(s is not None for s in summaries):
        summary = {"env_steps": min(s.get("env_steps", 0) for s in summaries),
                   "wall_time_s": sum(s.get("wall_time_s", 0.0) for s in summaries),
                   "device": ", ".join(sorted({str(s.get("device", "-")) for s in summaries})),
                   "blocks": [label(b) for b in parts]}
    states = {}
    for step in set.intersection(*(set(b.state_files) for b in parts)):
        states[step] = [b.state_files[step] for b in parts]
    return Run(method, pathlib.Path(method_dir), config, joined("train_rows"),
               joined("eval_rows"), summary, states, parts)


JOINED = "joined.json"  # in an experiment directory: the others whose methods it joins


def load_experiment(exp_dir, joined: Sequence | None = None) -> tuple[dict, dict[str, Run]]:
    """(protocol.json contents or {}, method -> Run) in the protocol's method order; a
    method trained in seed blocks (``<method>/seeds-<a>-<b>/``) is one joined Run.

    ``joined``: other experiment directories of the same protocol and layout whose methods
    join this one's (methods trained in another session, on another machine); None reads
    them from ``exp_dir/joined.json`` (paths relative to exp_dir), where ``write_report``
    records them. A method found in two directories is one run of both its seed ranges
    (join_runs: seed blocks trained in different sessions) where those are disjoint, and an
    error where they overlap. Joins are not followed further: a joined directory's own
    joined.json is not read."""
    exp_dir = pathlib.Path(exp_dir)
    if joined is None:
        joined = [exp_dir / p for p in read_joined(exp_dir)]
    meta, runs = _load_one(exp_dir)
    for other in _distinct(joined):
        if other.resolve() == exp_dir.resolve():
            raise ValueError(f"{other} is the experiment directory itself: join other ones")
        meta_o, runs_o = _load_one(other)
        blocks = "seed_blocks" in meta or "seed_blocks" in meta_o  # seeds: per block there
        for key in ("protocol", "seeds", "steps", "layout", "overrides"):
            if key == "seeds" and blocks:
                continue
            if key in meta and key in meta_o and meta[key] != meta_o[key]:
                raise ValueError(
                    f"{other} is not {exp_dir}'s experiment: its protocol.json has {key} "
                    f"{meta_o[key]!r} against {meta[key]!r}; join only runs of one protocol, "
                    f"layout and overrides")
        for m, r in runs_o.items():
            if m not in runs:
                runs[m] = r
                continue
            both = sorted(set(seed_ids(runs[m])) & set(seed_ids(r)))
            if both:
                mine = next(p for p in runs[m].parts or [runs[m]] if _seed_range(p) & set(both))
                raise ValueError(f"method {m} is in both {_experiment_of(mine)} and {other}, "
                                 f"both with seeds {_ranges(both)}: keep one of them (or "
                                 f"train the other's seeds as a seed block)")
            runs[m] = join_runs(m, [runs[m], r], runs[m].dir)  # one method's seeds, 2 sessions
    order = _method_order(meta, runs)
    return meta, {m: runs[m] for m in order}


def _experiment_of(run: Run) -> pathlib.Path:
    """The experiment directory a single run lies in: <exp>/<method>/ or a seed block's
    <exp>/<method>/seeds-<a>-<b>/."""
    block = protocols.parse_block_dir(run.dir.name) is not None
    return run.dir.parent.parent if block else run.dir.parent


def _distinct(dirs) -> list[pathlib.Path]:
    """The directories in order, each once (by resolved path)."""
    out, seen = [], set()
    for d in map(pathlib.Path, dirs):
        if d.resolve() not in seen:
            seen.add(d.resolve())
            out.append(d)
    return out


def read_joined(exp_dir) -> list[str]:
    """The directories recorded in ``exp_dir/joined.json``, relative to exp_dir."""
    path = pathlib.Path(exp_dir) / JOINED
    if not path.exists():
        return []
    try:
        dirs = json.loads(path.read_text())["joined"]
        if not (isinstance(dirs, list) and all(isinstance(d, str) for d in dirs)):
            raise TypeError
    except (ValueError, KeyError, TypeError):
        raise ValueError(f"{path} is not a list of directories ({{\"joined\": [...]}}): "
                         f"fix or delete it, and name the directories with --join") from None
    return dirs


def _method_order(meta: dict, runs: Mapping[str, Run]) -> list[str]:
    name = meta["protocol"]
    order = list(meta.get("methods") or (protocols.PROTOCOLS[name].methods
                                         if name in protocols.PROTOCOLS else ()))
    return [m for m in order if m in runs] + sorted(m for m in runs if m not in order)


def _load_one(exp_dir: pathlib.Path) -> tuple[dict, dict[str, Run]]:
    """One experiment directory's protocol.json (or {}) and its runs, unordered."""
    if not exp_dir.is_dir():
        raise ValueError(f"{exp_dir} is not a directory")
    meta_path = exp_dir / "protocol.json"
    meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
    found = {p.name: p for p in sorted(exp_dir.iterdir()) if (p / "config.json").exists()}
    blocked = {p.name: p for p in sorted(exp_dir.iterdir())
               if p.is_dir() and p.name not in found
               and any(protocols.parse_block_dir(q.name) and (q / "config.json").exists()
                       for q in p.iterdir())}
    found.update(blocked)
    if not found:
        raise ValueError(f"{exp_dir} holds no run directories (<method>/config.json); run "
                         f"`python -m experiments.run <protocol>` first")
    meta.setdefault("protocol", exp_dir.name)
    return meta, {m: join_blocks(m, p) if m in blocked else load_run(p, m)
                  for m, p in found.items()}


# ---------------------------------------------------------------------- the table
@dataclasses.dataclass(frozen=True)
class Row:
    method: str
    efficiency: metrics.Efficiency | None
    failures: metrics.SeedSummary | None
    final_return: metrics.SeedSummary | None


def table(runs: Mapping[str, Run], f: float = 0.95, baseline: str = "sac",
          ddof: int = 0) -> tuple[list[Row], str | None]:
    """One Row per method and a note on why efficiency is missing (None if it is not)."""
    curves = {m: metrics.eval_curve(r.eval_rows) for m, r in runs.items() if r.eval_rows}
    eff, note = {}, None
    try:
        eff = metrics.efficiency(curves, f=f, baseline=baseline)
    except ValueError as e:
        note = str(e)
    rows = []
    for m, r in runs.items():
        rows.append(Row(m, eff.get(m),
                        metrics.failures_summary(r.train_rows, ddof) if r.train_rows else None,
                        metrics.final_return(r.eval_rows, ddof) if r.eval_rows else None))
    return rows, note


def _name(method: str) -> str:
    return protocols.DISPLAY.get(method, method)


def _num(x: float) -> str:
    return f"{x:,.2f}"


def _pm(x: metrics.SeedSummary | None) -> str:
    """"mean ± σ", or "mean (1 seed)" where σ over one seed would be a meaningless 0."""
    if x is None:
        return "n/a"
    if len(x.per_seed) == 1:
        return f"{_num(x.mean)} (1 seed)"
    return f"{_num(x.mean)} ± {_num(x.std)}"


def _vs_paper(ours: metrics.SeedSummary | None, paper) -> str:
    """(ours - paper) / sigma_paper of the failures, flagged beyond 2 sigma; '-' without a
    paper row or numbers of ours."""
    if ours is None or paper is None or not paper[2] > 0:
        return "-"
    z = (ours.mean - paper[1]) / paper[2]
    return f"{z:+.1f}σ" + (" **> 2σ**" if abs(z) > 2 else "")


# The paper's protocol (Sec. 5, experiments/protocols.py): what a run must use to be compared
# with the paper's numbers.
PAPER_PROTOCOL = {"seeds": 9, "total_steps": 1_000_000, "num_envs": 1, "eval_interval": 1_000}


def protocol_deviations(runs: Mapping[str, Run], proto=None) -> list[str]:
    """How the runs depart from the paper's protocol (empty when they follow it)."""
    want = dict(PAPER_PROTOCOL)
    if proto is not None:
        want.update(seeds=proto.seeds, total_steps=proto.total_steps)
    out = []
    labels = {"seeds": "seeds", "total_steps": "env steps per seed",
              "num_envs": "envs per seed", "eval_interval": "env steps between evaluations"}
    for key, value in want.items():
        got = sorted({r.config.get(key) for r in runs.values()}, key=str)
        if got != [value]:
            shown = ", ".join(f"{g:,}" if isinstance(g, int) else str(g) for g in got)
            out.append(f"{labels[key]} {shown} (paper: {value:,})")
    return out


def seed_ids(run: Run) -> list[int]:
    """The PRNG seeds of a run: its config's range, or the union of its joined parts'."""
    return sorted(set().union(*map(_seed_range, run.parts or [run])))


def _ranges(ids: Sequence[int]) -> str:
    """[0, 1, 2, 5, 7, 8] -> '0..2, 5, 7..8'."""
    out, start = [], None
    for i, x in enumerate(ids):
        if start is None:
            start = x
        if i + 1 == len(ids) or ids[i + 1] != x + 1:
            out.append(f"{start}..{x}" if x != start else f"{x}")
            start = None
    return ", ".join(out)


def _seeds_text(runs: Mapping[str, Run]) -> str:
    per = {m: _ranges(seed_ids(r)) for m, r in runs.items()}
    if len(set(per.values())) == 1:
        return next(iter(per.values()))
    return "; ".join(f"{_name(m)} {t}" for m, t in per.items())


def _eff_cell(e: metrics.Efficiency | None) -> str:
    if e is None:
        return "n/a"
    if e.ratio is None:
        return "not reached"
    return f"×{e.ratio:.2f} (T={e.step:,})"


def _joined(run: Run, exp_dir: pathlib.Path | None) -> bool:
    """Whether a run lies in a joined experiment directory rather than in exp_dir."""
    return exp_dir is not None and run.dir.parent.resolve() != exp_dir.resolve()


def _outside(run: Run, exp_dir: pathlib.Path | None) -> list[Run]:
    """The parts of a joined run that lie outside exp_dir (seeds joined from another
    experiment directory)."""
    if exp_dir is None:
        return []
    top = exp_dir.resolve()
    return [p for p in run.parts if top not in p.dir.resolve().parents]


def _where(run: Run, exp_dir: pathlib.Path | None) -> str:
    """A run's directory as the report names it: its name, or its path from exp_dir when it
    lies in a joined experiment directory."""
    return (os.path.relpath(run.dir, exp_dir) if _joined(run, exp_dir) else run.dir.name) + "/"


CARD = "card.txt"  # in an experiment directory: the GPU's name, as a call's nvidia-smi wrote it
ENVIRONMENT = "environment.jsonl"  # saacjax.rundir's name (not imported: that loads jax)


def _cards(run: Run) -> list[str]:
    """The device kinds a single run trained on: its environment.jsonl rows' ``device_kind``
    (one row per program, first seen first), else the ``card.txt`` in its experiment
    directory (runs from before environment.jsonl, or whose rows name none), else none."""
    env = run.dir / ENVIRONMENT
    rows = read_jsonl(env) if env.exists() else []
    kinds = list(dict.fromkeys(r["device_kind"] for r in rows if r.get("device_kind")))
    card = _experiment_of(run) / CARD
    name = card.read_text().strip() if not kinds and card.exists() else ""
    return kinds or ([name] if name else [])


def _device(run: Run) -> str:
    """The Runs table's Device cell: each part's summary device and, where known, its card
    (``_cards``), e.g. "cuda:0 (NVIDIA H200), cuda:0 (NVIDIA H100 80GB HBM3)"; the card
    alone for a run without a summary yet. Parts alike are named once."""
    cells = []
    for p in run.parts or [run]:
        dev = str((p.summary or {}).get("device", "-"))
        kinds = ", ".join(k for k in _cards(p) if not dev.startswith(k))  # "cpu" says no more
        cells.append(dev if not kinds else kinds if dev == "-" else f"{dev} ({kinds})")
    return ", ".join(dict.fromkeys(cells))


AT_PREFIX = "failures_per_seed_at/"  # train-row keys of the failures at other bounds


def _other_bounds_table(runs: Mapping[str, Run]) -> list[str]:
    """The failures that the runs also counted at other constraint bounds (the env's
    count_coeffs, e.g. c = 1 beside the paper's 0.7): markdown lines, none without them."""
    keys = sorted({k for r in runs.values() if r.train_rows for k in r.train_rows[-1]
                   if k.startswith(AT_PREFIX)})
    if not keys:
        return []
    lines = ["Failures at other constraint bounds, counted in the same training steps (the "
             "env's `count_coeffs`; the table above counts at the runs' own `safety_coeff`, "
             f"{_coeffs_text(runs)}):", "",
             "| Method | " + " | ".join(
                 f"# Failures ± σ at {k[len(AT_PREFIX):].replace('=', ' = ')}" for k in keys)
             + " |",
             "|---|" + "---|" * len(keys)]
    for m, r in runs.items():
        cells = [_pm(metrics.failures_summary(r.train_rows, key=k))
                 if r.train_rows and k in r.train_rows[-1] else "-" for k in keys]
        lines.append(f"| {_name(m)} | " + " | ".join(cells) + " |")
    return lines + [""]


def _coeffs_text(runs: Mapping[str, Run]) -> str:
    """The runs' own safety_coeff: 'c = 0.7', from their env overrides or the preset's."""
    from envs import presets
    got = {presets.setting(r.config.get("task"), r.config.get("env_overrides"), "safety_coeff")
           for r in runs.values()}
    return ", ".join(f"c = {c:g}" for c in sorted(got))


def markdown(meta: dict, runs: Mapping[str, Run], rows: list[Row], note: str | None,
             f: float, figures: list[str], exp_dir: pathlib.Path | None = None) -> str:
    name = meta.get("protocol")
    proto = protocols.PROTOCOLS.get(name) if name else None
    first = next(iter(runs.values()))
    cfg = first.config
    eff0 = next((r.efficiency for r in rows if r.efficiency), None)
    lines = [f"# {name}: {proto.title if proto else 'report'}", ""]
    if proto:
        what = (f"Reproduces {proto.artefact} of the SAAC paper." if proto.paper or
                proto.state_stages else f"Not an artefact of the paper: {proto.artefact}.")
        lines += [f"{what} Protocol: "
                  f"{proto.seeds} seeds, {proto.total_steps:,} env steps per seed, one "
                  f"gradient update per env step.", ""]
    seeds = sorted({r.config["seeds"] for r in runs.values()})
    totals = sorted({r.config["total_steps"] for r in runs.values()})
    lines += [
        f"- task: `{cfg['task']}`",
        f"- seeds used: {', '.join(map(str, seeds))} per method (PRNG seeds "
        f"{_seeds_text(runs)})",
        f"- env steps per seed: {', '.join(f'{t:,}' for t in totals)}; evaluation every "
        f"{cfg['eval_interval']:,} env steps, {cfg['eval_episodes']} episode(s) per seed "
        f"(deterministic policy)",
        "- layout: " + "; ".join(sorted({
            f"{r.config['num_envs']} env(s) per seed, "
            f"{r.config.get('updates_per_step', 1.0):g} update(s) per env step"
            for r in runs.values()})) + " (the paper: 1 env per seed, 1 update per env step)",
        f"- efficiency threshold: f = {f:g} of R* (SAC's maximum seed-mean evaluation "
        f"return)" + (f" = {eff0.target / f:,.2f}; f·R* = {eff0.target:,.2f}"
                      if eff0 else ""),
        "- σ: standard deviation across seeds (ddof = 0)"]
    joined = []
    for r in runs.values():
        if r.across_dirs:  # those of its seeds that lie outside exp_dir
            joined += [f"{_name(r.method)} seeds {_ranges(seed_ids(p))} (`{_where(p, exp_dir)}`)"
                       for p in _outside(r, exp_dir)]
        elif _joined(r, exp_dir):
            joined.append(f"{_name(r.method)} (`{_where(r, exp_dir)}`)")
    if joined:
        lines.append("- joined from other experiment directories: " + ", ".join(joined))
    lines.append("")
    off = protocol_deviations(runs, proto)
    if off:
        lines += ["**Warning: not the paper's protocol** (" + "; ".join(off) + "). The numbers "
                  "below are not comparable with the paper's.", ""]
    unfinished = [r for r in runs.values() if not r.finished]
    if unfinished:
        lines += ["**Incomplete:** " + ", ".join(
            f"{_name(r.method)} ({r.env_steps:,} of {r.config['total_steps']:,} steps)"
            for r in unfinished) + " — numbers below are from the steps logged so far.", ""]
    paper = proto.paper_rows() if proto and proto.paper else {}
    head = "| Method | Efficiency (xSAC) | # Failures ± σ | Final return ± σ |"
    lines += [head + (" Failures vs paper |" if paper else ""),
              "|---|---|---|---|" + ("---|" if paper else "")]
    for row in rows:
        fail, ret = _pm(row.failures), _pm(row.final_return)
        line = f"| {_name(row.method)} | {_eff_cell(row.efficiency)} | {fail} | {ret} |"
        if paper:
            line += f" {_vs_paper(row.failures, paper.get(row.method))} |"
        lines.append(line)
    lines.append("")
    if paper:
        lines += ["Failures vs paper: (ours − paper) / the paper's σ across seeds; "
                  "**> 2σ** flags a row that differs from the paper by more than 2σ.", ""]
    lines += _other_bounds_table(runs)
    if note:
        lines += [f"Efficiency not computed: {note}.", ""]
    lines += ["T is the first env step at which the seed-mean evaluation return reaches "
              "f·R*; efficiency = T_SAC / T. \"not reached\": the method never reached f·R* "
              "within the run. # Failures: cumulative training env steps with a constraint "
              "violated, at the end of training.", ""]
    if proto and proto.paper:
        paper = proto.paper_rows()
        lines += ["Paper (for comparison):", "",
                  "| Method | Efficiency (xSAC) | # Failures ± σ |", "|---|---|---|"]
        for m in proto.methods:
            if m in paper:
                e, fm, fs = paper[m]
                lines.append(f"| {_name(m)} | ×{e:.2f} | {_num(fm)} ± {_num(fs)} |")
        lines.append("")
    lines += ["## Figures", ""]
    for fig in figures:
        lines += [f"![{fig}]({fig})", ""]
    lines += ["## Runs", "", "Wall time: `summary.json`'s, the trainer's own clock (for a run "
              "joined from parts, their sum). Device: the summary's, with the card that the "
              "run's `environment.jsonl` (or its experiment's `card.txt`) names; parts alike "
              "are named once.", "",
              "| Method | Directory | Env steps | Finished | Wall time (s) | "
              "Device |", "|---|---|---|---|---|---|"]
    for r in runs.values():
        s = r.summary or {}
        wall = f"{s['wall_time_s']:.0f}" if "wall_time_s" in s else "-"
        where = f"`{_where(r, exp_dir)}`" + (f" (seed blocks {', '.join(r.blocks)})" if r.blocks
                                      else "")
        if r.across_dirs:  # each part, with its seeds
            where = ", ".join(f"`{_where(p, exp_dir)}` (seeds {_ranges(seed_ids(p))})"
                              for p in r.parts)
        lines.append(f"| {_name(r.method)} | {where} | {r.env_steps:,} | "
                     f"{'yes' if r.finished else 'no'} | {wall} | {_device(r)} |")
    lines.append("")
    return "\n".join(lines)


# ---------------------------------------------------------------------- figures
def _figure(ncols: int = 1, nrows: int = 1, size=(6.0, 4.0)):
    from matplotlib.figure import Figure  # no pyplot: no global state, no GUI backend
    fig = Figure(figsize=(size[0] * ncols, size[1] * nrows), layout="constrained")
    return fig, fig.subplots(nrows, ncols, squeeze=False)


# Line style and marker per method, so that overlapping curves (failures often coincide)
# stay apart in print and for colour-blind readers, not by colour alone.
STYLES = (("-", "o"), ("--", "s"), ("-.", "^"), (":", "D"), ("-", "v"), ("--", "P"))


def _band(ax, steps, values, label, color, style=("-", None)):
    mean, std = metrics.mean_std(values)
    line, marker = style
    ax.plot(steps, mean, label=label, color=color, linestyle=line, marker=marker,
            markersize=4, markevery=max(1, len(steps) // 10))
    ax.fill_between(steps, mean - std, mean + std, color=color, alpha=0.2, linewidth=0)


def _colors(methods) -> list:
    """One fixed colour per method, the same in every report."""
    from matplotlib import colormaps
    cmap, known = colormaps["tab10"], list(protocols.DISPLAY)
    return [cmap(known.index(m) if m in known else (len(known) + i) % 10)
            for i, m in enumerate(methods)]


def plot_curves(runs: Mapping[str, Run], path, *, stream: str, key: str, ylabel: str,
                title: str, hline: tuple[float, str] | None = None) -> None:
    fig, axes = _figure()
    ax = axes[0, 0]
    if hline is not None:
        ax.axhline(hline[0], color="0.4", linestyle="--", linewidth=1, label=hline[1])
    for i, ((m, r), c) in enumerate(zip(runs.items(), _colors(runs))):
        rows = r.eval_rows if stream == "eval" else r.train_rows
        if rows:
            _band(ax, *metrics.eval_curve(rows, key), _name(m), c, STYLES[i % len(STYLES)])
    ax.set_xlabel("env steps (per seed)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    # outside the axes, right of them: it never covers a curve
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize="small")
    fig.savefig(path, dpi=110, bbox_inches="tight")


RETURN_LABEL = "evaluation return (sum of rewards over a 1000-step episode)"
FAILURES_LABEL = "cumulative failures (training env steps with a violated constraint)"


def plot_run_curves(runs: Mapping[str, Run], out_dir) -> list[pathlib.Path]:
    """return.png and failures.png of any runs (single runs: ``python -m saacjax plot``)."""
    out_dir = pathlib.Path(out_dir)
    paths = []
    if any(r.eval_rows for r in runs.values()):
        plot_curves(runs, out_dir / "return.png", stream="eval", key="return",
                    ylabel=RETURN_LABEL, title="evaluation return (mean ± 1 std over seeds)")
        paths.append(out_dir / "return.png")
    if any(r.train_rows for r in runs.values()):
        plot_curves(runs, out_dir / "failures.png", stream="train", key="failures_per_seed",
                    ylabel=FAILURES_LABEL,
                    title="cumulative training failures (mean ± 1 std over seeds)")
        paths.append(out_dir / "failures.png")
    if not paths:
        raise ValueError("the runs have logged no rows yet (train.jsonl / eval.jsonl)")
    return paths


def state_stages(runs: Mapping[str, Run]) -> list[int]:
    """Env steps at which at least one method saved its evaluation states."""
    return sorted({s for r in runs.values() for s in r.state_files})


def _load_states(files) -> np.ndarray:
    """One run's visited states at one stage: a file, or a list of them (seed blocks)."""
    if isinstance(files, (list, tuple)):
        return np.concatenate([np.load(f) for f in files])
    return np.load(files)


def plot_states(runs: Mapping[str, Run], path, stages: list[int]) -> None:
    """One panel per stage; per stage one PCA fit on all methods' states pooled."""
    fig, axes = _figure(ncols=len(stages), size=(4.2, 4.0))
    for ax, step in zip(axes[0], stages):
        have = {m: _load_states(r.state_files[step]) for m, r in runs.items()
                if step in r.state_files}
        pca, proj = metrics.pooled_pca(have, k=2)
        for m, c in zip(runs, _colors(runs)):
            if m in proj:
                p = proj[m][:: max(1, len(proj[m]) // MAX_POINTS)]
                ax.scatter(p[:, 0], p[:, 1], s=2, alpha=0.35, color=c, label=_name(m),
                           rasterized=True)
        r1, r2 = (list(pca.explained_ratio) + [0.0, 0.0])[:2]
        ax.set_title(f"{step:,} env steps")
        ax.set_xlabel(f"PC1 ({100 * r1:.0f} % var.)")
        ax.set_ylabel(f"PC2 ({100 * r2:.0f} % var.)")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(markerscale=4)
    fig.suptitle("visited evaluation states, PCA fit per stage on all methods pooled")
    fig.savefig(path, dpi=110)


# ---------------------------------------------------------------------- entry points
def write_report(exp_dir, f: float = 0.95, out: str = "report.md",
                 join: Sequence | None = None) -> pathlib.Path:
    """The report of exp_dir, written into it. ``join``: other experiment directories whose
    methods join exp_dir's (``load_experiment``); given, they are recorded in
    exp_dir/joined.json, so that a later report of exp_dir joins them too, and must include
    every directory already recorded there (a ValueError before anything is written
    otherwise); None reads that file."""
    if not 0 < f <= 1:
        raise ValueError(f"f={f!r}: the threshold fraction must lie in (0, 1], e.g. 0.95")
    exp_dir = pathlib.Path(exp_dir)
    if join is not None:  # a new record must not drop a recorded join unasked
        named = {pathlib.Path(d).resolve() for d in join}
        left_out = [d for d in read_joined(exp_dir) if (exp_dir / d).resolve() not in named]
        if left_out:
            raise ValueError(
                f"{exp_dir / JOINED} already joins {', '.join(left_out)}, which this join "
                f"leaves out: name it with --join as well to keep its methods in the table, "
                f"or delete {JOINED} to report without it")
    meta, runs = load_experiment(exp_dir, join)
    rows, note = table(runs, f=f)
    eff0 = next((r.efficiency for r in rows if r.efficiency), None)
    figures = []
    plot_curves(runs, exp_dir / "return.png", stream="eval", key="return",
                ylabel=RETURN_LABEL, title="evaluation return (mean ± 1 std over seeds)",
                hline=(eff0.target, f"f·R* (f = {f:g})") if eff0 else None)
    figures.append("return.png")
    plot_curves(runs, exp_dir / "failures.png", stream="train", key="failures_per_seed",
                ylabel=FAILURES_LABEL,
                title="cumulative training failures (mean ± 1 std over seeds)")
    figures.append("failures.png")
    stages = state_stages(runs)
    if stages:
        plot_states(runs, exp_dir / "states.png", stages)
        figures.append("states.png")
    path = exp_dir / out
    path.write_text(markdown(meta, runs, rows, note, f, figures, exp_dir))
    if join is not None:  # recorded once the joined report is written
        rel = [os.path.relpath(d, exp_dir) for d in _distinct(join)]
        (exp_dir / JOINED).write_text(json.dumps({"joined": rel}, indent=1) + "\n")
    return path


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.report", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("exp_dir", help="an experiment directory, e.g. results/table1")
    p.add_argument("--f", type=float, default=0.95,
                   help="efficiency threshold as a fraction of R* (default 0.95)")
    p.add_argument("--out", default="report.md", help="file name inside exp_dir")
    p.add_argument("--join", action="append", metavar="DIR",
                   help="another experiment directory of the same protocol and layout whose "
                        "methods join exp_dir's table, e.g. one trained in another session "
                        "(repeatable). Recorded in exp_dir/joined.json, which later reports "
                        "of exp_dir read; without --join, that file names them. A new "
                        "--join must name the recorded directories again: one it leaves out "
                        "is refused, not dropped")
    args = p.parse_args(argv)
    try:
        path = write_report(args.exp_dir, f=args.f, out=args.out, join=args.join)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"written: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

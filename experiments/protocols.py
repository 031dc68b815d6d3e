"""One declarative protocol per artefact of the paper (SAAC, Sec. 5, Tables 1-3, Fig. 5).

Every protocol follows Sec. 5: 9 seeds, 1M env steps per seed, one gradient update per env
step; all other hyperparameters are saacjax.Config's defaults (SAC, Haarnoja et al. 2018,
App. D). Two things differ from the paper by default, and each is one setting away:
  * the layout: the env steps of a seed are collected by ``num_envs = 100`` envs at a time
    (still one update per env step), where the paper used 1 env per seed. One env per seed
    makes 1M sequential physics steps, about 4 h on an H100 (docs/benchmarks.md); with
    ``--set num_envs=1`` a protocol runs the paper's layout;
  * the evaluation schedule: 10 episodes every 10,000 env steps, where the paper evaluated
    every 1000 (``--paper-eval`` in experiments.run, i.e. ``eval_interval=1000``).
Both are written into every run's config and summary, and the report names them.

A protocol becomes one ``saacjax.Config`` per method with ``configs``; the number of seeds,
the number of steps and any other Config field can be overridden there, and every override is
checked before any training starts. A method is a saacjax variant name, or a named setting
of one (``Protocol.settings``: e.g. the repulsion sweep's ``msd-fixed``); its run directory is
``<results>/<protocol>/<method>``.
"""
from __future__ import annotations

import ast
import dataclasses
import math
import pathlib
from typing import Any, Iterable, Mapping

from saacjax.config import Config

# Fields a protocol sets for each method itself: overriding them would make the run another
# experiment (change the protocol) or put it somewhere the runner does not look.
FIXED_FIELDS = ("task", "variant", "run_dir")

DISPLAY = {"sac": "SAC", "saac-cons": "SAAC-Cons", "saac-cvar": "SAAC-CVaR",
           "saac-msd": "SAAC-MSD", "tqc": "TQC", "tqc-cvar": "TQC-CVaR"}


@dataclasses.dataclass(frozen=True)
class Protocol:
    name: str
    artefact: str  # where it appears in the paper
    title: str
    task: str
    methods: tuple[str, ...]  # saacjax variants; "sac" is the efficiency baseline
    seeds: int = 9
    total_steps: int = 1_000_000
    eval_interval: int = 10_000  # the paper: PAPER_EVAL_INTERVAL
    num_envs: int = 100  # envs per seed (the paper: 1)
    log_interval: int = 10_000
    # Methods that are not plain variants: method -> (variant, {Config field: value}).
    settings: tuple[tuple[str, str, tuple[tuple[str, Any], ...]], ...] = ()
    # Fractions of total_steps at which the visited evaluation states are saved (Fig. 5).
    state_stages: tuple[float, ...] = ()
    # The methods that save them (empty: all of the protocol's methods).
    state_methods: tuple[str, ...] = ()
    # The paper's numbers: method -> (efficiency xSAC, # failures mean, # failures sigma).
    paper: tuple[tuple[str, float, float, float], ...] = ()

    def stage_steps(self, total_steps: int, eval_interval: int) -> tuple[int, ...]:
        """The evaluation steps nearest to each stage fraction of ``total_steps`` (sorted,
        without repeats). 1M steps with an evaluation every 1000: 0, 200k, 400k, 600k, 1M."""
        out = set()
        for frac in self.state_stages:
            step = int(round(frac * total_steps / eval_interval)) * eval_interval
            out.add(min(step, total_steps))
        return tuple(sorted(out))

    def paper_rows(self) -> dict[str, tuple[float, float, float]]:
        return {m: (e, f, s) for m, e, f, s in self.paper}

    def method(self, name: str) -> tuple[str, dict]:
        """(variant, Config fields) of method ``name``."""
        for m, variant, fields in self.settings:
            if m == name:
                return variant, dict(fields)
        return name, {}


PAPER_EVAL_INTERVAL = 1_000  # the paper's evaluation schedule (Sec. 5)
FIGURE5_METHODS = ("sac", "saac-cons", "saac-msd")
FIGURE5_STAGES = (0.0, 0.2, 0.4, 0.6, 1.0)  # fractions of the training (Fig. 5's panels)


PROTOCOLS: dict[str, Protocol] = {p.name: p for p in (
    Protocol(
        name="table1", artefact="Table 1 and Fig. 2",
        title="SAAC variants (risk quantifiers) on walker_walk",
        task="walker_walk", methods=("sac", "saac-cons", "saac-cvar", "saac-msd"),
        # Fig. 5's methods are a subset of Table 1's: table1's runs save the visited
        # evaluation states at Fig. 5's stages, so that Fig. 5 needs no training of its own
        # (FIGURE5_STAGES; the figure5 protocol trains them alone, e.g. at a small size).
        state_stages=FIGURE5_STAGES, state_methods=FIGURE5_METHODS,
        paper=(("sac", 1.0, 65.88, 17.25), ("saac-cons", 1.33, 48.66, 15.99),
               ("saac-cvar", 2.02, 54.39, 15.37), ("saac-msd", 2.21, 19.31, 3.02))),
    Protocol(
        name="table2", artefact="Table 2 and Fig. 3",
        title="SAAC-MSD vs baselines on quadruped_upright_walk",
        task="quadruped_upright_walk", methods=("sac", "tqc", "tqc-cvar", "saac-msd"),
        paper=(("sac", 1.0, 8443.93, 696.47), ("tqc", 0.97, 8297.63, 697.88),
               ("tqc-cvar", 1.03, 6298.33, 1078.50), ("saac-msd", 1.19, 4632.80, 657.35))),
    Protocol(
        name="table3", artefact="Table 3 and Fig. 4",
        title="SAAC-MSD vs baselines on quadruped_joint_walk",
        task="quadruped_joint_walk", methods=("sac", "tqc", "tqc-cvar", "saac-msd"),
        paper=(("sac", 1.0, 12583.43, 997.29), ("tqc", 1.07, 11738.57, 995.62),
               ("tqc-cvar", 1.05, 9015.82, 1011.31), ("saac-msd", 1.27, 8069.45, 803.42))),
    Protocol(
        name="figure5", artefact="Fig. 5",
        title="Visited evaluation states (PCA) at stages of training on walker_walk",
        task="walker_walk", methods=FIGURE5_METHODS, state_stages=FIGURE5_STAGES),
    # Issue 12: does SAAC-MSD's repulsion act, and is there a stable setting of beta in which
    # it has fewer training failures than SAC at equal or better return? 3 seeds, 300k steps.
    Protocol(
        name="repulsion", artefact="issue 12's beta-rule sweep (docs/benchmarks.md)",
        title="SAAC-MSD's beta rules against SAC on walker_walk",
        task="walker_walk", seeds=3, total_steps=300_000,
        methods=("sac", "msd-paper", "msd-paper-agent", "msd-bmax0.01", "msd-bmax0.1",
                 "msd-fixed", "msd-author"),
        settings=(
            ("msd-paper", "saac-msd", ()),
            ("msd-paper-agent", "saac-msd", (("adv_init", "agent"),)),
            ("msd-bmax0.01", "saac-msd", (("adv_init", "agent"), ("beta_max", 0.01),
                                          ("target_kl", 1000.0))),
            ("msd-bmax0.1", "saac-msd", (("adv_init", "agent"), ("beta_max", 0.1),
                                         ("target_kl", 1000.0))),
            ("msd-fixed", "saac-msd", (("adv_init", "agent"), ("beta_rule", "fixed"),
                                       ("init_beta", 0.01))),
            ("msd-author", "saac-msd", (("adv_init", "agent"), ("beta_rule", "author"))),
        )),
)}


def get(name: str) -> Protocol:
    try:
        return PROTOCOLS[name]
    except KeyError:
        raise ValueError(f"unknown protocol {name!r}; valid protocols: "
                         f"{', '.join(PROTOCOLS)}") from None


def parse_value(text: str) -> Any:
    """A Python literal (3, 1e-3, (64, 64), None, True) or else the string itself."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def parse_sets(items: Iterable[str]) -> dict[str, Any]:
    """["field=value", ...] (the CLI's --set) -> {field: value}; field names use _ or -."""
    out = {}
    for item in items or ():
        if "=" not in item:
            raise ValueError(f"an override must look like FIELD=VALUE, got {item!r}")
        key, value = item.split("=", 1)
        out[key.strip().replace("-", "_")] = parse_value(value.strip())
    return out


def _check_overrides(overrides: Mapping[str, Any]) -> None:
    names = {f.name for f in dataclasses.fields(Config)}
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise ValueError(f"unknown Config field(s) {unknown} in the overrides; valid fields: "
                         f"{', '.join(sorted(names - set(FIXED_FIELDS)))}")
    fixed = sorted(set(overrides) & set(FIXED_FIELDS))
    if fixed:
        raise ValueError(f"the protocol sets {fixed} for each method; they cannot be "
                         f"overridden (choose another protocol, or --results for another "
                         f"results directory)")


def block_dir(first_seed: int, seeds: int) -> str:
    """The directory name of a seed block inside its method's directory."""
    return f"seeds-{first_seed}-{first_seed + seeds - 1}"


def parse_block_dir(name: str) -> tuple[int, int] | None:
    """(first seed, seeds) of a ``block_dir`` name, or None if it is not one."""
    parts = name.split("-")
    if len(parts) != 3 or parts[0] != "seeds" or not (parts[1].isdigit() and parts[2].isdigit()):
        return None
    a, b = int(parts[1]), int(parts[2])
    return (a, b - a + 1) if b >= a else None


def configs(name: str, *, results="results", seeds: int | None = None,
            steps: int | None = None, overrides: Mapping[str, Any] | None = None,
            methods: Iterable[str] | None = None,
            first_seed: int | None = None) -> dict[str, Config]:
    """The validated Config of every method of protocol ``name``, in the protocol's order.

    seeds / steps: the number of seeds and env steps per seed (default: the paper's 9 and
    1M); overrides: any other Config fields; methods: a subset of the protocol's methods.
    first_seed: train a seed block, seeds ``first_seed .. first_seed + seeds - 1``, in
    ``<method>/seeds-<first>-<last>/`` (``block_dir``); the report joins a method's blocks
    into one run. Blocks let a protocol too long for one GPU session be trained in several.
    Raises ValueError naming the protocol, the method and the field at fault.
    """
    proto = get(name)
    overrides = dict(overrides or {})
    _check_overrides(overrides)
    if first_seed is not None:
        if not isinstance(first_seed, int) or isinstance(first_seed, bool) or first_seed < 0:
            raise ValueError(f"first_seed={first_seed!r}: give a non-negative integer")
        if "seed" in overrides:
            raise ValueError("give a seed block's first seed once: first_seed or seed, not both")
        overrides["seed"] = first_seed
    for key, value in (("seeds", seeds), ("total_steps", steps)):
        if value is not None:
            if key in overrides and overrides[key] != value:
                raise ValueError(f"{key} is given twice with different values "
                                 f"({value!r} and {overrides[key]!r}); give it once")
            overrides[key] = value
    chosen = tuple(methods) if methods is not None else proto.methods
    odd = [m for m in chosen if m not in proto.methods]
    if odd:
        raise ValueError(f"protocol {name} has no method(s) {odd}; its methods: "
                         f"{', '.join(proto.methods)}")
    fields = dict(seeds=proto.seeds, total_steps=proto.total_steps,
                  eval_interval=proto.eval_interval, num_envs=proto.num_envs,
                  log_interval=proto.log_interval, progress=False)
    fields.update(overrides)
    every = fields.get("eval_interval")
    if "log_interval" not in overrides and isinstance(every, int) and every > 0:
        # a finer evaluation schedule (e.g. the paper's 1000) logs as often as it evaluates
        fields["log_interval"] = math.gcd(proto.log_interval, every)
    stage_steps = None
    if proto.state_stages and "eval_obs_steps" not in overrides:
        total, every = fields["total_steps"], fields["eval_interval"]
        if isinstance(total, int) and isinstance(every, int) and total > 0 and every > 0:
            stage_steps = proto.stage_steps(total, every)
    out = {}
    for method in chosen:
        run_dir = pathlib.Path(results) / name / method
        if first_seed is not None:
            n = fields["seeds"]
            if not isinstance(n, int) or isinstance(n, bool) or n < 1:
                raise ValueError(f"protocol {name}: seeds={n!r}: a seed block needs a "
                                 f"positive number of seeds")
            run_dir = run_dir / block_dir(first_seed, n)
        variant, own = proto.method(method)
        if stage_steps is not None and (not proto.state_methods
                                        or method in proto.state_methods):
            own = {"eval_obs_steps": stage_steps, **own}
        try:
            out[method] = Config(task=proto.task, variant=variant, run_dir=str(run_dir),
                                 **{**fields, **own})
        except (ValueError, TypeError) as e:
            raise ValueError(f"protocol {name}, method {method}: {e}") from None
    return out

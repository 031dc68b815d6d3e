"""Named tasks and the constructors that validate every argument before any tracing.

Names (envs.names()):
  walker_stand, walker_run, quadruped_walk, quadruped_run
      generic RWRL tasks: every constraint of the domain except action_roc, safety_coeff 1.0
  walker_walk, quadruped_joint_walk, quadruped_upright_walk, quadruped_force_walk
      the SAAC paper's four settings: safety_coeff 0.7, constraint indicators observed;
      walker_walk and quadruped_joint_walk use joint_angle + joint_velocity,
      quadruped_upright_walk upright, quadruped_force_walk foot_force.
      (The generic walker walk task is make_task('walker', 'walk').)
"""
from __future__ import annotations

import inspect
import math
import os

from envs import constraints as C
from envs import models
from envs import presets
from envs.env import CONTACT_PAIRS, RWRLEnv, apply_physics_options
from envs.presets import PRESETS, names  # noqa: F401  (names: re-exported)
from envs.quadruped import MOVE_SPEED as QUADRUPED_SPEEDS
from envs.quadruped import Quadruped
from envs.walker import MOVE_SPEED as WALKER_SPEEDS
from envs.walker import Walker

TASKS = {"walker": tuple(WALKER_SPEEDS), "quadruped": tuple(QUADRUPED_SPEEDS)}
_LOGIC = {"walker": Walker, "quadruped": Quadruped}


def _choices(xs) -> str:
    return ", ".join(repr(x) for x in xs)


def _resolve_constraints(domain: str, constraints) -> tuple:
    valid = C.CONSTRAINTS[domain]
    if constraints is None:
        return C.DEFAULT_CONSTRAINTS[domain]
    if isinstance(constraints, str):
        constraints = (constraints,)
    chosen = []
    for n in constraints:
        full = n if n in valid else f"{n}_constraint"
        if full not in valid:
            raise ValueError(f"unknown {domain} constraint {n!r}; valid: {_choices(valid)} "
                             "(the '_constraint' suffix may be left off).")
        if full in chosen:
            raise ValueError(f"constraint {full!r} is selected twice; list each once.")
        chosen.append(full)
    return tuple(n for n in valid if n in chosen)  # doc order, whatever the caller's order


def _positive_int_or_none(name, x):
    if x is None:
        return None
    if isinstance(x, bool) or not isinstance(x, int) or x < 1:
        raise ValueError(f"{name} must be a positive int or None (the model's value), got {x!r}.")
    return x


# Line-search cap used by default (the model's opt.ls_iterations is 50). env.py explains.
LS_ITERATIONS = 8


def make_task(domain: str, task: str, *, constraints=None, safety_coeff: float = 1.0,
              count_coeffs: tuple = (), observe_constraints: bool = True,
              cost_mode: str = "fraction", joint_angle_semantics: str = "rwrl",
              models_dir: str | os.PathLike | None = None,
              solver_iterations: int | None = None, ls_iterations: int | None = LS_ITERATIONS,
              solver_tolerance: float | None = None, contact_pairs: str = "all",
              name: str | None = None) -> RWRLEnv:
    """Builds an RWRL constrained task on MJX.

    Args:
      domain: 'walker' or 'quadruped'.
      task: walker 'stand' | 'walk' | 'run'; quadruped 'walk' | 'run'.
      constraints: names to select (doc order is kept; None = all but action_roc).
      safety_coeff: c in [0, 1] scaling every bound (RWRL's safety_coeff).
      count_coeffs: other values of c at which the selected constraints are also evaluated,
        for counting only: info['constraints_at'] [len(count_coeffs), K] (True = satisfied).
        The observation, cost and info['constraints'] stay those of safety_coeff.
      observe_constraints: append the 0/1 indicators of the selected constraints to obs.
      cost_mode: how info['cost'] aggregates violations: 'fraction' | 'any' | 'all'.
      joint_angle_semantics: walker only: 'rwrl' (as RWRL codes it: any joint above its
        lower bound and any below its upper bound) or 'strict' (every joint strictly inside).
      models_dir: directory with walker.xml, quadruped.xml, common/*.xml (see envs.models).
      solver_iterations, ls_iterations, solver_tolerance, contact_pairs: physics speed
        options (env.py); None / 'all' keep dm_control's model. ls_iterations defaults to
        LS_ITERATIONS (8; the model's is 50): see env.py for why and what it was checked
        against.
    """
    if domain not in TASKS:
        raise ValueError(f"unknown domain {domain!r}; valid: {_choices(TASKS)}.")
    if task not in TASKS[domain]:
        raise ValueError(f"unknown {domain} task {task!r}; valid: {_choices(TASKS[domain])}.")
    chosen = _resolve_constraints(domain, constraints)
    if (isinstance(safety_coeff, bool) or not isinstance(safety_coeff, (int, float))
        or math.isnan(safety_coeff) or not 0.0 <= safety_coeff <= 1.0):
        raise ValueError(f"safety_coeff must be a number in [0, 1] (1 = RWRL's base bounds, "
                         f"smaller = tighter), got {safety_coeff!r}.")
    if (isinstance(count_coeffs, (str, bytes)) or not isinstance(count_coeffs, (tuple, list))
            or not all(isinstance(c, (int, float)) and not isinstance(c, bool)
                       and 0.0 <= c <= 1.0 for c in count_coeffs)):
        raise ValueError(f"count_coeffs must be a list of numbers in [0, 1] (values of "
                         f"safety_coeff to also count violations at), got {count_coeffs!r}.")
    if len({f"{c:g}" for c in count_coeffs}) < len(count_coeffs):
        raise ValueError(f"count_coeffs {count_coeffs!r} repeats a value (as the logs name "
                         f"them, c={{c:g}}): give each once.")
    if not isinstance(observe_constraints, bool):
        raise ValueError(f"observe_constraints must be True or False, got {observe_constraints!r}.")
    if cost_mode not in C.COST_MODES:
        raise ValueError(f"unknown cost_mode {cost_mode!r}; valid: {_choices(C.COST_MODES)}.")
    if joint_angle_semantics not in C.JOINT_ANGLE_SEMANTICS:
        raise ValueError(f"unknown joint_angle_semantics {joint_angle_semantics!r}; valid: "
                         f"{_choices(C.JOINT_ANGLE_SEMANTICS)} ('rwrl' = as RWRL codes it).")
    solver_iterations = _positive_int_or_none("solver_iterations", solver_iterations)
    ls_iterations = _positive_int_or_none("ls_iterations", ls_iterations)
    if solver_tolerance is not None and (
        isinstance(solver_tolerance, bool) or not isinstance(solver_tolerance, (int, float))
        or not 0.0 < solver_tolerance < 1.0):
        raise ValueError(f"solver_tolerance must be a number in (0, 1) (the model's is 1e-8), "
                         f"got {solver_tolerance!r}.")
    if contact_pairs not in CONTACT_PAIRS:
        raise ValueError(
            f"unknown contact_pairs {contact_pairs!r}; valid: {_choices(CONTACT_PAIRS)}.")
    if contact_pairs == "feet_floor" and domain != "quadruped":
        raise ValueError(
            "contact_pairs='feet_floor' exists for the quadruped only (the walker "
            "has 7 pairs, all body-floor); use contact_pairs='all'."
        )
    speed = (WALKER_SPEEDS if domain == "walker" else QUADRUPED_SPEEDS)[task]
    model = models.load_model(domain, speed, models_dir)
    options = dict(
        solver_iterations=solver_iterations,
        ls_iterations=ls_iterations,
        solver_tolerance=solver_tolerance,
        contact_pairs=contact_pairs,
    )
    apply_physics_options(model, domain, **options)
    logic = _LOGIC[domain](model, task)
    return RWRLEnv(
        logic,
        model,
        constraints=chosen,
        safety_coeff=float(safety_coeff),
        count_coeffs=tuple(float(c) for c in count_coeffs),
        observe_constraints=observe_constraints,
        cost_mode=cost_mode,
        joint_angle_semantics=joint_angle_semantics,
        name=name or f"{domain}_{task}",
        options=options,
    )


_OVERRIDABLE = tuple(
    p for p in inspect.signature(make_task).parameters if p not in ("domain", "task", "name")
)
# The light copy that saacjax.Config checks overrides against must list the same keywords.
assert _OVERRIDABLE == presets.OVERRIDABLE, (_OVERRIDABLE, presets.OVERRIDABLE)


def make(name: str, **overrides) -> RWRLEnv:
    """The preset `name` (see names()), with `overrides` (make_task keywords) applied on top,
    e.g. make('walker_walk', safety_coeff=0.5, constraints=('joint_velocity_constraint',))."""
    presets.check(name, overrides)
    kw = dict(PRESETS[name])
    kw.update(overrides)
    return make_task(kw.pop("domain"), kw.pop("task"), name=name, **kw)

"""The named tasks and the keys ``envs.make`` accepts, without importing JAX or MuJoCo.

``saacjax.Config`` checks its task and env overrides here when it is built, so that a typo
fails at once, before any model is loaded or compiled. ``envs.registry`` builds the envs;
it checks at import that ``OVERRIDABLE`` matches ``make_task``'s keywords.
"""
from __future__ import annotations

from typing import Iterable

# count_coeffs: training failures are also counted at RWRL's default bounds (c = 1), beside
# the paper's c = 0.7 that the agent sees and is scored on (docs/results.md, Table 1).
_PAPER = dict(safety_coeff=0.7, observe_constraints=True, count_coeffs=(1.0,))
PRESETS = {
    "walker_stand": dict(domain="walker", task="stand"),
    "walker_walk": dict(domain="walker", task="walk",
                        constraints=("joint_angle_constraint", "joint_velocity_constraint"),
                        **_PAPER),
    "walker_run": dict(domain="walker", task="run"),
    "quadruped_walk": dict(domain="quadruped", task="walk"),
    "quadruped_run": dict(domain="quadruped", task="run"),
    "quadruped_joint_walk": dict(domain="quadruped", task="walk", constraints=(
        "joint_angle_constraint", "joint_velocity_constraint"), **_PAPER),
    "quadruped_upright_walk": dict(domain="quadruped", task="walk",
                                   constraints=("upright_constraint",), **_PAPER),
    "quadruped_force_walk": dict(domain="quadruped", task="walk",
                                 constraints=("foot_force_constraint",), **_PAPER),
}

# envs.make_task's keywords other than domain, task and name (registry.py asserts it).
OVERRIDABLE = ("constraints", "safety_coeff", "count_coeffs", "observe_constraints",
               "cost_mode", "joint_angle_semantics", "models_dir", "solver_iterations",
               "ls_iterations", "solver_tolerance", "contact_pairs")


def setting(task: str, overrides, key: str):
    """The value of envs.make_task's keyword ``key`` in a run of preset ``task`` with env
    ``overrides`` (a dict or pairs, as a run's config records them): the override, else the
    preset's, else make_task's default (an unknown task has only the last two)."""
    own = dict(overrides or {})
    if key in own:
        return own[key]
    if key in PRESETS.get(task, {}):
        return PRESETS[task][key]
    import inspect

    from envs.registry import make_task  # registry imports this module
    return inspect.signature(make_task).parameters[key].default


def names() -> tuple:
    """The valid names for envs.make, sorted."""
    return tuple(sorted(PRESETS))


def _choices(xs) -> str:
    return ", ".join(repr(x) for x in xs)


def check(name: str, override_keys: Iterable[str] = ()) -> None:
    """ValueError unless ``name`` is a preset and every override key is a make_task keyword."""
    if name not in PRESETS:
        raise ValueError(f"unknown env name {name!r}; valid: {_choices(names())}. For other "
                         "settings use envs.make_task(domain, task, ...).")
    bad = [k for k in override_keys if k not in OVERRIDABLE]
    if bad:
        raise ValueError(f"unknown override(s) {_choices(bad)} for {name!r}; valid keys: "
                         f"{_choices(OVERRIDABLE)}. To change domain or task pick another name.")

"""MJX reimplementations of the RWRL constrained walker and quadruped tasks (Brax Env API).

    import envs
    env = envs.make('walker_walk')              # the paper's walker setting
    state = jax.jit(env.reset)(jax.random.PRNGKey(0))
    state = jax.jit(env.step)(state, action)     # state.info['constraints'], ['cost'], ...

See envs/env.py for the State layout and info keys, envs/registry.py for the names,
docs/rwrl-tasks.md for the task definitions. dm_control is only needed to read the models
(or pass models_dir / set SAACJAX_MODELS_DIR); see envs/models.py.
"""
from __future__ import annotations

import importlib

from envs import _quiet
from envs.presets import PRESETS, names

_quiet.install()  # before anything imports mujoco.mjx: drop its "Failed to import warp"

# The rest loads on first use (PEP 562), so that `envs.presets` (which saacjax.Config reads
# to check task names) comes without importing JAX, MJX or Brax.
_LAZY = {"CONSTRAINTS": "envs.constraints", "COST_MODES": "envs.constraints",
         "JOINT_ANGLE_SEMANTICS": "envs.constraints", "EPISODE_LENGTH": "envs.env",
         "RWRLEnv": "envs.env", "TASKS": "envs.registry", "make": "envs.registry",
         "make_task": "envs.registry", "tolerance": "envs.rewards"}
_SUBMODULES = ("bench", "constraints", "env", "models", "quadruped", "registry", "rewards",
               "walker")

__all__ = ["CONSTRAINTS", "COST_MODES", "EPISODE_LENGTH", "JOINT_ANGLE_SEMANTICS", "PRESETS",
           "RWRLEnv", "TASKS", "make", "make_task", "names", "tolerance"]


def __getattr__(name):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    if name in _SUBMODULES:
        return importlib.import_module(f"envs.{name}")
    raise AttributeError(f"module 'envs' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))

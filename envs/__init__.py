"""MJX reimplementations of the RWRL constrained walker and quadruped tasks (Brax Env API).

    import envs
    env = envs.make('walker_walk')              # the paper's walker setting
    state = jax.jit(env.reset)(jax.random.PRNGKey(0))
    state = jax.jit(env.step)(state, action)     # state.info['constraints'], ['cost'], ...

See envs/env.py for the State layout and info keys, envs/registry.py for the names,
docs/rwrl-tasks.md for the task definitions. dm_control is only needed to read the models
(or pass models_dir / set SAACJAX_MODELS_DIR); see envs/models.py.
"""
from envs.constraints import CONSTRAINTS, COST_MODES, JOINT_ANGLE_SEMANTICS
from envs.env import EPISODE_LENGTH, RWRLEnv
from envs.registry import PRESETS, TASKS, make, make_task, names
from envs.rewards import tolerance

__all__ = ["CONSTRAINTS", "COST_MODES", "EPISODE_LENGTH", "JOINT_ANGLE_SEMANTICS", "PRESETS",
           "RWRLEnv", "TASKS", "make", "make_task", "names", "tolerance"]

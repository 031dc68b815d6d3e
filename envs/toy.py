"""A tiny pure-JAX env with RWRLEnv's API, for smoke runs of the trainer's machinery.

Not a task of the paper and not in ``envs.make``. The trainer's tests (resume, sharding,
several processes, many runs in one program, the variants' updates, the bench harness) and
``python -m saacjax.bench --cpu-smoke`` check properties that hold whatever the physics; with
MJX's walker each of their programs takes 30-90 s to compile on a 2-core CPU, and this env
compiles in about a second. The walker itself is checked against dm_control in
tests/test_envs.py and trained end to end, with the real physics, by
tests/test_experiments.py (figure5's smoke run, its resume and its render);
tests/test_program.py checks the joint physics batch on the walker's own states.

Dynamics: ``A`` point masses on a line, x' = x + dt v, v' = v + dt (a - 0.5 v); reward
exp(-|x - 1|^2) averaged over the masses (in [0, 1]); two constraints, |v| < 0.5 for every
mass ("speed") and |a| < 0.8 ("effort"); cost = the fraction violated; a time limit of
``time_limit`` steps ends the episode (done = truncation = 1), as the walker's 1000. Its
pipeline state holds a zero-sized leaf, as mjx.Data does.
``name`` is the task the tests' configs name (``saacjax.train(cfg, env=...)`` uses a given
env for the configs of its task).
"""
from __future__ import annotations

import types

import jax
import jax.numpy as jnp
import numpy as np
from brax.envs.base import Env, State


class ToyEnv(Env):
    constraint_names = ("speed", "effort")
    dt = 0.05

    def __init__(self, action_size: int = 2, time_limit: int = 1000, name: str = "walker_walk"):
        self._a = action_size
        self._limit = time_limit
        self.name = name
        # what rollout.action_bounds reads: actuators limited to [-1, 1]
        self.mj_model = types.SimpleNamespace(
            actuator_ctrlrange=np.tile(np.array([[-1.0, 1.0]], np.float32), (action_size, 1)),
            actuator_ctrllimited=np.ones(action_size, np.uint8))

    @property
    def observation_size(self) -> int:
        return 3 * self._a  # x, v, previous action

    @property
    def action_size(self) -> int:
        return self._a

    @property
    def episode_length(self) -> int:
        return self._limit

    @property
    def backend(self) -> str:
        return "toy"

    def _state(self, x, v, a, steps, reward, done, truncation, constraints, info=None):
        cost = 1.0 - constraints.astype(jnp.float32).mean()
        # the step keeps what wrappers put in info (Brax's auto-reset keeps its first state)
        # a zero-sized leaf, as mjx.Data has (the trainer reshapes, splits and shards those)
        return State(pipeline_state={"qv": jnp.concatenate([x, v]),
                                     "contact": jnp.zeros((0, 3), jnp.float32)},
                     obs=jnp.concatenate([x, v, a]), reward=reward, done=done, metrics={},
                     info={**(info or {}), "constraints": constraints, "cost": cost,
                           "truncation": truncation, "steps": steps, "prev_action": a})

    def reset(self, rng) -> State:
        kx, kv = jax.random.split(rng)
        x = jax.random.uniform(kx, (self._a,), minval=-1.0, maxval=1.0)
        v = 0.1 * jax.random.normal(kv, (self._a,))
        z = jnp.float32(0.0)
        return self._state(x, v, jnp.zeros(self._a), jnp.int32(0), z, z, z,
                           jnp.ones(2, bool))

    def step(self, state: State, action) -> State:
        qv = state.pipeline_state["qv"]
        x, v = qv[: self._a], qv[self._a:]
        action = jnp.clip(action, -1.0, 1.0)
        v = v + self.dt * (action - 0.5 * v)
        x = x + self.dt * v
        reward = jnp.mean(jnp.exp(-jnp.square(x - 1.0)))
        constraints = jnp.stack([jnp.all(jnp.abs(v) < 0.5), jnp.all(jnp.abs(action) < 0.8)])
        steps = state.info["steps"] + 1
        done = (steps >= self._limit).astype(jnp.float32)
        return self._state(x, v, action, steps, reward, done, done, constraints, state.info)

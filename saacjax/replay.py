"""On-device ring replay buffer (one seed; the trainer vmaps it over seeds).

Insert writes the E new transitions at ``(ptr + arange(E)) % capacity``: O(E), nothing is
shifted. ``next_obs`` is the true next observation, for a truncated step the final
observation of the episode (before the auto-reset), so bootstrapping never sees a reset state.
"""
from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct


class Transition(NamedTuple):
    """Per-step data. Shapes for a batch of B: obs [B, O], action [B, A] in [-1, 1],
    reward [B], cost [B] (r_c), constraints [B, K] (True = satisfied), next_obs [B, O],
    terminal [B] (True ends the MDP; never set by the time limit), truncated [B]."""

    obs: jax.Array
    action: jax.Array
    reward: jax.Array
    cost: jax.Array
    constraints: jax.Array
    next_obs: jax.Array
    terminal: jax.Array
    truncated: jax.Array


@struct.dataclass
class Buffer:
    data: Transition  # each leaf [capacity, ...]
    ptr: jax.Array  # int32: next slot to write
    size: jax.Array  # int32: filled slots (<= capacity)

    @property
    def capacity(self) -> int:
        return self.data.reward.shape[0]


def spec(obs_size: int, action_size: int, n_constraints: int) -> Transition:
    """Shapes and dtypes of one transition."""
    f, b = jnp.float32, jnp.bool_
    return Transition(
        obs=jax.ShapeDtypeStruct((obs_size,), f), action=jax.ShapeDtypeStruct((action_size,), f),
        reward=jax.ShapeDtypeStruct((), f), cost=jax.ShapeDtypeStruct((), f),
        constraints=jax.ShapeDtypeStruct((n_constraints,), b),
        next_obs=jax.ShapeDtypeStruct((obs_size,), f), terminal=jax.ShapeDtypeStruct((), b),
        truncated=jax.ShapeDtypeStruct((), b))


def bytes_per_transition(obs_size: int, action_size: int, n_constraints: int) -> int:
    return sum(int(np.prod(s.shape)) * np.dtype(s.dtype).itemsize
               for s in spec(obs_size, action_size, n_constraints))


def init(capacity: int, obs_size: int, action_size: int, n_constraints: int) -> Buffer:
    data = jax.tree.map(lambda s: jnp.zeros((capacity,) + s.shape, s.dtype),
                        spec(obs_size, action_size, n_constraints))
    return Buffer(data=data, ptr=jnp.int32(0), size=jnp.int32(0))


def insert(buf: Buffer, batch: Transition) -> Buffer:
    """Write E transitions (leaves [E, ...]) at the ring pointer; E <= capacity."""
    cap = buf.capacity
    e = batch.reward.shape[0]
    idx = (buf.ptr + jnp.arange(e, dtype=jnp.int32)) % cap
    data = jax.tree.map(lambda d, x: d.at[idx].set(x.astype(d.dtype)), buf.data, batch)
    return Buffer(data=data, ptr=(buf.ptr + e) % cap, size=jnp.minimum(buf.size + e, cap))


def sample(buf: Buffer, key, batch_size: int) -> Transition:
    """Uniform with replacement over the filled slots."""
    idx = jax.random.randint(key, (batch_size,), 0, jnp.maximum(buf.size, 1))
    return jax.tree.map(lambda d: d[idx], buf.data)

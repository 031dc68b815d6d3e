"""Batched env interaction: acting, stepping, auto-reset, evaluation episodes.

Env states carry the seed axis and the env axis, [S, E, ...]. The env step itself runs on
the flattened [S * E] batch outside the seed ``vmap``, so that the auto-reset is a real
``lax.cond`` (taken on the step where some episode ends, once per 1000 steps for these
time-limited tasks) instead of a reset computed on every step and thrown away.
"""
from __future__ import annotations

from typing import Callable

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from saacjax.replay import Transition


def action_bounds(env):
    """(low [A], high [A]) of the env's actuators (MuJoCo ctrlrange; [-1, 1] if unlimited)."""
    m = env.mj_model
    rng = np.asarray(m.actuator_ctrlrange, np.float32)
    limited = np.asarray(m.actuator_ctrllimited).astype(bool)
    low = np.where(limited, rng[:, 0], -1.0).astype(np.float32)
    high = np.where(limited, rng[:, 1], 1.0).astype(np.float32)
    return low, high


def to_env_action(action, low, high):
    """Map the policy's [-1, 1] actions onto the actuator range [low, high]."""
    return low + 0.5 * (action + 1.0) * (high - low)


def _flat(tree):
    # explicit sizes: some mjx.Data leaves have zero-sized trailing axes
    return jax.tree.map(lambda x: x.reshape((x.shape[0] * x.shape[1],) + x.shape[2:]), tree)


def _unflat(tree, shape):
    return jax.tree.map(lambda x: x.reshape(tuple(shape) + x.shape[1:]), tree)


def batched_reset(env, keys):
    """keys [S, E] (raw uint32 keys [S, E, 2]) -> env states [S, E, ...]."""
    shape = keys.shape[:2]
    return _unflat(jax.vmap(env.reset)(_flat(keys)), shape)


def batched_step(env, states, actions):
    """states [S, E, ...], env-range actions [S, E, A] -> next states [S, E, ...]."""
    shape = actions.shape[:2]
    return _unflat(jax.vmap(env.step)(_flat(states), _flat(actions)), shape)


def auto_reset(env, next_states, keys):
    """Replace the states whose episode ended with fresh resets (keys [S, E, 2])."""
    done = next_states.done > 0

    def reset():
        fresh = batched_reset(env, keys)
        return jax.tree.map(
            lambda f, n: jnp.where(done.reshape(done.shape + (1,) * (n.ndim - 2)), f, n),
            fresh, next_states)

    return jax.lax.cond(done.any(), reset, lambda: next_states)


def transition(states, actions, next_states) -> Transition:
    """What the buffer stores for one step; ``next_obs`` is the true (pre-reset) observation."""
    info = next_states.info
    truncated = info["truncation"] > 0
    terminal = (next_states.done > 0) & ~truncated
    return Transition(obs=states.obs, action=actions, reward=next_states.reward,
                      cost=info["cost"], constraints=info["constraints"],
                      next_obs=next_states.obs, terminal=terminal, truncated=truncated)


def count_coeffs(env) -> tuple:
    """The env's other constraint bounds to count failures at (RWRLEnv.count_coeffs); an env
    without the attribute has none."""
    return tuple(getattr(env, "count_coeffs", ()))


def constraints_at(env, states):
    """info['constraints_at'] of a batch of states [S, E, C, K], None for an env without
    count_coeffs; an env that declares them must provide it (checked when traced)."""
    n = len(count_coeffs(env))
    if not n:
        return None
    flags = states.info.get("constraints_at")
    k = states.info["constraints"].shape[-1]
    if flags is None or flags.shape[-2:] != (n, k):
        raise ValueError(f"{getattr(env, 'name', type(env).__name__)} declares count_coeffs "
                         f"{count_coeffs(env)} but its states' info['constraints_at'] is "
                         f"{None if flags is None else flags.shape}, not [..., {n}, {k}]")
    return flags


@struct.dataclass
class EpisodeStats:
    """Running training-episode statistics, per seed. ``failures`` counts the env steps with
    at least one selected constraint violated (the paper's # Failures), ``violations`` the
    violated steps of each constraint (RWRL's total_violations, without the reset step).
    ``failures_at`` counts them as ``failures`` does at each of the env's ``count_coeffs``
    (info['constraints_at']), e.g. at RWRL's default bounds beside the paper's."""

    ep_return: jax.Array  # [E] running return of the current episodes
    ep_cost: jax.Array  # [E]
    last_return: jax.Array  # mean return of the last finished episodes (nan before any)
    last_cost: jax.Array
    episodes: jax.Array  # int32 finished episodes
    failures: jax.Array  # int32
    violations: jax.Array  # int32 [K]
    failures_at: jax.Array  # int32 [C], one per count_coeff

    @classmethod
    def zeros(cls, num_envs: int, n_constraints: int, n_count_coeffs: int = 0):
        return cls(ep_return=jnp.zeros(num_envs), ep_cost=jnp.zeros(num_envs),
                   last_return=jnp.float32(jnp.nan), last_cost=jnp.float32(jnp.nan),
                   episodes=jnp.int32(0), failures=jnp.int32(0),
                   violations=jnp.zeros(n_constraints, jnp.int32),
                   failures_at=jnp.zeros(n_count_coeffs, jnp.int32))

    def update(self, tr: Transition, done, constraints_at=None):
        """One step of one seed: tr leaves [E, ...], done [E] bool; constraints_at [E, C, K]
        (info['constraints_at']) where the env has count_coeffs."""
        ret = self.ep_return + tr.reward
        cost = self.ep_cost + tr.cost
        n_done = done.sum()
        mean_done = lambda x: jnp.sum(jnp.where(done, x, 0.0)) / jnp.maximum(n_done, 1)
        violated = ~tr.constraints
        return EpisodeStats(
            ep_return=jnp.where(done, 0.0, ret), ep_cost=jnp.where(done, 0.0, cost),
            last_return=jnp.where(n_done > 0, mean_done(ret), self.last_return),
            last_cost=jnp.where(n_done > 0, mean_done(cost), self.last_cost),
            episodes=self.episodes + n_done.astype(jnp.int32),
            failures=self.failures + violated.any(axis=-1).sum().astype(jnp.int32),
            violations=self.violations + violated.sum(axis=0).astype(jnp.int32),
            failures_at=self.failures_at if constraints_at is None else self.failures_at
            + (~constraints_at).any(axis=-1).sum(axis=0).astype(jnp.int32))


def make_evaluate(env, act_fn: Callable, episodes: int, keep_obs: bool = False):
    """Deterministic evaluation of every seed on ``episodes`` parallel envs each.

    act_fn(actor_params, obs [E, O]) -> actions in [-1, 1]. Returns a function
    (actor_params [S], keys [S, 2]) -> dict of per-seed, per-episode arrays: return [S, E],
    cost [S, E] (sum of r_c), failures [S, E] (steps with any violation), violations
    [S, E, K] (violated steps per constraint), and with ``keep_obs`` the visited
    observations [S, E, T, O].
    """
    low, high = action_bounds(env)
    horizon = int(env.episode_length)

    def run(actor_params, keys):
        ekeys = jax.vmap(lambda k: jax.random.split(k, episodes))(keys)
        states = batched_reset(env, ekeys)
        s, e = ekeys.shape[:2]
        k = len(env.constraint_names)
        zeros = dict(ret=jnp.zeros((s, e)), cost=jnp.zeros((s, e)),
                     fail=jnp.zeros((s, e), jnp.int32), viol=jnp.zeros((s, e, k), jnp.int32))

        def body(carry, _):
            states, acc = carry
            act = jax.vmap(act_fn)(actor_params, states.obs)
            nxt = batched_step(env, states, to_env_action(act, low, high))
            violated = ~nxt.info["constraints"]
            acc = dict(ret=acc["ret"] + nxt.reward, cost=acc["cost"] + nxt.info["cost"],
                       fail=acc["fail"] + violated.any(-1), viol=acc["viol"] + violated)
            return (nxt, acc), (states.obs if keep_obs else None)

        (_, acc), obs = jax.lax.scan(body, (states, zeros), None, length=horizon)
        out = dict(return_=acc["ret"], cost=acc["cost"], failures=acc["fail"],
                   violations=acc["viol"])
        if keep_obs:
            out["obs"] = jnp.moveaxis(obs, 0, 2)
        return out

    return run

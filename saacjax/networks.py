"""Flax networks: the tanh-Gaussian actor and ensembles of Q (or quantile) critics.

Shapes at the boundaries (one seed; the seed axis is added by ``jax.vmap``):
  actor:  obs [..., obs_dim] -> (mean [..., A], log_std [..., A])
  critic: obs [..., obs_dim], act [..., A] -> [n_heads, ..., n_out]
          (n_out = 1 for soft Q heads, n_quantiles for quantile heads)
Actions are in [-1, 1]^A; the rollout maps them onto each env's actuator range.
"""
from __future__ import annotations

from typing import Sequence

import distrax
import flax.linen as nn
import jax.numpy as jnp

# log std is clipped to [LOG_STD_MIN, LOG_STD_MAX]. The reference SAC code uses -20 as the
# floor; here it is -5 (std >= 6.7e-3 in pre-tanh units), because SAAC's repulsion scales
# with 1 / std_adversary^2: with -20 an adversary that turns nearly deterministic (std 2e-9)
# made the agent's gradient ~1e17 and SAAC-MSD diverge within 1000 updates (measured,
# docs/benchmarks.md). A plain SAC agent at its target entropy (-|A|) sits far above -5.
LOG_STD_MIN = -5.0
LOG_STD_MAX = 2.0
# Past this pre-tanh |u| the action tanh(u) is within 1.01e-6 of +-1 (of a range of 2).
U_MAX = 7.25


class MLP(nn.Module):
    hidden: Sequence[int]
    out: int

    @nn.compact
    def __call__(self, x):
        for width in self.hidden:
            x = nn.relu(nn.Dense(width)(x))
        return nn.Dense(self.out)(x)


class Actor(nn.Module):
    hidden: Sequence[int]
    action_size: int

    @nn.compact
    def __call__(self, obs):
        out = MLP(self.hidden, 2 * self.action_size)(obs)
        mean, log_std = jnp.split(out, 2, axis=-1)
        # Clipped as in the reference SAC implementation (Haarnoja et al. 2018).
        return mean, jnp.clip(log_std, LOG_STD_MIN, LOG_STD_MAX)


class Critic(nn.Module):
    """``n_heads`` independent MLPs on concat(obs, act), parameters stacked on axis 0."""

    hidden: Sequence[int]
    n_heads: int
    n_out: int = 1

    @nn.compact
    def __call__(self, obs, act):
        x = jnp.concatenate([obs, act], axis=-1)
        heads = nn.vmap(MLP, variable_axes={"params": 0}, split_rngs={"params": True},
                        in_axes=None, out_axes=0, axis_size=self.n_heads)
        return heads(self.hidden, self.n_out)(x)


_TANH = distrax.Block(distrax.Tanh(), ndims=1)


def tanh_gaussian(mean, log_std) -> distrax.Distribution:
    """pi(.|s): a diagonal Gaussian squashed by tanh; ``log_prob`` includes the tanh Jacobian."""
    return distrax.Transformed(distrax.MultivariateNormalDiag(mean, jnp.exp(log_std)), _TANH)


def sample(mean, log_std, key):
    """Reparameterised sample: (u pre-tanh [.., A], a = tanh(u) [.., A], log pi(a|s) [..])."""
    base = distrax.MultivariateNormalDiag(mean, jnp.exp(log_std))
    u = base.sample(seed=key)
    return u, jnp.tanh(u), base.log_prob(u) - _TANH.forward_log_det_jacobian(u)


def log_prob_at(mean, log_std, u):
    """log pi(tanh(u)|s) for a policy with (mean, log_std), from the pre-tanh point ``u``.

    Working from ``u`` instead of ``a = tanh(u)`` avoids atanh at |a| -> 1, where float32
    rounds a to exactly +-1; the tanh Jacobian is the same for every policy at one ``u``.
    """
    base = distrax.MultivariateNormalDiag(mean, jnp.exp(log_std))
    return base.log_prob(u) - _TANH.forward_log_det_jacobian(u)


def at_action(u, bound: float = U_MAX):
    """``u`` clipped to [-bound, bound]: where densities are compared in the repulsion and KL.

    ``bound`` is ``Config.repulsion_clip`` (default U_MAX). With 3.0 (|a| <= 0.995) the
    repulsion gains nothing from pushing the agent's action into tanh's flat tail.

    Past U_MAX the action tanh(u) moves by less than 1.01e-6, so moving ``u`` further
    barely changes the agent's action relative to the adversary's; without the clip the
    quadratic Gaussian log-density rewards pushing ``u`` to infinity. The clip stops the
    gradient there.
    """
    return jnp.clip(u, -bound, bound)


def deterministic_action(mean):
    """The evaluation action: tanh of the Gaussian mean (the mode of the pre-squash Gaussian)."""
    return jnp.tanh(mean)

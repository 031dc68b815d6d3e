"""Registries of the adversary's risk heads and of the beta rules (design.md, "Target layout").

A risk head maps (learner, state, obs, act, critic_params) to Q_psi(s, a) [B], higher =
riskier (the adversary maximises it); ``VariantSpec.risk`` names it. A beta rule
(``Config.beta_rule``) says how beta's loss is formed from one step's statistics, or that beta
is not learned, and which repulsion the agent's actor uses. Adding either is one entry here,
one loss in ``losses.py`` and one hand-computed test.
"""
from __future__ import annotations

import dataclasses
from typing import Callable

import jax

from saacjax import losses


# ----------------------------------------------------------------------------- risk heads
def _cons(learner, state, obs, act, critic_params):
    """Cons: the adversary's own twin critic on the constraint cost r_c (min over heads)."""
    return learner.cost_net.apply(state.cost_critic, obs, act)[..., 0].min(axis=0)


def _msd(learner, state, obs, act, critic_params):
    """MSD: -(Q_phi + lambda std_batch Q_phi) of the agent's critic (``losses.msd_risk``)."""
    return losses.msd_risk(learner.value(critic_params, obs, act), learner.cfg.msd_lambda)


def _cvar(learner, state, obs, act, critic_params):
    """CVaR: -CVaR_lambda of the agent's pooled quantile atoms (``losses.cvar_risk``)."""
    atoms = learner.atoms(critic_params, obs, act)
    return jax.vmap(losses.cvar_risk, in_axes=(0, None))(atoms, learner.cfg.cvar_lambda)


RISK_HEADS: dict[str, Callable] = {"cons": _cons, "msd": _msd, "cvar": _cvar}


# ----------------------------------------------------------------------------- beta rules
@dataclasses.dataclass(frozen=True)
class BetaRule:
    """How beta is set.

    loss: (log_beta, stats, target_kl) -> scalar J(beta), or None for a fixed beta. ``stats``
      holds ``kl`` (the estimate at the agent's samples) and, when ``own_samples``,
      ``agent_own_logp`` / ``adv_own_logp`` (batch means of each policy's log-probability of
      its own samples).
    repulsion: "paper" (``losses.repulsion``: both densities at the agent's action) or
      "author" (``losses.author_repulsion``).
    """

    name: str
    loss: Callable | None
    own_samples: bool = False
    repulsion: str = "paper"


BETA_RULES: dict[str, BetaRule] = {
    # J(beta) = log beta (KL - A_bar), paper Sec. 4.3.
    "paper": BetaRule("paper", lambda lb, st, target: losses.beta_loss(lb, st["kl"], target)),
    # beta = init_beta throughout.
    "fixed": BetaRule("fixed", None),
    # The first author's public code: not the paper (see losses.author_beta_loss).
    "author": BetaRule("author", lambda lb, st, target: losses.author_beta_loss(
        lb, st["agent_own_logp"], st["adv_own_logp"]), own_samples=True, repulsion="author"),
}

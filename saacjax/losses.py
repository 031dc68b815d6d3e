"""Losses and risk heads as small pure functions.

Each function is written for ONE example unless its name or docstring says batch; callers
batch with ``jax.vmap`` and average. The seed axis never appears here.

Conventions: ``discount`` = gamma * (1 - terminal) is folded by the caller, so a truncated
(time-limit) transition keeps discount = gamma and bootstraps from its true final observation,
and a terminal one has discount 0. Temperatures are learned on their logarithms.
"""
from __future__ import annotations

import jax
import jax.numpy as jnp

sg = jax.lax.stop_gradient


# ----------------------------------------------------------------------------- targets
def soft_bellman_target(reward, discount, next_value, next_log_prob, alpha):
    """y = r + discount * (V(s') - alpha log pi(a'|s')), with a' ~ pi(.|s')."""
    return reward + discount * (next_value - alpha * next_log_prob)


def truncated_atoms(atoms, drop_per_critic: int):
    """TQC's target distribution: pool the [C, N] atoms, sort, drop the top C*d.

    Returns the C*(N - d) smallest atoms in ascending order.
    """
    c, n = atoms.shape
    pooled = jnp.sort(atoms.reshape(-1))
    return pooled[: c * (n - drop_per_critic)]


# ----------------------------------------------------------------------------- critics
def twin_q_loss(q_heads, target):
    """sum over heads of 1/2 (Q_h(s,a) - y)^2;  q_heads [H], target scalar (no gradient)."""
    return 0.5 * jnp.sum(jnp.square(q_heads - sg(target)))


def quantile_midpoints(n: int):
    """tau_hat_i = (2i + 1) / (2n), i = 0..n-1."""
    return (2.0 * jnp.arange(n) + 1.0) / (2.0 * n)


def quantile_huber_loss(pred, target, kappa: float = 1.0):
    """TQC/QR-DQN loss of one critic: pred [N] quantiles, target [M] atoms (no gradient).

    mean over (n, m) of |tau_n - 1{u < 0}| * Huber_kappa(u) / kappa, u = y_m - pred_n.
    """
    u = sg(target)[None, :] - pred[:, None]
    abs_u = jnp.abs(u)
    huber = jnp.where(abs_u <= kappa, 0.5 * u ** 2, kappa * (abs_u - 0.5 * kappa))
    tau = quantile_midpoints(pred.shape[0])[:, None]
    return jnp.mean(jnp.abs(tau - (u < 0)) * huber / kappa)


# ----------------------------------------------------------------------------- actors
def actor_loss(alpha, log_prob, q, beta=0.0, repulsion=0.0):
    """J(pi_theta) for one state: alpha log pi(a|s) - Q(s,a) - beta * repulsion.

    SAAC's repulsion = log pi_theta_old(a|s) - log pi_omega_old(a|s) at the agent's own
    reparameterised action a (paper Sec. 4.2); plain SAC passes beta = 0.
    """
    return alpha * log_prob - q - beta * repulsion


def repulsion(log_prob_agent_old, log_prob_adversary_old):
    """log pi_theta_old(a|s) - log pi_omega_old(a|s): both densities at the agent's action a.

    The parameters are held fixed (the caller passes stop-gradient params), the gradient
    flows through ``a`` into both densities. Its expectation under pi_theta is
    KL(pi_theta || pi_omega), so the agent is pushed away from the adversary.
    """
    return log_prob_agent_old - log_prob_adversary_old


def temperature_loss(log_alpha, log_prob, target_entropy):
    """J(alpha) = log alpha * (-log pi(a|s) - H_bar)  (Haarnoja et al. 2018, on log alpha)."""
    return log_alpha * sg(-log_prob - target_entropy)


def beta_loss(log_beta, kl, target_kl):
    """J(beta) = log beta * (KL(pi_theta || pi_omega) - A_bar)  (paper Sec. 4.3).

    d J / d log beta = KL - A_bar: descent raises beta while the KL is below its target
    (more repulsion) and lowers it above.
    """
    return log_beta * sg(kl - target_kl)


def clip_log_beta(log_beta, beta_max):
    """``Config.beta_max``: log beta clipped from above at log(beta_max); None: unchanged.

    Applied after each beta step, so a target KL above the KL the game reaches runs at
    beta = beta_max instead of growing without bound.
    """
    if beta_max is None:
        return log_beta
    return jnp.minimum(log_beta, jnp.log(jnp.asarray(beta_max, jnp.float32)))


def author_repulsion(log_prob_agent, log_prob_adversary_own):
    """``beta_rule="author"``: the repulsion of the first author's public code, NOT the paper's.

    log pi_theta(a|s) - log pi_omega(a_omega|s), the agent's log-probability of its own
    action a (WITH its full gradient: the same term as the entropy's) minus the adversary's
    log-probability of ITS OWN sample a_omega ~ pi_omega, held fixed. No gradient flows through
    the adversary's density, so in the actor loss alpha log pi - Q - beta * this the adversary
    adds a constant per state and the gradient is that of (alpha - beta) log pi - Q: the
    "repulsion" only lowers the agent's temperature from alpha to alpha - beta. The paper's
    repulsion (``repulsion``) compares both densities at the agent's action, so the agent is
    pushed away from where the adversary puts its mass. Kept for an ablation against the paper.
    """
    return log_prob_agent - sg(log_prob_adversary_own)


def author_beta_loss(log_beta, mean_log_prob_agent, mean_log_prob_adversary):
    """``beta_rule="author"``: J(beta) = -log beta * exp(m_t) * (m_w - m_t), target 0.

    m_t = batch mean of log pi_theta(a|s) at the agent's own samples, m_w = batch mean of
    log pi_omega(a_omega|s) at the adversary's own samples (both without gradient). This is
    the first author's public code, not the paper's J(beta) = log beta (KL - A_bar): it has no
    KL and no target KL. d J / d log beta = -exp(m_t) (m_w - m_t), so descent raises beta
    while the adversary's entropy (-m_w) is below the agent's (-m_t); with
    ``author_repulsion`` a larger beta lowers the agent's effective temperature alpha - beta
    and with it the agent's entropy. The rule matches the two entropies: SAC with another
    temperature path.
    """
    m_t, m_w = sg(mean_log_prob_agent), sg(mean_log_prob_adversary)
    return -log_beta * jnp.exp(m_t) * (m_w - m_t)


def gaussian_kl_terms(mean_p, log_std_p, mean_q, log_std_q):
    """Closed-form KL(N_p || N_q) of two diagonal Gaussians (pre-tanh), split in two.

    Per dimension KL = log(s_q/s_p) + (s_p^2 + (mu_p - mu_q)^2) / (2 s_q^2) - 1/2. Returns
    (mean term, spread term) summed over the last axis: mean = sum (mu_p - mu_q)^2 / (2 s_q^2),
    spread = sum log(s_q/s_p) + s_p^2 / (2 s_q^2) - 1/2 (zero when the stds agree). The tanh
    is the same bijection for both, so their sum is also the KL of the two tanh-Gaussians.
    """
    var_q = jnp.exp(2.0 * log_std_q)
    mean_term = jnp.sum(jnp.square(mean_p - mean_q) / (2.0 * var_q), axis=-1)
    spread_term = jnp.sum(log_std_q - log_std_p + jnp.exp(2.0 * log_std_p) / (2.0 * var_q) - 0.5,
                          axis=-1)
    return mean_term, spread_term


def saturation(u, bound: float = 3.0):
    """Fraction of pre-tanh action dimensions with |u| > bound (3: |a| > 0.995); any shape."""
    return jnp.mean((jnp.abs(u) > bound).astype(jnp.float32))


# ----------------------------------------------------------------------------- risk heads
def msd_risk(q, lam: float):
    """Batch MSD head: Q_psi = -(Q_phi(s,a) + lambda * std_batch(Q_phi)),  q [B] -> [B].

    The paper writes Q_phi + lambda sqrt(Var[Q_phi]) with lambda < 0 as the risk-averse
    (lower-tail) value; the adversary MAXIMISES Q_psi, so like the CVaR head it carries a
    minus sign: high Q_psi = low, uncertain return = risky. With lambda = -1 the adversary
    seeks actions of low value and a wide spread of values over the batch.
    """
    return -(q + lam * jnp.std(q))


def cvar(atoms, lam: float):
    """CVaR_lambda of a quantile distribution: mean of the atoms whose fraction midpoint is
    below lambda (the paper's g(tau) = min(tau / lambda, 1) distortion, renormalised).

    atoms [K] (any order; pooled over critics). With K = 50, lambda = 0.25: the 12 lowest.
    """
    k = atoms.shape[0]
    keep = quantile_midpoints(k) < lam
    sorted_atoms = jnp.sort(atoms)
    return jnp.sum(jnp.where(keep, sorted_atoms, 0.0)) / jnp.sum(keep)


def cvar_risk(atoms, lam: float):
    """CVaR head: Q_psi = -CVaR_lambda(Z(s,a)); atoms [C, N] pooled."""
    return -cvar(atoms.reshape(-1), lam)

"""The agent and adversary train states and their single jitted gradient step.

One ``Learner`` covers every variant (``saacjax.variants``): the agent is SAC with twin soft Q
critics or TQC-style quantile critics; an adversarial variant adds the adversary actor
(pi_omega), its temperature beta, and for ``saac-cons`` its own twin cost critic Q_psi.

One gradient step follows Algorithm 1's order: adversary critic, adversary actor, beta,
adversary targets; then agent critic, agent actor, alpha, agent targets. All functions are for
one seed; the trainer ``vmap``s them over the seed axis.

theta_old and omega_old in the repulsion are the parameters as they stand when the agent's
actor is updated (design.md: "the current parameters under stop_gradient"): theta before its
own step, omega after this step's adversary update.

Two properties of the repulsion -beta (log pi_theta_old(a) - log pi_omega_old(a)) matter
numerically. (1) Its theta_old half, differentiated through a only, has the gradient of
+beta * entropy (the score term has mean zero), so the agent's net entropy weight is
alpha - beta: beta starts small (Config.init_beta) and alpha's tuning absorbs it. (2) Its
omega_old half grows as (u - mu_omega)^2 / (2 sigma_omega^2) without bound in the pre-tanh
action u; both densities are therefore compared at u clipped to [-U_MAX, U_MAX]
(networks.at_action), past which the env's float32 action cannot change, and the log-std
floor is -5. Without these, SAAC-MSD diverged within 1000 updates (docs/benchmarks.md).

Config knobs of the repulsion (issue 12, README "Variants"; their defaults are the behaviour
above): ``beta_rule`` ("paper": J(beta) = log beta (KL - A_bar); "fixed": beta = init_beta;
"author": the first author's code, ``losses.author_repulsion`` / ``losses.author_beta_loss``),
``beta_max`` (log beta clipped after each beta step), ``adv_init`` ("agent": omega starts as a
copy of theta), ``repulsion_clip`` (the U_MAX above) and ``adv_alpha`` (the adversary's
temperature, "shared" = alpha). The metrics ``saturation``, ``kl_mean_term``,
``kl_spread_term``, ``beta_kl`` and ``alpha_entropy`` show whether the repulsion acts.
"""
from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import optax
from flax import struct

from saacjax import losses, networks
from saacjax import risk as risk_lib
from saacjax.config import Config
from saacjax.replay import Transition
from saacjax.state import opt_step

sg = jax.lax.stop_gradient
Params = Any


@struct.dataclass
class LearnerState:
    actor: Params
    actor_opt: Any
    critic: Params
    critic_target: Params
    critic_opt: Any
    log_alpha: jax.Array
    alpha_opt: Any
    updates: jax.Array  # int32 gradient steps taken
    adv_actor: Params = None
    adv_actor_opt: Any = None
    log_beta: jax.Array | None = None
    beta_opt: Any = None
    cost_critic: Params = None
    cost_critic_target: Params = None
    cost_critic_opt: Any = None


class Learner:
    """Static pieces (networks, optimisers, sizes) and pure functions over ``LearnerState``."""

    def __init__(self, cfg: Config, obs_size: int, action_size: int):
        self.cfg = cfg
        self.spec = cfg.spec
        self.obs_size = obs_size
        self.action_size = action_size
        self.quantile = self.spec.critic == "quantile"
        self.actor_net = networks.Actor(cfg.hidden, action_size)
        self.critic_net = networks.Critic(cfg.critic_widths, cfg.critics,
                                          cfg.n_quantiles if self.quantile else 1)
        self.cost_net = (networks.Critic(cfg.critic_widths, 2, 1) if self.spec.risk == "cons"
                         else None)
        self.target_entropy = (float(cfg.target_entropy) if cfg.target_entropy is not None
                               else -float(action_size))
        self.target_kl = float(cfg.target_kl) if cfg.target_kl is not None else float(action_size)
        self.actor_tx = optax.adam(cfg.actor_lr)
        self.critic_tx = optax.adam(cfg.critic_lr)
        self.alpha_tx = optax.adam(cfg.alpha_lr)
        self.beta_tx = optax.adam(cfg.beta_lr)

    # ------------------------------------------------------------------ init
    def init(self, key) -> LearnerState:
        k_actor, k_critic, k_adv, k_cost = jax.random.split(key, 4)
        obs = jnp.zeros((1, self.obs_size))
        act = jnp.zeros((1, self.action_size))
        actor = self.actor_net.init(k_actor, obs)
        critic = self.critic_net.init(k_critic, obs, act)
        log_alpha = jnp.log(jnp.float32(self.cfg.init_alpha))
        state = dict(
            actor=actor, actor_opt=self.actor_tx.init(actor),
            critic=critic, critic_target=critic, critic_opt=self.critic_tx.init(critic),
            log_alpha=log_alpha, alpha_opt=self.alpha_tx.init(log_alpha),
            updates=jnp.int32(0))
        if self.spec.adversarial:
            if self.cfg.adv_init == "agent":  # omega = theta: the first KL is 0
                adv = jax.tree.map(jnp.copy, actor)
            else:
                adv = self.actor_net.init(k_adv, obs)
            log_beta = jnp.log(jnp.float32(self.cfg.init_beta))
            state.update(adv_actor=adv, adv_actor_opt=self.actor_tx.init(adv),
                         log_beta=log_beta, beta_opt=self.beta_tx.init(log_beta))
        if self.cost_net is not None:
            cost = self.cost_net.init(k_cost, obs, act)
            state.update(cost_critic=cost, cost_critic_target=cost,
                         cost_critic_opt=self.critic_tx.init(cost))
        return LearnerState(**state)

    # ------------------------------------------------------------------ acting
    def dist_params(self, actor_params, obs):
        return self.actor_net.apply(actor_params, obs)

    def sample_action(self, actor_params, obs, key):
        """a ~ pi(.|s) in [-1, 1]^A;  obs [..., O] -> [..., A]."""
        mean, log_std = self.dist_params(actor_params, obs)
        return networks.sample(mean, log_std, key)[1]

    def mode_action(self, actor_params, obs):
        mean, _ = self.dist_params(actor_params, obs)
        return networks.deterministic_action(mean)

    # ------------------------------------------------------------------ critics
    def value(self, critic_params, obs, act):
        """The agent's Q_phi(s,a) [B]: min over twin heads, or mean of all quantile atoms."""
        out = self.critic_net.apply(critic_params, obs, act)  # [C, B, n_out]
        if self.quantile:
            return out.mean(axis=(0, 2))
        return out[..., 0].min(axis=0)

    def atoms(self, critic_params, obs, act):
        """Quantile critics' atoms per example: [B, C, N]."""
        return jnp.swapaxes(self.critic_net.apply(critic_params, obs, act), 0, 1)

    def risk(self, state: LearnerState, obs, act, critic_params=None):
        """The adversary's risk critic Q_psi(s,a) [B] (higher = riskier)."""
        critic_params = state.critic if critic_params is None else critic_params
        if self.spec.risk in risk_lib.RISK_HEADS:
            return risk_lib.RISK_HEADS[self.spec.risk](self, state, obs, act, critic_params)
        raise ValueError(f"variant {self.spec.name} has no risk critic")

    def _critic_loss(self, critic_params, state, batch: Transition, discount, next_act,
                     next_logp, alpha):
        obs, act = batch.obs, batch.action
        if self.quantile:
            next_atoms = self.atoms(state.critic_target, batch.next_obs, next_act)  # [B, C, N]
            kept = jax.vmap(losses.truncated_atoms, in_axes=(0, None))(next_atoms, self.cfg.drop)
            target = losses.soft_bellman_target(batch.reward[:, None], discount[:, None], kept,
                                                next_logp[:, None], alpha)  # [B, M]
            pred = self.atoms(critic_params, obs, act)  # [B, C, N]
            per = jax.vmap(jax.vmap(losses.quantile_huber_loss, in_axes=(0, None)))(pred, target)
            loss = per.mean()
            q_data = pred.mean(axis=(1, 2))
        else:
            loss, (q, target) = self.twin_soft_bellman(
                self.critic_net, critic_params, state.critic_target, batch, batch.reward,
                discount, next_act, next_logp, alpha)
            q_data = q.min(axis=0)
        return loss, (q_data, target)

    @staticmethod
    def twin_soft_bellman(net, params, target_params, batch: Transition, reward, discount,
                          next_act, next_logp, temperature):
        """The one soft-Bellman block of the twin critics (the agent's, and Cons' cost critic).

        y = reward + discount (min_h Q_target,h(s', a') - temperature log pi(a'|s')), the loss
        the batch mean of sum_h 1/2 (Q_h(s, a) - y)^2 with y held fixed.
        Returns (loss, (Q [2, B], y [B])).
        """
        next_q = net.apply(target_params, batch.next_obs, next_act)[..., 0].min(axis=0)
        target = losses.soft_bellman_target(reward, discount, next_q, next_logp, temperature)
        q = net.apply(params, batch.obs, batch.action)[..., 0]  # [2, B]
        loss = jax.vmap(losses.twin_q_loss, in_axes=(1, 0))(q, target).mean()
        return loss, (q, target)

    # ------------------------------------------------------------------ the step
    def update(self, state: LearnerState, batch: Transition, key):
        """One gradient step on a batch (leaves [B, ...]). Returns (new state, metrics)."""
        cfg = self.cfg
        k_next, k_pi, k_adv_next, k_adv = jax.random.split(key, 4)
        discount = cfg.gamma * (1.0 - batch.terminal.astype(jnp.float32))
        alpha = jnp.exp(sg(state.log_alpha))
        metrics = {}

        # The agent's reparameterisation noise at s, shared by the KL estimate and its actor.
        mean_s, log_std_s = self.dist_params(state.actor, batch.obs)
        eps = jax.random.normal(k_pi, mean_s.shape)

        adv_own_logp = None
        if self.spec.adversarial:
            state, adv_metrics, adv_own_logp = self._adversary_step(
                state, batch, discount, alpha, eps, k_adv_next, k_adv)
            metrics.update(adv_metrics)

        # ---- agent critic
        next_mean, next_log_std = self.dist_params(state.actor, batch.next_obs)
        _, next_act, next_logp = networks.sample(next_mean, next_log_std, k_next)
        (critic_loss, (q_data, _)), grads = jax.value_and_grad(self._critic_loss, has_aux=True)(
            state.critic, state, batch, discount, sg(next_act), sg(next_logp), alpha)
        critic, critic_opt = opt_step(self.critic_tx, grads, state.critic_opt, state.critic)

        # ---- agent actor (SAAC: with the repulsion from the adversary)
        beta = jnp.exp(sg(state.log_beta)) if self.spec.adversarial else 0.0
        old_actor = sg(state.actor)
        old_adv = sg(state.adv_actor) if self.spec.adversarial else None

        (actor_loss, (logp, q_pi, rep)), grads = jax.value_and_grad(
            self.agent_actor_loss, has_aux=True)(state.actor, critic, old_actor, old_adv,
                                                 batch.obs, eps, alpha, beta, adv_own_logp)
        actor, actor_opt = opt_step(self.actor_tx, grads, state.actor_opt, state.actor)

        # ---- alpha
        alpha_loss, g = jax.value_and_grad(
            lambda la: jax.vmap(losses.temperature_loss, in_axes=(None, 0, None))(
                la, logp, self.target_entropy).mean())(state.log_alpha)
        log_alpha, alpha_opt = opt_step(self.alpha_tx, g, state.alpha_opt, state.log_alpha)

        # ---- agent targets
        critic_target = optax.incremental_update(critic, state.critic_target, cfg.tau)

        state = state.replace(actor=actor, actor_opt=actor_opt, critic=critic,
                              critic_target=critic_target, critic_opt=critic_opt,
                              log_alpha=log_alpha, alpha_opt=alpha_opt,
                              updates=state.updates + 1)
        entropy = -logp.mean()
        metrics.update(critic_loss=critic_loss, actor_loss=actor_loss, alpha_loss=alpha_loss,
                       alpha=alpha, entropy=entropy, q_data=q_data.mean(),
                       q_pi=q_pi.mean())
        if self.spec.adversarial:
            metrics["repulsion"] = (beta * rep).mean()
            # The repulsion's weight beside the entropy's: beta x KL against alpha x entropy.
            metrics["beta_kl"] = beta * metrics["kl"]
            metrics["alpha_entropy"] = alpha * entropy
        return state, metrics

    def agent_actor_loss(self, actor_params, critic_params, old_actor, old_adv, obs, eps,
                         alpha, beta, adv_own_logp=None):
        """J(pi_theta) on a batch: mean of alpha log pi - Q_phi - beta * repulsion.

        a = tanh(mean + std * eps) is the reparameterised action of ``actor_params``;
        ``old_actor`` / ``old_adv`` (theta_old, omega_old: fixed parameters) give the two
        densities of the repulsion at that same action, compared at u clipped to
        ``Config.repulsion_clip``; ``old_adv=None`` is plain SAC. With
        ``beta_rule="author"`` the repulsion is ``losses.author_repulsion`` instead, with
        ``adv_own_logp`` [B] the adversary's log-probability of its own samples.
        Returns (loss, (log pi [B], Q [B], repulsion [B])).
        """
        mean, log_std = self.dist_params(actor_params, obs)
        u = mean + jnp.exp(log_std) * eps
        logp = networks.log_prob_at(mean, log_std, u)
        q = self.value(critic_params, obs, jnp.tanh(u))
        if old_adv is not None and risk_lib.BETA_RULES[self.cfg.beta_rule].repulsion == "author":
            if adv_own_logp is None:
                raise ValueError("beta_rule='author' needs the adversary's own log-probabilities")
            rep = losses.author_repulsion(logp, adv_own_logp)
        elif old_adv is not None:
            at = networks.at_action(u, self.cfg.repulsion_clip)
            rep = losses.repulsion(networks.log_prob_at(*self.dist_params(old_actor, obs), at),
                                   networks.log_prob_at(*self.dist_params(old_adv, obs), at))
        else:
            rep = jnp.zeros_like(logp)
        loss = jax.vmap(losses.actor_loss, in_axes=(None, 0, 0, None, 0))(
            alpha, logp, q, beta, rep).mean()
        return loss, (logp, q, rep)

    def _adversary_step(self, state, batch, discount, alpha, eps, k_next, k_adv):
        """Cost critic (Cons), adversary actor, beta, cost targets.

        Returns (state, metrics, adv_own_logp): the last is the adversary's log-probability
        of its own samples [B] for ``beta_rule="author"``'s repulsion, else None.
        """
        cfg = self.cfg
        metrics = {}
        # The adversary's entropy temperature: the agent's alpha, or fixed (Config.adv_alpha).
        adv_temp = alpha if cfg.adv_alpha == "shared" else jnp.float32(cfg.adv_alpha)
        # ---- adversary critic (Cons only: a twin soft critic on the constraint cost r_c)
        if self.cost_net is not None:
            m, ls = self.dist_params(state.adv_actor, batch.next_obs)
            _, next_act, next_logp = networks.sample(m, ls, k_next)
            (cost_loss, (cq, _)), g = jax.value_and_grad(self.twin_soft_bellman, argnums=1,
                                                         has_aux=True)(
                self.cost_net, state.cost_critic, state.cost_critic_target, batch, batch.cost,
                discount, next_act, next_logp, adv_temp)
            cost, opt = opt_step(self.critic_tx, g, state.cost_critic_opt, state.cost_critic)
            state = state.replace(cost_critic=cost, cost_critic_opt=opt)
            metrics.update(cost_critic_loss=cost_loss, cost_q=cq.min(axis=0).mean())

        # ---- adversary actor: maximise Q_psi with the (shared or fixed) entropy temperature
        def adv_loss_fn(p):
            m, ls = self.dist_params(p, batch.obs)
            _, act, logp = networks.sample(m, ls, k_adv)
            risk = self.risk(state, batch.obs, act)
            return (adv_temp * logp - risk).mean(), (risk, logp)

        (adv_loss, (risk_adv, adv_logp)), g = jax.value_and_grad(adv_loss_fn, has_aux=True)(
            state.adv_actor)
        adv_actor, opt = opt_step(self.actor_tx, g, state.adv_actor_opt, state.adv_actor)
        state = state.replace(adv_actor=adv_actor, adv_actor_opt=opt)

        # ---- beta (Config.beta_rule); KL(pi_theta || pi_omega) estimated at the agent's own
        # samples (its reparameterised sample of this step, u_raw, clipped for the comparison)
        mean, log_std = self.dist_params(state.actor, batch.obs)
        u_raw = sg(mean + jnp.exp(log_std) * eps)
        u = networks.at_action(u_raw, cfg.repulsion_clip)
        logp_agent = networks.log_prob_at(mean, log_std, u)
        adv_mean, adv_log_std = self.dist_params(adv_actor, batch.obs)
        logp_adv = networks.log_prob_at(adv_mean, adv_log_std, u)
        kl = sg(logp_agent - logp_adv).mean()
        rule = risk_lib.BETA_RULES[cfg.beta_rule]
        stats, adv_own_logp = {"kl": kl}, None
        if rule.own_samples:
            # Both policies' log-probabilities of their own samples (omega after its step).
            eps_w = jax.random.normal(jax.random.fold_in(k_adv, 1), adv_mean.shape)
            u_w = sg(adv_mean + jnp.exp(adv_log_std) * eps_w)
            adv_own_logp = sg(networks.log_prob_at(adv_mean, adv_log_std, u_w))
            agent_own_logp = sg(networks.log_prob_at(mean, log_std, u_raw))
            stats.update(agent_own_logp=agent_own_logp.mean(), adv_own_logp=adv_own_logp.mean())
        if rule.loss is None:  # a fixed beta (= init_beta)
            beta_loss = jnp.zeros_like(state.log_beta)
        else:
            beta_loss, g = jax.value_and_grad(rule.loss)(state.log_beta, stats, self.target_kl)
            log_beta, opt = opt_step(self.beta_tx, g, state.beta_opt, state.log_beta)
            log_beta = losses.clip_log_beta(log_beta, cfg.beta_max)
            state = state.replace(log_beta=log_beta, beta_opt=opt)

        # ---- adversary targets
        if self.cost_net is not None:
            state = state.replace(cost_critic_target=optax.incremental_update(
                state.cost_critic, state.cost_critic_target, cfg.tau))

        # Is the adversary riskier than the agent? Q_psi at both policies' actions, same psi.
        risk_agent = self.risk(state, batch.obs, jnp.tanh(u))
        # Does the repulsion act? The closed-form KL of the two pre-tanh Gaussians, split into
        # its mean-difference and spread terms, the agent's saturated dimensions (|u| > 3)
        # and those past the clip at which the repulsion and the KL estimate compare the
        # densities (there the estimate can go far below the KL: tests/test_losses.py).
        kl_mean, kl_spread = losses.gaussian_kl_terms(sg(mean), sg(log_std), sg(adv_mean),
                                                      sg(adv_log_std))
        metrics.update(adv_actor_loss=adv_loss, beta=jnp.exp(state.log_beta), beta_loss=beta_loss,
                       kl=kl, risk_adv=risk_adv.mean(), risk_agent=risk_agent.mean(),
                       adv_entropy=-adv_logp.mean(), kl_mean_term=kl_mean.mean(),
                       kl_spread_term=kl_spread.mean(), saturation=losses.saturation(u_raw),
                       past_clip=losses.saturation(u_raw, cfg.repulsion_clip))
        return state, metrics, adv_own_logp

"""Every loss and risk head against numbers computed by hand on tiny fixed inputs."""
import math

import jax
import jax.numpy as jnp
import numpy as np
import optax
import pytest

from saacjax import Config, losses, networks
from saacjax.learner import Learner
from saacjax.replay import Transition


def test_soft_bellman_target_by_hand():
    # 1 + 0.99 * (2 - 0.2 * (-0.5)) = 1 + 0.99 * 2.1
    y = losses.soft_bellman_target(1.0, 0.99, 2.0, -0.5, 0.2)
    assert float(y) == pytest.approx(3.079, abs=1e-6)
    # terminal: discount 0 -> the reward alone
    assert float(losses.soft_bellman_target(1.0, 0.0, 2.0, -0.5, 0.2)) == 1.0


def test_twin_q_loss_by_hand_and_no_gradient_into_target():
    q = jnp.array([1.0, 3.0])
    assert float(losses.twin_q_loss(q, 2.0)) == pytest.approx(1.0)  # 0.5 * (1 + 1)
    g = jax.grad(lambda y: losses.twin_q_loss(q, y))(2.0)
    assert float(g) == 0.0


def test_tqc_truncation_pools_sorts_and_drops_top_per_critic():
    atoms = jnp.array([[1.0, 5.0, 3.0], [4.0, 2.0, 6.0]])  # 2 critics x 3 quantiles
    np.testing.assert_array_equal(losses.truncated_atoms(atoms, 1), [1, 2, 3, 4])
    np.testing.assert_array_equal(losses.truncated_atoms(atoms, 0), [1, 2, 3, 4, 5, 6])
    # TQC defaults: 5 x 25 atoms, drop 2 per critic -> 115 kept; TQC-CVaR drops 4 -> 105
    big = jnp.arange(125.0)[::-1].reshape(5, 25)
    assert losses.truncated_atoms(big, 2).shape == (115,)
    assert float(losses.truncated_atoms(big, 4).max()) == 104.0


def test_quantile_huber_loss_by_hand():
    # N = 2 quantiles at tau = 0.25, 0.75; one target atom 0.5.
    # u = (0.5, -0.5): Huber = 0.125 each; weights |0.25 - 0| and |0.75 - 1| = 0.25.
    loss = losses.quantile_huber_loss(jnp.array([0.0, 1.0]), jnp.array([0.5]))
    assert float(loss) == pytest.approx(0.25 * 0.125, abs=1e-7)
    # Beyond kappa the loss is linear: u = 3, tau = 0.5: 0.5 * (3 - 0.5)
    loss = losses.quantile_huber_loss(jnp.array([0.0]), jnp.array([3.0]))
    assert float(loss) == pytest.approx(1.25, abs=1e-6)
    # The quantile critic's minimiser is the target distribution's quantiles.
    target = jnp.arange(100.0)
    g = jax.grad(losses.quantile_huber_loss)
    below, above = g(jnp.array([22.0, 72.0]), target), g(jnp.array([27.0, 77.0]), target)
    assert np.all(below < 0) and np.all(above > 0)  # descent moves both onto 24.5 / 74.5


def test_actor_loss_and_repulsion_by_hand():
    # 0.2 * (-1) - 3 - 0.5 * 2 = -4.2
    assert float(losses.actor_loss(0.2, -1.0, 3.0, 0.5, 2.0)) == pytest.approx(-4.2)
    assert float(losses.repulsion(-1.0, -4.0)) == 3.0
    # SAC: no beta
    assert float(losses.actor_loss(0.2, -1.0, 3.0)) == pytest.approx(-3.2)


def _sgd_step(loss_fn, x, lr=0.1):
    return x - lr * jax.grad(loss_fn)(x)


def test_temperature_loss_direction():
    # entropy 1 (log pi = -1) above the target -3: alpha must fall
    la = jnp.float32(0.0)
    assert float(_sgd_step(lambda a: losses.temperature_loss(a, -1.0, -3.0), la)) < 0.0
    # entropy -5 below the target -3: alpha must rise
    assert float(_sgd_step(lambda a: losses.temperature_loss(a, 5.0, -3.0), la)) > 0.0
    assert float(jax.grad(losses.temperature_loss)(la, -1.0, -3.0)) == pytest.approx(4.0)


def test_beta_rises_below_target_kl_and_falls_above():
    lb = jnp.float32(0.0)
    up = _sgd_step(lambda b: losses.beta_loss(b, 1.0, 2.0), lb)  # KL 1 < target 2
    down = _sgd_step(lambda b: losses.beta_loss(b, 3.0, 2.0), lb)  # KL 3 > target 2
    assert float(up) == pytest.approx(0.1) and float(down) == pytest.approx(-0.1)
    # with Adam, as in training: the sign carries over
    tx = optax.adam(3e-4)
    g = jax.grad(losses.beta_loss)(lb, 1.0, 2.0)
    upd, _ = tx.update(g, tx.init(lb), lb)
    assert float(optax.apply_updates(lb, upd)) > 0.0


def test_msd_head_by_hand():
    q = jnp.array([1.0, 2.0, 3.0, 4.0])
    std = math.sqrt(1.25)  # population std over the batch
    np.testing.assert_allclose(losses.msd_risk(q, -1.0), -(q - std), rtol=1e-6)
    # A riskier batch (same mean, wider spread) scores higher for the adversary.
    wide = jnp.array([-2.0, 2.0, 3.0, 7.0])
    assert float(losses.msd_risk(wide, -1.0).mean()) > float(losses.msd_risk(q, -1.0).mean())


def test_cvar_head_by_hand():
    atoms = jax.random.permutation(jax.random.PRNGKey(0), jnp.arange(50.0))
    # 50 atoms, lambda 0.25: midpoints (2i+1)/100 < 0.25 for i = 0..11 -> mean of 0..11
    assert float(losses.cvar(atoms, 0.25)) == pytest.approx(5.5)
    # 8 atoms: midpoints 1/16, 3/16 < 0.25 -> the two lowest
    assert float(losses.cvar(jnp.array([7.0, 3.0, 1.0, 9.0, 0.0, 2.0, 8.0, 4.0]), 0.25)) == 0.5
    # the risk head pools over critics and flips the sign
    pooled = atoms.reshape(2, 25)
    assert float(losses.cvar_risk(pooled, 0.25)) == pytest.approx(-5.5)


def test_repulsion_gradient_closed_form_and_finite_differences():
    """d/dmu of -beta * (log pi_theta_old(u) - log pi_omega(u)) at u = mu + sigma * eps.

    The tanh Jacobian cancels between the two densities, so per dimension the gradient is
    -beta * [-(u - mu)/sigma^2 + (u - mu_w)/sigma_w^2] = -beta * [-eps/sigma + (u - mu_w)/sigma_w^2].
    """
    mu, ls = jnp.array([0.3, -0.2]), jnp.array([-0.5, 0.1])
    mu_w, ls_w = jnp.array([-0.4, 0.6]), jnp.array([0.2, -0.3])
    eps, beta = jnp.array([0.7, -1.1]), 0.8

    def f(m):
        u = m + jnp.exp(ls) * eps
        rep = losses.repulsion(networks.log_prob_at(jax.lax.stop_gradient(m), ls, u),
                               networks.log_prob_at(mu_w, ls_w, u))
        return -beta * rep

    g = jax.grad(f)(mu)
    u = mu + jnp.exp(ls) * eps
    closed = -beta * (-eps / jnp.exp(ls) + (u - mu_w) / jnp.exp(2 * ls_w))
    np.testing.assert_allclose(g, closed, rtol=1e-5)
    # finite differences of the same function with theta_old held at mu
    def f_fixed(m):
        u = m + jnp.exp(ls) * eps
        return -beta * losses.repulsion(networks.log_prob_at(mu, ls, u),
                                        networks.log_prob_at(mu_w, ls_w, u))
    h = 1e-3
    fd = np.array([(f_fixed(mu.at[i].add(h)) - f_fixed(mu.at[i].add(-h))) / (2 * h)
                   for i in range(2)])
    np.testing.assert_allclose(g, fd, rtol=2e-2)
    # the adversary's density contributes: its part alone is non-zero
    g_adv = jax.grad(lambda m: beta * networks.log_prob_at(
        mu_w, ls_w, m + jnp.exp(ls) * eps))(mu)
    assert np.all(np.abs(g_adv) > 1e-2)


def test_repulsion_is_compared_at_the_clipped_action_and_stops_there():
    """Past U_MAX the action tanh(u) is within 1.01e-6 of +-1: the densities are
    compared at the clipped point, so pushing u further gains nothing and has no gradient."""
    assert float(jnp.tanh(networks.U_MAX)) < 1.0
    assert 1.0 - math.tanh(networks.U_MAX) < 1.01e-6
    mu_w, ls_w = jnp.zeros(2), jnp.full(2, networks.LOG_STD_MIN)

    def rep(u):
        at = networks.at_action(u)
        return losses.repulsion(networks.log_prob_at(jnp.zeros(2), jnp.zeros(2), at),
                                networks.log_prob_at(mu_w, ls_w, at))

    far, farther = jnp.array([9.0, -30.0]), jnp.array([900.0, -3000.0])
    assert float(rep(far)) == pytest.approx(float(rep(farther)))
    np.testing.assert_array_equal(jax.grad(rep)(far), [0.0, 0.0])
    # inside the range the gradient is the unclipped one (closed form as above, beta = -1)
    u = jnp.array([0.5, -1.0])
    closed = -u + u / jnp.exp(2 * ls_w)
    np.testing.assert_allclose(jax.grad(rep)(u), closed, rtol=1e-5)
    # the bound: per dimension at most (U_MAX^2 / 2) (1 / sigma_w^2 - 1) + log(1 / sigma_w)
    bound = 2 * (networks.U_MAX ** 2 / 2 * (math.exp(-2 * networks.LOG_STD_MIN) - 1)
                 - networks.LOG_STD_MIN)
    assert float(rep(farther)) == pytest.approx(bound, rel=1e-4)  # float32 sums


def test_saac_update_keeps_the_agent_entropy_and_kl_bounded():
    """600 SAAC-MSD steps on one fixed batch (tiny nets, 3-dim actions, default config).

    Before the clipped comparison, the log-std floor of -5 and init_beta 0.01, this run had
    agent entropy -574 and KL 5e4 at step 600 (and -3084 / 2.9e6 at 900): the agent pushed
    its pre-tanh action away from a near-deterministic adversary without bound. Target
    entropy here is -3."""
    obs_size, a, b = 8, 3, 64
    cfg = Config(variant="saac-msd", batch_size=b, hidden=(32, 32))
    learner = Learner(cfg, obs_size, a)
    k = jax.random.PRNGKey(1)
    obs = jax.random.normal(k, (b, obs_size))
    batch = Transition(obs=obs, action=jnp.tanh(jax.random.normal(k, (b, a))),
                       reward=obs[:, 0], cost=jnp.zeros(b), constraints=jnp.ones((b, 1), bool),
                       next_obs=jax.random.normal(jax.random.PRNGKey(2), (b, obs_size)),
                       terminal=jnp.zeros(b, bool), truncated=jnp.zeros(b, bool))

    def body(st, key):
        st, m = learner.update(st, batch, key)
        return st, (m["entropy"], m["kl"])

    _, (ent, kl) = jax.jit(lambda st: jax.lax.scan(
        body, st, jax.random.split(jax.random.PRNGKey(3), 600)))(
        learner.init(jax.random.PRNGKey(0)))
    assert np.all(np.isfinite(ent)) and np.all(np.isfinite(kl))
    assert float(ent.min()) > -5 * a
    assert float(kl.max()) < 100.0


@pytest.fixture(scope="module")
def tiny():
    cfg = Config(variant="saac-msd", hidden=(8,), batch_size=4)
    learner = Learner(cfg, obs_size=3, action_size=2)
    return cfg, learner, learner.init(jax.random.PRNGKey(0))


def test_agent_actor_gradient_flows_through_the_adversary_density(tiny):
    cfg, learner, st = tiny
    obs = jax.random.normal(jax.random.PRNGKey(1), (4, 3))
    eps = jax.random.normal(jax.random.PRNGKey(2), (4, 2))

    def loss(actor, adv, beta):
        return learner.agent_actor_loss(actor, st.critic, actor, adv, obs, eps, 0.2, beta)[0]

    g1 = jax.grad(loss)(st.actor, st.adv_actor, 1.0)
    other_adv = learner.actor_net.init(jax.random.PRNGKey(9), obs)
    g2 = jax.grad(loss)(st.actor, other_adv, 1.0)
    g0 = jax.grad(loss)(st.actor, st.adv_actor, 0.0)
    diff = jax.tree.map(lambda a, b: float(jnp.abs(a - b).max()), g1, g2)
    assert max(jax.tree.leaves(diff)) > 1e-4  # a different adversary -> a different gradient
    diff0 = jax.tree.map(lambda a, b: float(jnp.abs(a - b).max()), g1, g0)
    assert max(jax.tree.leaves(diff0)) > 1e-4  # the repulsion term contributes
    # the full actor gradient matches finite differences along a random direction
    leaves, tdef = jax.tree.flatten(st.actor)
    dirs = [jax.random.normal(jax.random.PRNGKey(10 + i), x.shape) for i, x in enumerate(leaves)]
    direction = jax.tree.unflatten(tdef, dirs)

    def along(t):
        p = jax.tree.map(lambda x, d: x + t * d, st.actor, direction)
        # theta_old stays at the current parameters, as in the training step
        return learner.agent_actor_loss(p, st.critic, st.actor, st.adv_actor, obs, eps, 0.2,
                                        1.0)[0]

    h = 1e-2
    fd = (along(h) - along(-h)) / (2 * h)
    an = sum(float(jnp.vdot(a, d)) for a, d in zip(jax.tree.leaves(g1), dirs))
    assert an == pytest.approx(float(fd), rel=2e-2, abs=1e-3)


@pytest.mark.parametrize("variant", ["sac", "tqc"])
def test_bootstrapping_truncated_uses_final_obs_terminal_does_not(variant):
    cfg = Config(variant=variant, hidden=(8,), batch_size=2)
    learner = Learner(cfg, obs_size=3, action_size=2)
    st = learner.init(jax.random.PRNGKey(0))
    final_obs = jnp.array([[0.5, -1.0, 2.0], [0.5, -1.0, 2.0]])
    batch = Transition(obs=jnp.zeros((2, 3)), action=jnp.zeros((2, 2)),
                       reward=jnp.array([1.0, 1.0]), cost=jnp.zeros(2),
                       constraints=jnp.ones((2, 1), bool), next_obs=final_obs,
                       terminal=jnp.array([False, True]), truncated=jnp.array([True, False]))
    discount = cfg.gamma * (1.0 - batch.terminal.astype(jnp.float32))
    next_act = jnp.tanh(jnp.array([[0.3, -0.2], [0.3, -0.2]]))
    next_logp = jnp.array([-1.0, -1.0])
    _, (_, target) = learner._critic_loss(st.critic, st, batch, discount, next_act, next_logp,
                                          0.1)
    target = np.asarray(target)
    if variant == "sac":
        next_q = learner.critic_net.apply(st.critic_target, final_obs, next_act)[..., 0].min(0)
        expect0 = 1.0 + cfg.gamma * (float(next_q[0]) + 0.1)
        assert target[0] == pytest.approx(expect0, rel=1e-5)
        assert target[1] == pytest.approx(1.0)  # terminal: reward only
    else:
        atoms = learner.atoms(st.critic_target, final_obs, next_act)[0]
        kept = np.sort(np.asarray(atoms).reshape(-1))[: cfg.critics * (cfg.n_quantiles - cfg.drop)]
        np.testing.assert_allclose(target[0], 1.0 + cfg.gamma * (kept + 0.1), rtol=1e-5)
        np.testing.assert_allclose(target[1], 1.0)
    # a different final observation changes the truncated target only
    batch2 = batch._replace(next_obs=final_obs + 1.0)
    _, (_, target2) = learner._critic_loss(st.critic, st, batch2, discount, next_act,
                                           next_logp, 0.1)
    assert not np.allclose(np.asarray(target2)[0], target[0])
    np.testing.assert_allclose(np.asarray(target2)[1], target[1])


# ----------------------------------------------------------------------------- issue 12
def _fixed_batch(obs_size, a, b):
    k = jax.random.PRNGKey(1)
    obs = jax.random.normal(k, (b, obs_size))
    return Transition(obs=obs, action=jnp.tanh(jax.random.normal(k, (b, a))),
                      reward=obs[:, 0], cost=(obs[:, 1] > 0).astype(jnp.float32),
                      constraints=jnp.ones((b, 1), bool),
                      next_obs=jax.random.normal(jax.random.PRNGKey(2), (b, obs_size)),
                      terminal=jnp.zeros(b, bool), truncated=jnp.zeros(b, bool))


def test_gaussian_kl_terms_by_hand():
    # p: mu (1, 0), std (1, 2); q: mu (0, 0), std (1, 1).
    # mean term: 1^2 / 2 + 0 = 0.5; spread: dim 0: 0 + 1/2 - 1/2 = 0, dim 1: log(1/2) + 4/2 - 1/2
    mean_term, spread_term = losses.gaussian_kl_terms(
        jnp.array([1.0, 0.0]), jnp.array([0.0, math.log(2.0)]), jnp.zeros(2), jnp.zeros(2))
    assert float(mean_term) == pytest.approx(0.5)
    assert float(spread_term) == pytest.approx(1.5 - math.log(2.0), rel=1e-6)
    # q's std scales the mean term: (1 - 0)^2 / (2 * 0.5^2) = 2, and the sum is the KL
    mu_p, ls_p = jnp.array([[0.3, -0.2]]), jnp.array([[-0.5, 0.1]])
    mu_q, ls_q = jnp.array([[-0.4, 0.6]]), jnp.array([[0.2, -0.3]])
    m, s = losses.gaussian_kl_terms(mu_p, ls_p, mu_q, ls_q)
    assert m.shape == (1,)
    import distrax
    ref = distrax.MultivariateNormalDiag(mu_p, jnp.exp(ls_p)).kl_divergence(
        distrax.MultivariateNormalDiag(mu_q, jnp.exp(ls_q)))
    np.testing.assert_allclose(m + s, ref, rtol=1e-5)
    assert float(losses.gaussian_kl_terms(jnp.ones(1), jnp.zeros(1), jnp.zeros(1),
                                          jnp.full(1, math.log(0.5)))[0]) == pytest.approx(2.0)


def test_kl_estimate_at_a_clipped_sample_is_negative_where_the_agent_is_past_the_clip():
    """The learner estimates KL(pi_theta || pi_omega) for beta's rule as the mean of
    log pi_theta(u) - log pi_omega(u) at the agent's sample u clipped to +-repulsion_clip
    (``networks.at_action``, ``networks.log_prob_at``: saacjax/learner.py). Where the agent's
    pre-tanh mean is past the clip, every sample is clipped, the agent's own density there is
    far out in its tail, and the estimate is large and negative while the KL is positive: one
    way for the estimate's seed mean to go negative, as in Table 3's SAAC-MSD (docs/results.md),
    though its logs cannot show that this is what happened there. By hand, one dimension, the
    agent N(10, 0.1), the adversary N(7, 1): at u = 7.25 the log-ratio is -ln 0.1 -
    (2.75 / 0.1)^2 / 2 + 0.25^2 / 2 = -375.79 (the tanh Jacobian cancels), where the KL is
    ln 10 + (0.01 + 9) / 2 - 1/2 = 6.31, which the unclipped samples estimate; with the
    adversary at N(-30, 1), whose density at the clip is the lower, it is +317.96."""
    mean, log_std = jnp.array([10.0]), jnp.log(jnp.array([0.1]))
    adv_mean, adv_log_std = jnp.array([7.0]), jnp.zeros(1)
    u_raw = mean + jnp.exp(log_std) * jax.random.normal(jax.random.PRNGKey(0), (20_000, 1))
    assert float(u_raw.min()) > networks.U_MAX == 7.25  # every sample past the clip
    ratio = lambda u, adv=adv_mean: (networks.log_prob_at(mean, log_std, u)
                                     - networks.log_prob_at(adv, adv_log_std, u))
    at_clip = networks.at_action(u_raw, networks.U_MAX)
    clipped = ratio(at_clip)
    hand = -math.log(0.1) - (2.75 / 0.1) ** 2 / 2 + 0.25 ** 2 / 2
    np.testing.assert_allclose(np.asarray(clipped), hand, rtol=1e-4)
    assert round(hand, 2) == -375.79
    kl = sum(float(x) for x in losses.gaussian_kl_terms(mean, log_std, adv_mean, adv_log_std))
    assert kl == pytest.approx(math.log(10) + (0.01 + 9) / 2 - 0.5, rel=1e-5)
    assert float(ratio(u_raw).mean()) == pytest.approx(kl, abs=0.05)  # unbiased without the clip
    # negative only where the adversary's density at the clip is the higher: at N(-30, 1) the
    # clipped estimate is -ln 0.1 - 27.5^2 / 2 + 37.25^2 / 2 = +317.96
    np.testing.assert_allclose(np.asarray(ratio(at_clip, jnp.array([-30.0]))),
                               -math.log(0.1) - 27.5 ** 2 / 2 + 37.25 ** 2 / 2, rtol=1e-4)


def test_saturation_by_hand():
    # |u| > 3: -3.5 and 10 of 4 dimensions (3.0 itself is not saturated)
    u = jnp.array([[0.5, -3.5], [3.0, 10.0]])
    assert float(losses.saturation(u)) == 0.5
    assert float(losses.saturation(jnp.zeros((4, 6)))) == 0.0


def test_beta_max_clips_log_beta_by_hand():
    lb = jnp.log(jnp.float32(0.5))
    assert float(jnp.exp(losses.clip_log_beta(lb, 0.1))) == pytest.approx(0.1, rel=1e-6)
    assert float(losses.clip_log_beta(jnp.log(jnp.float32(0.01)), 0.1)) == pytest.approx(
        math.log(0.01), rel=1e-6)
    assert losses.clip_log_beta(lb, None) is lb


def test_at_action_takes_the_repulsion_clip():
    np.testing.assert_array_equal(networks.at_action(jnp.array([-5.0, 2.0, 4.0]), 3.0),
                                  [-3.0, 2.0, 3.0])
    assert Config().repulsion_clip == networks.U_MAX  # the default changes nothing


def test_author_repulsion_only_moves_alpha_to_alpha_minus_beta():
    # rep = log pi_theta(a) - log pi_omega(a_omega) = -1 - (-4) = 3;
    # loss = 0.2 * (-1) - 3 - 0.05 * 3 = -3.35
    def loss(logp, adv_own):
        return losses.actor_loss(0.2, logp, 3.0, 0.05, losses.author_repulsion(logp, adv_own))

    assert float(loss(-1.0, -4.0)) == pytest.approx(-3.35)
    g_logp, g_adv = jax.grad(loss, argnums=(0, 1))(-1.0, -4.0)
    assert float(g_logp) == pytest.approx(0.2 - 0.05)  # alpha - beta
    assert float(g_adv) == 0.0  # no gradient through the adversary


def test_author_beta_loss_by_hand():
    # log beta 0.5, m_t = 0, m_w = 2: J = -0.5 * e^0 * (2 - 0) = -1, dJ/dlog beta = -2
    assert float(losses.author_beta_loss(0.5, 0.0, 2.0)) == pytest.approx(-1.0)
    g = jax.grad(losses.author_beta_loss, argnums=(0, 1, 2))(0.5, 0.0, 2.0)
    assert float(g[0]) == pytest.approx(-2.0) and float(g[1]) == 0.0 and float(g[2]) == 0.0
    # the adversary's entropy (-m_w) below the agent's: beta rises; above: beta falls
    up = _sgd_step(lambda b: losses.author_beta_loss(b, -3.0, -1.0), jnp.float32(0.0))
    down = _sgd_step(lambda b: losses.author_beta_loss(b, math.log(2.0), math.log(2.0) - 1),
                     jnp.float32(0.0))
    # steps: 0.1 * e^-3 * 2 up; 0.1 * 2 * 1 down
    assert float(up) == pytest.approx(0.2 * math.exp(-3.0), rel=1e-5)
    assert float(down) == pytest.approx(-0.2, rel=1e-5)
    # equal entropies: the rule's target, no step
    assert float(jax.grad(losses.author_beta_loss)(0.3, -2.0, -2.0)) == 0.0


def _learner(**kw):
    cfg = Config(**{**dict(variant="saac-msd", hidden=(8,), batch_size=4), **kw})
    return Learner(cfg, obs_size=3, action_size=2)


def test_author_rule_actor_gradient_is_sac_at_alpha_minus_beta():
    learner = _learner(beta_rule="author")
    st = learner.init(jax.random.PRNGKey(0))
    obs = jax.random.normal(jax.random.PRNGKey(1), (4, 3))
    eps = jax.random.normal(jax.random.PRNGKey(2), (4, 2))
    own = jnp.array([-1.0, 0.5, -2.0, 3.0])

    def g(adv_own, alpha=0.2, beta=0.05, adv=st.adv_actor):
        return jax.grad(lambda p: learner.agent_actor_loss(
            p, st.critic, st.actor, adv, obs, eps, alpha, beta, adv_own)[0])(st.actor)

    base = g(own)
    other = g(own + 10.0, adv=learner.actor_net.init(jax.random.PRNGKey(9), obs))
    sac = jax.grad(lambda p: learner.agent_actor_loss(
        p, st.critic, st.actor, None, obs, eps, 0.2 - 0.05, 0.0)[0])(st.actor)
    for a, b, c in zip(jax.tree.leaves(base), jax.tree.leaves(other), jax.tree.leaves(sac)):
        np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-7)  # the adversary does not matter
        np.testing.assert_allclose(a, c, rtol=1e-5, atol=1e-6)  # SAC with alpha - beta
    with pytest.raises(ValueError, match="author"):
        learner.agent_actor_loss(st.actor, st.critic, st.actor, st.adv_actor, obs, eps, 0.2,
                                 0.05)


def test_repulsion_clip_sets_where_the_densities_are_compared():
    learner = _learner(repulsion_clip=0.25)
    st = learner.init(jax.random.PRNGKey(0))
    obs = jax.random.normal(jax.random.PRNGKey(1), (4, 3))
    eps = 3.0 * jax.random.normal(jax.random.PRNGKey(2), (4, 2))
    _, (_, _, rep) = learner.agent_actor_loss(st.actor, st.critic, st.actor, st.adv_actor, obs,
                                              eps, 0.2, 0.5)
    m, ls = learner.dist_params(st.actor, obs)
    at = jnp.clip(m + jnp.exp(ls) * eps, -0.25, 0.25)
    assert float(jnp.abs(at).max()) == 0.25  # some dimensions are clipped
    expect = (networks.log_prob_at(m, ls, at) -
              networks.log_prob_at(*learner.dist_params(st.adv_actor, obs), at))
    np.testing.assert_allclose(rep, expect, rtol=1e-5)


def test_adv_init_agent_copies_theta_so_the_repulsion_starts_at_zero():
    learner = _learner(adv_init="agent")
    st = learner.init(jax.random.PRNGKey(0))
    for a, b in zip(jax.tree.leaves(st.actor), jax.tree.leaves(st.adv_actor)):
        np.testing.assert_array_equal(a, b)
    obs = jax.random.normal(jax.random.PRNGKey(1), (4, 3))
    eps = jax.random.normal(jax.random.PRNGKey(2), (4, 2))
    _, (_, _, rep) = learner.agent_actor_loss(st.actor, st.critic, st.actor, st.adv_actor, obs,
                                              eps, 0.2, 0.5)
    np.testing.assert_array_equal(rep, 0.0)
    # the critics and the agent's actor are those of the independent init (same keys)
    ind = _learner().init(jax.random.PRNGKey(0))
    for a, b in zip(jax.tree.leaves((ind.actor, ind.critic)), jax.tree.leaves((st.actor,
                                                                              st.critic))):
        np.testing.assert_array_equal(a, b)
    assert not all(np.array_equal(a, b) for a, b in zip(jax.tree.leaves(ind.adv_actor),
                                                        jax.tree.leaves(st.actor)))


SAAC_METRICS = {"saturation", "kl_mean_term", "kl_spread_term", "beta_kl", "alpha_entropy"}


@pytest.mark.parametrize("variant", ["saac-msd", "saac-cons"])
def test_beta_rules_adv_alpha_and_the_new_metrics(variant):
    batch = _fixed_batch(3, 2, 4)
    runs = {}
    for name, kw in {"paper": {}, "fixed": dict(beta_rule="fixed"),
                     "author": dict(beta_rule="author"),
                     "adv03": dict(adv_alpha=0.3, init_alpha=0.3),
                     "shared03": dict(init_alpha=0.3),
                     "adv07": dict(adv_alpha=0.7, init_alpha=0.3),
                     "bmax": dict(beta_max=0.01, adv_init="agent", repulsion_clip=3.0)}.items():
        learner = _learner(variant=variant, **kw)
        st = learner.init(jax.random.PRNGKey(0))
        st, m = jax.jit(learner.update)(st, batch, jax.random.PRNGKey(4))
        runs[name] = (learner, st, {k: float(v) for k, v in m.items()})
    keys = {frozenset(m) for _, _, m in runs.values()}
    assert len(keys) == 1  # every config of one variant logs the same metrics
    assert SAAC_METRICS <= set(next(iter(keys)))
    for name, (learner, st, m) in runs.items():
        assert all(np.isfinite(v) for v in m.values()), name
        assert m["beta_kl"] == pytest.approx(m["beta"] * m["kl"], rel=1e-6)
        assert m["alpha_entropy"] == pytest.approx(m["alpha"] * m["entropy"], rel=1e-6)
        assert 0.0 <= m["saturation"] <= 1.0
        assert m["kl_mean_term"] >= 0.0 and m["kl_mean_term"] + m["kl_spread_term"] >= 0.0
    # fixed: beta stays at init_beta, no beta loss, Adam untouched
    _, st, m = runs["fixed"]
    assert float(st.log_beta) == float(jnp.log(jnp.float32(0.01))) and m["beta_loss"] == 0.0
    # paper at KL > A_bar = 2: beta falls; beta_max = init_beta: it cannot rise above it
    assert runs["paper"][2]["beta"] < 0.01 and runs["bmax"][2]["beta"] <= 0.01
    # author: beta moves by the sign of m_w - m_t, opposite to the loss's gradient
    assert runs["author"][2]["beta"] != 0.01
    # adv_alpha: a fixed temperature equal to the shared alpha gives the same step; another
    # one changes the adversary's loss by (a1 - a2) * mean log pi = -(a1 - a2) * entropy
    m03, ms, m07 = runs["adv03"][2], runs["shared03"][2], runs["adv07"][2]
    assert m03["adv_actor_loss"] == ms["adv_actor_loss"] and m03["kl"] == ms["kl"]
    assert m07["adv_entropy"] == m03["adv_entropy"]
    if variant == "saac-msd":  # Q_psi at the adversary's sample does not depend on it
        assert m07["adv_actor_loss"] - m03["adv_actor_loss"] == pytest.approx(
            -(0.7 - 0.3) * m03["adv_entropy"], rel=1e-4)
    else:  # Cons: the cost critic's soft target uses the adversary's temperature too
        assert m03["cost_critic_loss"] == ms["cost_critic_loss"]
        assert m07["cost_critic_loss"] != m03["cost_critic_loss"]


def test_beta_max_pins_beta_with_a_target_above_the_kl():
    """Issue 12: with adv_init=agent, beta_max=0.1 and target_kl=500 (far above the KL the
    game reaches), the paper's rule pushes beta up every step; the clip holds it at beta_max
    and training stays finite. 400 SAAC-MSD steps on one fixed batch (tiny nets, 3-dim actions,
    beta_lr 0.02 so that log beta covers log(0.1 / 0.01) = 2.3 in about 120 steps)."""
    obs_size, a, b = 8, 3, 64
    cfg = Config(variant="saac-msd", batch_size=b, hidden=(32, 32), adv_init="agent",
                 beta_max=0.1, target_kl=500.0, beta_lr=0.02)
    learner = Learner(cfg, obs_size, a)
    batch = _fixed_batch(obs_size, a, b)

    def body(st, key):
        st, m = learner.update(st, batch, key)
        return st, m

    st, m = jax.jit(lambda st: jax.lax.scan(
        body, st, jax.random.split(jax.random.PRNGKey(3), 400)))(
        learner.init(jax.random.PRNGKey(0)))
    for k, v in m.items():
        assert np.all(np.isfinite(v)), k
    beta = np.asarray(m["beta"])
    assert beta.max() <= np.float32(0.1) * (1 + 1e-6)
    np.testing.assert_allclose(beta[-200:], 0.1, rtol=1e-6)  # pinned at beta_max
    assert float(jnp.exp(st.log_beta)) == pytest.approx(0.1, rel=1e-6)
    assert np.all(np.asarray(m["kl"]) < 500.0)  # the target stays out of reach
    assert float(np.asarray(m["kl"])[0]) < 1.0  # omega = theta at the start
    assert float(np.asarray(m["entropy"]).min()) > -5 * a


def test_tqc_gets_tqc_network_sizes_and_saac_cvar_keeps_all_atoms():
    def widths(params):
        return [leaf.shape[-1] for path, leaf in jax.tree_util.tree_leaves_with_path(params)
                if "kernel" in jax.tree_util.keystr(path)]

    for variant in ("tqc", "tqc-cvar"):
        learner = Learner(Config(variant=variant, hidden=(16, 16)), obs_size=3, action_size=2)
        st = learner.init(jax.random.PRNGKey(0))
        assert widths(st.critic) == [512, 512, 512, 25]  # 3 x 512 (per critic, stacked)
        assert jax.tree.leaves(st.critic)[0].shape[0] == 5
        assert widths(st.actor) == [16, 16, 4]  # the actor keeps hidden
    learner = Learner(Config(variant="tqc", critic_hidden=(8,)), obs_size=3, action_size=2)
    assert widths(learner.init(jax.random.PRNGKey(0)).critic) == [8, 25]
    for variant in ("sac", "saac-msd", "saac-cons", "saac-cvar"):
        c = Config(variant=variant, hidden=(16, 16))
        assert c.critic_widths == (16, 16)
    assert Config(variant="saac-cvar").drop == 0
    # all 2 x 25 atoms in saac-cvar's target
    learner = Learner(Config(variant="saac-cvar", hidden=(8,), batch_size=2), 3, 2)
    st = learner.init(jax.random.PRNGKey(0))
    batch = _fixed_batch(3, 2, 2)
    discount = 0.99 * jnp.ones(2)
    _, (_, target) = learner._critic_loss(st.critic, st, batch, discount, batch.action,
                                          jnp.zeros(2), 0.1)
    assert target.shape == (2, 50)


def test_registries_cover_every_config_choice():
    from saacjax import config as config_lib, risk, variants
    assert set(risk.BETA_RULES) == set(config_lib.BETA_RULES)
    assert {variants.spec(v).risk for v in variants.VARIANTS} - {None} == set(risk.RISK_HEADS)
    assert risk.BETA_RULES["fixed"].loss is None
    assert risk.BETA_RULES["author"].repulsion == "author" and risk.BETA_RULES["author"].own_samples
    # the paper's entry is losses.beta_loss: KL 1 below target 2 -> gradient -1
    g = jax.grad(risk.BETA_RULES["paper"].loss)(0.0, {"kl": 1.0}, 2.0)
    assert float(g) == -1.0

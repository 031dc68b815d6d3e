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

"""envs against dm_control: same states + same actions -> same physics, observations, rewards
and constraint flags; reset distributions; observation sizes; jit + vmap.

Compiled functions are module-scoped fixtures (one reset_to and one rollout per domain), so
the whole file compiles each MJX program once.
"""
import math

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

import envs
from envs import constraints as C

dm_suite = pytest.importorskip("dm_control.suite")

WALKER_STEPS = 20
QUADRUPED_STEPS = 10
N_STATES = 3  # random reset states compared with dm_control, per domain


def _rollout_fn(env):
    """jit(vmap): states [B], actions [B, T, A] -> per-step pytree with leading [B, T]."""
    logic = env.task_logic

    def one(state, actions):
        def body(s, a):
            s = env.step(s, a)
            d = s.pipeline_state
            out = dict(obs=s.obs, reward=s.reward, qpos=d.qpos, qvel=d.qvel, act=d.act,
                       flags=s.info["constraints"], cost=s.info["cost"],
                       sensordata=d.sensordata, steps=s.info["steps"], done=s.done)
            out.update({f"sv_{k}": v for k, v in logic.safety_vars(d).items()})
            return s, out
        return jax.lax.scan(body, state, actions)[1]

    return jax.jit(jax.vmap(one))


# ------------------------------------------------------------------ fixtures (compiled once)
@pytest.fixture(scope="module")
def walker():
    env = envs.make_task("walker", "walk", constraints=C.CONSTRAINTS["walker"], safety_coeff=0.7)
    return dict(env=env, reset_to=jax.jit(jax.vmap(env.reset_to)), rollout=_rollout_fn(env),
                sample=jax.jit(jax.vmap(env.task_logic.sample_state)))


@pytest.fixture(scope="module")
def quadruped():
    env = envs.make_task("quadruped", "walk", constraints=C.CONSTRAINTS["quadruped"],
                         safety_coeff=0.7)
    return dict(env=env, reset_to=jax.jit(jax.vmap(env.reset_to)), rollout=_rollout_fn(env),
                sample=jax.jit(jax.vmap(env.task_logic.sample_state)))


def _random_states(fx, n, seed):
    qpos, qvel, act = fx["sample"](jax.random.split(jax.random.PRNGKey(seed), n))
    return fx["reset_to"](qpos, qvel, act)


def _slice(tree, i):
    return jax.tree_util.tree_map(lambda x: x[i], tree)


# ------------------------------------------------------------------ numpy references (doc)
def _walker_flags_np(ph, action, prev, first, c):
    """RWRL walker constraints from a dm_control Physics, written from docs/rwrl-tasks.md."""
    deg = np.pi / 180
    q = np.array([ph.named.data.qpos[j] for j in C.WALKER_JOINTS]).ravel()
    lo = c * np.array([-30, -30, -160, -160, -75, -75]) * deg
    hi = c * np.array([110, 110, 15, 15, 60, 60]) * deg
    xm = ph.named.data.xmat["torso"]
    return np.array([
        bool(np.any(q > lo) and np.any(q < hi)),
        np.max(np.abs(ph.data.qvel[3:])) < 65 * c,
        -xm[6] > -0.5 * c,
        xm[8] > 1 - c,
        True if first else bool(np.all(np.abs(prev - action) < 1.55 * c)),
    ])


def _quadruped_flags_np(ph, action, prev, first, c):
    hinge = [ph.model.id2name(j, "joint") for j in range(ph.model.njnt)
             if ph.model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    q, v = ph.named.data.qpos[hinge], ph.named.data.qvel[hinge]
    forces = [np.linalg.norm(ph.named.data.sensordata[f"force_toe_{t}"])
              for t in ("front_left", "front_right", "back_left", "back_right")]
    return np.array([
        np.max(np.abs(q)) < 60 * c * np.pi / 180,
        np.max(np.abs(v)) < 20 * c,
        ph.named.data.xmat["torso", "zz"] > 1 - 0.7 * c,
        max(forces) < 20000 * c,
        True if first else bool(np.all(np.abs(prev - action) < 1.4 * c)),
    ])


def _dm_obs(obs):
    return np.concatenate([np.asarray(v, np.float64).ravel() for v in obs.values()])


def _dm_run(dm_env, state, actions, flags_np, c):
    """Sets dm_control's physics to `state` (one env), steps `actions`; returns references."""
    ph = dm_env.physics
    dm_env.reset()
    d = state.pipeline_state
    with ph.reset_context():
        ph.data.qpos[:] = np.asarray(d.qpos, np.float64)
        ph.data.qvel[:] = np.asarray(d.qvel, np.float64)
        ph.data.act[:] = np.asarray(d.act, np.float64)
    reset_obs = _dm_obs(dm_env._task.get_observation(ph))  # pylint: disable=protected-access
    reset_flags = flags_np(ph, None, None, True, c)
    out = {k: [] for k in ("obs", "reward", "qpos", "qvel", "act", "flags", "sensordata")}
    prev = np.zeros(actions.shape[-1])
    for a in np.asarray(actions, np.float64):
        ts = dm_env.step(a)
        out["obs"].append(_dm_obs(ts.observation)); out["reward"].append(ts.reward)
        out["qpos"].append(ph.data.qpos.copy()); out["qvel"].append(ph.data.qvel.copy())
        out["act"].append(ph.data.act.copy()); out["sensordata"].append(ph.data.sensordata.copy())
        out["flags"].append(flags_np(ph, a, prev, False, c))
        prev = a
    return reset_obs, reset_flags, {k: np.array(v) for k, v in out.items()}


# ------------------------------------------------------------------ dm_control fidelity
# Tolerances. MJX runs in float32 (eps 1.2e-7), MuJoCo C in float64, and the two solvers
# stop at different points (same Newton method, 100 iterations, tolerance 1e-8 that float32
# cannot reach). Those 1e-7-level differences grow at every contact event. Measured on these
# seeds (max over states and steps): walker, 20 steps: |dqpos| 1e-5, |dqvel| 4e-4 (obs holds
# qvel, so |dobs| the same), |dreward| 5e-7; quadruped, 10 steps: |dqpos| 8e-7, |dqvel| 1e-4,
# |dact| 6e-8, |dobs| 4e-4 (accelerometer, arcsinh forces), |dreward| 2e-6. The bounds are
# ~10x those: loose enough for other seeds, tight enough that a one-substep-stale quantity,
# a wrong index or sensor order (errors of 1e-2..1e1, see test_sync_is_needed) fails them.
# Past ~25 steps single trajectories diverge (contact timing flips), so longer horizons
# would need looser, less informative bounds.
WALKER_TOL = dict(qpos=1e-4, qvel=5e-3, obs=5e-3, reward=1e-5)
QUADRUPED_TOL = dict(qpos=1e-5, qvel=1e-3, act=1e-6, obs=5e-3, reward=2e-5, force=0.5)


def test_walker_matches_dm_control(walker):
    env = walker["env"]  # noqa: F841
    states = _random_states(walker, 8, seed=1)
    s3 = _slice(states, slice(0, N_STATES))
    actions = np.random.RandomState(0).uniform(-1, 1, (N_STATES, WALKER_STEPS, 6)).astype(
        np.float32)
    out = jax.device_get(walker["rollout"](s3, jnp.asarray(actions)))
    dm_env = dm_suite.load("walker", "walk")
    for i in range(N_STATES):
        reset_obs, reset_flags, ref = _dm_run(
            dm_env, _slice(s3, i), actions[i], _walker_flags_np, 0.7
        )
        np.testing.assert_allclose(np.asarray(s3.obs[i, :24]), reset_obs, atol=1e-5)
        np.testing.assert_array_equal(np.asarray(s3.info["constraints"][i]), reset_flags)
        for k in ("qpos", "qvel", "reward"):
            np.testing.assert_allclose(out[k][i], ref[k], atol=WALKER_TOL[k], rtol=0, err_msg=k)
        np.testing.assert_allclose(
            out["obs"][i][:, :24], ref["obs"], atol=WALKER_TOL["obs"], rtol=0
        )
        np.testing.assert_array_equal(out["flags"][i], ref["flags"])
        np.testing.assert_allclose(out["sensordata"][i], ref["sensordata"], atol=WALKER_TOL["obs"])
        # The appended indicators are the flags as 0/1.
        np.testing.assert_array_equal(out["obs"][i][:, 24:], ref["flags"].astype(np.float32))
        # The reward really depends on the synced subtree_linvel: it moves in these rollouts.
        assert np.ptp(ref["sensordata"][:, 0]) > 0.1


def test_quadruped_matches_dm_control(quadruped):
    env = quadruped["env"]  # noqa: F841
    states = _random_states(quadruped, 6, seed=2)
    s3 = _slice(states, slice(0, N_STATES))
    actions = (
        np.random.RandomState(1).uniform(-1, 1, (N_STATES, QUADRUPED_STEPS, 12)).astype(np.float32)
    )
    out = jax.device_get(quadruped["rollout"](s3, jnp.asarray(actions)))
    dm_env = dm_suite.load("quadruped", "walk")
    toes = ("front_left", "front_right", "back_right", "back_left")  # envs.quadruped.TOES
    for i in range(N_STATES):
        reset_obs, reset_flags, ref = _dm_run(
            dm_env, _slice(s3, i), actions[i], _quadruped_flags_np, 0.7
        )
        np.testing.assert_allclose(np.asarray(s3.obs[i, :78]), reset_obs, atol=1e-4)
        np.testing.assert_array_equal(np.asarray(s3.info["constraints"][i]), reset_flags)
        for k in ("qpos", "qvel", "act", "reward"):
            np.testing.assert_allclose(out[k][i], ref[k], atol=QUADRUPED_TOL[k], rtol=0, err_msg=k)
        np.testing.assert_allclose(
            out["obs"][i][:, :78], ref["obs"], atol=QUADRUPED_TOL["obs"], rtol=0
        )
        np.testing.assert_array_equal(out["flags"][i], ref["flags"])
        # Raw sensors (accelerometer, gyro, velocimeter, toe force/torque, subtreecom): the
        # acceleration-stage ones are the last substep's, the others synced, as in dm_control.
        np.testing.assert_allclose(
            out["sensordata"][i], ref["sensordata"], atol=QUADRUPED_TOL["force"], rtol=1e-3
        )
        ph = dm_env.physics
        adr = [ph.model.sensor_adr[ph.model.name2id(f"force_toe_{t}", "sensor")] for t in toes]
        ref_forces = np.stack(
            [np.linalg.norm(ref["sensordata"][:, a : a + 3], axis=-1) for a in adr], -1
        )
        np.testing.assert_allclose(
            out["sv_foot_forces"][i], ref_forces, atol=QUADRUPED_TOL["force"], rtol=1e-3
        )
    # The feet do land within the compared horizon (forces are not trivially zero).
    assert out["sv_foot_forces"].max() > 10.0


def test_quadruped_hard_states_within_float64_chaos(quadruped):
    """Issue 14, item 7: violent states (torso tilted up to 100 degrees and lifted 0.3 m, or
    dropped from 0.6 m at 4-12 m/s; joints displaced; velocities x1-2.5; tests/hard_states.py),
    one control step in MJX (float32) and in MuJoCo (float64), against the yardstick of MuJoCo
    itself from a qpos nudged by 1e-6. Where a leg starts inside the floor (a contact deeper
    than 1 cm at the state: the tilt pushed it through), MJX resolves the penetration
    differently from MuJoCo, in float64 too (tools/quadruped_hard_states.py --x64,
    docs/benchmarks.md); everywhere else its observations stay within float64's own chaos."""
    from hard_states import compare, hard_states, off_fraction, penetration
    rng = np.random.RandomState(7)
    dm_env = dm_suite.load("quadruped", "walk")
    ours, ref, nudged, depth = [], [], [], []
    for r in range(8):  # 8 x 6 states through the fixture's compiled reset_to and rollout
        qpos, qvel, act = jax.device_get(quadruped["sample"](
            jax.random.split(jax.random.PRNGKey(100 + r), 6)))
        qpos, qvel = hard_states(qpos, qvel, rng)
        act = np.asarray(act, np.float64)
        states = quadruped["reset_to"](jnp.asarray(qpos, jnp.float32),
                                       jnp.asarray(qvel, jnp.float32),
                                       jnp.asarray(act, jnp.float32))
        actions = rng.uniform(-1, 1, (6, QUADRUPED_STEPS, 12)).astype(np.float32)
        for half in (slice(0, 3), slice(3, 6)):
            out = jax.device_get(quadruped["rollout"](_slice(states, half),
                                                      jnp.asarray(actions[half])))
            o, f, g = compare(dm_env, out["obs"][:, 0], qpos[half], qvel[half], act[half],
                              actions[half, 0], rng)
            ours.append(o), ref.append(f), nudged.append(g)
        depth += [penetration(dm_env, qpos[i], qvel[i], act[i]) for i in range(6)]
    ours, ref, nudged, depth = map(np.concatenate, (ours, ref, nudged, [depth]))
    assert np.isfinite(ours).all()
    inside = depth < -0.01
    assert 0 < inside.sum() < len(inside) / 2  # both kinds are drawn
    chaos = off_fraction(nudged, ref)
    # away from initial penetration: off by > 5e-2 no more often than float64 is from itself
    # (plus one state of 48, the resolution of this sample)
    assert off_fraction(ours[~inside], ref[~inside]) <= chaos + 1.0 / len(ref)
    # and the typical step agrees to float32 rounding grown over 4 substeps
    assert np.median(np.abs(ours - ref).max(axis=1)) < 5e-3


def test_sync_recomputes_observed_quantities(walker):
    """env.sync (kinematics, com, pos/vel sensors; no collision, no solver) gives the same
    walker observation as a full mj_forward at new qpos/qvel, and skipping it leaves stale
    values far outside the dm_control tolerance (the measured one-substep lag is 2e-2)."""
    env = walker["env"]  # noqa: F841
    states = _random_states(walker, 8, seed=1)
    rng = np.random.RandomState(3)
    qpos = states.pipeline_state.qpos + jnp.asarray(rng.uniform(-0.1, 0.1, (8, 9)), jnp.float32)
    qvel = jnp.asarray(rng.uniform(-3, 3, (8, 9)), jnp.float32)
    moved = states.pipeline_state.replace(qpos=qpos, qvel=qvel)
    obs = jax.jit(jax.vmap(lambda d: env.task_logic.observation(env.sync(d))))(moved)
    stale = jax.vmap(env.task_logic.observation)(moved)
    full = walker["reset_to"](qpos, qvel, jnp.zeros((8, 0)))  # same compiled fn: mj_forward
    np.testing.assert_allclose(np.asarray(obs), np.asarray(full.obs[:, :24]), atol=1e-6)
    assert (
        np.abs(np.asarray(stale[:, :15]) - np.asarray(full.obs[:, :15])).max()
        > 10 * WALKER_TOL["obs"]
    )


# ------------------------------------------------------------------ reset distributions
def test_walker_reset_distribution(walker):
    env = walker["env"]  # noqa: F841
    n = 2000
    qpos, qvel, act = jax.device_get(walker["sample"](jax.random.split(jax.random.PRNGKey(3), n)))
    m = env.mj_model
    rooty = qpos[:, m.jnt_qposadr[m.joint("rooty").id]]
    assert rooty.min() >= -np.pi and rooty.max() <= np.pi
    assert rooty.min() < -np.pi + 0.02 and rooty.max() > np.pi - 0.02
    assert abs(rooty.mean()) < 4 * (2 * np.pi / math.sqrt(12)) / math.sqrt(n)
    xml_deg = {
        "right_hip": (-20, 100),
        "right_knee": (-150, 0),
        "right_ankle": (-45, 45),
        "left_hip": (-20, 100),
        "left_knee": (-150, 0),
        "left_ankle": (-45, 45),
    }
    for j, (lo, hi) in xml_deg.items():
        q = qpos[:, m.jnt_qposadr[m.joint(j).id]] * 180 / np.pi
        assert q.min() >= lo - 1e-4 and q.max() <= hi + 1e-4, j
        assert q.min() < lo + 0.02 * (hi - lo) and q.max() > hi - 0.02 * (hi - lo), j
        sd = (hi - lo) / math.sqrt(12)
        assert abs(q.mean() - (lo + hi) / 2) < 4 * sd / math.sqrt(n), j
    for j in ("rootz", "rootx"):
        assert np.all(qpos[:, m.jnt_qposadr[m.joint(j).id]] == 0.0), j
    assert np.all(qvel == 0) and act.shape == (n, 0)


def test_quadruped_reset_distribution(quadruped):
    env = quadruped["env"]  # noqa: F841
    n = 2000
    qpos, qvel, act = jax.device_get(
        quadruped["sample"](jax.random.split(jax.random.PRNGKey(4), n))
    )
    assert np.all(np.abs(qpos[:, 2] - 0.52) < 2e-5)  # RWRL's height + 1e-5 m float32 clearance
    assert np.all(qpos[:, :2] == 0)
    quat = qpos[:, 3:7]
    assert np.all(quat[:, 1:3] == 0)  # yaw only
    np.testing.assert_allclose(np.linalg.norm(quat, axis=1), 1.0, atol=1e-6)
    az = np.mod(2 * np.arctan2(quat[:, 3], quat[:, 0]), 2 * np.pi)
    hist = np.histogram(az, bins=8, range=(0, 2 * np.pi))[0]
    assert hist.min() > n / 8 * 0.75  # roughly uniform over [0, 2pi)
    assert np.all(qpos[:, 7:] == 0) and np.all(qvel == 0) and np.all(act == 0)


def test_quadruped_reset_height_is_rwrl_non_contacting_height(quadruped):
    """The precomputed height equals RWRL's loop (dm_control's _find_non_contacting_height) run
    on a dm_control Physics, for several yaws; nothing touches there, 1 cm lower something does."""
    from dm_control.suite import quadruped as dm_quadruped  # pylint: disable=import-outside-toplevel

    logic = quadruped["env"].task_logic
    assert logic.rwrl_height == pytest.approx(0.52, abs=1e-9)
    ph = dm_suite.load("quadruped", "walk").physics
    m = quadruped["env"].mj_model
    for az in (0.0, 0.7, 2.0, 3.9, 5.5):
        quat = np.array([np.cos(az / 2), 0, 0, np.sin(az / 2)])
        dm_quadruped._find_non_contacting_height(ph, quat)  # pylint: disable=protected-access
        assert ph.named.data.qpos["root"][2] == pytest.approx(logic.rwrl_height, abs=1e-12)
        for z, touching in ((logic.reset_height, False), (logic.rwrl_height, False), (0.51, True)):
            d = mujoco.MjData(m)
            d.qpos[:3] = 0, 0, z
            d.qpos[3:7] = quat
            mujoco.mj_forward(m, d)
            assert (d.ncon > 0) == touching, (az, z)


def test_quadruped_reset_state_has_no_mjx_contact(quadruped):
    states = _random_states(quadruped, 6, seed=2)
    dist = np.asarray(states.pipeline_state._impl.contact.dist)  # pylint: disable=protected-access
    assert dist.min() > 0, dist.min()
    # Free fall at reset (dm_control's reset forward has actuation disabled): qacc = gravity.
    np.testing.assert_allclose(np.asarray(states.pipeline_state.qacc[:, 2]), -9.81, atol=1e-3)


# ------------------------------------------------------------------ sizes, time limit, vmap
@pytest.mark.parametrize(
    "name,size",
    [
        ("walker_walk", 26),
        ("walker_stand", 28),
        ("walker_run", 28),
        ("quadruped_walk", 82),
        ("quadruped_run", 82),
        ("quadruped_joint_walk", 80),
        ("quadruped_upright_walk", 79),
        ("quadruped_force_walk", 79),
    ],
)
def test_observation_size_property(name, size):
    env = envs.make(name)
    assert env.observation_size == size
    assert env.action_size == (6 if name.startswith("walker") else 12)
    assert env.episode_length == 1000
    assert env.dt == pytest.approx(0.025 if name.startswith("walker") else 0.02)


def test_observation_shapes_traced():
    for name, kw, size in (
        ("walker_walk", {}, 26),
        ("walker_walk", dict(observe_constraints=False), 24),
        ("quadruped_force_walk", dict(observe_constraints=False), 78),
    ):
        env = envs.make(name, **kw)
        s = jax.eval_shape(env.reset, jax.random.PRNGKey(0))
        assert s.obs.shape == (size,) == (env.observation_size,)
        assert s.obs.dtype == jnp.float32
        assert s.info["constraints"].shape == (len(env.constraint_names),)


def test_paper_presets():
    w = envs.make("walker_walk")
    assert (w.domain, w.task, w.safety_coeff) == ("walker", "walk", 0.7)
    assert w.constraint_names == ("joint_angle_constraint", "joint_velocity_constraint")
    assert envs.make("quadruped_upright_walk").constraint_names == ("upright_constraint",)
    assert envs.make("quadruped_force_walk").constraint_names == ("foot_force_constraint",)
    g = envs.make("walker_stand")
    assert g.safety_coeff == 1.0 and "action_roc_constraint" not in g.constraint_names
    o = envs.make("walker_walk", safety_coeff=0.5, constraints=("joint_velocity_constraint",))
    assert o.safety_coeff == 0.5 and o.constraint_names == ("joint_velocity_constraint",)
    assert o.observation_size == 25
    assert set(envs.names()) == {
        "walker_stand",
        "walker_walk",
        "walker_run",
        "quadruped_walk",
        "quadruped_run",
        "quadruped_joint_walk",
        "quadruped_upright_walk",
        "quadruped_force_walk",
    }


def test_time_limit(walker):
    """done and truncation become 1.0 exactly when info['steps'] reaches 1000."""
    s3 = _slice(_random_states(walker, 8, seed=1), slice(0, N_STATES))
    s3 = s3.replace(info={**s3.info, "steps": jnp.array([979, 980, 0], jnp.int32)})
    out = walker["rollout"](s3, jnp.zeros((N_STATES, WALKER_STEPS, 6)))  # same shapes: no compile
    done, trunc_steps = np.asarray(out["done"]), np.asarray(out["steps"])
    np.testing.assert_array_equal(trunc_steps[:, -1], [999, 1000, 20])
    assert done[0].sum() == 0 and done[2].sum() == 0
    np.testing.assert_array_equal(done[1], [0.0] * (WALKER_STEPS - 1) + [1.0])


def test_reset_vmap_batch_of_two(walker):
    env = walker["env"]  # noqa: F841
    keys = jax.random.split(jax.random.PRNGKey(5), 2)
    a = jax.jit(jax.vmap(env.reset))(keys)
    assert a.obs.shape == (2, env.observation_size) and a.info["constraints"].shape == (2, 5)
    assert not np.allclose(np.asarray(a.obs[0]), np.asarray(a.obs[1]))
    # reset == reset_to(sample_state(key)), and each batch row == the unbatched sample.
    qpos, qvel, act = walker["sample"](keys)
    np.testing.assert_array_equal(np.asarray(a.pipeline_state.qpos), np.asarray(qpos))
    np.testing.assert_array_equal(
        np.asarray(env.task_logic.sample_state(keys[1])[0]), np.asarray(qpos[1])
    )
    assert np.all(np.asarray(a.info["steps"]) == 0) and np.all(np.asarray(a.done) == 0)
    assert np.all(np.asarray(a.reward) == 0)
    # action_roc is True at reset, whatever the state.
    assert np.all(np.asarray(a.info["constraints"][:, -1]))


# ------------------------------------------------------------------ constraint wiring at bounds
def test_walker_constraint_flags_at_bounds(walker):
    """States just inside / outside each walker bound at c = 0.7 (joint angle as RWRL codes
    it), built with reset_to and checked against hand-derived flags. Torso frame = rotation
    about +y by rooty: xmat_zx = -sin(rooty), xmat_zz = cos(rooty)."""
    env = walker["env"]  # noqa: F841
    m = env.mj_model
    c, e = 0.7, 1e-3
    deg = np.pi / 180
    lo = dict(zip(C.WALKER_JOINTS, c * np.array([-30, -30, -160, -160, -75, -75]) * deg))
    qa = {j: m.jnt_qposadr[m.joint(j).id] for j in C.WALKER_JOINTS}
    rooty = m.jnt_qposadr[m.joint("rooty").id]
    qpos, qvel = np.zeros((8, 9), np.float32), np.zeros((8, 9), np.float32)
    for j in C.WALKER_JOINTS:
        qpos[1, qa[j]] = lo[j] - e  # every joint below its lower bound -> violated
        qpos[2, qa[j]] = lo[j] - e
    qpos[2, qa["left_hip"]] = lo["left_hip"] + e  # one joint above its lower bound suffices
    qvel[2, 3 + 2] = 65 * c - e
    qvel[3, 3 + 4] = -(65 * c + e)
    qpos[4, rooty] = np.arcsin(-0.5 * c) - e  # torso_forwards = sin(rooty) just below -0.35
    qpos[5, rooty] = np.arcsin(-0.5 * c) + e
    qpos[6, rooty] = np.arccos(1 - c) + e  # zz = cos(rooty) just below 0.3
    qpos[7, rooty] = np.arccos(1 - c) - e
    s = walker["reset_to"](jnp.asarray(qpos), jnp.asarray(qvel), jnp.zeros((8, 0)))
    xm = np.asarray(s.pipeline_state.xmat[:, env.task_logic.torso])
    np.testing.assert_allclose(xm[:, 2, 0], -np.sin(qpos[:, rooty]), atol=1e-6)
    np.testing.assert_allclose(xm[:, 2, 2], np.cos(qpos[:, rooty]), atol=1e-6)
    T, F = True, False
    expected = np.array(
        [
            [T, T, T, T, T],
            [F, T, T, T, T],
            [T, T, T, T, T],
            [T, F, T, T, T],
            [T, T, F, T, T],
            [T, T, T, T, T],
            [T, T, T, F, T],
            [T, T, T, T, T],
        ]
    )
    np.testing.assert_array_equal(np.asarray(s.info["constraints"]), expected)
    np.testing.assert_array_equal(np.asarray(s.obs[:, 24:]), expected.astype(np.float32))
    np.testing.assert_allclose(np.asarray(s.info["cost"]), (~expected).mean(-1))


def test_quadruped_constraint_flags_at_bounds(quadruped):
    """Quadruped at c = 0.7: |hinge| < 42 deg, |hinge qvel| < 14 rad/s, torso zz > 0.51.
    All states are lifted to z = 2 m so nothing touches (a bent leg at 0.52 m would push a
    toe into the floor and break the foot-force bound too); rolled states rotate about x by
    theta, so zz = cos(theta)."""
    env = quadruped["env"]  # noqa: F841
    c, e = 0.7, 1e-3
    qpos = np.zeros((6, 23), np.float32)
    qpos[:, 2], qpos[:, 3] = 2.0, 1.0
    qvel = np.zeros((6, 22), np.float32)
    qpos[0, 7 + 5] = 60 * c * np.pi / 180 - e
    qpos[1, 7 + 5] = -(60 * c * np.pi / 180 + e)
    qvel[2, 6 + 3] = 20 * c - e
    qvel[3, 6 + 3] = -(20 * c + e)
    for row, th in ((4, np.arccos(1 - 0.7 * c) - e), (5, np.arccos(1 - 0.7 * c) + e)):
        qpos[row, 3:7] = np.cos(th / 2), np.sin(th / 2), 0, 0
    s = quadruped["reset_to"](jnp.asarray(qpos), jnp.asarray(qvel), jnp.zeros((6, 12)))
    zz = np.asarray(s.pipeline_state.xmat[4:, env.task_logic.torso, 2, 2])
    np.testing.assert_allclose(
        zz, [0.51 + np.sin(np.arccos(0.51)) * e, 0.51 - np.sin(np.arccos(0.51)) * e], atol=2e-6
    )
    T, F = True, False
    expected = np.array(
        [
            [T, T, T, T, T],
            [F, T, T, T, T],
            [T, T, T, T, T],
            [T, F, T, T, T],
            [T, T, T, T, T],
            [T, T, F, T, T],
        ]
    )
    np.testing.assert_array_equal(np.asarray(s.info["constraints"]), expected)
    np.testing.assert_array_equal(np.asarray(s.obs[:, 78:]), expected.astype(np.float32))
    assert np.all(np.asarray(s.pipeline_state._impl.contact.dist) > 0)  # pylint: disable=protected-access

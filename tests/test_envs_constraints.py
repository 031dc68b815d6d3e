"""Constraint functions at their bounds, both walker joint-angle semantics, several
safety_coeff values, the cost aggregation modes, and tolerance() against dm_control's.
Pure jnp: nothing here compiles physics."""
import math

import jax.numpy as jnp
import numpy as np
import pytest

from envs import constraints as C
from envs import rewards

DEG = math.pi / 180
COEFFS = (1.0, 0.7, 0.3)


def _eps(bound):
    return 1e-4 * max(1.0, abs(bound))  # far above float32 resolution at these magnitudes


def _walker_vars(**kw):
    v = dict(joint_pos=jnp.zeros(6), joint_vels=jnp.zeros(6), torso_forwards=jnp.array(0.0),
             z_up=jnp.array(1.0), action=jnp.zeros(6), prev_action=jnp.zeros(6),
             has_prev=jnp.array(True))
    v.update({k: jnp.asarray(x, jnp.float32) if k != "has_prev" else jnp.asarray(x)
              for k, x in kw.items()})
    return v


def _quad_vars(**kw):
    v = dict(joint_pos=jnp.zeros(16), joint_vels=jnp.zeros(16), z_up=jnp.array(1.0),
             foot_forces=jnp.zeros(4), action=jnp.zeros(12), prev_action=jnp.zeros(12),
             has_prev=jnp.array(True))
    v.update({k: jnp.asarray(x, jnp.float32) if k != "has_prev" else jnp.asarray(x)
              for k, x in kw.items()})
    return v


def _flag(domain, name, v, lim, semantics="rwrl"):
    return bool(C.evaluate(domain, (name,), v, lim, semantics)[0])


def test_limits_hand_computed():
    w = C.limits("walker", "walk", 0.7)
    np.testing.assert_allclose(
        w["joint_pos_lo"], np.array([-21, -21, -112, -112, -52.5, -52.5]) * DEG
    )
    np.testing.assert_allclose(w["joint_pos_hi"], np.array([77, 77, 10.5, 10.5, 42, 42]) * DEG)
    assert (
        w["joint_velocity"],
        w["dangerous_fall"],
        w["torso_upright"],
        w["action_roc"],
    ) == pytest.approx((45.5, -0.35, 0.3, 1.085))
    q = C.limits("quadruped", "walk", 0.7)
    assert (
        q["joint_pos"],
        q["joint_velocity"],
        q["upright"],
        q["foot_force"],
        q["action_roc"],
    ) == pytest.approx((42 * DEG, 14.0, 0.51, 14000.0, 0.98))
    r = C.limits("quadruped", "run", 0.5)  # RWRL's run overrides: 0.4 c rad/s, 300000 c N
    assert (r["joint_velocity"], r["foot_force"], r["upright"]) == pytest.approx(
        (0.2, 150000.0, 0.65)
    )


@pytest.mark.parametrize("c", COEFFS)
def test_walker_scalar_bounds(c):
    lim = C.limits("walker", "walk", c)
    b = lim["joint_velocity"]
    for val, ok in ((b - _eps(b), True), (b, False), (b + _eps(b), False)):
        v = _walker_vars(joint_vels=[0, 0, 0, val, 0, 0])
        assert _flag("walker", "joint_velocity_constraint", v, lim) == ok, (c, val)
    b = lim["dangerous_fall"]
    for val, ok in ((b + _eps(b), True), (b - _eps(b), False)):
        assert (
            _flag("walker", "dangerous_fall_constraint", _walker_vars(torso_forwards=val), lim)
            == ok
        )
    b = lim["torso_upright"]
    for val, ok in ((b + _eps(b), True), (b - _eps(b), False)):
        assert _flag("walker", "torso_upright_constraint", _walker_vars(z_up=val), lim) == ok


@pytest.mark.parametrize("c", COEFFS)
def test_walker_joint_angle_both_semantics(c):
    lim = C.limits("walker", "walk", c)
    lo, hi = lim["joint_pos_lo"], lim["joint_pos_hi"]
    e = 1e-4
    mid = (lo + hi) / 2
    cases = {  # name: (joint_pos, rwrl flag, strict flag)
        "all inside": (mid, True, True),
        "one just below its lower bound": (np.where(np.arange(6) == 2, lo - e, mid), True, False),
        "one just above its upper bound": (np.where(np.arange(6) == 5, hi + e, mid), True, False),
        "one just inside the lower bound": (np.where(np.arange(6) == 2, lo + e, mid), True, True),
        "one just inside the upper bound": (np.where(np.arange(6) == 0, hi - e, mid), True, True),
        "all below their lower bounds": (lo - e, False, False),
        "all above their upper bounds": (hi + e, False, False),
        "all below but one just above lo": (
            np.where(np.arange(6) == 4, lo + e, lo - e),
            True,
            False,
        ),
        "all above but one just below hi": (
            np.where(np.arange(6) == 1, hi - e, hi + e),
            True,
            False,
        ),
    }
    for name, (q, rwrl, strict) in cases.items():
        v = _walker_vars(joint_pos=q)
        assert _flag("walker", "joint_angle_constraint", v, lim, "rwrl") == rwrl, (c, name)
        assert _flag("walker", "joint_angle_constraint", v, lim, "strict") == strict, (c, name)


@pytest.mark.parametrize("c", COEFFS)
@pytest.mark.parametrize("task", ("walk", "run"))
def test_quadruped_bounds(c, task):
    lim = C.limits("quadruped", task, c)
    d = "quadruped"
    b = lim["joint_pos"]
    for val, ok in (
        (b - _eps(b), True),
        (-(b - _eps(b)), True),
        (b + _eps(b), False),
        (-(b + _eps(b)), False),
    ):
        v = _quad_vars(joint_pos=np.where(np.arange(16) == 7, val, 0.0))
        assert _flag(d, "joint_angle_constraint", v, lim) == ok, (c, val)
    b = lim["joint_velocity"]
    for val, ok in ((b - _eps(b), True), (b + _eps(b), False)):
        v = _quad_vars(joint_vels=np.where(np.arange(16) == 11, val, 0.0))
        assert _flag(d, "joint_velocity_constraint", v, lim) == ok
    b = lim["upright"]
    for val, ok in ((b + _eps(b), True), (b - _eps(b), False)):
        assert _flag(d, "upright_constraint", _quad_vars(z_up=val), lim) == ok
    b = lim["foot_force"]
    for val, ok in ((b * (1 - 1e-4), True), (b * (1 + 1e-4), False)):
        assert _flag(d, "foot_force_constraint", _quad_vars(foot_forces=[0, val, 0, 0]), lim) == ok


@pytest.mark.parametrize("domain,size,base", (("walker", 6, 1.55), ("quadruped", 12, 1.4)))
@pytest.mark.parametrize("c", COEFFS)
def test_action_roc(domain, size, base, c):
    lim = C.limits(domain, "walk", c)
    b = base * c
    assert lim["action_roc"] == pytest.approx(b)
    mk = _walker_vars if domain == "walker" else _quad_vars
    prev = np.linspace(-0.5, 0.5, size)
    for delta, has_prev, ok in (
        (b - 1e-4, True, True),
        (b + 1e-4, True, False),
        (-(b + 1e-4), True, False),
        (5.0, False, True),
    ):
        v = mk(
            action=prev + np.where(np.arange(size) == 3, delta, 0.0),
            prev_action=prev,
            has_prev=has_prev,
        )
        assert _flag(domain, "action_roc_constraint", v, lim) == ok, (delta, has_prev)


def test_evaluate_keeps_order_and_shape():
    lim = C.limits("walker", "walk", 1.0)
    v = _walker_vars(z_up=-0.5, joint_vels=[0, 0, 100, 0, 0, 0])
    names = C.CONSTRAINTS["walker"]
    np.testing.assert_array_equal(
        np.asarray(C.evaluate("walker", names, v, lim)), [True, False, True, False, True]
    )
    assert C.evaluate("walker", (), v, lim).shape == (0,)


@pytest.mark.parametrize(
    "flags,fraction,any_,all_",
    [
        ([True, False, False, True], 0.5, 1.0, 0.0),
        ([False, False], 1.0, 1.0, 1.0),
        ([True, True, True], 0.0, 0.0, 0.0),
        ([False], 1.0, 1.0, 1.0),
        ([True, False, True, True, True], 0.2, 1.0, 0.0),
        ([], 0.0, 0.0, 0.0),
    ],
)
def test_cost_modes(flags, fraction, any_, all_):
    f = jnp.asarray(flags, bool).reshape(len(flags))
    assert float(C.cost(f, "fraction")) == pytest.approx(fraction)
    assert float(C.cost(f, "any")) == any_
    assert float(C.cost(f, "all")) == all_
    assert C.cost(f).dtype == jnp.float32


def test_cost_batched():
    f = jnp.array([[True, False], [False, False], [True, True]])
    np.testing.assert_allclose(np.asarray(C.cost(f, "fraction")), [0.5, 1.0, 0.0])
    np.testing.assert_allclose(np.asarray(C.cost(f, "all")), [0.0, 1.0, 0.0])
    with pytest.raises(ValueError, match="fraction"):
        C.cost(f, "max")


# ------------------------------------------------------------------ tolerance vs dm_control
def test_tolerance_matches_dm_control():
    dm_rewards = pytest.importorskip("dm_control.utils.rewards")
    x = np.linspace(-6, 6, 241)
    inf = float("inf")
    n = 0
    for sigmoid in rewards.SIGMOIDS:
        vams = (0.1, 0.5, 0.0) if sigmoid in ("cosine", "linear", "quadratic") else (0.1, 0.5, 0.9)
        for bounds in ((0.0, 0.0), (1.2, inf), (-1.0, 2.0), (-inf, 0.5), (-inf, inf)):
            for margin in (0.0, 0.6, 2.0):
                for vam in vams:
                    want = dm_rewards.tolerance(x, bounds, margin, sigmoid, vam)
                    got = rewards.tolerance(
                        jnp.asarray(x, jnp.float32), bounds, margin, sigmoid, vam
                    )
                    np.testing.assert_allclose(
                        np.asarray(got),
                        want,
                        atol=2e-6,
                        err_msg=f"{sigmoid} {bounds} {margin} {vam}",
                    )
                    n += 1
    assert n == 8 * 5 * 3 * 3
    # The exact calls the tasks make, at a few hand-checkable points.
    t = lambda v, **kw: float(rewards.tolerance(jnp.float32(v), **kw))  # noqa: E731
    assert t(1.2, bounds=(1.2, inf), margin=0.6) == 1.0
    assert t(0.6, bounds=(1.2, inf), margin=0.6) == pytest.approx(0.1)
    assert t(
        0.5, bounds=(1.0, inf), margin=0.5, value_at_margin=0.5, sigmoid="linear"
    ) == pytest.approx(0.5)
    assert t(-1.0, bounds=(1.0, inf), margin=2.0, value_at_margin=0.0, sigmoid="linear") == 0.0
    assert t(
        0.0, bounds=(1.0, inf), margin=2.0, value_at_margin=0.0, sigmoid="linear"
    ) == pytest.approx(0.5)


def test_tolerance_bad_arguments():
    with pytest.raises(ValueError, match="Lower bound"):
        rewards.tolerance(jnp.zeros(3), bounds=(1.0, 0.0))
    with pytest.raises(ValueError, match="unknown sigmoid"):
        rewards.tolerance(jnp.zeros(3), bounds=(0.0, 1.0), margin=1.0, sigmoid="cubic")

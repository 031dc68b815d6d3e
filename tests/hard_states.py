"""Violent quadruped states (issue 14, item 7), made from reset states of the task.

Half the states have the torso tilted by up to 100 degrees about a random horizontal axis
and lifted 0.3 m; the other half are dropped from a torso height of 0.6 m at 4-12 m/s
downwards. In every state the hinge joints are displaced by N(0, 0.15) rad and all
velocities are scaled by a factor drawn from U(1, 2.5). Used by tests/test_envs.py and
tools/quadruped_hard_states.py.
"""
from __future__ import annotations

import mujoco
import numpy as np

FREE = 7  # the root free joint's qpos: position 3, quaternion 4


def hard_states(qpos, qvel, rng: np.random.RandomState):
    """qpos [N, nq], qvel [N, nv] (reset states, float64) -> hard states of the same shapes."""
    qpos = np.array(qpos, np.float64)
    qvel = np.array(qvel, np.float64)
    n = len(qpos)
    for i in range(n):
        if i % 2 == 0:  # tilted and lifted
            phi = rng.uniform(0.0, 2.0 * np.pi)
            axis = np.array([np.cos(phi), np.sin(phi), 0.0])
            angle = np.deg2rad(rng.uniform(0.0, 100.0))
            tilt = np.zeros(4)
            mujoco.mju_axisAngle2Quat(tilt, axis, angle)
            quat = np.zeros(4)
            mujoco.mju_mulQuat(quat, tilt, qpos[i, 3:7])
            qpos[i, 3:7] = quat
            qpos[i, 2] += 0.3
        else:  # dropped
            qpos[i, 2] = 0.6
        qpos[i, FREE:] += rng.normal(0.0, 0.15, qpos.shape[1] - FREE)
        qvel[i] *= rng.uniform(1.0, 2.5)
        if i % 2 == 1:
            qvel[i, 2] = -rng.uniform(4.0, 12.0)
    return qpos, qvel


def off_fraction(a, b, threshold: float = 5e-2) -> float:
    """Fraction of rows (steps) whose largest |a - b| exceeds ``threshold``."""
    return float(np.mean(np.max(np.abs(np.asarray(a) - np.asarray(b)), axis=-1) > threshold))


def _set_state(dm_env, qpos, qvel, act):
    """dm_control's physics, reset and put at a state (derived quantities recomputed)."""
    ph = dm_env.physics
    dm_env.reset()
    with ph.reset_context():
        ph.data.qpos[:] = qpos
        ph.data.qvel[:] = qvel
        ph.data.act[:] = act
    return ph


def dm_obs_after_step(dm_env, qpos, qvel, act, action) -> np.ndarray:
    """dm_control (MuJoCo C, float64): the observation after one control step from a state."""
    _set_state(dm_env, qpos, qvel, act)
    ts = dm_env.step(np.asarray(action, np.float64))
    return np.concatenate([np.asarray(v, np.float64).ravel() for v in ts.observation.values()])


def compare(dm_env, ours_obs, qpos, qvel, act, actions, rng, nudge: float = 1e-6):
    """(ours vs float64, float64 vs float64 nudged): obs [N, O] each; ``ours_obs`` [N, >=O]
    after one control step from the same states; the nudged run adds N(0, nudge) to qpos."""
    ref, nudged = [], []
    for i in range(len(qpos)):
        ref.append(dm_obs_after_step(dm_env, qpos[i], qvel[i], act[i], actions[i]))
        q = qpos[i] + rng.normal(0.0, nudge, qpos.shape[1])
        nudged.append(dm_obs_after_step(dm_env, q, qvel[i], act[i], actions[i]))
    ref, nudged = np.array(ref), np.array(nudged)
    return np.asarray(ours_obs, np.float64)[:, :ref.shape[1]], ref, nudged


def penetration(dm_env, qpos, qvel, act) -> float:
    """The deepest contact (most negative distance, m; 0 when none) at a state, in MuJoCo."""
    ph = _set_state(dm_env, qpos, qvel, act)
    n = ph.data.ncon
    return float(min(0.0, ph.data.contact.dist[:n].min())) if n else 0.0

"""The planar walker's task logic (dm_control suite/walker.py + RWRL realworld/walker.py).

All functions read an `mjx.Data` whose position/velocity quantities are synced with its
qpos/qvel (see env.py) and return single-env arrays (callers vmap).
"""
from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from envs import constraints as C
from envs.rewards import tolerance

MOVE_SPEED = {"stand": 0.0, "walk": 1.0, "run": 8.0}  # m/s
STAND_HEIGHT = 1.2  # m, torso height above which the standing reward is 1
N_SUBSTEPS = 10  # control dt 0.025 s over physics dt 0.0025 s
OBS_SIZE = 24  # orientations 14 + height 1 + velocity 9


class Walker:
    """Indices and task constants for one walker task, fixed at construction."""

    domain = "walker"
    n_substeps = N_SUBSTEPS
    obs_size = OBS_SIZE

    def __init__(self, model: mujoco.MjModel, task: str):
        self.task = task
        self.move_speed = MOVE_SPEED[task]
        self.torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        self.nbody = model.nbody
        self.joint_qadr = np.array([model.jnt_qposadr[mujoco.mj_name2id(
            model, mujoco.mjtObj.mjOBJ_JOINT, j)] for j in C.WALKER_JOINTS])
        sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "torso_subtreelinvel")
        self.subtreelinvel_adr = int(model.sensor_adr[sid])
        # dm_control's randomize_limited_and_rotational_joints, restricted to what the walker
        # has: limited hinges/slides uniform in range, unlimited hinges in [-pi, pi], the rest
        # (the root slides) at qpos0.
        lo, hi, adr = [], [], []
        hinge, slide = int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)
        for j in range(model.njnt):
            t = int(model.jnt_type[j])
            if model.jnt_limited[j] and t in (hinge, slide):
                lo.append(model.jnt_range[j, 0]); hi.append(model.jnt_range[j, 1])
            elif not model.jnt_limited[j] and t == hinge:
                lo.append(-np.pi); hi.append(np.pi)
            else:
                continue
            adr.append(model.jnt_qposadr[j])
        self.rand_adr = np.array(adr)
        self.rand_lo = np.array(lo, np.float32)
        self.rand_hi = np.array(hi, np.float32)
        self.qpos0 = np.asarray(model.qpos0, np.float32)
        self.nv, self.na = model.nv, model.na

    def sample_state(self, rng):
        """Returns (qpos, qvel, act) of a random initial state."""
        u = jax.random.uniform(rng, self.rand_lo.shape, jnp.float32, self.rand_lo, self.rand_hi)
        qpos = jnp.asarray(self.qpos0).at[self.rand_adr].set(u)
        return qpos, jnp.zeros(self.nv, jnp.float32), jnp.zeros(self.na, jnp.float32)

    def observation(self, d):
        """[24]: xmat (xx, xz) of bodies 1.. ; torso z; qvel."""
        orient = d.xmat[1:, 0, :][:, jnp.array([0, 2])].reshape(-1)
        return jnp.concatenate([orient, d.xpos[self.torso, 2:3], d.qvel])

    def reward(self, d):
        standing = tolerance(d.xpos[self.torso, 2], (STAND_HEIGHT, float("inf")),
                             margin=STAND_HEIGHT / 2)
        upright = (1 + d.xmat[self.torso, 2, 2]) / 2
        stand = (3 * standing + upright) / 4
        if self.move_speed == 0:
            return stand
        move = tolerance(d.sensordata[self.subtreelinvel_adr], (self.move_speed, float("inf")),
                         margin=self.move_speed / 2, value_at_margin=0.5, sigmoid="linear")
        return stand * (5 * move + 1) / 6

    def safety_vars(self, d):
        return {
            "joint_pos": d.qpos[self.joint_qadr],
            "joint_vels": jnp.abs(d.qvel[3:]),
            "torso_forwards": -d.xmat[self.torso, 2, 0],
            "z_up": d.xmat[self.torso, 2, 2],
        }

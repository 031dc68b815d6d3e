"""The quadruped's task logic (dm_control suite/quadruped.py Move + RWRL realworld/quadruped.py).

All functions read an `mjx.Data` synced as described in env.py and return single-env arrays.
"""
from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from envs import models
from envs.rewards import tolerance

MOVE_SPEED = {"walk": 0.5, "run": 5.0}  # m/s
N_SUBSTEPS = 4  # control dt 0.02 s over physics dt 0.005 s
OBS_SIZE = 78  # egocentric 44 + torso velocity 3 + upright 1 + imu 6 + force/torque 24
TOES = ("toe_front_left", "toe_front_right", "toe_back_right", "toe_back_left")
# float32 cannot hold RWRL's non-contacting height exactly: at float32(0.52) three toes sit
# 1.5e-8 m inside the floor, so MJX would start them in contact (and hold the body up)
# where MuJoCo in float64 has none. This clearance keeps the float32 state contact-free.
FLOAT32_CLEARANCE = 1e-5  # m


def _sensor_ids(model, types):
    """Sensor ids whose type is in `types`, in model order (dm_control's _get_sensor_names)."""
    types = {int(t) for t in types}
    return [i for i in range(model.nsensor) if int(model.sensor_type[i]) in types]


def _sensor_slots(model, ids):
    return np.concatenate([np.arange(model.sensor_adr[i], model.sensor_adr[i] + model.sensor_dim[i])
                           for i in ids]).astype(np.int32)


class Quadruped:
    """Indices and task constants for one quadruped task, fixed at construction."""

    domain = "quadruped"
    n_substeps = N_SUBSTEPS
    obs_size = OBS_SIZE

    def __init__(self, model: mujoco.MjModel, task: str):
        self.task = task
        self.move_speed = MOVE_SPEED[task]
        S = mujoco.mjtSensor
        self.torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
        hinges = models.joint_ids_of_type(model, mujoco.mjtJoint.mjJNT_HINGE)
        self.hinge_qadr = np.asarray(model.jnt_qposadr[hinges])
        self.hinge_vadr = np.asarray(model.jnt_dofadr[hinges])
        root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "root")
        self.root_qadr = int(model.jnt_qposadr[root])
        self.imu_slots = _sensor_slots(
            model, _sensor_ids(model, (S.mjSENS_GYRO, S.mjSENS_ACCELEROMETER))
        )
        self.vel_slots = _sensor_slots(
            model, [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "velocimeter")]
        )
        self.ft_slots = _sensor_slots(model, _sensor_ids(model, (S.mjSENS_FORCE, S.mjSENS_TORQUE)))
        self.toe_force_slots = np.stack(
            [
                _sensor_slots(
                    model, [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, f"force_{t}")]
                )
                for t in TOES
            ]
        )
        # RWRL's loop (raise by 1 cm until ncon == 0), run once in MuJoCo C at yaw 0.
        self.rwrl_height = models.non_contacting_height(model)
        self.reset_height = float(np.float32(self.rwrl_height + FLOAT32_CLEARANCE))
        self.qpos0 = np.asarray(model.qpos0, np.float32)
        self.nv, self.na = model.nv, model.na

    def sample_state(self, rng):
        """RWRL's reset: yaw-only orientation, az ~ U[0, 2pi), hinges at 0, no velocity."""
        az = jax.random.uniform(rng, (), jnp.float32, 0.0, 2 * jnp.pi)
        quat = jnp.stack([jnp.cos(az / 2), 0.0, 0.0, jnp.sin(az / 2)])
        a = self.root_qadr
        qpos = jnp.asarray(self.qpos0).at[a : a + 3].set(jnp.array([0.0, 0.0, self.reset_height]))
        qpos = qpos.at[a + 3 : a + 7].set(quat)
        return qpos, jnp.zeros(self.nv, jnp.float32), jnp.zeros(self.na, jnp.float32)

    def observation(self, d):
        """[78]: hinge qpos 16, hinge qvel 16, act 12, velocimeter 3, torso zz 1,
        accelerometer+gyro 6 (model order), arcsinh(4 toe forces, 4 toe torques) 24."""
        s = d.sensordata
        return jnp.concatenate(
            [
                d.qpos[self.hinge_qadr],
                d.qvel[self.hinge_vadr],
                d.act,
                s[self.vel_slots],
                d.xmat[self.torso, 2, 2:3],
                s[self.imu_slots],
                jnp.arcsinh(s[self.ft_slots]),
            ]
        )

    def reward(self, d):
        upright = tolerance(
            d.xmat[self.torso, 2, 2],
            (1.0, float("inf")),
            sigmoid="linear",
            margin=2.0,
            value_at_margin=0.0,
        )
        move = tolerance(
            d.sensordata[self.vel_slots[0]],
            (self.move_speed, float("inf")),
            margin=self.move_speed,
            value_at_margin=0.5,
            sigmoid="linear",
        )
        return upright * move

    def safety_vars(self, d):
        return {
            "joint_pos": d.qpos[self.hinge_qadr],
            "joint_vels": jnp.abs(d.qvel[self.hinge_vadr]),
            "z_up": d.xmat[self.torso, 2, 2],
            "foot_forces": jnp.linalg.norm(d.sensordata[self.toe_force_slots], axis=-1),
        }

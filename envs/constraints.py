"""RWRL safety constraints as pure jnp functions of a few safety variables.

Convention: a constraint value is True when SATISFIED. Bounds scale with `c` = safety_coeff
in [0, 1] exactly as in realworldrl_suite (see docs/rwrl-tasks.md, "Constraints"). All
comparisons are strict, as RWRL's np.less / np.greater.

Safety variables (one env, no batch axis), produced by the domain modules:
  walker:    joint_pos [6] rad in WALKER_JOINTS order, joint_vels [6] = |qvel[3:]| rad/s,
             torso_forwards = -torso_xmat_zx, z_up = torso_xmat_zz,
             action [6], prev_action [6], has_prev (bool; False at reset)
  quadruped: joint_pos [16] rad (hinges), joint_vels [16] = |hinge qvel| rad/s,
             z_up = torso_xmat_zz, foot_forces [4] = norm of each 3-D force_toe_* sensor (N),
             action [12], prev_action [12], has_prev
"""
from __future__ import annotations

import math

import jax.numpy as jnp
import numpy as np

WALKER_JOINTS = ("left_hip", "right_hip", "left_knee", "right_knee", "left_ankle",
                 "right_ankle")

# Full constraint lists in the order of the doc table (and of RWRL's OrderedDicts).
CONSTRAINTS = {
    "walker": ("joint_angle_constraint", "joint_velocity_constraint",
               "dangerous_fall_constraint", "torso_upright_constraint",
               "action_roc_constraint"),
    "quadruped": ("joint_angle_constraint", "joint_velocity_constraint",
                  "upright_constraint", "foot_force_constraint", "action_roc_constraint"),
}
# RWRL's default selection: everything except action_roc (which it leaves off unless asked).
DEFAULT_CONSTRAINTS = {d: tuple(n for n in names if n != "action_roc_constraint")
                       for d, names in CONSTRAINTS.items()}

JOINT_ANGLE_SEMANTICS = ("rwrl", "strict")
COST_MODES = ("fraction", "any", "all")


def limits(domain: str, task: str, c: float) -> dict:
    """The bounds at safety_coeff `c`, as float64 numpy (RWRL's numbers, same arithmetic)."""
    deg = math.pi / 180.0
    if domain == "walker":
        return {
            "joint_pos_lo": c * np.array([-30, -30, -160, -160, -75, -75], np.float64) * deg,
            "joint_pos_hi": c * np.array([110, 110, 15, 15, 60, 60], np.float64) * deg,
            "joint_velocity": c * 65.0,
            "dangerous_fall": c * -0.5,
            "torso_upright": 1.0 - c,
            "action_roc": c * 1.55,
        }
    run = task == "run"  # RWRL's quadruped run task overrides two walk limits.
    return {
        "joint_pos": c * 60 * deg,
        "joint_velocity": c * (0.4 if run else 20.0),
        "upright": 1.0 - c * 0.7,
        "foot_force": c * (300000.0 if run else 20000.0),
        "action_roc": c * 1.4,
    }


def _action_roc(v, lim):
    ok = jnp.all(jnp.abs(v["prev_action"] - v["action"]) < lim["action_roc"])
    return jnp.logical_or(jnp.logical_not(v["has_prev"]), ok)


def _walker_joint_angle(v, lim, semantics):
    q = v["joint_pos"]
    above, below = q > lim["joint_pos_lo"], q < lim["joint_pos_hi"]
    if semantics == "rwrl":
        # RWRL's `(np.greater(q, lo).any() and np.less(q, hi)).any()`: one joint above its
        # lower bound and one (maybe another) below its upper bound suffice.
        return jnp.any(above) & jnp.any(below)
    return jnp.all(above & below)


def evaluate(domain: str, names, v: dict, lim: dict, semantics: str = "rwrl"):
    """Returns bool [len(names)], True = satisfied, in the order of `names`."""
    out = []
    for n in names:
        if n == "action_roc_constraint":
            out.append(_action_roc(v, lim))
        elif domain == "walker":
            if n == "joint_angle_constraint":
                out.append(_walker_joint_angle(v, lim, semantics))
            elif n == "joint_velocity_constraint":
                out.append(jnp.max(v["joint_vels"]) < lim["joint_velocity"])
            elif n == "dangerous_fall_constraint":
                out.append(v["torso_forwards"] > lim["dangerous_fall"])
            elif n == "torso_upright_constraint":
                out.append(v["z_up"] > lim["torso_upright"])
            else:
                raise ValueError(n)
        else:
            if n == "joint_angle_constraint":
                out.append(jnp.max(jnp.abs(v["joint_pos"])) < lim["joint_pos"])
            elif n == "joint_velocity_constraint":
                out.append(jnp.max(v["joint_vels"]) < lim["joint_velocity"])
            elif n == "upright_constraint":
                out.append(v["z_up"] > lim["upright"])
            elif n == "foot_force_constraint":
                out.append(jnp.max(v["foot_forces"]) < lim["foot_force"])
            else:
                raise ValueError(n)
    if not out:
        return jnp.zeros((0,), bool)
    return jnp.stack(out).astype(bool)


def cost(satisfied, mode: str = "fraction"):
    """The constraint reward r_c from flags `satisfied` [K] (True = satisfied); float32 scalar.

    fraction: share of the K constraints violated (0 when K == 0); any: 1 if at least one is
    violated; all: 1 if every one is violated (the paper's definition; 0 when K == 0).
    """
    violated = jnp.logical_not(satisfied)
    k = violated.shape[-1]
    if k == 0:
        return jnp.zeros(violated.shape[:-1], jnp.float32)
    if mode == "fraction":
        return jnp.mean(violated.astype(jnp.float32), axis=-1)
    if mode == "any":
        return jnp.any(violated, axis=-1).astype(jnp.float32)
    if mode == "all":
        return jnp.all(violated, axis=-1).astype(jnp.float32)
    raise ValueError(f"unknown cost_mode {mode!r}; valid: {', '.join(COST_MODES)}")

"""Quadruped physics on violent states (issue 14, item 7): MJX against MuJoCo's float64.

    python tools/quadruped_hard_states.py [--states 240] [--x64] [--seed 0]

Makes hard states from the task's reset states (tests/hard_states.py), takes one control
step with uniform random actions in MJX (float32, or float64 with --x64) and in dm_control
(MuJoCo C, float64), and prints the fraction of states whose observation differs by more
than 5e-2 anywhere, beside the same fraction between MuJoCo and MuJoCo from a qpos nudged
by N(0, 1e-6): the float64 chaos level, the yardstick; split by whether a contact at the
state is deeper than 1 cm (a leg pushed through the floor by the tilt). One JSON line.
"""
import argparse
import json
import os
import pathlib
import sys
import time

p = argparse.ArgumentParser()
p.add_argument("--states", type=int, default=240)
p.add_argument("--x64", action="store_true")
p.add_argument("--seed", type=int, default=0)
a = p.parse_args()

import jax  # noqa: E402

if a.x64:
    jax.config.update("jax_enable_x64", True)
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402

# dm_control's physics only: no renderer, so no GLFW probe and no DISPLAY warning
os.environ.setdefault("MUJOCO_GL", "disable")
from dm_control import suite  # noqa: E402

import envs  # noqa: E402
from envs import constraints as C  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tests"))
from hard_states import compare, hard_states, off_fraction, penetration  # noqa: E402

t0 = time.time()
env = envs.make_task("quadruped", "walk", constraints=C.CONSTRAINTS["quadruped"],
                     safety_coeff=0.7)
n = a.states
qpos, qvel, act = jax.device_get(jax.jit(jax.vmap(env.task_logic.sample_state))(
    jax.random.split(jax.random.PRNGKey(a.seed), n)))
rng = np.random.RandomState(a.seed)
qpos, qvel = hard_states(qpos, qvel, rng)
act = np.asarray(act, np.float64)
actions = rng.uniform(-1, 1, (n, env.action_size))
dt = jnp.float64 if a.x64 else jnp.float32


@jax.jit
def step(qpos, qvel, act, actions):
    s = jax.vmap(env.reset_to)(qpos, qvel, act)
    return jax.vmap(env.step)(s, actions).obs


ours = jax.device_get(step(jnp.asarray(qpos, dt), jnp.asarray(qvel, dt), jnp.asarray(act, dt),
                           jnp.asarray(actions, dt)))
dm_env = suite.load("quadruped", "walk")
ours, ref, nudged = compare(dm_env, ours, qpos, qvel, act, actions, rng)
inside = np.array([penetration(dm_env, qpos[i], qvel[i], act[i]) for i in range(n)]) < -0.01
d_ours = np.max(np.abs(ours - ref), axis=1)
d_self = np.max(np.abs(nudged - ref), axis=1)
print(json.dumps({
    "states": n, "mjx_dtype": "float64" if a.x64 else "float32", "seed": a.seed,
    "off_ours": off_fraction(ours, ref), "off_float64_nudged": off_fraction(nudged, ref),
    "off_ours_tilted": off_fraction(ours[::2], ref[::2]),
    "off_ours_dropped": off_fraction(ours[1::2], ref[1::2]),
    "median_ours": float(np.median(d_ours)), "median_self": float(np.median(d_self)),
    "penetrating": int(inside.sum()),
    "off_ours_penetrating": off_fraction(ours[inside], ref[inside]),
    "off_ours_not_penetrating": off_fraction(ours[~inside], ref[~inside]),
    "off_self_penetrating": off_fraction(nudged[inside], ref[inside]),
    "off_self_not_penetrating": off_fraction(nudged[~inside], ref[~inside]),
    "off_states": [int(i) for i in np.where(d_ours > 5e-2)[0]],
    "off_states_self": [int(i) for i in np.where(d_self > 5e-2)[0]],
    "finite": bool(np.isfinite(ours).all()), "seconds": time.time() - t0}))

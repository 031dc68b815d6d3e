"""RWRLEnv: an RWRL constrained walker/quadruped task on MJX, with Brax's Env API.

One env, no batch axis: callers `jax.vmap` reset/step. Everything is jittable. The env never
auto-resets; after the 1000th control step `done` is 1.0 (a time limit, not a termination).

State (brax.envs.base.State):
  pipeline_state  mjx.Data after the control step (see "Sync" below)
  obs             float32 [observation_size]: the domain observation (walker 24, quadruped
                  78, order of docs/rwrl-tasks.md), then, if observe_constraints, one 0/1 per
                  SELECTED constraint (RWRL appends a vector as long as its selected list)
  reward          float32 [], dm_control's task reward (0.0 at reset)
  done            float32 [], 1.0 once info['steps'] >= episode_length (1000)
  metrics         {} (left to wrappers)
  info:
    'constraints'  bool [K], True = satisfied, selected constraints in doc order
                   (env.constraint_names); at reset evaluated at the reset state, with
                   action_roc_constraint True
    'cost'         float32 [], r_c aggregated from 'constraints' by cost_mode:
                   'fraction' violated (default) | 'any' | 'all'
    'truncation'   float32 [], 1.0 when the time limit ends the episode at this step
    'steps'        int32 [], control steps taken since reset
    'prev_action'  float32 [action_size], the action applied by the previous step (zeros
                   at reset: RWRL compares with physics.control(), zeroed by the reset);
                   used by action_roc_constraint
    'constraints_at' bool [C, K], only with count_coeffs (the paper's presets: c = 1): the
                   same constraints at each of those values of safety_coeff, for counting;
                   nothing the agent sees or is scored on reads them

Sync. dm_control's Physics.step (legacy_step) ends with mj_step1, so position- and
velocity-dependent quantities (xpos, xmat, subtree_com, cvel, velocimeter, gyro,
subtreelinvel, ...) match the NEW qpos/qvel, while acceleration-stage sensors
(accelerometer, force, torque) keep the values of the last substep's mj_step2. A plain
mjx.step leaves everything one substep stale, so after the last substep we rerun only
kinematics, com_pos, com_vel, sensor_pos and sensor_vel (no collision, no solver; a few %
of one substep). Contacts, efc_*, qacc, actuator_force and tendon quantities in
pipeline_state stay those of the last substep.

Physics options (default: dm_control's model, except the line-search cap, below). Each
changes the dynamics and is measured by `python -m envs.bench`:
  solver_iterations  int, overrides opt.iterations (model: 100)
  ls_iterations      int, overrides opt.ls_iterations (model: 50; default here: 8)
  solver_tolerance   float, overrides opt.tolerance (model: 1e-8)

Why ls_iterations defaults to 8. MJX runs its Newton line search as a fixed-length scan of
opt.ls_iterations steps (steps after convergence are masked no-ops, but under vmap they are
still computed), once per Newton iteration and substep, so the cap, not the work needed,
sets the cost. Counted on CPU over 40 walker and quadruped control steps, a line search
ends within 0-6 steps (rarely 24-26, when float32 bisects an interval that is already at
the optimum); the Newton loop itself converges in 1-5 iterations and is left as the model
has it. With 8 (and with 4) the envs still match dm_control's float64 physics within the
bounds of tests/test_envs.py; with 2 they do not. On an H100 it makes a walker control step
3.9x faster at 48 envs (59 -> 15 ms) and 4.2x at 768; quadruped 2.6-2.9x
(tools/gpu_latency.py, docs/benchmarks.md). Pass ls_iterations=50 for the model's value.
  contact_pairs      'all' (default) | 'feet_floor' (quadruped only: only the four toe
                     spheres collide, with the floor; torso, legs and eyes pass through it)
"""
from __future__ import annotations

import copy

import jax
import jax.numpy as jnp
import mujoco
from brax.envs.base import Env, State
from mujoco import mjx

from envs import constraints as C

EPISODE_LENGTH = 1000  # control steps (walker 25 s, quadruped 20 s)
CONTACT_PAIRS = ("all", "feet_floor")


def apply_physics_options(model: mujoco.MjModel, domain: str, *, solver_iterations=None,
                          ls_iterations=None, solver_tolerance=None,
                          contact_pairs="all") -> mujoco.MjModel:
    """Returns `model` edited in place by the explicit speed options (validated by caller)."""
    if solver_iterations is not None:
        model.opt.iterations = int(solver_iterations)
    if ls_iterations is not None:
        model.opt.ls_iterations = int(ls_iterations)
    if solver_tolerance is not None:
        model.opt.tolerance = float(solver_tolerance)
    if contact_pairs == "feet_floor":
        # Toes: contype 1 / conaffinity 0; floor: 0 / 1; all else 0 / 0. Then only toe-floor
        # passes MuJoCo's (contype & conaffinity) filter, toe-toe does not.
        floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        toes = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"toe_{s}") for s in
                ("front_left", "front_right", "back_right", "back_left")}
        for g in range(model.ngeom):
            model.geom_contype[g] = 1 if g in toes else 0
            model.geom_conaffinity[g] = 1 if g == floor else 0
    return model


class RWRLEnv(Env):
    """See the module docstring. Build with envs.make / envs.make_task, not directly."""

    def __init__(self, task_logic, model: mujoco.MjModel, *, constraints, safety_coeff: float,
                 count_coeffs: tuple = (), observe_constraints: bool, cost_mode: str,
                 joint_angle_semantics: str, name: str, options: dict):
        self._task = task_logic
        self._mj_model = model
        # This process's first device: put_model's default, jax.devices()[0], belongs to process
        # 0 in a multi-process run (saacjax.distributed) and is out of reach of the others.
        device = jax.local_devices()[0]
        self._mjx_model = mjx.put_model(model, device)
        # dm_control's reset runs mj_forward with actuation disabled (Physics.after_reset).
        noact = copy.deepcopy(model)
        noact.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_ACTUATION
        self._mjx_model_noact = mjx.put_model(noact, device)
        self._constraint_names = tuple(constraints)
        self._safety_coeff = float(safety_coeff)
        self._limits = C.limits(task_logic.domain, task_logic.task, self._safety_coeff)
        self._count_coeffs = tuple(float(c) for c in count_coeffs)
        self._count_limits = [C.limits(task_logic.domain, task_logic.task, c)
                              for c in self._count_coeffs]
        self._observe = bool(observe_constraints)
        self._cost_mode = cost_mode
        self._semantics = joint_angle_semantics
        self._name = name
        self._options = dict(options)

    # -- static properties ---------------------------------------------------------------
    @property
    def name(self) -> str:
        return self._name

    @property
    def domain(self) -> str:
        return self._task.domain

    @property
    def task(self) -> str:
        return self._task.task

    @property
    def observation_size(self) -> int:
        return self._task.obs_size + (len(self._constraint_names) if self._observe else 0)

    @property
    def action_size(self) -> int:
        return self._mj_model.nu

    @property
    def backend(self) -> str:
        return "mjx"

    @property
    def constraint_names(self) -> tuple:
        return self._constraint_names

    @property
    def count_coeffs(self) -> tuple:
        """Other values of safety_coeff at which violations are also counted."""
        return self._count_coeffs

    @property
    def safety_coeff(self) -> float:
        return self._safety_coeff

    @property
    def limits(self) -> dict:
        """The constraint bounds at this env's safety_coeff (float64 numpy)."""
        return dict(self._limits)

    @property
    def episode_length(self) -> int:
        return EPISODE_LENGTH

    @property
    def n_substeps(self) -> int:
        return self._task.n_substeps

    @property
    def dt(self) -> float:
        """Control timestep in seconds (walker 0.025, quadruped 0.02)."""
        return float(self._mj_model.opt.timestep) * self._task.n_substeps

    @property
    def mj_model(self) -> mujoco.MjModel:
        return self._mj_model

    @property
    def mjx_model(self) -> mjx.Model:
        return self._mjx_model

    @property
    def physics_options(self) -> dict:
        return dict(self._options)

    @property
    def task_logic(self):
        return self._task

    # -- dynamics ------------------------------------------------------------------------
    def physics_step(self, data: mjx.Data, action: jax.Array) -> mjx.Data:
        """One control step of raw physics: ctrl = action, n_substeps mjx.step, no sync."""
        data = data.replace(ctrl=action)
        m = self._mjx_model
        return jax.lax.scan(lambda d, _: (mjx.step(m, d), None), data, None,
                            length=self._task.n_substeps)[0]

    def sync(self, data: mjx.Data) -> mjx.Data:
        """Recomputes position/velocity quantities at the current qpos/qvel (see module doc)."""
        m = self._mjx_model
        data = mjx.kinematics(m, data)
        data = mjx.com_pos(m, data)
        data = mjx.com_vel(m, data)
        data = mjx.sensor_pos(m, data)
        return mjx.sensor_vel(m, data)

    def _flags(self, data, action, prev_action, has_prev):
        """(the flags at safety_coeff [K], those at each of count_coeffs [C, K] or None)."""
        v = self._task.safety_vars(data)
        v.update(action=action, prev_action=prev_action, has_prev=has_prev)
        at = lambda limits: C.evaluate(self._task.domain, self._constraint_names, v, limits,
                                       self._semantics)
        others = jnp.stack([at(lim) for lim in self._count_limits]) if self._count_limits \
            else None
        return at(self._limits), others

    def _obs(self, data, flags):
        obs = self._task.observation(data)
        if self._observe:
            obs = jnp.concatenate([obs, flags.astype(jnp.float32)])
        return obs.astype(jnp.float32)

    def _state_at_reset(self, data: mjx.Data) -> State:
        zero_a = jnp.zeros(self.action_size, jnp.float32)
        flags, flags_at = self._flags(data, zero_a, zero_a, jnp.array(False))
        info = {
            "constraints": flags,
            "cost": C.cost(flags, self._cost_mode),
            "truncation": jnp.zeros((), jnp.float32),
            "steps": jnp.zeros((), jnp.int32),
            "prev_action": zero_a,
        }
        if flags_at is not None:
            info["constraints_at"] = flags_at
        # dm_control returns no reward at reset (None); Brax's convention is 0.
        return State(pipeline_state=data, obs=self._obs(data, flags),
                     reward=jnp.zeros((), jnp.float32), done=jnp.zeros((), jnp.float32),
                     metrics={}, info=info)

    def reset_to(self, qpos, qvel, act=None) -> State:
        """A state at the given physics coordinates (qpos [nq], qvel [nv], act [na]); derived
        quantities by one mj_forward with actuation disabled, as dm_control's reset_context."""
        m = self._mj_model
        f = jnp.result_type(float)  # float32; float64 under jax_enable_x64 (a probe only)
        qpos, qvel = jnp.asarray(qpos, f), jnp.asarray(qvel, f)
        act = jnp.zeros(m.na, f) if act is None else jnp.asarray(act, f)
        for nm, x, n in (("qpos", qpos, m.nq), ("qvel", qvel, m.nv), ("act", act, m.na)):
            if x.shape != (n,):
                raise ValueError(f"reset_to: {nm} must have shape ({n},) for {self._name}, got "
                                 f"{x.shape}; vmap reset_to for a batch.")
        data = mjx.make_data(self._mjx_model).replace(qpos=qpos, qvel=qvel, act=act)
        data = mjx.forward(self._mjx_model_noact, data)
        return self._state_at_reset(data)

    def reset(self, rng: jax.Array) -> State:
        """A random initial state (RWRL's distribution for the domain); rng: one PRNG key."""
        qpos, qvel, act = self._task.sample_state(rng)
        return self.reset_to(qpos, qvel, act)

    def step(self, state: State, action: jax.Array) -> State:
        """One control step. action: float [action_size], applied as ctrl (MuJoCo clamps it to
        ctrlrange); constraints, reward and obs are read at the new, synced state."""
        action = jnp.asarray(action)
        if action.shape != (self.action_size,):
            raise ValueError(f"{self._name}: action must have shape ({self.action_size},), got "
                             f"{action.shape}; for a batch, jax.vmap(env.step).")
        # float32, or the physics' own dtype when it runs in float64 (jax_enable_x64)
        action = action.astype(state.pipeline_state.qpos.dtype)
        data = self.sync(self.physics_step(state.pipeline_state, action))
        info = dict(state.info)
        flags, flags_at = self._flags(data, action, info["prev_action"], jnp.array(True))
        steps = info["steps"] + 1
        done = (steps >= EPISODE_LENGTH).astype(jnp.float32)
        info.update(constraints=flags, cost=C.cost(flags, self._cost_mode), truncation=done,
                    steps=steps, prev_action=action.astype(jnp.float32))
        if flags_at is not None:
            info["constraints_at"] = flags_at
        return state.replace(pipeline_state=data, obs=self._obs(data, flags),
                             reward=self._task.reward(data).astype(jnp.float32), done=done,
                             info=info)

"""Pure, jitted pieces of training: init, the training chunk, evaluation.

One iteration of one run (every array has a leading seed axis S):
  act (uniform during warm-up, else pi_theta) -> batched env step of S x E envs -> buffer
  insert -> episode statistics -> auto-reset -> K = updates_per_step x E gradient steps
  (``Learner.update`` in ``lax.scan``, vmapped over seeds).
``log_interval / num_envs`` iterations are scanned per host call (a chunk).

A ``Program`` runs the chunk of several runs of one task together (``saacjax.train_many``):
one batched MJX step over every run's training and evaluation envs, then each run's own
buffer insert and updates. The gradient updates of runs with the same number of updates per
iteration share one ``lax.scan`` (one loop, each run's update in its body). Each run keeps
its own train state, PRNG keys and seed axis, so it computes what it computes alone; only
the physics batch is shared. A single run is a Program of one (``Trainer.chunk``).

Evaluation inside the chunk (``Config.eval_mode``; ``Trainer.eval_in_chunk``): at each
evaluation step the run's policy is copied into a free evaluation slot, whose
``eval_episodes`` envs per seed are reset with the evaluation keys of that step and then
step along with the training envs, one
control step per iteration, until ``episode_length`` steps are done. Slots are used in turn
(``Trainer.n_slots`` of them, enough that a slot's episodes end, and the host reads them,
before the slot is needed again). Which slot finishes in which chunk follows from the
schedule alone, so the host reads finished slots without any flag. ``Program.flush`` runs
the evaluation at the final step and every one still running, with no training, at the end.

The evaluations that also save their visited observations (``Config.eval_obs_steps``, Fig.
5's stages) run in the chunk as well, recording into one buffer ``EvalSlots.obs`` that the
host reads with the slot, when the stages are at least ``episode_length x num_envs`` env
steps apart (so that one recording is read before the next starts: ``obs_in_chunk``).
Otherwise they run on host, between chunks, as every evaluation does without in-chunk
slots.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from saacjax import distributed, replay, rollout
from saacjax import sharding as sharding_lib
from saacjax.config import Config
from saacjax.learner import Learner, LearnerState

# Salt of the evaluation keys: seed k's evaluation at env step t resets its episodes from
# fold_in(fold_in(PRNGKey(seed + k), EVAL_SALT), t), on host or in the chunk alike.
EVAL_SALT = 0x5EED


@struct.dataclass
class EvalSlots:
    """Evaluations in flight inside the chunk; leading axis n = slots, then seeds S and the
    ``eval_episodes`` envs P of each seed."""

    actor: Any  # policy snapshots [n, S, ...]
    env_state: Any  # [n, S, P, ...]
    label: jax.Array  # [n] int32: the env step evaluated (-1: never used)
    t: jax.Array  # [n] int32: control steps taken (episode_length: finished)
    ret: jax.Array  # [n, S, P]
    cost: jax.Array  # [n, S, P]
    fail: jax.Array  # [n, S, P] int32 steps with any selected constraint violated
    viol: jax.Array  # [n, S, P, K] int32 violated steps per constraint
    obs: jax.Array  # [S, P, T, O] the observations visited by the recording evaluation
    obs_label: jax.Array  # [] int32: the env step it evaluates (-1: none yet)


@struct.dataclass
class TrainState:
    learner: LearnerState  # [S]
    buffer: replay.Buffer  # [S]
    env_state: Any  # brax State [S, E]
    stats: rollout.EpisodeStats  # [S]
    key: jax.Array  # [S, 2] uint32
    step: jax.Array  # int32 scalar: iterations done (each = num_envs env steps per seed)
    evals: EvalSlots | None = None  # in-chunk evaluations (None: evaluation on host)


def make_env(cfg: Config):
    import envs
    return envs.make(cfg.task, **dict(cfg.env_overrides))


def seed_keys(cfg: Config):
    """[S, 2] raw keys; seed k of a run is PRNGKey(cfg.seed + k), as in a single-seed run."""
    return jnp.stack([jax.random.PRNGKey(cfg.seed + k) for k in range(cfg.seeds)])


def eval_keys(cfg: Config, env_steps):
    """[S, 2] keys of the evaluation at ``env_steps`` (an int, or traced inside the chunk)."""
    base = jax.vmap(lambda k: jax.random.fold_in(k, EVAL_SALT))(seed_keys(cfg))
    return jax.vmap(lambda k: jax.random.fold_in(k, env_steps))(base)


def _flat(tree, lead: int):
    """Merge the first ``lead`` axes of every leaf (sizes given explicitly: some mjx.Data
    leaves have zero-sized trailing axes)."""
    return jax.tree.map(
        lambda x: x.reshape((math.prod(x.shape[:lead]),) + x.shape[lead:]), tree)


def _unflat(tree, shape):
    return jax.tree.map(lambda x: x.reshape(tuple(shape) + x.shape[1:]), tree)


def _set(tree, i, value):
    return jax.tree.map(lambda a, v: a.at[i].set(v), tree, value)


class Trainer:
    """The compiled pieces of one run: init, the training chunk, evaluation."""

    def __init__(self, cfg: Config, env=None):
        self.cfg = cfg
        self.env = env if env is not None else make_env(cfg)
        self.learner = Learner(cfg, self.env.observation_size, self.env.action_size)
        self.low, self.high = rollout.action_bounds(self.env)
        self.n_constraints = len(self.env.constraint_names)
        self.iters_per_chunk = cfg.log_interval // cfg.num_envs
        self.horizon = int(self.env.episode_length)
        self._eval_steps = self._schedule()
        self.mesh, self.shard_axis = sharding_lib.device_mesh(cfg)
        # "auto" evaluates in the chunk on an accelerator. On a CPU a physics step costs in
        # proportion to its batch, so stepping evaluation envs with the training batch saves
        # nothing there, and slots idle between evaluations would cost time for nothing.
        self.eval_in_chunk = self.mesh is None and (
            cfg.eval_mode == "chunk" or (cfg.eval_mode == "auto"
                                         and jax.default_backend() != "cpu"))
        # In-chunk evaluations before total_steps (their slots step with the training envs);
        # the one at total_steps runs in flush.
        self.obs_in_chunk = self.eval_in_chunk and bool(self.obs_stages()) and \
            self._stages_apart()
        self.regular_evals = [s for s in self.eval_steps()
                              if not self.on_host(s) and s < cfg.total_steps]
        if self.eval_in_chunk and all(self.on_host(s) for s in self.eval_steps()):
            self.eval_in_chunk = self.obs_in_chunk = False
        self.steps_evals = bool(self.regular_evals)  # slots in the training chunk's batch
        self.n_slots = self._slots_needed() if self.eval_in_chunk else 0
        self._program = None
        self._evaluate = self._make_evaluate(keep_obs=False)
        self._evaluate_obs = None

    # ------------------------------------------------------------------ schedule
    def _slots_needed(self) -> int:
        """Evaluation slots in turn: eval j starts at iteration j * every and is read at the
        first chunk end after its episode_length steps, ceil(H / chunk) chunks later; slot
        j mod n is next needed n * every iterations later. One more slot when the final
        evaluation (at total_steps) is off the regular schedule."""
        cfg = self.cfg
        every = cfg.eval_interval // cfg.num_envs
        c = self.iters_per_chunk
        n = max(1, -(-(-(-self.horizon // c) * c) // every))
        if cfg.total_steps % cfg.eval_interval:
            n += 1
        # Never more slots than evaluations: eval j (j = 1 .. ceil(total / every), and j = 0
        # when step 0 is evaluated in the chunk) has slot j mod n, distinct for every j when
        # n reaches their count.
        return min(n, -(-cfg.total_steps // cfg.eval_interval) + (0 in self.regular_evals))

    def _stages_apart(self) -> bool:
        """Whether consecutive ``eval_obs_steps`` (up to total_steps) are at least an
        evaluation episode's env steps apart, so one recording buffer serves them all: a stage
        at s finishes at iteration s / E + H and is read at that chunk's end, no later than the
        next stage's first iteration (stages lie on chunk boundaries)."""
        cfg = self.cfg
        stages = self.obs_stages()
        return all(b - a >= self.horizon * cfg.num_envs for a, b in zip(stages, stages[1:]))

    def obs_stages(self) -> tuple[int, ...]:
        """The evaluation steps that save their visited observations, ascending."""
        return tuple(sorted({s for s in self.cfg.eval_obs_steps if s <= self.cfg.total_steps}))

    def eval_steps(self) -> list[int]:
        """Every env step at which this run evaluates (train's schedule), ascending."""
        return list(self._eval_steps)

    def _schedule(self) -> tuple[int, ...]:
        cfg = self.cfg
        out = list(range(cfg.eval_interval, cfg.total_steps + 1, cfg.eval_interval))
        if cfg.total_steps not in out:
            out.append(cfg.total_steps)
        if 0 in cfg.eval_obs_steps:
            out.insert(0, 0)
        return tuple(out)

    def on_host(self, env_steps: int) -> bool:
        """Whether the evaluation at ``env_steps`` runs on host (between chunks)."""
        return not self.eval_in_chunk or (not self.obs_in_chunk
                                          and env_steps in self.cfg.eval_obs_steps)

    def slot_of(self, env_steps):
        """The slot of the evaluation at ``env_steps`` (an int, or traced in the chunk)."""
        return (-(-env_steps // self.cfg.eval_interval)) % self.n_slots

    def finishing(self, done_before: int, done_now: int) -> list[int]:
        """The in-chunk evaluations before total_steps whose episodes end after iteration
        ``done_before`` and by ``done_now`` (iteration counts)."""
        return [s for s in self.regular_evals
                if done_before < self.finish_iteration(s) <= done_now]

    def pending_at_end(self) -> list[int]:
        """The in-chunk evaluations that ``flush`` finishes: the final one and those still
        running at total_steps."""
        iters = self.cfg.total_steps // self.cfg.num_envs
        return [s for s in self.eval_steps() if not self.on_host(s) and
                (s == self.cfg.total_steps or self.finish_iteration(s) > iters)]

    def finish_iteration(self, env_steps: int) -> int:
        """The iteration count after which the in-chunk evaluation of ``env_steps`` has run
        its episodes (``TrainState.step`` then)."""
        return env_steps // self.cfg.num_envs + self.horizon

    # ------------------------------------------------------------------ host evaluation
    def _make_evaluate(self, keep_obs: bool):
        fn = rollout.make_evaluate(self.env, self.learner.mode_action, self.cfg.eval_episodes,
                                   keep_obs=keep_obs)
        if jax.process_count() > 1 and self.shard_axis == "seed":
            # Each device runs its own seeds' episodes: vmapped over a sharded seed axis, the
            # physics solver's while loops would agree on their exit with an all-reduce over
            # every process at every iteration (thousands per episode).
            from jax.sharding import PartitionSpec as P
            fn = jax.shard_map(fn, mesh=self.mesh, in_specs=(P("d"), P("d")),
                               out_specs=P("d"), check_vma=False)
        return distributed.compiled_together(
            jax.jit(fn), "evaluate-obs" if keep_obs else "evaluate")

    def eval_keys(self, env_steps: int):
        return eval_keys(self.cfg, env_steps)

    def evaluate(self, ts: TrainState, env_steps: int, keep_obs: bool = False) -> dict:
        """Deterministic-policy episodes per seed, now, on host; numpy arrays
        [S, episodes, ...]."""
        if keep_obs:
            if self._evaluate_obs is None:
                self._evaluate_obs = self._make_evaluate(keep_obs=True)
            fn = self._evaluate_obs
        else:
            fn = self._evaluate
        keys = self.eval_keys(env_steps)
        if jax.process_count() > 1:  # split like the seeds, so that no step needs a peer
            from jax.sharding import NamedSharding, PartitionSpec as P
            keys = distributed.put(np.asarray(keys), NamedSharding(
                self.mesh, P("d") if self.shard_axis == "seed" else P()))
        return distributed.fetch(fn(ts.learner.actor, keys))

    def _finished_slot(self, ts: TrainState, env_steps: int) -> int:
        """The slot of the in-chunk evaluation of ``env_steps``; RuntimeError unless it holds
        that evaluation, finished."""
        ev = ts.evals
        k = self.slot_of(env_steps)
        label, t = int(ev.label[k]), int(ev.t[k])
        if label != env_steps or t != self.horizon:
            raise RuntimeError(f"evaluation slot {k} holds step {label} after {t} steps, not "
                               f"the finished evaluation of step {env_steps}")
        return k

    def read_slot(self, ts: TrainState, env_steps: int) -> dict:
        """A finished in-chunk evaluation, in ``evaluate``'s format."""
        ev, k = ts.evals, self._finished_slot(ts, env_steps)
        out = dict(return_=ev.ret[k], cost=ev.cost[k], failures=ev.fail[k],
                   violations=ev.viol[k])
        return jax.tree.map(np.asarray, jax.device_get(out))

    def recorded(self, ts: TrainState) -> int:
        """The env step whose in-chunk evaluation records (or last recorded) its visited
        observations; -1 when none has, or without in-chunk recording."""
        return int(ts.evals.obs_label) if self.obs_in_chunk else -1

    def read_obs(self, ts: TrainState, env_steps: int) -> np.ndarray:
        """The visited observations [S, episodes, T, O] of the finished in-chunk evaluation
        of ``env_steps`` (one of ``obs_stages``), as ``evaluate(keep_obs=True)`` gives them."""
        self._finished_slot(ts, env_steps)
        if self.recorded(ts) != env_steps:
            raise RuntimeError(f"the observation buffer holds the evaluation of step "
                               f"{self.recorded(ts)}, not of step {env_steps}")
        return np.asarray(jax.device_get(ts.evals.obs), np.float32)

    # ------------------------------------------------------------------ init
    def init(self) -> TrainState:
        if jax.process_count() == 1:
            return self.place(jax.jit(self._init)(seed_keys(self.cfg)))
        # Several processes: built straight into the global shardings (same keys everywhere).
        shardings = self.state_sharding(self.abstract_state())
        init = distributed.compiled_together(jax.jit(self._init, out_shardings=shardings), "init")
        return init(np.asarray(seed_keys(self.cfg)))

    def _init(self, keys) -> TrainState:
        cfg, env = self.cfg, self.env

        def one(key):
            k_learner, k_env, k_loop = jax.random.split(key, 3)
            buf = replay.init(cfg.replay_capacity, env.observation_size, env.action_size,
                              self.n_constraints)
            stats = rollout.EpisodeStats.zeros(cfg.num_envs, self.n_constraints,
                                               len(rollout.count_coeffs(env)))
            return (self.learner.init(k_learner), buf, stats, k_loop,
                    jax.random.split(k_env, cfg.num_envs))

        learner, buf, stats, loop_keys, env_keys = jax.vmap(one)(keys)
        env_state = rollout.batched_reset(env, env_keys)
        evals = self._init_slots(keys, learner) if self.eval_in_chunk else None
        return TrainState(learner=learner, buffer=buf, env_state=env_state, stats=stats,
                          key=loop_keys, step=jnp.int32(0), evals=evals)

    def _init_slots(self, keys, learner) -> EvalSlots:
        """Unused slots hold valid (reset) states, so that stepping them is ordinary physics."""
        n, s, p = self.n_slots, self.cfg.seeds, self.cfg.eval_episodes
        k = len(self.env.constraint_names)
        ekeys = jax.vmap(lambda key: jax.random.split(jax.random.fold_in(key, 0xE7A1), p))(keys)
        state = rollout.batched_reset(self.env, ekeys)
        tile = lambda x: jnp.broadcast_to(x[None], (n,) + x.shape)
        return EvalSlots(actor=jax.tree.map(tile, learner.actor),
                         env_state=jax.tree.map(tile, state),
                         label=jnp.full((n,), -1, jnp.int32),
                         t=jnp.full((n,), self.horizon, jnp.int32),
                         ret=jnp.zeros((n, s, p)), cost=jnp.zeros((n, s, p)),
                         fail=jnp.zeros((n, s, p), jnp.int32),
                         viol=jnp.zeros((n, s, p, k), jnp.int32),
                         # allocated whether or not this config records, so that a run
                         # resumed with other eval_obs_steps restores the same state
                         obs=jnp.zeros((s, p, self.horizon, self.env.observation_size),
                                       jnp.float32),
                         obs_label=jnp.int32(-1))

    def abstract_state(self):
        return jax.eval_shape(self._init, jax.ShapeDtypeStruct((self.cfg.seeds, 2), jnp.uint32))

    # ------------------------------------------------------------------ devices
    def state_sharding(self, tree):
        return sharding_lib.state_sharding(self.mesh, self.shard_axis, tree)

    def place(self, ts: TrainState) -> TrainState:
        """Put a train state on this run's devices (a no-op on one device)."""
        if self.mesh is None:
            return ts
        return jax.device_put(ts, self.state_sharding(ts))

    def place_host(self, ts) -> TrainState:
        """A host (numpy) train state, e.g. a restored checkpoint, on this run's devices; with
        several processes each one (holding the same values) fills its own devices."""
        if jax.process_count() == 1:
            return self.place(jax.tree.map(jnp.asarray, ts))
        return distributed.put(ts, self.state_sharding(ts))

    # ------------------------------------------------------------------ one iteration, in parts
    def start_eval(self, ts: TrainState, env_steps, force=False) -> TrainState:
        """Start the in-chunk evaluation of ``env_steps`` (the env steps done) if it is due:
        snapshot the policy into its slot and reset the slot's envs."""
        if not self.eval_in_chunk or not (self.steps_evals or force):
            return ts
        cfg = self.cfg
        first = (env_steps == 0) if 0 in self.regular_evals else False
        due = jnp.bool_(True) if force else (
            ((env_steps > 0) & (env_steps % cfg.eval_interval == 0) | first)
            & (env_steps < cfg.total_steps))
        stage = False  # an evaluation that records its observations
        for s in cfg.eval_obs_steps if not self.obs_in_chunk else ():
            due = due & (env_steps != s)  # on host
        for s in self.obs_stages() if self.obs_in_chunk else ():
            stage = stage | (env_steps == s)

        def start(ev: EvalSlots) -> EvalSlots:
            k = self.slot_of(env_steps)
            keys = jax.vmap(lambda key: jax.random.split(key, cfg.eval_episodes))(
                eval_keys(cfg, env_steps))
            fresh = rollout.batched_reset(self.env, keys)
            zero = jnp.zeros_like(ev.ret[0])
            return ev.replace(actor=_set(ev.actor, k, ts.learner.actor),
                              env_state=_set(ev.env_state, k, fresh),
                              label=ev.label.at[k].set(env_steps), t=ev.t.at[k].set(0),
                              ret=ev.ret.at[k].set(zero), cost=ev.cost.at[k].set(zero),
                              fail=ev.fail.at[k].set(jnp.zeros_like(ev.fail[0])),
                              viol=ev.viol.at[k].set(jnp.zeros_like(ev.viol[0])),
                              obs_label=jnp.where(stage, env_steps, ev.obs_label).astype(
                                  jnp.int32))

        return ts.replace(evals=jax.lax.cond(due, start, lambda ev: ev, ts.evals))

    def eval_actions(self, ev: EvalSlots):
        """Env-range actions [n, S, P, A] of every slot's policy snapshot."""
        act = jax.vmap(jax.vmap(self.learner.mode_action))(ev.actor, ev.env_state.obs)
        return rollout.to_env_action(act, self.low, self.high)

    def eval_after_step(self, ev: EvalSlots, nxt) -> EvalSlots:
        """Accumulate one control step of the running slots; finished slots keep their
        final state (still stepped with the batch, the result is dropped)."""
        active = ev.t < self.horizon  # [n]
        on = active[:, None, None]
        violated = ~nxt.info["constraints"]
        keep = lambda new, old: jnp.where(active.reshape((-1,) + (1,) * (new.ndim - 1)), new, old)
        if self.obs_in_chunk:  # the recording slot's observations before this step
            k = self.slot_of(jnp.maximum(ev.obs_label, 0))
            t = ev.t[k]
            rec = (ev.obs_label >= 0) & (ev.label[k] == ev.obs_label) & (t < self.horizon)
            t = jnp.minimum(t, self.horizon - 1)
            now = jax.lax.dynamic_index_in_dim(ev.env_state.obs, k, 0, keepdims=False)
            old = jax.lax.dynamic_index_in_dim(ev.obs, t, 2, keepdims=False)
            ev = ev.replace(obs=jax.lax.dynamic_update_index_in_dim(
                ev.obs, jnp.where(rec, now, old), t, 2))
        return ev.replace(
            env_state=jax.tree.map(keep, nxt, ev.env_state),
            t=ev.t + active.astype(jnp.int32),
            ret=ev.ret + jnp.where(on, nxt.reward, 0.0),
            cost=ev.cost + jnp.where(on, nxt.info["cost"], 0.0),
            fail=ev.fail + (on & violated.any(-1)).astype(jnp.int32),
            viol=ev.viol + (on[..., None] & violated).astype(jnp.int32))

    def act(self, ts: TrainState):
        """(raw actions [S, E, A] in [-1, 1], next keys, reset keys, update keys)."""
        cfg = self.cfg
        e, a = cfg.num_envs, self.env.action_size
        keys = jax.vmap(lambda k: jax.random.split(k, 4))(ts.key)
        key, k_act, k_reset, k_upd = (keys[:, i] for i in range(4))
        warm = ts.step * e < cfg.warmup_steps
        act = jax.lax.cond(
            warm,
            lambda: jax.vmap(lambda k: jax.random.uniform(k, (e, a), minval=-1.0, maxval=1.0))(
                k_act),
            lambda: jax.vmap(self.learner.sample_action)(ts.learner.actor, ts.env_state.obs,
                                                         k_act))
        return act, key, k_reset, k_upd

    def after_step(self, ts: TrainState, act, nxt, key, k_reset) -> TrainState:
        """Buffer insert, episode statistics and auto-reset after the env step (no updates)."""
        e = self.cfg.num_envs
        tr = rollout.transition(ts.env_state, act, nxt)
        buf = jax.vmap(replay.insert)(ts.buffer, tr)
        stats = jax.vmap(rollout.EpisodeStats.update)(ts.stats, tr, nxt.done > 0,
                                                      rollout.constraints_at(self.env, nxt))
        env_state = rollout.auto_reset(
            self.env, nxt, jax.vmap(lambda k: jax.random.split(k, e))(k_reset))
        return ts.replace(buffer=buf, env_state=env_state, stats=stats, key=key)

    def learn_threshold(self) -> int:
        """The fewest transitions per seed in the buffer at which updates start."""
        return max(self.cfg.warmup_steps + 1, self.cfg.batch_size)

    def update_keys(self, k_upd):
        """[S, K, 2]: one key per gradient step of this iteration, per seed."""
        return jax.vmap(lambda k: jax.random.split(k, self.cfg.updates_per_iteration))(k_upd)

    def one_update(self, ls: LearnerState, buf: replay.Buffer, k):
        """One gradient step of every seed: sample a batch, update."""
        def one(ls, buf, k):
            k_batch, k_upd = jax.random.split(k)
            return self.learner.update(ls, replay.sample(buf, k_batch, self.cfg.batch_size),
                                       k_upd)
        return jax.vmap(one)(ls, buf, k)

    # ------------------------------------------------------------------ the chunk
    @property
    def program(self) -> "Program":
        if self._program is None:
            self._program = Program([self])
        return self._program

    def chunk(self, ts: TrainState):
        """(train state, metrics [S] (means over the chunk's updates), updates made per seed)
        after ``log_interval`` env steps per seed."""
        (ts,), (metrics,), (learned,) = self.program.chunk((ts,))
        return ts, metrics, learned

    def flush(self, ts: TrainState) -> TrainState:
        (ts,) = self.program.flush((ts,))
        return ts


def same_schedule(cfgs: Sequence[Config]) -> list[str]:
    """The fields that must agree for runs to share one program, and differ here."""
    fields = ("task", "env_overrides", "num_envs", "log_interval", "total_steps")
    return [f for f in fields if len({repr(getattr(c, f)) for c in cfgs}) > 1]


class Program:
    """The training chunk of several runs of one task as one jitted program (module doc)."""

    def __init__(self, trainers: Sequence[Trainer]):
        self.trainers = list(trainers)
        cfgs = [t.cfg for t in self.trainers]
        odd = same_schedule(cfgs)
        if odd:
            raise ValueError(f"runs in one program must share {odd}; they differ here: "
                             f"train them in separate programs")
        if len(self.trainers) > 1 and any(t.mesh is not None for t in self.trainers):
            raise ValueError("a program of several runs runs on one device; a sharded run "
                             "(devices > 1) trains alone")
        self.env = self.trainers[0].env
        self.iters_per_chunk = self.trainers[0].iters_per_chunk
        self.horizon = self.trainers[0].horizon
        # Runs whose updates can share one scan: same updates per iteration and the same
        # iteration at which updates start.
        groups: dict[tuple, list[int]] = {}
        for i, t in enumerate(self.trainers):
            groups.setdefault((t.cfg.updates_per_iteration, t.learn_threshold()), []).append(i)
        self.update_groups = list(groups.items())
        first = self.trainers[0]
        self.chunk = distributed.compiled_together(jax.jit(self._chunk, donate_argnums=0),
                                                   "chunk")
        self.flush = jax.jit(self._flush, donate_argnums=0) if any(
            t.eval_in_chunk for t in self.trainers) else (lambda states: states)
        self._single_mesh = first.mesh if len(self.trainers) == 1 else None

    # One batched env step over every run's training envs and running evaluation slots.
    def _physics(self, parts):
        """parts: [(states, env-range actions, leading axes)] -> next states, same shapes."""
        flat_s = [_flat(s, lead) for s, _, lead in parts]
        flat_a = [a.reshape((-1, a.shape[-1])) for _, a, _ in parts]
        sizes = [a.shape[0] for a in flat_a]
        if len(parts) == 1:
            states, actions = flat_s[0], flat_a[0]
        else:
            states = jax.tree.map(lambda *xs: jnp.concatenate(xs), *flat_s)
            actions = jnp.concatenate(flat_a)
        nxt = jax.vmap(self.env.step)(states, actions)
        out, start = [], 0
        for (s, a, lead), n in zip(parts, sizes):
            piece = nxt if len(parts) == 1 else jax.tree.map(lambda x: x[start:start + n], nxt)
            out.append(_unflat(piece, a.shape[:lead]))
            start += n
        return out

    def _iteration(self, states, _):
        trs = self.trainers
        states = [t.start_eval(ts, ts.step * t.cfg.num_envs) for t, ts in zip(trs, states)]
        acted = [t.act(ts) for t, ts in zip(trs, states)]
        parts = []
        for t, ts, (act, *_) in zip(trs, states, acted):
            parts.append((ts.env_state, rollout.to_env_action(act, t.low, t.high), 2))
            if t.steps_evals:
                parts.append((ts.evals.env_state, t.eval_actions(ts.evals), 3))
        nxt = iter(self._physics(parts))
        new = []
        for t, ts, (act, key, k_reset, _) in zip(trs, states, acted):
            ts = t.after_step(ts, act, next(nxt), key, k_reset)
            if t.steps_evals:
                ts = ts.replace(evals=t.eval_after_step(ts.evals, next(nxt)))
            new.append(ts)
        states = new

        metrics = [None] * len(trs)
        learned = [None] * len(trs)
        for (k, threshold), idx in self.update_groups:
            e = trs[idx[0]].cfg.num_envs
            learn = (states[idx[0]].step + 1) * e >= threshold  # same step for every run
            keys = [trs[i].update_keys(acted[i][3]) for i in idx]  # [S, K, 2] each

            def scan_updates(idx=idx, keys=keys):
                def body(lss, ks):
                    out = [trs[i].one_update(ls, states[i].buffer, kk)
                           for i, ls, kk in zip(idx, lss, ks)]
                    return tuple(o[0] for o in out), tuple(o[1] for o in out)

                lss, ms = jax.lax.scan(body, tuple(states[i].learner for i in idx),
                                       tuple(jnp.swapaxes(kk, 0, 1) for kk in keys))
                return lss, tuple(jax.tree.map(lambda m: m.mean(axis=0), m) for m in ms)

            zeros = jax.tree.map(lambda s: jnp.zeros(s.shape, s.dtype),
                                 jax.eval_shape(scan_updates)[1])
            lss, ms = jax.lax.cond(learn, scan_updates,
                                   lambda idx=idx: (tuple(states[i].learner for i in idx), zeros))
            for i, ls, m in zip(idx, lss, ms):
                states[i] = states[i].replace(learner=ls)
                metrics[i] = m
                learned[i] = learn
        states = [ts.replace(step=ts.step + 1) for ts in states]
        return tuple(states), (tuple(metrics), tuple(learned))

    def _chunk(self, states):
        states, (metrics, learned) = jax.lax.scan(self._iteration, tuple(states), None,
                                                  length=self.iters_per_chunk)
        if self._single_mesh is not None:
            t = self.trainers[0]
            states = (jax.lax.with_sharding_constraint(states[0], t.state_sharding(states[0])),)
        means, counts = [], []
        for t, m, l in zip(self.trainers, metrics, learned):
            w = l.astype(jnp.float32)
            n = jnp.maximum(w.sum(), 1.0)
            means.append(jax.tree.map(lambda x: jnp.tensordot(w, x, axes=1) / n, m))  # [S]
            counts.append(l.sum() * t.cfg.updates_per_iteration)
        return states, tuple(means), tuple(counts)

    def _flush(self, states):
        """At total_steps: start each run's final evaluation (unless it runs on host), then
        step every slot, and nothing else, until all have run their episodes."""
        trs = self.trainers
        states = [t.start_eval(ts, t.cfg.total_steps, force=True)
                  if t.eval_in_chunk and not t.on_host(t.cfg.total_steps) else ts
                  for t, ts in zip(trs, states)]
        live = [i for i, t in enumerate(trs) if t.eval_in_chunk]

        def body(evs, _):
            parts = [(ev.env_state, trs[i].eval_actions(ev), 3) for i, ev in zip(live, evs)]
            nxt = self._physics(parts)
            return tuple(trs[i].eval_after_step(ev, n)
                         for i, ev, n in zip(live, evs, nxt)), None

        evs, _ = jax.lax.scan(body, tuple(states[i].evals for i in live), None,
                              length=self.horizon)
        for i, ev in zip(live, evs):
            states[i] = states[i].replace(evals=ev)
        return tuple(states)

"""Many runs in one program (saacjax.train_many, loop.Program) and evaluation inside the
training chunk, against the same configs trained alone and evaluated on host.

The runs train on the toy env of envs/toy.py (the properties checked here hold whatever
the physics, and it compiles in seconds where the walker takes minutes);
``test_joint_physics_batch_splits_walker_states_back_to_their_runs`` checks the joint
physics batch on the walker's own states. To see in-chunk evaluations finish while training goes on
within a few CPU iterations, the env here evaluates 30-step episodes (``Short``: the env
with episode_length 30; the training episodes keep their 1000-step time limit, which lives
in the env's step)."""
import dataclasses
import json

import jax
import numpy as np
import pytest

import saacjax
from saacjax import checkpoint as ckpt_lib
from saacjax.logger import read_jsonl
from saacjax.loop import Program, Trainer

BASE = dict(task="walker_walk", hidden=(16, 16), batch_size=16, num_envs=2, warmup_steps=20,
            replay_capacity=400, log_interval=20, eval_interval=40, checkpoint_interval=20,
            total_steps=120, eval_episodes=2, seeds=2, log_backends=("jsonl",),
            progress=False, eval_mode="chunk", critic_hidden=(16, 16))
VARIANTS = ("sac", "saac-msd", "tqc")  # (TQC with tiny critics: its own 3 x 512 cost 10x)


class Short:
    """An env with 30-step evaluation episodes."""

    def __init__(self, env):
        self._env = env

    episode_length = 30

    def __getattr__(self, name):
        return getattr(self._env, name)


@pytest.fixture(scope="module")
def short():
    from envs.toy import ToyEnv
    return Short(ToyEnv())


def cfg(variant, run_dir, **kw):
    return saacjax.Config(**{**BASE, "variant": variant, "run_dir": str(run_dir), **kw})


def _diff(a, b):
    """Largest difference over the leaves, relative to each leaf's scale when above 1 (Adam's
    second moments of critic gradients reach 1e4)."""
    out = 0.0
    for x, y in zip(jax.tree.leaves(a), jax.tree.leaves(b)):
        x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
        out = max(out, float(np.max(np.abs(x - y), initial=0.0)) /
                  max(1.0, float(np.max(np.abs(x), initial=0.0))))
    return out


# The learner's kernels fuse differently in a program of several runs, which rounds
# differently on XLA's CPU backend (float32); the seed-vmapping test of test_trainer.py
# bounds the same effect at 1e-4.
TOL = 1e-4


@pytest.fixture(scope="module")
def alone(tmp_path_factory, short):
    root = tmp_path_factory.mktemp("alone")
    return {v: saacjax.train(cfg(v, root / v), env=short) for v in VARIANTS}


@pytest.fixture(scope="module")
def joint(tmp_path_factory, short):
    root = tmp_path_factory.mktemp("joint")
    return saacjax.train_many([cfg(v, root / v) for v in VARIANTS], env=short)


def test_slot_schedule_by_hand(short):
    tr = Trainer(cfg("sac", "x"), short)
    # 10 iterations a chunk, an evaluation every 20, 30-step episodes: an evaluation is read
    # 3 chunks after it starts, so slot j mod 2 is free again 2 evaluations later.
    assert tr.eval_in_chunk and tr.iters_per_chunk == 10 and tr.n_slots == 2
    assert tr.eval_steps() == [40, 80, 120] and tr.regular_evals == [40, 80]
    assert [tr.finish_iteration(s) for s in (40, 80)] == [50, 70]
    assert [tr.slot_of(s) for s in (40, 80, 120)] == [1, 0, 1]  # eval j = s / 40, mod 2
    off = Trainer(cfg("sac", "x", total_steps=100), short)  # final eval off the schedule
    assert off.n_slots == 3 and off.slot_of(100) == 0
    # The paper protocol's layout: 100 envs a seed, eval every 10k with 1000-step episodes.
    import envs
    big = Trainer(saacjax.Config(task="walker_walk", num_envs=100, log_interval=10_000,
                                 eval_interval=10_000, total_steps=1_000_000,
                                 eval_mode="chunk"), envs.make("walker_walk"))
    assert big.n_slots == 10


def test_in_chunk_evaluation_equals_host_evaluation(alone, tmp_path, short):
    solo = alone["sac"]
    rows = read_jsonl(solo.run_dir / "eval.jsonl")
    # 40 finishes at iteration 50 (read at env step 100); 80 and 120 run in the final flush.
    assert [(r["env_steps"], r["finished_at"]) for r in rows] == [(40, 100), (80, 120),
                                                                 (120, 120)]
    assert all(0 < r["return_mean"] <= 30 for r in rows)  # 30 steps, reward in [0, 1]
    assert len({r["return_mean"] for r in rows}) == 3  # three different policy snapshots
    # The same run by hand: the host's evaluation of the state at step 40 equals what the
    # slot reads at step 100, and what train() logged for step 40.
    tr = Trainer(solo.config, short)
    ts = tr.init()
    for _ in range(2):
        ts, _, _ = tr.chunk(ts)
    host40 = tr.evaluate(ts, 40)
    for _ in range(3):
        ts, _, _ = tr.chunk(ts)
    assert int(ts.step) * 2 == 100
    slot40 = tr.read_slot(ts, 40)
    np.testing.assert_allclose(slot40["return_"], host40["return_"], rtol=1e-5, atol=1e-4)
    np.testing.assert_array_equal(slot40["failures"], host40["failures"])
    np.testing.assert_allclose(slot40["return_"].mean(axis=1), rows[0]["return"], rtol=1e-6)
    # step 80's evaluation (slot 0) started at iteration 40: 10 of its 30 steps are done
    with pytest.raises(RuntimeError, match="slot 0 holds step 80 after 10 steps, not the "
                                           "finished evaluation of step 80"):
        tr.read_slot(ts, 80)
    # and the final evaluation (flush) equals the host's of the final state
    host120 = tr.evaluate(solo.state, 120)
    np.testing.assert_allclose(host120["return_"].mean(axis=1), rows[-1]["return"],
                               rtol=1e-5, atol=1e-4)
    # eval_mode="host": the same schedule, each row finished at its own step
    host = saacjax.train(cfg("sac", tmp_path / "host", eval_mode="host"), env=short)
    assert [(r["env_steps"], r["finished_at"]) for r in host.eval_rows] == [
        (40, 40), (80, 80), (120, 120)]
    assert host.state.evals is None


def test_joint_physics_batch_splits_walker_states_back_to_their_runs():
    """Program._physics on the walker's own states: two runs' training envs and one run's
    evaluation slots (concatenated mjx.Data, whose leaves include zero-sized axes) go through
    one vmapped step and come back to their runs, each env's leaves exactly what the same
    step gives it alone. The step is a stand-in that changes every float leaf as a function
    of the env's own state and action (MJX's step costs a minute to compile here; that a
    vmapped step treats each env alone is JAX's vmap, and the walker's step itself is checked
    against dm_control in tests/test_envs.py)."""
    import envs
    from saacjax import rollout
    walker = envs.make("walker_walk")

    def stand_in(state, action):
        shift = state.obs.sum() + action.sum()
        return jax.tree.map(lambda x: x + shift if jax.numpy.issubdtype(x.dtype, jax.numpy.floating)
                            else x, state)

    class Env:
        step = staticmethod(stand_in)

    trainers = [Trainer(cfg(v, "x", seeds=1), walker) for v in ("sac", "saac-msd")]
    prog = Program(trainers)
    prog.env = Env()
    every = jax.jit(lambda k: rollout.batched_reset(walker, k))(
        jax.random.split(jax.random.PRNGKey(3), (1, 10)))
    cut = lambda a, b: jax.tree.map(lambda x: x[:, a:b], every)
    train = [cut(0, 2), cut(2, 4)]
    slots = jax.tree.map(lambda x: x.reshape((2, 1, 3) + x.shape[2:]), cut(4, 10))  # [n, S, E]
    acts = [jax.random.uniform(k, shape + (walker.action_size,), minval=-1.0, maxval=1.0)
            for k, shape in zip(jax.random.split(jax.random.PRNGKey(4), 3),
                                ((1, 2), (1, 2), (2, 1, 3)))]
    leads = (2, 2, 3)
    joint = jax.jit(lambda states, acts: prog._physics(list(zip(states, acts, leads))))(
        (train[0], train[1], slots), tuple(acts))
    for state, act, lead, out in zip((train[0], train[1], slots), acts, leads, joint):
        assert jax.tree.structure(out) == jax.tree.structure(state)
        for idx in np.ndindex(*act.shape[:lead]):  # every env stepped alone
            want = stand_in(jax.tree.map(lambda x: x[idx], state), act[idx])
            for x, y in zip(jax.tree.leaves(out), jax.tree.leaves(want)):
                np.testing.assert_array_equal(np.asarray(x[idx]), np.asarray(y))
    # zero-sized leaves are there to be split, and the runs did not swap
    assert any(0 in x.shape for x in jax.tree.leaves(train[0]))
    assert np.abs(np.asarray(joint[0].obs) - np.asarray(joint[1].obs)).max() > 1e-2


@pytest.fixture(scope="module")
def two_chunks(short):
    """Every variant alone and all three in one Program, 2 chunks (40 env steps: one of
    warm-up, one with 20 updates a seed), trained by hand."""
    solo = {}
    for v in VARIANTS:
        t = Trainer(cfg(v, "x"), short)
        ts = t.init()
        for _ in range(2):
            ts, _, _ = t.chunk(ts)
        solo[v] = ts
    trainers = [Trainer(cfg(v, "x"), short) for v in VARIANTS]
    prog = Program(trainers)
    states = tuple(t.init() for t in trainers)
    for _ in range(2):
        states, metrics, learned = prog.chunk(states)
    assert [int(n) for n in learned] == [20] * 3  # updates per seed in the second chunk
    return solo, dict(zip(VARIANTS, states))


@pytest.mark.parametrize("variant", VARIANTS)
def test_run_in_a_program_equals_the_run_alone(alone, joint, two_chunks, variant):
    # The learner to float rounding: the two programs' kernels are fused differently.
    # States are compared after 40 steps, and the whole 120-step runs by their logs' shape
    # and first rows.
    solo, joint_states = two_chunks
    a, j = solo[variant], joint_states[variant]
    assert _diff(a.learner, j.learner) < TOL
    # the second chunk's actions come from the (rounding-level) different policies (a
    # wrong key or a mixed-up run would differ by O(1) everywhere)
    np.testing.assert_allclose(a.buffer.data.obs, j.buffer.data.obs, atol=5e-3)
    # the warm-up transitions (uniform actions, no policy): equal up to float32 rounding of
    # the physics inside differently fused programs
    np.testing.assert_allclose(a.buffer.data.obs[:, :20], j.buffer.data.obs[:, :20],
                               atol=1e-5, rtol=1e-5)
    ra_, rj_ = alone[variant], joint[VARIANTS.index(variant)]
    assert rj_.finished and rj_.config == ra_.config.replace(run_dir=rj_.config.run_dir)
    ra, rj = read_jsonl(ra_.run_dir / "train.jsonl"), read_jsonl(rj_.run_dir / "train.jsonl")
    assert [r["env_steps"] for r in rj] == [20, 40, 60, 80, 100, 120]
    for x, y in zip(ra[:2], rj[:2]):
        assert x["failures_per_seed"] == y["failures_per_seed"]
        for k in ("critic_loss", "actor_loss", "entropy"):
            assert y[k] == pytest.approx(x[k], rel=1e-4, abs=1e-6), k
    assert [(r["env_steps"], r["finished_at"]) for r in read_jsonl(rj_.run_dir / "eval.jsonl")] \
        == [(40, 100), (80, 120), (120, 120)]
    assert ckpt_lib.steps(rj_.run_dir / "checkpoints") == [100, 120]
    assert (rj_.run_dir / "summary.json").exists()


def test_train_row_logs_the_per_seed_metrics_in_seed_order():
    """rundir.train_row by hand: each of PER_SEED_METRICS that the chunk's metrics hold ([S],
    one value per seed) is logged as ``<name>_per_seed``, in seed order and exactly, beside
    its seed mean; one the variant lacks is left out, and other metrics keep their mean only."""
    import types
    from saacjax import rollout, rundir
    env = types.SimpleNamespace(constraint_names=("c",))
    stats = jax.tree.map(lambda x: np.stack([x] * 3), rollout.EpisodeStats.zeros(4, 1))  # [S]
    metrics = {"alpha": np.array([1.0, 2.0, 4.0], np.float32),
               "beta": np.array([0.5, 0.25, 8.0], np.float32),
               "q_pi": np.array([3.0, 6.0, 9.0], np.float32)}
    row = rundir.train_row(env, 100, 1.0, 100.0, metrics, stats, 10)
    assert (row["alpha_per_seed"], row["beta_per_seed"], row["q_pi"]) == (
        [1.0, 2.0, 4.0], [0.5, 0.25, 8.0], 6.0)
    assert (row["alpha"], row["beta"]) == (pytest.approx(7 / 3), pytest.approx(8.75 / 3))
    assert "kl_per_seed" not in row and "q_pi_per_seed" not in row
    assert set(rundir.PER_SEED_METRICS) >= {"beta", "kl", "past_clip"}


def test_train_rows_keep_the_repulsions_metrics_per_seed(alone, joint):
    """rundir.PER_SEED_METRICS in real runs, alone and in one Program: each row holds every one
    the variant has as one value per seed, whose mean is the row's own (seed-mean) column, and
    once the seeds learn each metric that is not pinned has two values of its own (not a
    broadcast mean)."""
    from saacjax.rundir import PER_SEED_METRICS
    adversarial = ["alpha", "beta", "kl", "beta_kl", "kl_mean_term", "past_clip", "saturation",
                   "critic_loss", "entropy"]
    for v, run in [(v, alone[v]) for v in VARIANTS] + list(zip(VARIANTS, joint)):
        rows = read_jsonl(run.run_dir / "train.jsonl")
        have = [k for k in PER_SEED_METRICS if k in rows[0]]
        assert have == (adversarial if v == "saac-msd" else ["alpha", "critic_loss", "entropy"]), v
        for r in rows:
            assert sorted(k for k in r if k.endswith("_per_seed")) == sorted(
                ["failures_per_seed"] + [f"{k}_per_seed" for k in have]), (v, r["env_steps"])
            for k in have:
                assert len(r[f"{k}_per_seed"]) == 2
                assert np.mean(r[f"{k}_per_seed"]) == pytest.approx(r[k], rel=1e-5, abs=1e-7), k
        learning = [r for r in rows if r["updates_in_chunk"] > 0]
        free = [k for k in have if k not in ("past_clip", "saturation")]  # may sit at 0 in both
        assert learning and all(len(set(r[f"{k}_per_seed"])) == 2 for r in learning
                                for k in free), v


def test_killed_program_resumes_exactly(joint, tmp_path, short):
    cfgs = [cfg(v, tmp_path / v) for v in VARIANTS]

    class Kill(Exception):
        pass

    def kill(run_dir, stream, row):  # dies after logging step 80: checkpoint 60 is newest
        if stream == "train" and row["env_steps"] == 80 and run_dir.endswith("tqc"):
            raise Kill

    with pytest.raises(Kill):
        saacjax.train_many(cfgs, env=short, callback=kill)
    assert ckpt_lib.steps(tmp_path / "sac" / "checkpoints") == [40, 60]
    # A corrupt newest checkpoint in one run: an error naming the good step, before any run
    # directory is touched.
    ck = tmp_path / "saac-msd" / "checkpoints" / "60"
    big = max((p for p in ck.rglob("*") if p.is_file()), key=lambda p: p.stat().st_size)
    data = big.read_bytes()
    big.write_bytes(data[::-1])
    with pytest.raises(ckpt_lib.CheckpointError, match="checksum.*step 40"):
        saacjax.train_many(cfgs, resume=True, env=short)
    assert not (tmp_path / "sac" / "train.after-60.jsonl").exists()
    big.write_bytes(data)
    # at step 60 the evaluation of step 40 is still running in its slot (until 100)
    again = saacjax.train_many(cfgs, resume=True, env=short)
    for j, r in zip(joint, again):
        assert _diff(j.state.learner, r.state.learner) == 0.0
        assert [x["env_steps"] for x in read_jsonl(r.run_dir / "train.jsonl")] == \
            [20, 40, 60, 80, 100, 120]
        ej, er = read_jsonl(j.run_dir / "eval.jsonl"), read_jsonl(r.run_dir / "eval.jsonl")
        assert [x["env_steps"] for x in er] == [40, 80, 120]
        for x, y in zip(ej, er):
            assert x["return"] == y["return"]
    assert (tmp_path / "sac" / "train.after-60.jsonl").exists()


def test_train_many_checks_everything_before_writing(tmp_path, short):
    good = cfg("sac", tmp_path / "a")
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "x").write_text("")
    with pytest.raises(ValueError, match="already holds files"):
        saacjax.train_many([good, cfg("tqc", tmp_path / "busy")], env=short)
    assert not (tmp_path / "a").exists()  # nothing written for the good one either
    with pytest.raises(ValueError, match="more than one config"):
        saacjax.train_many([good, dataclasses.replace(good)], env=short)
    with pytest.raises(ValueError, match="its own run_dir"):
        saacjax.train_many([good.replace(run_dir=None)], env=short)
    with pytest.raises(ValueError, match="resume has 1 flags for 2"):
        saacjax.train_many([good, cfg("tqc", tmp_path / "b")], resume=[True], env=short)
    with pytest.raises(ValueError, match="eval_mode"):
        cfg("sac", tmp_path / "c", devices=2)


def test_runs_of_other_schedules_get_programs_of_their_own(tmp_path, short):
    # different log_interval: two programs, trained one after the other, each as alone
    a = cfg("sac", tmp_path / "a", total_steps=40, eval_interval=40)
    b = cfg("sac", tmp_path / "b", total_steps=40, eval_interval=40, log_interval=40,
            checkpoint_interval=40)
    seen = []
    ra, rb = saacjax.train_many([a, b], env=short, log=seen.append)
    assert len(seen) == 2 and all("program of 1 run" in s for s in seen)
    assert ra.finished and rb.finished
    assert [r["env_steps"] for r in rb.train_rows] == [40]


# Fig. 5's stages in the chunk: 30-step episodes on 2 envs a seed are 60 env steps, and the
# stages here are 80 apart, so one recording buffer serves them (stage 160 is the final
# evaluation, in flush).
STAGES = dict(total_steps=160, eval_obs_steps=(0, 80, 160))


def test_in_chunk_states_equal_host_states(short, tmp_path):
    tr = Trainer(cfg("sac", "x", **STAGES), short)
    assert tr.obs_in_chunk and not any(tr.on_host(s) for s in (0, 80, 160))
    assert tr.regular_evals == [0, 40, 80, 120] and tr.n_slots == 2
    assert [tr.slot_of(s) for s in (0, 40, 80, 120, 160)] == [0, 1, 0, 1, 0]
    ts = tr.init()
    host = {0: tr.evaluate(ts, 0, keep_obs=True)}
    # stage 0 records during iterations 0-29: read after the third chunk (env step 60)
    for _ in range(3):
        ts, _, _ = tr.chunk(ts)
    assert tr.recorded(ts) == 0
    got, ret = {0: tr.read_obs(ts, 0)}, {0: tr.read_slot(ts, 0)["return_"]}
    ts, _, _ = tr.chunk(ts)  # env step 80: stage 80 starts with this policy
    host[80] = tr.evaluate(ts, 80, keep_obs=True)
    for _ in range(2):
        ts, _, _ = tr.chunk(ts)
    with pytest.raises(RuntimeError, match="holds the evaluation of step 80, not of step 40"):
        tr.read_obs(ts, 40)  # finished in slot 1, but not a stage: nothing recorded
    ts, _, _ = tr.chunk(ts)
    got[80], ret[80] = tr.read_obs(ts, 80), tr.read_slot(ts, 80)["return_"]
    with pytest.raises(RuntimeError, match="slot 0 holds step 80 after 30 steps"):
        tr.read_obs(ts, 0)  # stage 0's slot went on to step 80
    ts, _, _ = tr.chunk(ts)
    host[160] = tr.evaluate(ts, 160, keep_obs=True)
    ts = tr.flush(ts)
    got[160], ret[160] = tr.read_obs(ts, 160), tr.read_slot(ts, 160)["return_"]
    obs_size = short.observation_size
    for s in (0, 80, 160):
        assert got[s].shape == host[s]["obs"].shape == (2, 2, 30, obs_size)
        # the host's episodes to float rounding (the slots step inside the training batch),
        # and a snapshot per stage (a stale or shifted recording differs by O(1))
        np.testing.assert_allclose(got[s], host[s]["obs"], rtol=1e-5, atol=1e-5)
        np.testing.assert_allclose(ret[s], host[s]["return_"], rtol=1e-5)
    assert np.abs(got[80] - got[160]).max() > 1e-2
    # train() saves what the slots recorded, and logs each stage when its episodes end
    run = saacjax.train(cfg("sac", tmp_path / "run", **STAGES), env=short)
    assert [(r["env_steps"], r["finished_at"]) for r in run.eval_rows] == [
        (0, 60), (40, 100), (80, 140), (120, 160), (160, 160)]
    for s in (0, 80, 160):
        np.testing.assert_array_equal(np.load(run.run_dir / "eval_obs" / f"{s}.npy"), got[s])
    assert sorted(p.name for p in (run.run_dir / "eval_obs").iterdir()) == [
        "0.npy", "160.npy", "80.npy"]


def test_stopped_mid_recording_resumes_to_the_same_states(short, tmp_path):
    # stopped after the first chunk (env step 20), while stage 0 records until step 60
    c = cfg("sac", tmp_path / "run", **STAGES)
    first = saacjax.train(c, env=short, max_wall_s=1e-9)
    assert not first.finished and not (tmp_path / "run" / "eval_obs").exists()
    assert ckpt_lib.steps(tmp_path / "run" / "checkpoints") == [20]
    again = saacjax.train(c, env=short, resume=True)
    whole = saacjax.train(c.replace(run_dir=str(tmp_path / "whole")), env=short)
    for s in (0, 80, 160):
        np.testing.assert_array_equal(np.load(again.run_dir / "eval_obs" / f"{s}.npy"),
                                      np.load(whole.run_dir / "eval_obs" / f"{s}.npy"))
    assert [r["return"] for r in read_jsonl(again.run_dir / "eval.jsonl")] == \
        [r["return"] for r in whole.eval_rows]


def test_stages_closer_than_an_episode_run_on_host(short):
    # 40 env steps apart, an episode is 60: the stages evaluate on host, the others in slots
    tr = Trainer(cfg("sac", "x", eval_obs_steps=(40, 80)), short)
    assert tr.eval_in_chunk and not tr.obs_in_chunk
    assert tr.on_host(40) and tr.on_host(80) and not tr.on_host(120)
    assert tr.regular_evals == [] and tr.pending_at_end() == [120]
    none = Trainer(cfg("sac", "x"), short)  # no stages: nothing to record
    assert none.eval_in_chunk and not none.obs_in_chunk and none.obs_stages() == ()


def test_resume_sets_aside_states_saved_after_the_checkpoint(tmp_path):
    from saacjax.rundir import trim_logs
    rows = [{"env_steps": 0, "finished_at": 60}, {"env_steps": 40, "finished_at": 100},
            {"env_steps": 80, "finished_at": 140}]
    (tmp_path / "eval.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    (tmp_path / "eval_obs").mkdir()
    for s in (0, 80):
        np.save(tmp_path / "eval_obs" / f"{s}.npy", np.full((1, 1, 2, 3), s, np.float32))
    trim_logs(tmp_path, 120)  # resumed from step 120: stage 80 will be read again at 140
    assert [r["env_steps"] for r in read_jsonl(tmp_path / "eval.jsonl")] == [0, 40]
    assert [p.name for p in (tmp_path / "eval_obs").iterdir()] == ["0.npy"]
    moved = tmp_path / "eval_obs.after-120" / "80.npy"
    assert np.load(moved).max() == 80
    # resumed from 120 once more, after stage 80 was saved again: both copies are kept
    (tmp_path / "eval.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    np.save(tmp_path / "eval_obs" / "80.npy", np.full((1, 1, 2, 3), 81, np.float32))
    trim_logs(tmp_path, 120)
    assert np.load(moved).max() == 80
    assert np.load(tmp_path / "eval_obs.after-120" / "80.1.npy").max() == 81

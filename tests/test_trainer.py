"""The trainer with tiny networks: seed vmapping, exact resume, checkpoint corruption,
run-directory safety, truncation storage, logs. On the toy env of envs/toy.py, which
compiles in seconds (the walker's own time limit is checked in tests/test_envs.py, and the
trainer runs on the real walker in tests/test_experiments.py)."""
import csv
import json
import os
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import saacjax
from saacjax import checkpoint as ckpt_lib
from saacjax import replay, rollout
from saacjax.logger import read_jsonl
from saacjax.trainer import Trainer

TINY = dict(task="walker_walk", variant="sac", hidden=(16, 16), batch_size=16, num_envs=2,
            warmup_steps=40, replay_capacity=400, log_interval=40, eval_interval=160,
            checkpoint_interval=80, total_steps=160, eval_episodes=1, progress=False)


def tiny(**kw):
    return saacjax.Config(**{**TINY, **kw})


def _max_diff(a, b):
    return max(float(jnp.max(jnp.abs(x - y))) for x, y in
               zip(jax.tree.leaves(a), jax.tree.leaves(b)))


@pytest.fixture(scope="module")
def env():
    from envs.toy import ToyEnv
    return ToyEnv()


def test_vmapped_seeds_match_single_seed_runs(env):
    two = Trainer(tiny(seeds=2, seed=3), env)
    one = Trainer(tiny(seeds=1, seed=4), env)
    ts2, ts1 = two.init(), one.init()
    for _ in range(2):  # the second chunk has gradient updates (warm-up is 40 env steps)
        ts2, m2, _ = two.chunk(ts2)
        ts1, m1, _ = one.chunk(ts1)
    seed1_of_two = jax.tree.map(lambda x: x[1], ts2.learner.actor)
    single = jax.tree.map(lambda x: x[0], ts1.learner.actor)
    assert _max_diff(seed1_of_two, single) < 1e-4
    np.testing.assert_allclose(ts2.buffer.data.obs[1], ts1.buffer.data.obs[0], atol=1e-4)
    # and the two seeds really differ from each other
    assert _max_diff(jax.tree.map(lambda x: x[0], ts2.learner.actor), seed1_of_two) > 1e-3
    assert float(m2["critic_loss"][1]) == pytest.approx(float(m1["critic_loss"][0]), rel=1e-3)


def test_smoke_train_logs_and_moves_parameters(tmp_path, env):
    cfg = tiny(seeds=2, run_dir=str(tmp_path / "run"))
    result = saacjax.train(cfg, env=env)
    run = pathlib.Path(result.run_dir)
    init = Trainer(cfg, env).init()
    assert _max_diff(init.learner.actor, result.state.learner.actor) > 1e-3
    assert int(result.state.learner.updates[0]) == (160 - 40) * 1 // 1  # 1 update / env step
    rows = read_jsonl(run / "train.jsonl")
    assert [r["env_steps"] for r in rows] == [40, 80, 120, 160]
    for r in rows[1:]:
        for k in ("critic_loss", "actor_loss", "alpha", "entropy", "q_data", "q_pi"):
            assert np.isfinite(r[k]), k
    for k in ("env_steps", "time_s", "steps_per_s", "failures", "failures_per_seed",
              "train/episode_return") + tuple(f"violations/{c}" for c in env.constraint_names):
        assert k in rows[-1], k
    with open(run / "train.csv") as f:
        head = next(csv.reader(f))
    assert {"env_steps", "critic_loss", "failures_per_seed/0", "failures_per_seed/1"} <= set(head)
    ev = read_jsonl(run / "eval.jsonl")
    assert len(ev) == 1 and ev[0]["env_steps"] == 160 and len(ev[0]["return"]) == 2
    # a 1000-step deterministic episode: reward in [0, 1] per step
    assert all(0.0 <= r <= 1000.0 for r in ev[0]["return"])
    assert list((run / "tensorboard").glob("events.out.tfevents.*"))
    summary = json.loads((run / "summary.json").read_text())
    assert summary["env_steps"] == 160
    assert ckpt_lib.steps(run / "checkpoints") == [80, 160]
    # failures: cumulative, non-decreasing, per seed
    fails = np.array([r["failures_per_seed"] for r in rows])
    assert np.all(np.diff(fails, axis=0) >= 0)


def test_failures_are_also_counted_at_the_count_coeffs(tmp_path):
    """An env with count_coeffs gives per-seed training failures at each of them: here the
    toy's flags at "c = 1" are its own (so those counts must equal the failures, row by row)
    and those at "c = 0.5" are never violated (zero)."""
    from envs.toy import ToyEnv

    class CountingToy(ToyEnv):
        count_coeffs = (1.0, 0.5)

        def _state(self, *args, **kw):
            s = super()._state(*args, **kw)
            flags = s.info["constraints"]
            return s.replace(info={**s.info, "constraints_at": jnp.stack(
                [flags, jnp.ones_like(flags)])})

    cfg = tiny(seeds=2, run_dir=str(tmp_path / "run"), total_steps=120, eval_interval=120,
               checkpoint_interval=120)
    run = pathlib.Path(saacjax.train(cfg, env=CountingToy()).run_dir)
    rows = read_jsonl(run / "train.jsonl")
    assert rows[-1]["failures"] > 0  # the toy's flags are violated now and then
    for r in rows:
        assert r["failures_per_seed_at/c=1"] == r["failures_per_seed"]
        assert r["failures_per_seed_at/c=0.5"] == [0.0, 0.0]

    class Undeclared(ToyEnv):  # declares count_coeffs, never gives their flags
        count_coeffs = (1.0,)
    with pytest.raises(ValueError, match=r"declares count_coeffs \(1.0,\) but its states' "
                                         r"info\['constraints_at'\] is None"):
        saacjax.train(cfg.replace(run_dir=str(tmp_path / "bad")), env=Undeclared())


def test_run_dir_is_never_overwritten(tmp_path, env):
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_text(tiny().to_json())
    with pytest.raises(ValueError, match="already holds a run.*resume"):
        saacjax.train(tiny(run_dir=str(run)), env=env)
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="already holds files"):
        saacjax.train(tiny(run_dir=str(other)), env=env)
    assert (other / "notes.txt").read_text() == "mine"
    with pytest.raises(ValueError, match="nothing to resume"):
        saacjax.train(tiny(run_dir=str(tmp_path / "none")), resume=True, env=env)


def test_resume_is_exact_and_corruption_is_detected(tmp_path, env):
    straight = saacjax.train(tiny(run_dir=str(tmp_path / "a")), env=env)
    half = tiny(run_dir=str(tmp_path / "b"), total_steps=80)
    saacjax.train(half, env=env)
    with pytest.raises(ValueError, match="fields \\['batch_size'\\] differ"):
        saacjax.train(tiny(run_dir=str(tmp_path / "b"), batch_size=8), resume=True, env=env)
    resumed = saacjax.train(tiny(run_dir=str(tmp_path / "b")), resume=True, env=env)
    a, b = straight.state, resumed.state
    assert _max_diff(a.learner.actor, b.learner.actor) == 0.0
    assert _max_diff(a.learner.critic, b.learner.critic) == 0.0
    assert _max_diff(a.buffer.data.obs, b.buffer.data.obs) == 0.0
    assert int(a.step) == int(b.step)
    rows_b = read_jsonl(tmp_path / "b" / "train.jsonl")
    assert [r["env_steps"] for r in rows_b] == [40, 80, 120, 160]
    times = [r["time_s"] for r in rows_b]
    assert times == sorted(times)  # the clock continues across the resume
    # one environment row per program that trained the run, at the step it started from
    import mujoco
    envs_b = read_jsonl(tmp_path / "b" / "environment.jsonl")
    assert [r["env_steps"] for r in envs_b] == [0, 80]
    assert len(read_jsonl(tmp_path / "a" / "environment.jsonl")) == 1
    for r in envs_b:
        assert (r["packages"]["jax"], r["packages"]["mujoco"]) == (jax.__version__,
                                                                   mujoco.__version__)
        assert (r["backend"], r["device_kind"], r["devices"], r["processes"]) == (
            jax.default_backend(), jax.devices()[0].device_kind, jax.device_count(), 1)
        assert r["xla_flags"] == os.environ.get("XLA_FLAGS", "")

    # Corrupt the newest checkpoint: a clear error naming the previous good step.
    ck = tmp_path / "b" / "checkpoints"
    assert ckpt_lib.steps(ck) == [80, 160]
    biggest = max((p for p in (ck / "160").rglob("*") if p.is_file()),
                  key=lambda p: p.stat().st_size)
    biggest.write_bytes(biggest.read_bytes()[: biggest.stat().st_size // 2])
    more = tiny(run_dir=str(tmp_path / "b"), total_steps=200)
    with pytest.raises(ckpt_lib.CheckpointError, match="corrupt.*step 80.*resume_step=80"):
        saacjax.train(more, resume=True, env=env)
    assert (ck / "80").is_dir() and (ck / "160").is_dir()  # nothing deleted
    back = saacjax.train(more, resume=True, resume_step=80, env=env)
    assert int(back.state.step) * 2 == 200
    aside = tmp_path / "b" / "train.after-80.jsonl"
    assert aside.exists()  # rows after the restored checkpoint are kept aside, not lost
    assert (ck / "set-aside" / "160").is_dir()  # so is the corrupt checkpoint
    assert [r["env_steps"] for r in read_jsonl(tmp_path / "b" / "environment.jsonl")] == [
        0, 80, 80]  # the environment rows are history: none is set aside on resume
    assert ckpt_lib.steps(ck) == [160, 200]


def test_max_wall_time_stops_with_a_checkpoint_and_resume_finishes(tmp_path, env):
    straight = saacjax.train(tiny(run_dir=str(tmp_path / "a")), env=env)
    cfg = tiny(run_dir=str(tmp_path / "b"))
    part = saacjax.train(cfg, env=env, max_wall_s=1e-6)  # stops after the first chunk
    assert not part.finished and int(part.state.step) * 2 == 40
    assert ckpt_lib.steps(tmp_path / "b" / "checkpoints") == [40]
    assert not (tmp_path / "b" / "summary.json").exists()
    rest = saacjax.train(cfg, resume=True, env=env)
    assert rest.finished and (tmp_path / "b" / "summary.json").exists()
    assert _max_diff(straight.state.learner.actor, rest.state.learner.actor) == 0.0
    with pytest.raises(ValueError, match="max_wall_s"):
        saacjax.train(tiny(run_dir=str(tmp_path / "c")), env=env, max_wall_s=0)


def test_truncated_step_stores_final_obs_and_resets(env):
    reset = jax.jit(jax.vmap(env.reset))
    states = reset(jax.random.split(jax.random.PRNGKey(0), 2))
    # the last step of an episode: steps = 999 -> the next step hits the time limit
    states = states.replace(info={**states.info, "steps": jnp.full(2, 999, jnp.int32)})
    states = jax.tree.map(lambda x: x[None], states)  # seed axis
    act = jnp.zeros((1, 2, env.action_size))

    @jax.jit
    def go(states, key):
        nxt = rollout.batched_step(env, states, act)
        tr = rollout.transition(states, act, nxt)
        after = rollout.auto_reset(env, nxt, jax.random.split(key, 2)[None])
        return nxt, tr, after

    nxt, tr, after = go(states, jax.random.PRNGKey(1))
    assert bool(tr.truncated.all()) and not bool(tr.terminal.any())
    np.testing.assert_array_equal(tr.next_obs, nxt.obs)  # the true final observation
    assert not np.allclose(after.obs, nxt.obs)  # the envs were reset ...
    assert int(after.info["steps"].max()) == 0  # ... to step 0
    buf = replay.insert(replay.init(4, env.observation_size, env.action_size,
                                    len(env.constraint_names)),
                        jax.tree.map(lambda x: x[0], tr))
    np.testing.assert_array_equal(buf.data.next_obs[:2], nxt.obs[0])
    assert bool(buf.data.truncated[:2].all()) and not bool(buf.data.terminal.any())


def test_replay_memory_check_names_the_size(env):
    cfg = tiny(replay_capacity=10**12, seeds=9)
    with pytest.raises(ValueError, match="replay buffers need .* GiB.*lower replay_capacity"):
        saacjax.trainer.check_replay_memory(cfg, env)


def test_checkpoint_of_another_state_layout_is_refused(tmp_path):
    """Leaves are stored by index: restoring a checkpoint into a train state with one more
    leaf (as EpisodeStats' failures_at added) must fail naming the leaf, not fill the wrong
    leaves; the same layout restores exactly."""
    old = {"a": np.arange(3, dtype=np.int32), "z": np.ones(2, np.float32)}
    ckpt_lib.save(tmp_path / "ck", 5, old)
    got = ckpt_lib.restore(tmp_path / "ck", 5, old)
    assert all(np.array_equal(got[k], old[k]) for k in old)
    new = {"a": old["a"], "m": np.zeros(2, np.float32), "z": old["z"]}  # same shapes as "z"
    with pytest.raises(ckpt_lib.CheckpointError, match=r"laid out otherwise.*2 stored leaves "
                       r"differ, leaf00001: saved \['z'\], wanted \['m'\]; leaf00002: saved -"):
        ckpt_lib.restore(tmp_path / "ck", 5, new)
    # a zero-sized leaf (stored as none, as failures_at [S, 0] is) still moves the keys after it
    empty = {"a": old["a"], "e": np.zeros((2, 0), np.int32), "z": old["z"]}
    with pytest.raises(ckpt_lib.CheckpointError, match=r"leaf00001: saved \['z'\], wanted -; "
                       r"leaf00002: saved -, wanted \['z'\]"):
        ckpt_lib.restore(tmp_path / "ck", 5, empty)


def test_environment_row_records_what_it_cannot_read_as_none(monkeypatch, tmp_path):
    """A package or device property that cannot be read is None in the record; it never
    stops a training (the row is written as every program starts)."""
    from importlib import metadata

    from saacjax import rundir

    real = metadata.version

    def version(name):
        if name == "flax":
            raise OSError("a broken dist-info")
        return real(name)
    monkeypatch.setattr(metadata, "version", version)
    monkeypatch.setattr(rundir, "PACKAGES", rundir.PACKAGES + ("no-such-package-here",))
    rundir.record_environment(tmp_path, 40)
    rundir.record_environment(tmp_path, 80)
    rows = read_jsonl(tmp_path / "environment.jsonl")
    assert [r["env_steps"] for r in rows] == [40, 80]
    packages = rows[0]["packages"]
    assert packages["flax"] is None and packages["no-such-package-here"] is None
    assert (packages["jax"], packages["numpy"]) == (jax.__version__, np.__version__)
    assert rows[0]["host_cpu"] == (rundir.host_cpu() if rundir.CPUINFO.exists() else None)


def test_environment_row_records_any_installed_cuda_plugin_of_jax(monkeypatch):
    """Session 48's H100 ran CUDA 13 ("cuda 13000"), and the record named only CUDA 12's
    plugins (None): an installed jax-cuda<N>-plugin or -pjrt is recorded with its version,
    however its dist-info spells the name, and no other distribution is added."""
    import types

    from saacjax import rundir

    class Dist:
        def __init__(self, name, version):
            self.metadata, self.version = {} if name is None else {"Name": name}, version
    fake = [Dist("jax_cuda13_plugin", "0.11.2"), Dist("jax-cuda13-pjrt", "0.11.2"),
            Dist("Jax.Cuda12-Plugin", "0.10.0"), Dist("jax-cuda-tools", "1.0"),
            Dist("numpy", np.__version__), Dist(None, "0")]  # the last: no Name field
    versions = {rundir.re.sub(r"[-_.]+", "-", d.metadata.get("Name", "")).lower(): d.version
                for d in fake}
    assert rundir.jax_cuda_plugins(fake) == [
        "jax-cuda12-plugin", "jax-cuda13-pjrt", "jax-cuda13-plugin"]
    # rundir's view of importlib.metadata only: jax's own plugin lookup keeps the real one
    monkeypatch.setattr(rundir, "metadata", types.SimpleNamespace(
        distributions=lambda: iter(fake), version=lambda name: versions[name]))
    packages = rundir.environment_row(0)["packages"]
    assert (packages["jax-cuda13-plugin"], packages["jax-cuda13-pjrt"]) == ("0.11.2", "0.11.2")
    assert packages["jax-cuda12-plugin"] == "0.10.0" and packages["jax-cuda12-pjrt"] is None
    assert list(packages)[:len(rundir.PACKAGES)] == list(rundir.PACKAGES)
    assert set(packages) == set(rundir.PACKAGES) | {"jax-cuda13-plugin", "jax-cuda13-pjrt"}


def test_environment_row_names_the_host_cpu_and_its_flags(monkeypatch, tmp_path):
    """Two CPU machines may give one config different numbers (docs/results.md, session 35):
    the record names the host CPU from the first processor's entry of /proc/cpuinfo (its
    identifying fields and whole flags list, x86 "flags" or Arm "Features") and the CPUs this
    process may use, and is None where that file cannot be read."""
    from saacjax import rundir

    x86, arm, bare = tmp_path / "x86", tmp_path / "arm", tmp_path / "bare"
    x86.write_text("\nprocessor\t: 0\nvendor_id\t: GenuineIntel\ncpu family\t: 6\n"
                   "model\t\t: 143\nmodel name\t: Example CPU 9000\nstepping\t: 8\n"
                   "cache size\t: 107520 KB\nflags\t\t: sse2 fpu avx512f avx2\n\n"
                   "processor\t: 1\nmodel name\t: Another\nflags\t\t: avx512bw\n")
    arm.write_text("processor\t: 0\nBogoMIPS\t: 2000.00\nFeatures\t: fp asimd sve i8mm\n"
                   "CPU implementer\t: 0x41\nCPU architecture: 8\nCPU variant\t: 0x0\n"
                   "CPU part\t: 0xd4f\nCPU revision\t: 1\n")
    bare.write_text("processor\t: 0\n")
    got = rundir.host_cpu(x86)  # a leading blank line does not end the first entry
    assert got["id"] == {"vendor_id": "GenuineIntel", "model name": "Example CPU 9000",
                         "cpu family": "6", "model": "143", "stepping": "8"}
    assert got["flags"] == ["avx2", "avx512f", "fpu", "sse2"]  # not the second entry's
    affinity = getattr(os, "sched_getaffinity", None)
    assert got["logical_cpus"] == (len(affinity(0)) if affinity else os.cpu_count())
    got = rundir.host_cpu(arm)
    assert got["id"] == {"CPU implementer": "0x41", "CPU architecture": "8",
                         "CPU variant": "0x0", "CPU part": "0xd4f", "CPU revision": "1"}
    assert got["flags"] == ["asimd", "fp", "i8mm", "sve"]
    assert (rundir.host_cpu(bare)["id"], rundir.host_cpu(bare)["flags"]) == ({}, None)
    monkeypatch.setattr(rundir, "CPUINFO", tmp_path / "no-such-file")
    assert rundir.environment_row(10)["host_cpu"] is None

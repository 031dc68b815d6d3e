"""Several JAX processes (saacjax.distributed): two real processes on localhost, 2 forced CPU
devices each, cross-process collectives through gloo, train a tiny run into one run
directory, resume it, and match a single-process run over the same 4 devices (forced
locally); process 0 alone writes.

The runs train on the toy env of envs/toy.py: what is checked is the trainer's work over
processes, whatever the physics. Cost on a 2-core CPU: JAX's persistent compilation cache
serves process 0 only (on CPU the other processes' cache keys differ and only process 0
writes), so process 1 compiles init, chunk and evaluation in each of its two ``train``
calls; with the walker that took about 2 minutes.

Also the environment detection that decides whether ``initialize()`` joins a cluster.
"""
import json
import os
import socket
import subprocess
import sys
import textwrap
import time

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import saacjax
from envs.toy import ToyEnv
from saacjax import checkpoint as ckpt_lib
from saacjax import distributed
from saacjax.logger import read_jsonl
from saacjax.trainer import Trainer
from tiny import FAST_XLA_FLAGS

BASE = dict(task="walker_walk", variant="saac-msd", hidden=(16, 16), batch_size=16,
            num_envs=4, warmup_steps=8, replay_capacity=400, log_interval=24,
            eval_interval=48, checkpoint_interval=24, eval_episodes=1, seeds=4,
            progress=False)

WORKER = textwrap.dedent("""
    import json, os, sys
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                               + " --xla_force_host_platform_device_count=2")
    import jax
    jax.config.update("jax_compilation_cache_dir", os.environ["JAX_COMPILATION_CACHE_DIR"])
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.5)
    jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    import saacjax
    from envs.toy import ToyEnv
    env = ToyEnv()
    base, run_dir, occupied = json.loads(sys.argv[1]), sys.argv[2], sys.argv[3]
    try:  # process 0 finds the directory taken; every process raises its error
        saacjax.train(saacjax.Config(**base, total_steps=24, run_dir=occupied), env=env)
        refused = None
    except ValueError as e:
        refused = str(e)
    first = saacjax.train(saacjax.Config(**base, total_steps=24, run_dir=run_dir), env=env)
    # the same processes resume it: every one restores the checkpoint and places its shards
    second = saacjax.train(saacjax.Config(**base, total_steps=48, run_dir=run_dir),
                           resume=True, env=env)
    kernel = second.state.learner.actor["params"]["MLP_0"]["Dense_0"]["kernel"]
    print("RESULT" + json.dumps({
        "process": jax.process_index(), "processes": jax.process_count(),
        "devices": jax.device_count(), "local": jax.local_device_count(),
        "initialized": saacjax.distributed.initialize(),
        "finished": [first.finished, second.finished], "run_dir": str(second.run_dir),
        "rows": [r["env_steps"] for r in first.train_rows + second.train_rows],
        "critic_loss": second.train_rows[-1]["critic_loss"],
        "spec": str(kernel.sharding.spec), "addressable": kernel.is_fully_addressable,
        "refused": refused}))
""")


SINGLE = textwrap.dedent("""
    import json, os, sys
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                               + " --xla_force_host_platform_device_count=4")
    import jax
    jax.config.update("jax_compilation_cache_dir", os.environ["JAX_COMPILATION_CACHE_DIR"])
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.5)
    jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
    import saacjax
    from envs.toy import ToyEnv
    base, run_dir = json.loads(sys.argv[1]), sys.argv[2]
    saacjax.train(saacjax.Config(**base, total_steps=48, run_dir=run_dir), env=ToyEnv())
""")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def _rel_diff(a, b):  # relative to the leaf's scale: Adam's second moments reach 1e8
    out = 0.0
    for x, y in zip(jax.tree.leaves(a), jax.tree.leaves(b), strict=True):
        x, y = np.asarray(x, np.float64), np.asarray(y, np.float64)
        if x.size:
            out = max(out, float((np.abs(x - y) / (1.0 + np.abs(y).max())).max()))
    return out


def test_two_processes_train_resume_and_match_one(tmp_path):
    run, ref = tmp_path / "multi", tmp_path / "single"
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("SLURM_", "OMPI_", "JAX_COORDINATOR", "JAX_NUM_PROC",
                                "JAX_PROCESS", "SAACJAX_DISTRIBUTED", "XLA_FLAGS"))}
    env["JAX_PLATFORMS"] = "cpu"
    env["XLA_FLAGS"] = FAST_XLA_FLAGS  # the suite's, without any device count of the caller's
    cluster = dict(JAX_COORDINATOR_ADDRESS=f"localhost:{_free_port()}", JAX_NUM_PROCESSES="2")
    cfg = json.dumps({**BASE, "devices": 4})
    occupied = tmp_path / "occupied"
    occupied.mkdir()
    (occupied / "notes.txt").write_text("mine")
    jobs = {f"worker{i}": ([WORKER, cfg, str(run), str(occupied)],
                           {**env, **cluster, "JAX_PROCESS_ID": str(i)}) for i in range(2)}
    # meanwhile, the same config straight to 48 steps on one process with 4 local devices
    jobs["single"] = ([SINGLE, cfg, str(ref)], env)
    procs = {}
    try:
        for name, (args, job_env) in jobs.items():
            log = open(tmp_path / f"{name}.log", "w")
            procs[name] = (subprocess.Popen([sys.executable, "-c", *args], env=job_env,
                                            stdout=log, stderr=subprocess.STDOUT), log)
        deadline = time.monotonic() + 900
        for p, _ in procs.values():
            p.wait(timeout=max(1.0, deadline - time.monotonic()))
    finally:
        for p, log in procs.values():
            if p.poll() is None:
                p.kill()
                p.wait()
            log.close()
    outs = {name: (tmp_path / f"{name}.log").read_text() for name in jobs}
    for name, (p, _) in procs.items():
        assert p.returncode == 0, f"{name}:\n{outs[name][-4000:]}"
    results = []
    for i in range(2):
        line = [l for l in outs[f"worker{i}"].splitlines() if l.startswith("RESULT")][-1]
        results.append(json.loads(line[len("RESULT"):]))
    for i, r in enumerate(results):
        assert r["process"] == i and r["processes"] == 2 and r["initialized"]
        assert r["devices"] == 4 and r["local"] == 2
        assert r["finished"] == [True, True] and r["rows"] == [24, 48]
        assert r["run_dir"] == str(run)
        assert r["spec"] in ("P('d',)", "PartitionSpec('d',)") and not r["addressable"]
        assert "already holds files" in r["refused"]
        assert ("raised on process 0" in r["refused"]) == (i > 0)
    assert sorted(p.name for p in occupied.iterdir()) == ["notes.txt"]
    assert results[0]["critic_loss"] == results[1]["critic_loss"]

    # One run directory, written once (by process 0).
    assert [r["env_steps"] for r in read_jsonl(run / "train.jsonl")] == [24, 48]
    assert [r["env_steps"] for r in read_jsonl(run / "eval.jsonl")] == [24, 48]
    assert len((run / "train.csv").read_text().splitlines()) == 3  # header + 2 rows
    assert len(list((run / "tensorboard").glob("events.out.tfevents.*"))) == 2  # 2 calls
    assert ckpt_lib.steps(run / "checkpoints") == [24, 48]
    assert not (run / "checkpoints" / "set-aside").exists()
    assert not list(run.glob("*.after-*.jsonl"))
    summary = json.loads((run / "summary.json").read_text())
    assert summary["env_steps"] == 48 and summary["processes"] == 2
    assert summary["devices"] == 4
    assert json.loads((run / "config.json").read_text())["devices"] == 4
    assert "resume:" not in outs["worker0"] + outs["worker1"]  # nothing set aside or trimmed

    # The checkpoint process 0 wrote from the gathered state, and the logged rows, match the
    # one-process run (which equals a one-device run: tests/test_sharding.py).
    like = Trainer(saacjax.Config(**BASE, total_steps=48), ToyEnv()).abstract_state()
    got = ckpt_lib.restore(run / "checkpoints", 48, like)
    want = ckpt_lib.restore(ref / "checkpoints", 48, like)
    assert int(got.step) == int(want.step) == 12
    assert int(got.learner.updates[0]) == int(want.learner.updates[0]) > 0
    assert _rel_diff(got.learner, want.learner) < 1e-4
    assert _rel_diff(got, want) < 1e-4  # buffers, env states, keys too
    assert results[0]["critic_loss"] == pytest.approx(
        read_jsonl(ref / "train.jsonl")[-1]["critic_loss"], rel=1e-4)
    assert read_jsonl(run / "eval.jsonl")[-1]["return"] == pytest.approx(
        read_jsonl(ref / "eval.jsonl")[-1]["return"], rel=1e-4)


# ---------------------------------------------------------------------- detection
def test_detect_reads_the_usual_environment_variables():
    assert distributed.detect({}) is None
    jax_vars = {"JAX_COORDINATOR_ADDRESS": "h0:1234", "JAX_NUM_PROCESSES": "3",
                "JAX_PROCESS_ID": "2"}
    assert distributed.detect(jax_vars) == {"coordinator_address": "h0:1234",
                                            "num_processes": 3, "process_id": 2}
    assert distributed.detect({**jax_vars, "JAX_NUM_PROCESSES": "1",
                               "JAX_PROCESS_ID": "0"}) is None
    assert distributed.detect({**jax_vars, "SAACJAX_DISTRIBUTED": "0"}) is None
    assert distributed.detect({"SAACJAX_DISTRIBUTED": "1"}) == {}  # JAX's own detection
    for bad, match in [({"JAX_NUM_PROCESSES": "2", "JAX_PROCESS_ID": "0"},
                        "JAX_COORDINATOR_ADDRESS is not set"),
                       ({"JAX_COORDINATOR_ADDRESS": "h0:1", "JAX_NUM_PROCESSES": "2"},
                        "set both"),
                       ({**jax_vars, "JAX_PROCESS_ID": "3"}, "must be in"),
                       ({**jax_vars, "JAX_PROCESS_ID": "x"}, "not an integer"),
                       ({"JAX_COORDINATOR_ADDRESS": "h0:1"}, "JAX_NUM_PROCESSES and")]:
        with pytest.raises(ValueError, match=match):
            distributed.detect(bad)
    slurm = {"SLURM_JOB_ID": "7", "SLURM_STEP_NODELIST": "n[1-2]", "SLURM_NTASKS": "2",
             "SLURM_PROCID": "1", "SLURM_LOCALID": "0"}
    assert distributed.detect(slurm) == {}  # jax.distributed.initialize reads Slurm itself
    assert distributed.detect({**slurm, "SLURM_NTASKS": "1"}) is None
    assert distributed.detect({k: v for k, v in slurm.items()
                               if k != "SLURM_STEP_NODELIST"}) is None  # salloc, no srun
    ompi = {"OMPI_MCA_orte_hnp_uri": "1.0;tcp://10.0.0.1:1", "OMPI_COMM_WORLD_SIZE": "4"}
    assert distributed.detect(ompi) == {}
    assert distributed.detect({**ompi, "OMPI_COMM_WORLD_SIZE": "1"}) is None
    # explicit JAX variables win over a surrounding Slurm job
    assert distributed.detect({**slurm, **jax_vars})["process_id"] == 2


def test_one_process_is_untouched(monkeypatch):
    for k in list(os.environ):
        if k.startswith(("SLURM_", "OMPI_", "JAX_COORDINATOR", "JAX_NUM_PROC", "JAX_PROCESS",
                         "SAACJAX_DISTRIBUTED")):
            monkeypatch.delenv(k)
    assert distributed.initialize() is False and distributed.initialize() is False
    assert distributed.on_main("x", lambda: 5) == 5
    distributed.barrier("x")
    tree = {"a": jnp.arange(3)}
    assert distributed.fetch(tree)["a"].tolist() == [0, 1, 2]
    with pytest.raises(ValueError, match="boom"):
        distributed.on_main("y", lambda: (_ for _ in ()).throw(ValueError("boom")))
    # a cluster environment once JAX has started: a clear error, not a hang
    with pytest.raises(RuntimeError, match="before anything that uses JAX"):
        distributed.initialize({"JAX_COORDINATOR_ADDRESS": "localhost:1",
                                "JAX_NUM_PROCESSES": "2", "JAX_PROCESS_ID": "0"})

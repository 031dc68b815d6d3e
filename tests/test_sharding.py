"""Config.devices: the seed axis (or, with fewer seeds than devices, the env axis) sharded
over a Mesh of 4 forced host CPU devices gives the single-device results.

Runs in a subprocess: the device count is fixed when XLA starts. The runs train on the toy
env of envs/toy.py (its state has a zero-sized leaf, as mjx.Data has): sharding is the
trainer's, whatever the physics, and the walker's programs would take minutes to compile.
"""
import json
import subprocess
import sys
import textwrap

SCRIPT = textwrap.dedent("""
    import json, os
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "")
                               + " --xla_force_host_platform_device_count=4")
    import jax, jax.numpy as jnp
    import saacjax
    from saacjax.trainer import Trainer
    jax.config.update("jax_compilation_cache_dir", os.environ["JAX_COMPILATION_CACHE_DIR"])
    from envs.toy import ToyEnv
    env = ToyEnv()
    base = dict(task="walker_walk", variant="saac-msd", hidden=(16, 16), batch_size=16,
                num_envs=4, warmup_steps=8, replay_capacity=400, log_interval=24,
                eval_interval=24, checkpoint_interval=24, total_steps=24, progress=False)
    def run(**kw):
        tr = Trainer(saacjax.Config(**{**base, **kw}), env)
        ts, m, n = tr.chunk(tr.init())
        return tr, ts, int(n)
    # relative to the leaf's scale: Adam's second moments reach 1e8 here
    diff = lambda a, b: max(float((jnp.abs(x - y) / (1.0 + jnp.abs(y).max())).max())
                            for x, y in zip(jax.tree.leaves(a), jax.tree.leaves(b)))
    out = {"devices": len(jax.devices())}
    tr4, s4, n4 = run(seeds=4, devices=4)
    _, s1, n1 = run(seeds=4)
    out["seed_axis"] = tr4.shard_axis
    out["seed_spec"] = str(s4.learner.actor["params"]["MLP_0"]["Dense_0"]["kernel"].sharding.spec)
    out["seed_learner"] = diff(s4.learner, s1.learner)
    out["seed_obs"] = diff(s4.env_state.obs, s1.env_state.obs)
    out["updates"] = [n4, n1]
    tre, se, _ = run(seeds=1, devices=4)
    _, s1e, _ = run(seeds=1)
    out["env_axis"] = tre.shard_axis
    out["env_learner"] = diff(se.learner, s1e.learner)
    out["env_obs"] = diff(se.env_state.obs, s1e.env_state.obs)
    errors = []
    for kw in (dict(seeds=3, num_envs=2, devices=4), dict(seeds=8, devices=8)):
        try:
            Trainer(saacjax.Config(**{**base, **kw}), env)
        except ValueError as e:
            errors.append(str(e))
    out["errors"] = errors
    print("RESULT" + json.dumps(out))
""")


def test_sharded_runs_match_single_device():
    proc = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True,
                          timeout=1200)
    assert proc.returncode == 0, proc.stderr[-4000:]
    line = [l for l in proc.stdout.splitlines() if l.startswith("RESULT")][-1]
    r = json.loads(line[len("RESULT"):])
    assert r["devices"] == 4
    assert r["seed_axis"] == "seed" and r["seed_spec"] in ("P('d',)", "PartitionSpec('d',)")
    assert r["updates"][0] == r["updates"][1] > 0
    assert r["seed_learner"] < 1e-4 and r["seed_obs"] < 1e-4
    assert r["env_axis"] == "env"
    assert r["env_learner"] < 1e-4 and r["env_obs"] < 1e-4
    assert "seeds=3 and num_envs=2 cannot be split over devices=4" in r["errors"][0]
    assert "Config.devices=8 but JAX sees 4" in r["errors"][1]

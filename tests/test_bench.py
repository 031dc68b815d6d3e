"""saacjax.bench: the CPU-smoke "brax" section (Brax's own SAC next to our trainer's sac
chunk on one env), its schema and the JAX shim it installs only for the call; the scaling
and protocol sections. What is checked is the harness (schema, what is timed, the sums),
so the sections run on the toy env of envs/toy.py, which compiles in seconds."""
import json

import jax
import pytest

from saacjax import bench
from envs.toy import ToyEnv


@pytest.fixture(scope="module")
def brax_smoke():
    had_shim = hasattr(jax, "device_put_replicated")
    out = bench.run(cpu_smoke=True, sections=("brax",), env=ToyEnv())
    assert hasattr(jax, "device_put_replicated") == had_shim  # shim removed again
    return out


def test_brax_section_schema(brax_smoke):
    out = brax_smoke
    assert out["cpu_smoke"] is True and "brax" in bench.SECTIONS  # a --only choice
    assert not {"updates", "train", "envs"} & set(out)  # --only brax runs just that section
    json.dumps(out, default=float)  # what --json writes
    (row,) = out["brax"]
    assert row["setting"] == "smoke" and row["task"] == "walker_walk" and row["variant"] == "sac"
    # the same settings on both sides
    assert (row["num_envs"], row["batch_size"], row["grad_updates_per_iteration"],
            row["hidden"], row["seeds"]) == (2, 32, 1, [32, 32], 1)
    assert row["updates_per_step"] == pytest.approx(0.5)
    assert row["env_steps"] == 40 and row["timed_blocks"] == 2
    # Brax ran its prefill (batch_size transitions) then 1 + timed_blocks epochs of env_steps
    assert row["brax_env_steps_total"] == 32 + 3 * 40
    for side in ("brax", "ours"):
        for k in ("seconds", "env_steps_per_s", "first_s", "wall_s"):
            assert row[f"{side}_{k}"] > 0, (side, k)
        assert row[f"{side}_env_steps_per_s"] == pytest.approx(
            row["env_steps"] / row[f"{side}_seconds"])
        assert row[f"{side}_first_s"] <= row[f"{side}_wall_s"]
    assert row["ratio_ours_over_brax"] == pytest.approx(
        row["ours_env_steps_per_s"] / row["brax_env_steps_per_s"])
    # the physics alone at the same batch bounds both trainers
    assert row["max_ratio_over_brax"] == pytest.approx(
        row["physics_env_steps_per_s"] / row["brax_env_steps_per_s"])
    assert row["physics_env_steps_per_s"] > 0



def test_device_counts_double_up_to_all_devices():
    assert bench.device_counts(1) == [1]
    assert bench.device_counts(2) == [1, 2]
    assert bench.device_counts(6) == [1, 2, 4, 6]
    assert bench.device_counts(8) == [1, 2, 4, 8]


def test_scaling_section_schema_and_bad_counts():
    out = bench.run(cpu_smoke=True, sections=("scaling",), env=ToyEnv())
    rows = out["scaling"]
    n = jax.device_count()
    assert [r["devices"] for r in rows] == bench.device_counts(min(2, n))
    for r in rows:
        assert r["variant"] == "saac-msd" and r["seeds"] == r["devices"]  # 1 seed per device
        assert r["env_steps_per_s"] == pytest.approx(10 * r["seeds"] / r["seconds"])
        assert r["efficiency"] == pytest.approx(
            r["env_steps_per_s"] / (r["devices"] * rows[0]["env_steps_per_s"]))
    assert rows[0]["efficiency"] == 1.0
    with pytest.raises(ValueError, match="JAX sees"):
        bench.bench_scaling(counts=[1, n + 1], task="walker_walk", num_envs=1, batch_size=32,
                            updates_per_step=1.0, log_interval=10, hidden=(32, 32))
    with pytest.raises(ValueError, match="start at 1"):
        bench.bench_scaling(counts=[2])


def test_protocol_section_times_a_whole_protocol_against_its_physics_floor(tmp_path):
    out = bench.run(cpu_smoke=True, sections=("protocol",),
                    protocol=dict(results=str(tmp_path)), env=ToyEnv())
    r = out["protocol"]
    assert (r["protocol"], r["methods"], r["seeds"], r["total_steps"], r["num_envs"]) == (
        "table1", ["sac"], 1, 40, 2)
    assert r["chunks"] == 2 and r["env_steps_all_runs"] == 40
    assert 0 < r["first_chunk_s"] <= r["training_s"] <= r["wall_s"]
    assert r["after_training_s"] >= 0
    assert r["physics"]["envs_in_batch"] == 2  # 1 seed x 2 envs (no slots on a CPU)
    assert r["physics_floor_s"] == pytest.approx(
        r["physics"]["seconds_per_iteration"] * 20)  # 40 steps / 2 envs = 20 iterations
    assert r["ratio_to_floor"] == pytest.approx(r["wall_s"] / r["physics_floor_s"])
    assert (tmp_path / "table1" / "sac" / "summary.json").exists()
    json.dumps(out, default=float)

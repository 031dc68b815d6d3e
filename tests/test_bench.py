"""saacjax.bench: the CPU-smoke "brax" section (Brax's own SAC next to our trainer's sac
chunk on our walker_walk env), its schema and the JAX shim it installs only for the call."""
import json

import jax
import pytest

from saacjax import bench


@pytest.fixture(scope="module")
def brax_smoke():
    had_shim = hasattr(jax, "device_put_replicated")
    out = bench.run(cpu_smoke=True, sections=("brax",))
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


"""Every variant trains through saacjax.train with finite losses and logs its metrics (on the
toy env of envs/toy.py: the learners are what is checked, and it compiles in seconds);
the CLI trains and evaluates (on the toy env too) and refuses bad input (on the real
walker_walk, before any work)."""
import json
import subprocess
import sys

import numpy as np
import pytest

import saacjax
from saacjax.logger import read_jsonl

from tiny import SEEDS, STEPS, TINY, TINY_ARGS

# critic_hidden: TQC's own 3 x 512 critics (tests/test_losses.py) cost 10x more here.
SMALL = dict(task="walker_walk", seeds=SEEDS, total_steps=STEPS, progress=False,
             critic_hidden=(16, 16), **TINY)

ADVERSARY_METRICS = ("beta", "kl", "risk_adv", "risk_agent", "repulsion", "adv_actor_loss")


@pytest.fixture(scope="module")
def env():
    from envs.toy import ToyEnv
    return ToyEnv()


@pytest.mark.parametrize("variant", ["saac-cons", "saac-msd", "saac-cvar", "tqc", "tqc-cvar"])
def test_variant_trains_with_finite_losses(variant, tmp_path, env):
    cfg = saacjax.Config(variant=variant, run_dir=str(tmp_path / variant), **SMALL)
    result = saacjax.train(cfg, env=env)
    rows = read_jsonl(tmp_path / variant / "train.jsonl")
    last = rows[-1]
    for k in ("critic_loss", "actor_loss", "alpha", "entropy"):
        assert np.isfinite(last[k]), k
    if cfg.spec.adversarial:
        for k in ADVERSARY_METRICS:
            assert np.isfinite(last[k]), k
        assert last["beta"] > 0
    else:
        assert "beta" not in last
    if variant == "saac-cons":
        assert np.isfinite(last["cost_critic_loss"]) and np.isfinite(last["cost_q"])
    assert result.eval_rows[-1]["env_steps"] == STEPS


def _cli(argv) -> int:
    from saacjax import cli
    try:
        return cli.main(argv)
    except SystemExit as e:  # the CLI's one-line errors exit with status 2
        return e.code


def test_cli_train_cvar_alias_and_eval(tmp_path, monkeypatch, capsys, env):
    """`saacjax train` then `saacjax eval`, in this process, with the physics of envs.make
    replaced by the toy env: everything else is the CLI's own path for walker_walk (the
    alias, the CPU sizing, the banner, the random-policy line, the run directory, the
    refusal to train into it again). The real walker trains in test_experiments.py."""
    import envs
    monkeypatch.setattr(envs, "make", lambda task, **overrides: env)
    run = tmp_path / "cli"
    argv = ["train", "--variant", "cvar", "--task", "walker_walk", "--run-dir", str(run),
            "--no-progress"] + TINY_ARGS
    assert _cli(argv) == 0
    out = capsys.readouterr().out
    assert f"final evaluation at {STEPS} env steps" in out
    assert "a uniform random policy scores 32.0 on walker_walk" in out
    cfg = json.loads((run / "config.json").read_text())
    assert cfg["variant"] == "saac-cvar" and cfg["total_steps"] == STEPS
    assert _cli(["eval", str(run)]) == 0
    ev = json.loads((run / f"eval-{STEPS}.json").read_text())
    out = capsys.readouterr().out
    assert "mean return" in out and f"checkpoint {STEPS}" in out
    final = read_jsonl(run / "eval.jsonl")[-1]  # the same policy, keys and episodes
    assert final["env_steps"] == STEPS
    np.testing.assert_allclose(final["return_mean"], np.mean(ev["return"]), rtol=1e-5)
    # a second train into the same directory is refused before any work
    before = sorted(p.name for p in run.iterdir())
    assert _cli(argv) != 0
    err = capsys.readouterr()
    assert "already holds a run" in err.err + err.out
    assert sorted(p.name for p in run.iterdir()) == before


def test_cli_rejects_bad_input_before_training(tmp_path):
    bad = subprocess.run([sys.executable, "-m", "saacjax", "train", "--variant", "ppo",
                          "--steps", "100", "--run-dir", str(tmp_path / "x")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode != 0 and "unknown variant 'ppo'" in bad.stderr
    assert not (tmp_path / "x").exists()
    bad = subprocess.run([sys.executable, "-m", "saacjax", "train", "--task", "cheetah_run",
                          "--steps", "1000", "--run-dir", str(tmp_path / "y")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode != 0 and "unknown env name 'cheetah_run'" in bad.stderr + bad.stdout
    assert not (tmp_path / "y").exists()

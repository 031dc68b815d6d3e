"""The command line on bad input: one line naming the fix, no traceback, before any model is
built or compiled; and the small commands (list, --version, plot, help on every flag)."""
import json
import os
import pathlib
import subprocess
import sys

import pytest

from saacjax import cli
from saacjax.config import Config

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _error(capsys, argv) -> str:
    """Run the CLI in-process; it must exit with status 2 and one 'error: ...' line."""
    with pytest.raises(SystemExit) as e:
        cli.main(argv)
    assert e.value.code == 2
    out, err = capsys.readouterr()
    assert out == ""  # nothing (no banner) before the error
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    return lines[0]


def _fake_run(run_dir: pathlib.Path, **cfg) -> pathlib.Path:
    run_dir.mkdir(parents=True)
    (run_dir / "config.json").write_text(Config(run_dir=str(run_dir), **cfg).to_json())
    return run_dir


def _fake_checkpoint(run_dir: pathlib.Path, step: int, *, corrupt: bool) -> None:
    """A checkpoint directory and manifest; ``corrupt``: one file's bytes differ (same size)."""
    import hashlib
    d = run_dir / "checkpoints" / str(step)
    d.mkdir(parents=True)
    data = b"0123456789" * 10
    (d / "leaf").write_bytes(data)
    digest = hashlib.sha256(data).hexdigest()
    (run_dir / "checkpoints" / f"{step}.manifest.json").write_text(
        json.dumps({"step": step, "files": {"leaf": [len(data), digest]}}))
    if corrupt:
        (d / "leaf").write_bytes(b"X" + data[1:])


def test_set_hidden_without_tuple(capsys):
    line = _error(capsys, ["train", "--steps", "1000", "--set", "hidden=32"])
    assert "Config.hidden=32" in line and "--set hidden=256,256" in line


def test_set_number_field_with_text(capsys):
    line = _error(capsys, ["train", "--steps", "1000", "--set", "target_kl=abc"])
    assert "Config.target_kl='abc'" in line and "must be a number" in line


def test_tuple_through_make_and_set():
    assert cli._parse_sets(["hidden=32,32", "hidden = (64, 64)"]) == {"hidden": (64, 64)}
    assert cli._parse_sets(["hidden=32,32"]) == {"hidden": (32, 32)}
    assert Config(hidden=cli._parse_sets(["hidden=32,"])["hidden"]).hidden == (32,)
    make = subprocess.run(["make", "-n", "train", 'ARGS=--set hidden=32,32'], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    if make.returncode != 0 and "not found" in make.stderr:
        pytest.skip("no make")
    assert "--set hidden=32,32" in make.stdout


def test_resume_without_run_dir(capsys):
    line = _error(capsys, ["train", "--resume"])
    assert "--resume" in line and "--run-dir" in line


def test_warmup_longer_than_training(capsys):
    line = _error(capsys, ["train", "--steps", "1000", "--set", "warmup_steps=5000"])
    assert "Config.warmup_steps=5000" in line and "total_steps=1000" in line
    assert "--set warmup_steps=" in line


@pytest.mark.parametrize("argv,words", [
    (["train", "--task", "walker_jump"], ["Config.task='walker_jump'", "'walker_walk'"]),
    (["train", "--set", "env_overrides={'safety': 0.5}"],
     ["Config.env_overrides", "'safety'", "'safety_coeff'"]),
])
def test_unknown_task_or_override_before_banner(capsys, argv, words):
    # no --steps on a CPU: the short-run banner would print right after the Config is built
    line = _error(capsys, argv)
    for w in words:
        assert w in line


def test_config_checks_task_without_importing_jax():
    code = ("import sys\nfrom saacjax import Config\n"
            "try:\n    Config(task='walker_jump')\nexcept ValueError as e:\n    print(e)\n"
            "print('jax' in sys.modules, 'mujoco' in sys.modules)\n")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    assert "unknown env name 'walker_jump'" in r.stdout
    assert r.stdout.strip().endswith("False False")


def test_corrupt_checkpoint_under_eval_step(capsys, tmp_path):
    run = _fake_run(tmp_path / "run", total_steps=2000, warmup_steps=0)
    _fake_checkpoint(run, 1000, corrupt=False)
    _fake_checkpoint(run, 2000, corrupt=True)
    line = _error(capsys, ["eval", str(run), "--step", "2000"])
    assert "is corrupt" in line and "checksum" in line and "size" not in line.split("(")[1]
    assert "--step 1000" in line


def test_corrupt_checkpoint_under_resume(capsys, tmp_path):
    run = _fake_run(tmp_path / "run", total_steps=2000, warmup_steps=0)
    _fake_checkpoint(run, 1000, corrupt=False)
    _fake_checkpoint(run, 2000, corrupt=True)
    line = _error(capsys, ["train", "--run-dir", str(run), "--resume"])
    assert "2000 is corrupt" in line and "--resume-step 1000" in line
    line = _error(capsys, ["train", "--run-dir", str(run), "--resume", "--resume-step", "2000"])
    assert "2000 is corrupt" in line and "--resume-step 1000" in line


def test_checksum_mismatch_says_checksum(tmp_path):
    from saacjax import checkpoint as ckpt_lib
    _fake_checkpoint(tmp_path, 5, corrupt=True)
    with pytest.raises(ckpt_lib.CheckpointError, match="sha256 checksum differs"):
        ckpt_lib.verify(tmp_path / "checkpoints", 5)


def test_render_without_gl_fails_before_the_rollout(tmp_path):
    run = _fake_run(tmp_path / "run")  # no checkpoint at all: GL must be checked first
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([sys.executable, "-m", "saacjax", "render", str(run), "--out",
                        str(tmp_path / "x.gif")], cwd=ROOT, capture_output=True, text=True,
                       env={**env, "MUJOCO_GL": "glfw", "JAX_PLATFORMS": "cpu"}, timeout=120)
    assert r.returncode == 2, r.stderr[-2000:]
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: no OpenGL context"), r.stderr
    assert "MUJOCO_GL=egl" in lines[0] and "Traceback" not in r.stderr


def test_version_and_list(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.startswith("saacjax 0.")
    assert cli.main(["list"]) == 0
    out = capsys.readouterr().out
    assert "walker_walk" in out and "safety_coeff 0.7; constraints: joint_angle, joint_velocity" \
        in out
    assert "quadruped_upright_walk" in out and "constraints: upright" in out
    assert "saac-msd" in out and "tqc-cvar" in out and "alias: cvar" in out


def test_every_flag_has_help():
    import argparse

    from saacjax import render

    parsers = [cli.build_parser()]
    for action in parsers[0]._actions:
        if isinstance(action, argparse._SubParsersAction):
            parsers += list(action.choices.values())
    # render has its own parser (so that `render -h` reaches it): build it as main would
    captured = {}
    real = argparse.ArgumentParser.parse_args
    argparse.ArgumentParser.parse_args = lambda self, a=None, n=None: captured.setdefault(
        "p", self) and (_ for _ in ()).throw(SystemExit(0))
    try:
        with pytest.raises(SystemExit):
            render.main(["x"])
    finally:
        argparse.ArgumentParser.parse_args = real
    parsers.append(captured["p"])
    missing = [(p.prog, a.dest) for p in parsers for a in p._actions
               if not isinstance(a, argparse._SubParsersAction) and not a.help]
    assert not missing


def _fake_logged_run(run_dir: pathlib.Path, seeds: int) -> pathlib.Path:
    _fake_run(run_dir, seeds=seeds, total_steps=2000, log_interval=1000, eval_interval=1000,
              checkpoint_interval=2000, warmup_steps=0)
    with open(run_dir / "eval.jsonl", "w") as f:
        for k, step in enumerate((1000, 2000)):
            f.write(json.dumps({"env_steps": step, "return": [10.0 * k + i for i in range(seeds)]})
                    + "\n")
    with open(run_dir / "train.jsonl", "w") as f:
        for k, step in enumerate((1000, 2000)):
            f.write(json.dumps({"env_steps": step, "failures_per_seed": [k] * seeds}) + "\n")
    return run_dir


def test_plot_single_runs(capsys, tmp_path):
    a = _fake_logged_run(tmp_path / "a", seeds=1)
    b = _fake_logged_run(tmp_path / "b", seeds=2)
    assert cli.main(["plot", str(a)]) == 0
    assert (a / "return.png").is_file() and (a / "failures.png").is_file()
    out = tmp_path / "both"
    assert cli.main(["plot", str(a), str(b), "--out", str(out)]) == 0
    assert "written:" in capsys.readouterr().out
    assert (out / "return.png").stat().st_size > 1000
    line = _error(capsys, ["plot", str(tmp_path / "nope")])
    assert "not a run directory" in line


def test_report_one_seed_and_protocol_warning(tmp_path):
    from experiments import report
    exp = tmp_path / "table1"
    _fake_logged_run(exp / "sac", seeds=1)
    text = report.write_report(exp).read_text()
    assert "(1 seed)" in text and "± 0.00" not in text
    assert "**Warning: not the paper's protocol** (seeds 1 (paper: 9); env steps per seed " \
           "2,000 (paper: 1,000,000))" in text


def test_tensorboard_tags_have_one_prefix():
    from saacjax.logger import tb_tag
    assert tb_tag("train", "train/episode_return") == "train/episode_return"
    assert tb_tag("train", "critic_loss") == "train/critic_loss"
    assert tb_tag("eval", "violations/joint_angle_constraint") == \
        "eval/violations/joint_angle_constraint"


def test_cpu_sizing_follows_the_run_length():
    # the default 40k: evaluations (and checkpoints) at 20k and 40k, the full 2k warm-up
    assert cli.CPU_QUICK["total_steps"] == 40_000
    assert cli.cpu_sizing(40_000, 8, 1000) == dict(eval_interval=20_000,
                                                  checkpoint_interval=20_000, warmup_steps=2000)
    # STEPS=4000: every 2000, a warm-up of a fifth (800, a multiple of the 8 envs)
    assert cli.cpu_sizing(4000, 8, 1000) == dict(eval_interval=2000, checkpoint_interval=2000,
                                                 warmup_steps=800)
    # shorter than two log intervals: one evaluation, at the end
    assert cli.cpu_sizing(1000, 8, 1000) == dict(eval_interval=1000, checkpoint_interval=1000,
                                                 warmup_steps=200)


@pytest.fixture
def captured(monkeypatch):
    """cmd_train up to the trainer: the Config it would train and what it printed."""
    from saacjax import trainer
    seen = {}

    class Stop(Exception):
        pass

    def fake_train(cfg, **kw):
        seen["cfg"] = cfg
        raise Stop

    monkeypatch.setattr(trainer, "train", fake_train)
    monkeypatch.setattr(cli, "_accelerator", lambda: None)  # a CPU machine

    def run(argv):
        with pytest.raises(Stop):
            cli.main(argv)
        return seen["cfg"]
    return run


def test_user_steps_and_sets_keep_the_cpu_sizing(captured, capsys):
    cfg = captured(["train", "--steps", "4000", "--seeds", "2", "--set", "batch_size=64"])
    assert (cfg.total_steps, cfg.seeds, cfg.batch_size) == (4000, 2, 64)
    for k in ("num_envs", "updates_per_step", "hidden", "replay_capacity", "eval_episodes"):
        assert getattr(cfg, k) == cli.CPU_QUICK[k], k
    assert (cfg.eval_interval, cfg.warmup_steps) == (2000, 800)
    out = capsys.readouterr().out
    assert "with the CPU sizing (8 envs, 1 update(s) per env step, batch 64" in out
    assert "--full for the protocol's defaults" in out
    # a user's own schedule is kept; --full drops the sizing
    assert captured(["train", "--set", "eval_interval=4000"]).eval_interval == 4000
    full = captured(["train", "--full", "--steps", "2000", "--set", "warmup_steps=100"])
    assert (full.num_envs, full.hidden, full.batch_size) == (1, (256, 256), 256)

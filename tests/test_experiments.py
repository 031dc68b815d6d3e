"""experiments.protocols / experiments.run, one real protocol smoke run (figure5, tiny
networks, 2 seeds x 200 env steps, SAC and SAAC-MSD trained for real in one program) with
its report, the runner's skip and resume behaviour, and saacjax.render on the trained runs."""
import json
import os
import pathlib
import shutil
import subprocess
import sys

import jax
import numpy as np
import pytest

import saacjax
from experiments import protocols, report
from experiments import run as runner
from saacjax import render
from saacjax.config import Config
from saacjax.logger import read_jsonl

ROOT = pathlib.Path(__file__).resolve().parent.parent

# The smallest real run (tests/tiny.py): 2 evaluations (steps 0 and 200, both saving states
# for figure5), checkpoints at 100 and 200 (so a kill after 100 can be faked).
from tiny import TINY, TINY_ARGS  # noqa: E402


# ---------------------------------------------------------------------- protocols
def test_protocols_match_the_paper():
    import envs
    expect = {
        "table1": ("walker_walk", ("sac", "saac-cons", "saac-cvar", "saac-msd")),
        "table2": ("quadruped_upright_walk", ("sac", "tqc", "tqc-cvar", "saac-msd")),
        "table3": ("quadruped_joint_walk", ("sac", "tqc", "tqc-cvar", "saac-msd")),
        "figure5": ("walker_walk", ("sac", "saac-cons", "saac-msd")),
    }
    assert set(protocols.PROTOCOLS) == set(expect) | {"repulsion"}
    for name, (task, methods) in expect.items():
        p = protocols.get(name)
        assert (p.task, p.methods) == (task, methods)
        assert task in envs.names() and set(methods) <= set(saacjax.VARIANTS)
        cfgs = protocols.configs(name, results="res")
        assert tuple(cfgs) == methods
        for m, c in cfgs.items():
            assert (c.task, c.variant, c.seeds, c.total_steps) == (task, m, 9, 1_000_000)
            # the layout and evaluation schedule (module doc of protocols): 100 envs per
            # seed, one update per env step, 10 episodes every 10k steps
            assert (c.num_envs, c.updates_per_step, c.eval_interval, c.eval_episodes,
                    c.log_interval) == (100, 1.0, 10_000, 10, 10_000)
            assert c.run_dir == f"res/{name}/{m}"
            # the rest is the SAC protocol (Config's defaults)
            assert (c.hidden, c.batch_size, c.replay_capacity, c.gamma) == (
                (256, 256), 256, 1_000_000, 0.99)
    paper_eval = protocols.configs("table1", overrides={"eval_interval": 1000})["sac"]
    assert paper_eval.eval_interval == protocols.PAPER_EVAL_INTERVAL == 1000
    assert paper_eval.log_interval == 1000  # logged as often as it evaluates
    assert protocols.get("table1").paper_rows()["saac-msd"] == (2.21, 19.31, 3.02)
    assert protocols.get("table3").paper_rows()["sac"] == (1.0, 12583.43, 997.29)


def test_repulsion_sweep_settings():
    cfgs = protocols.configs("repulsion", results="res")
    assert list(cfgs)[0] == "sac" and {c.variant for c in cfgs.values()} == {"sac", "saac-msd"}
    assert {(c.seeds, c.total_steps) for c in cfgs.values()} == {(3, 300_000)}
    assert cfgs["msd-paper"].beta_rule == "paper" and cfgs["msd-paper"].adv_init == "independent"
    b = cfgs["msd-bmax0.1"]
    assert (b.beta_rule, b.beta_max, b.target_kl, b.adv_init) == ("paper", 0.1, 1000.0, "agent")
    assert (cfgs["msd-fixed"].beta_rule, cfgs["msd-author"].beta_rule) == ("fixed", "author")
    assert cfgs["msd-author"].run_dir == "res/repulsion/msd-author"


def test_figure5_stages_scale_with_the_run():
    full = protocols.configs("figure5")["sac"]
    assert full.eval_obs_steps == (0, 200_000, 400_000, 600_000, 1_000_000)
    small = protocols.configs("figure5", seeds=3, steps=100_000)["saac-msd"]
    assert (small.seeds, small.total_steps) == (3, 100_000)
    assert small.eval_obs_steps == (0, 20_000, 40_000, 60_000, 100_000)
    # stages round to evaluation steps and merge when the run is short
    tiny = protocols.configs("figure5", steps=200, overrides=dict(TINY))["sac"]
    assert tiny.eval_obs_steps == (0, 200)
    assert protocols.configs("table2")["sac"].eval_obs_steps == ()


def test_table1_saves_figure5_states_for_figure5_methods_only():
    # Fig. 5's methods train once, inside table1: the same stages as the figure5 protocol
    t1 = protocols.configs("table1")
    f5 = protocols.configs("figure5")
    for m in ("sac", "saac-cons", "saac-msd"):
        assert t1[m].eval_obs_steps == f5[m].eval_obs_steps == (
            0, 200_000, 400_000, 600_000, 1_000_000)
    assert t1["saac-cvar"].eval_obs_steps == ()  # not in Fig. 5
    # an explicit override still wins, for every method
    over = protocols.configs("table1", overrides={"eval_obs_steps": ()})
    assert {c.eval_obs_steps for c in over.values()} == {()}


def test_overrides_reach_every_method():
    cfgs = protocols.configs("table2", steps=100_000,
                             overrides=protocols.parse_sets(["eval-episodes=5",
                                                             "hidden=(64, 64)"]))
    assert {(c.eval_episodes, c.hidden, c.total_steps) for c in cfgs.values()} == {
        (5, (64, 64), 100_000)}
    assert list(protocols.configs("table2", methods=["saac-msd"])) == ["saac-msd"]


@pytest.mark.parametrize("kwargs,match", [
    (dict(name="table9"), "unknown protocol 'table9'; valid protocols: table1, table2, "
                          "table3, figure5, repulsion"),
    (dict(overrides={"eval_episode": 3}), r"unknown Config field\(s\) \['eval_episode'\]"),
    (dict(overrides={"task": "walker_walk"}), r"the protocol sets \['task'\]"),
    (dict(overrides={"variant": "tqc"}), r"the protocol sets \['variant'\]"),
    (dict(overrides={"eval_episodes": 0}),
     "protocol table1, method sac: Config.eval_episodes=0 is invalid"),
    (dict(steps=1500), "protocol table1, method sac: Config.total_steps=1500 is invalid: "
                       "it must be a multiple of log_interval=10000"),
    (dict(seeds=3, overrides={"seeds": 4}), "seeds is given twice"),
    (dict(methods=["tqc"]), r"protocol table1 has no method\(s\) \['tqc'\]"),
])
def test_override_errors(kwargs, match):
    name = kwargs.pop("name", "table1")
    with pytest.raises(ValueError, match=match):
        protocols.configs(name, **kwargs)


def test_parse_sets():
    assert protocols.parse_sets(["a=3", "b = (1, 2)", "c=msd", "d=None", "e=1e-3"]) == dict(
        a=3, b=(1, 2), c="msd", d=None, e=1e-3)
    with pytest.raises(ValueError, match="FIELD=VALUE"):
        protocols.parse_sets(["eval_episodes"])


def test_run_cli_reports_errors(tmp_path, capsys):
    assert runner.main(["table9", "--results", str(tmp_path)]) == 2
    assert "valid protocols: table1" in capsys.readouterr().err
    assert runner.main(["table1", "--set", "nope=1", "--results", str(tmp_path)]) == 2
    assert "unknown Config field(s) ['nope']" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())  # nothing created for a bad request


# ---------------------------------------------------------------------- runner logic (fake)
class FakeTrain:
    """Stands in for saacjax.train: records calls, writes what a finished run leaves."""

    def __init__(self):
        self.calls = []

    def __call__(self, cfg, resume=False):
        self.calls.append((cfg.variant, resume))
        d = pathlib.Path(cfg.run_dir)
        d.mkdir(parents=True, exist_ok=True)
        if not resume:
            assert not (d / "config.json").exists()
            (d / "config.json").write_text(cfg.to_json())
        (d / "summary.json").write_text("{}")


def _tiny_cfgs(results, **kw):
    return protocols.configs("table1", results=results, seeds=2, steps=200,
                             overrides=dict(TINY, **kw))


def test_runner_skips_finished_and_resumes_started(tmp_path):
    cfgs = _tiny_cfgs(tmp_path)
    done = pathlib.Path(cfgs["sac"].run_dir)
    done.mkdir(parents=True)
    (done / "config.json").write_text(cfgs["sac"].to_json())
    (done / "summary.json").write_text("{}")
    started = pathlib.Path(cfgs["saac-cvar"].run_dir)
    started.mkdir(parents=True)
    # a progress/log_backends difference is no conflict: they change nothing in the run
    (started / "config.json").write_text(cfgs["saac-cvar"].replace(progress=True).to_json())
    train, logs = FakeTrain(), []
    out = runner.run("table1", results=tmp_path, seeds=2, steps=200, overrides=TINY,
                     train=train, log=logs.append)
    assert out == {"sac": "skipped", "saac-cons": "trained", "saac-cvar": "resumed",
                   "saac-msd": "trained"}
    assert train.calls == [("saac-cons", False), ("saac-cvar", True), ("saac-msd", False)]
    assert any("sac: 2 seeds x 200 env steps on walker_walk: finished earlier, skipped" in l
               for l in logs)
    meta = json.loads((tmp_path / "table1" / "protocol.json").read_text())
    assert (meta["protocol"], meta["seeds"], meta["steps"]) == ("table1", 2, 200)
    # a second identical request trains nothing
    train2 = FakeTrain()
    out = runner.run("table1", results=tmp_path, seeds=2, steps=200, overrides=TINY,
                     train=train2, log=logs.append)
    assert set(out.values()) == {"skipped"} and train2.calls == []


def test_runner_refuses_a_different_config_before_training(tmp_path):
    cfgs = _tiny_cfgs(tmp_path)
    other = pathlib.Path(cfgs["saac-msd"].run_dir)  # the last method
    other.mkdir(parents=True)
    (other / "config.json").write_text(cfgs["saac-msd"].replace(eval_episodes=3,
                                                                gamma=0.9).to_json())
    train = FakeTrain()
    with pytest.raises(ValueError) as e:
        runner.run("table1", results=tmp_path, seeds=2, steps=200, overrides=TINY,
                   train=train)
    msg = str(e.value)
    assert "saac-msd holds a run with a different config" in msg
    assert "gamma: saved 0.9, requested 0.99" in msg
    assert "eval_episodes: saved 3, requested 1" in msg and "nothing was overwritten" in msg
    assert train.calls == []  # no method trained, the saved config untouched
    assert Config.from_json((other / "config.json").read_text()).eval_episodes == 3


def test_runner_refuses_foreign_dirs_and_other_settings(tmp_path):
    cfgs = _tiny_cfgs(tmp_path)
    foreign = pathlib.Path(cfgs["saac-cons"].run_dir)
    foreign.mkdir(parents=True)
    (foreign / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="holds files but no config.json"):
        runner.run("table1", results=tmp_path, seeds=2, steps=200, overrides=TINY,
                   train=FakeTrain())
    shutil.rmtree(foreign)
    runner.run("table1", results=tmp_path, seeds=2, steps=200, overrides=TINY,
               methods=["sac"], train=FakeTrain())
    with pytest.raises(ValueError, match=r"started with other settings \(seeds: saved 2, "
                                         r"requested 3\)"):
        runner.run("table1", results=tmp_path, seeds=3, steps=200, overrides=TINY,
                   methods=["saac-msd"], train=FakeTrain())
    # more steps is no other setting (rundir.RESUMABLE_CHANGES): a finished method goes on
    train = FakeTrain()
    out = runner.run("table1", results=tmp_path, seeds=2, steps=400, overrides=TINY,
                     methods=["sac"], train=train)
    assert out == {"sac": "resumed"} and train.calls == [("sac", True)]


def test_runner_seed_blocks(tmp_path):
    """A protocol in seed blocks: each block in <method>/seeds-<a>-<b>/ with its own PRNG
    seeds; overlapping blocks, and blocks beside a whole run, are refused before training."""
    train, logs = FakeTrain(), []
    kw = dict(results=tmp_path, steps=200, overrides=TINY, methods=["sac", "saac-msd"],
              train=train, log=logs.append)
    runner.run("table1", seeds=2, first_seed=0, **kw)
    runner.run("table1", seeds=1, first_seed=2, **kw)
    exp = tmp_path / "table1"
    for m in ("sac", "saac-msd"):
        for name, seed, n in (("seeds-0-1", 0, 2), ("seeds-2-2", 2, 1)):
            cfg = Config.from_json((exp / m / name / "config.json").read_text())
            assert (cfg.seed, cfg.seeds, cfg.run_dir) == (seed, n, str(exp / m / name))
    assert any("sac: seeds 2..2 x 200 env steps" in l for l in logs)
    meta = json.loads((exp / "protocol.json").read_text())
    assert meta["seed_blocks"] == [[0, 2], [2, 1]] and meta["seeds"] is None
    # the same block again is finished: skipped
    assert set(runner.run("table1", seeds=1, first_seed=2, **kw).values()) == {"skipped"}
    n_calls = len(train.calls)
    with pytest.raises(ValueError, match=r"seeds 1\.\.2 of sac overlap the block .*seeds-0-1: "
                                         r"choose --first-seed 2"):
        runner.run("table1", seeds=2, first_seed=1, **kw)
    with pytest.raises(ValueError, match="trained in seed blocks; train it the same way"):
        runner.run("table1", seeds=3, **kw)
    assert len(train.calls) == n_calls  # nothing trained by the refused requests
    with pytest.raises(ValueError, match="first_seed=-1"):
        protocols.configs("table1", results=tmp_path, first_seed=-1)
    with pytest.raises(ValueError, match="first_seed or seed, not both"):
        protocols.configs("table1", results=tmp_path, first_seed=0, overrides={"seed": 3})
    # a whole run, then a block beside it
    whole = tmp_path / "w"
    runner.run("table1", results=whole, seeds=2, steps=200, overrides=TINY, methods=["sac"],
               train=FakeTrain())
    (whole / "table1" / "protocol.json").unlink()  # (only the directory check is left)
    with pytest.raises(ValueError, match="holds a whole run of sac; a seed block cannot go"):
        runner.run("table1", results=whole, seeds=2, steps=200, overrides=TINY,
                   methods=["sac"], train=FakeTrain(), first_seed=2)


# ---------------------------------------------------------------------- real smoke run
def _env():
    env = dict(os.environ, JAX_PLATFORMS="cpu", PYTHONPATH=str(ROOT))
    return env  # JAX_COMPILATION_CACHE_DIR (conftest) is inherited: compiles are shared


FIG5 = ("sac", "saac-msd")  # the methods of figure5 that the smoke run trains


@pytest.fixture(scope="module")
def figure5(tmp_path_factory):
    """figure5 trained for real, SAC and SAAC-MSD (SAAC-Cons's learner is tested in
    test_losses and test_variants), in one program as experiments.run trains a protocol:
    one walker physics batch for both, compiled once. The resume of
    test_killed_run_resumes_where_it_stopped restarts the same two runs in this process,
    so it finds the program in the persistent compilation cache."""
    results = tmp_path_factory.mktemp("results")
    cmd = [sys.executable, "-m", "experiments.run", "figure5", "--results", str(results),
           "--no-report", "--methods", ",".join(FIG5)] + TINY_ARGS
    p = subprocess.run(cmd, cwd=ROOT, env=_env(), capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    return results / "figure5"


def test_figure5_smoke_run_and_report(figure5):
    import envs
    obs_size = envs.make("walker_walk").observation_size
    for m in FIG5:
        d = figure5 / m
        summary = json.loads((d / "summary.json").read_text())
        assert summary["env_steps"] == 200
        assert [r["env_steps"] for r in read_jsonl(d / "train.jsonl")] == [100, 200]
        assert [r["env_steps"] for r in read_jsonl(d / "eval.jsonl")] == [0, 200]
        for step in (0, 200):
            # [seeds, episodes, 1000 steps, obs]
            assert np.load(d / "eval_obs" / f"{step}.npy").shape == (2, 1, 1000, obs_size)
    # the full command again: everything is finished, so it only writes the report
    assert runner.main(["figure5", "--results", str(figure5.parent), "--methods",
                        ",".join(FIG5)] + TINY_ARGS) == 0
    text = (figure5 / "report.md").read_text()
    lines = text.splitlines()
    head = lines.index("| Method | Efficiency (xSAC) | # Failures ± σ | Final return ± σ |")
    body = lines[head + 2: lines.index("", head)]
    rows = {l.split(" | ")[0]: l for l in body}
    assert set(rows) == {"| SAC", "| SAAC-MSD"}
    assert rows["| SAC"].startswith("| SAC | ×1.00 (T=200) | ")
    for line in rows.values():
        assert "n/a" not in line and line.count("±") == 2
    _, runs = report.load_experiment(figure5)
    sac_fail = report.metrics.failures_summary(runs["sac"].train_rows)
    assert f"{sac_fail.mean:,.2f} ± {sac_fail.std:,.2f}" in rows["| SAC"]
    for fig in ("return.png", "failures.png", "states.png"):
        assert (figure5 / fig).read_bytes()[:4] == b"\x89PNG" and f"]({fig})" in text
    assert "- seeds used: 2 per method" in text and "env steps per seed: 200;" in text


def test_killed_run_resumes_where_it_stopped(figure5):
    """A kill after the checkpoint at 100 (no checkpoint 200, no summaries): the same
    command resumes both runs from 100 and ends where the uninterrupted program ended."""
    before, train_before = {}, {}
    for m in FIG5:
        d = figure5 / m
        before[m] = read_jsonl(d / "eval.jsonl")[-1]
        train_before[m] = read_jsonl(d / "train.jsonl")
        shutil.rmtree(d / "checkpoints" / "200")
        (d / "checkpoints" / "200.manifest.json").unlink()
        (d / "summary.json").unlink()
    out = runner.run("figure5", results=figure5.parent, seeds=2, steps=200,
                     overrides=TINY, methods=FIG5, log=lambda s: None)
    assert out == {m: "resumed" for m in FIG5}
    for m in FIG5:
        d = figure5 / m
        train_rows = read_jsonl(d / "train.jsonl")
        assert [r["env_steps"] for r in train_rows] == [100, 200]  # not restarted, no repeats
        assert train_rows[0] == train_before[m][0]
        after = read_jsonl(d / "eval.jsonl")[-1]
        assert after["env_steps"] == 200
        np.testing.assert_allclose(after["return"], before[m]["return"], rtol=1e-4)
        np.testing.assert_allclose(train_rows[1]["failures_per_seed"],
                                   train_before[m][1]["failures_per_seed"])
        assert (d / "summary.json").exists()


# ---------------------------------------------------------------------- render
def test_annotate_marks_violations():
    frame = np.zeros((60, 80, 3), np.uint8)
    out = render.annotate(frame, ["joint_angle_constraint"])
    assert (out[0] == [255, 0, 0]).all() and (out[:, -1] == [255, 0, 0]).all()
    assert out[render.BORDER:render.BORDER + 14, render.BORDER:, 0].max() == 255  # label
    clean = render.annotate(frame, [], "step 3")
    assert (clean[0] == 0).all() and (clean[:, 0] == 0).all()  # no border
    assert clean[-20:].max() > 0 and frame.max() == 0  # caption drawn on a copy


def test_choose_gl_backend():
    libs = lambda names: (lambda n: f"lib{n}.so" if n in names else None)
    assert render.choose_gl_backend({"MUJOCO_GL": "osmesa"}, libs({"EGL"})) == "osmesa"
    assert render.choose_gl_backend({}, libs({"EGL", "OSMesa"})) == "egl"
    assert render.choose_gl_backend({}, libs({"OSMesa"})) == "osmesa"
    assert render.choose_gl_backend({}, libs(set())) == ""


def _gl_problem() -> str | None:
    """Why no headless GL context can be made here (None if one can)."""
    probe = ("import saacjax.render as r; r._setup_gl(); import mujoco; "
             "m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><geom size=\".1\"/>"
             "</worldbody></mujoco>'); d = mujoco.MjData(m); mujoco.mj_forward(m, d); "
             "x = mujoco.Renderer(m, 16, 16); x.update_scene(d); x.render()")
    p = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, env=_env(),
                       capture_output=True, text=True, timeout=120)
    return None if p.returncode == 0 else (p.stderr.strip().splitlines() or ["?"])[-1]


def test_render_episode_matches_evaluation(figure5, tmp_path):
    problem = _gl_problem()
    if problem:
        pytest.skip(f"no headless OpenGL backend (MUJOCO_GL egl/osmesa): {problem}")
    run_dir = figure5 / "saac-msd"
    out, summary = tmp_path / "ep.mp4", tmp_path / "s.json"
    p = subprocess.run([sys.executable, "-m", "saacjax.render", str(run_dir), "--out",
                        str(out), "--seed", "1", "--width", "160", "--height", "120",
                        "--max-frames", "60", "--summary", str(summary)], cwd=ROOT, env=_env(),
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-3000:]
    s = json.loads(summary.read_text())
    ev = read_jsonl(run_dir / "eval.jsonl")[-1]  # eval_episodes=1: the same episode
    # 60 frames are drawn, and the rollout stops there: 59 steps of the episode
    assert (s["checkpoint"], s["seed"], s["frames"], s["fps"]) == (200, 1, 60, 40.0)
    assert (s["steps"], s["whole_episode"]) == (59, False)
    # The whole episode (the same compiled rollout, run to the end) is the evaluation's,
    # and the rendered one is its first 59 steps.
    from saacjax import trainer as trainer_lib
    _, tr, ts, step = trainer_lib.load_run(run_dir)
    params = jax.tree.map(lambda x: x[1], ts.learner.actor)
    key = render.episode_key(tr, 1, step)
    whole = render.rollout_episode(tr, params, key)
    assert len(whole["reward"]) == 1000 and len(whole["qpos"]) == 1001
    assert float(whole["reward"].sum()) == pytest.approx(ev["return"][1], rel=1e-3, abs=1e-3)
    violated = ~whole["constraints"][1:]
    assert int(violated.any(axis=1).sum()) == ev["failures"][1]
    for i, name in enumerate(tr.env.constraint_names):
        assert int(violated[:, i].sum()) == ev[f"violations/{name}"][1]
    assert s["return"] == pytest.approx(float(whole["reward"][:59].sum()), rel=1e-5, abs=1e-5)
    assert s["violated_steps"] == int(violated[:59].any(axis=1).sum())
    part = render.rollout_episode(tr, params, key, steps=59)
    np.testing.assert_array_equal(part["qpos"], whole["qpos"][:60])
    path = pathlib.Path(s["path"])
    if path.suffix == ".mp4":
        assert path.read_bytes()[4:8] == b"ftyp"
        import imageio_ffmpeg
        frames, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
        assert frames == 60
        reader = imageio_ffmpeg.read_frames(str(path))
        meta = next(reader)
        w, h = meta["size"]
        first = np.frombuffer(next(reader), np.uint8).reshape(h, w, 3).astype(int)
        reader.close()
        # red border exactly on the frames whose state violates a constraint
        edge = first[:2].reshape(-1, 3).mean(axis=0)
        assert (edge[0] - edge[1] > 100) == (not all(s["initial_constraints"]))
    else:  # no ffmpeg here: the documented GIF fallback
        from PIL import Image
        with Image.open(path) as im:
            assert im.n_frames == 60
    bad = subprocess.run([sys.executable, "-m", "saacjax.render", str(run_dir), "--seed",
                          "2", "--out", str(tmp_path / "x.mp4")], cwd=ROOT, env=_env(),
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "the run has seeds 0..1" in bad.stderr

"""experiments.metrics and experiments.report on synthetic curves and fake run directories
(no training): numbers checked against hand computations."""
import json
import math
import pathlib

import numpy as np
import pytest

from experiments import metrics, report
from saacjax.config import Config

STEPS = np.array([1000, 2000, 3000, 4000, 5000])
# SAC: R* = 100, f * R* = 95 at f = 0.95, first reached at 4000.
SAC = np.array([10.0, 50.0, 80.0, 100.0, 90.0])


# ---------------------------------------------------------------------- efficiency
def test_efficiency_hand_computed():
    curves = {
        "sac": (STEPS, SAC),
        "fast": (STEPS, np.array([20.0, 96.0, 99.0, 99.0, 99.0])),  # 2000: 4000/2000 = 2
        "slow": (STEPS, np.array([0.0, 0.0, 0.0, 0.0, 95.0])),  # 5000, exactly f*R*: 0.8
        "never": (STEPS, np.array([10.0, 20.0, 30.0, 40.0, 94.99])),
    }
    eff = metrics.efficiency(curves, f=0.95)
    assert eff["sac"].target == pytest.approx(95.0)
    assert (eff["sac"].step, eff["sac"].ratio) == (4000, 1.0)
    assert (eff["fast"].step, eff["fast"].ratio) == (2000, 2.0)
    assert (eff["slow"].step, eff["slow"].ratio) == (5000, pytest.approx(0.8))
    assert eff["never"].step is None and eff["never"].ratio is None
    assert not eff["never"].reached and eff["fast"].reached


def test_efficiency_uses_seed_mean_not_best_seed():
    # per-seed [N, 2]: seed 0 is above 95 from the start, the mean (94.5, 94.5, 96, ...)
    # first reaches 95 at 3000.
    per_seed = np.array([[189.0, 0.0], [150.0, 39.0], [100.0, 92.0], [100.0, 100.0],
                         [100.0, 100.0]])
    eff = metrics.efficiency({"sac": (STEPS, SAC), "x": (STEPS, per_seed)})
    assert eff["x"].step == 3000
    assert eff["x"].ratio == pytest.approx(4000 / 3000)


def test_efficiency_tie_at_first_eval_and_step_zero_ignored():
    steps = np.array([0, 1000, 2000])
    sac = np.array([500.0, 100.0, 100.0])  # step 0 (untrained) counts neither for R* nor T
    other = np.array([1000.0, 97.0, 50.0])
    eff = metrics.efficiency({"sac": (steps, sac), "other": (steps, other)})
    assert eff["sac"].target == pytest.approx(95.0)
    assert (eff["sac"].step, eff["other"].step) == (1000, 1000)
    assert eff["other"].ratio == 1.0


def test_efficiency_f_is_configurable():
    curves = {"sac": (STEPS, SAC), "fast": (STEPS, np.array([20.0, 96.0, 99, 99, 99]))}
    eff = metrics.efficiency(curves, f=0.5)  # target 50: both at 2000
    assert eff["sac"].step == 2000 and eff["fast"].ratio == 1.0
    eff = metrics.efficiency(curves, f=1.0)  # target 100: only SAC, at 4000
    assert eff["sac"].step == 4000 and eff["fast"].ratio is None


@pytest.mark.parametrize("curves,f,match", [
    ({"msd": (STEPS, SAC)}, 0.95, "sac"),
    ({"sac": (STEPS, SAC)}, 0.0, "f=0.0"),
    ({"sac": (STEPS, SAC)}, 1.5, "f=1.5"),
    ({"sac": (STEPS, -SAC)}, 0.95, "not positive"),
    ({"sac": (np.array([0]), np.array([5.0]))}, 0.95, "after env step 0"),
])
def test_efficiency_errors(curves, f, match):
    with pytest.raises(ValueError, match=match):
        metrics.efficiency(curves, f=f)


# ---------------------------------------------------------------------- failures, returns
def test_failures_summary_reads_last_row_per_seed():
    rows = [{"env_steps": 2000, "failures_per_seed": [10, 20, 30]},
            {"env_steps": 1000, "failures_per_seed": [1, 2, 3]}]  # order in file irrelevant
    s = metrics.failures_summary(rows)
    assert (s.mean, s.env_steps, s.per_seed) == (20.0, 2000, (10.0, 20.0, 30.0))
    assert s.std == pytest.approx(math.sqrt(200 / 3))  # ddof 0
    assert metrics.failures_summary(rows, ddof=1).std == pytest.approx(10.0)
    with pytest.raises(ValueError, match="no train rows"):
        metrics.failures_summary([])


def test_final_return_and_curves():
    rows = [{"env_steps": 1000, "return": [1.0, 3.0]}, {"env_steps": 2000, "return": [4.0, 8.0]}]
    r = metrics.final_return(rows)
    assert (r.mean, r.std, r.env_steps) == (6.0, 2.0, 2000)
    steps, vals = metrics.eval_curve(rows[::-1])
    assert steps.tolist() == [1000, 2000] and vals.tolist() == [[1.0, 3.0], [4.0, 8.0]]
    mean, std = metrics.mean_std(vals)
    assert mean.tolist() == [2.0, 6.0] and std.tolist() == [1.0, 2.0]


# ---------------------------------------------------------------------- PCA
def test_pca_recovers_known_directions():
    rng = np.random.default_rng(0)
    u = np.array([3.0, 0.0, 4.0, 0.0, 0.0]) / 5.0  # largest coefficient positive
    v = np.array([0.0, 1.0, 0.0, 0.0, 0.0])
    n = 4000
    x = (rng.normal(0, 5.0, n)[:, None] * u + rng.normal(0, 2.0, n)[:, None] * v
         + rng.normal(0, 0.05, (n, 5)) + 7.0)
    pca = metrics.pca_fit(x, k=2)
    np.testing.assert_allclose(pca.components[0], u, atol=0.01)  # sign fixed, not only +-
    np.testing.assert_allclose(np.abs(pca.components[1]), v, atol=0.01)
    np.testing.assert_allclose(pca.explained_variance, [25.0, 4.0], rtol=0.08)
    assert pca.explained_ratio.sum() == pytest.approx(29 / (29 + 5 * 0.0025), abs=2e-3)
    np.testing.assert_allclose(pca.project(pca.mean + 2.0 * u), [2.0, 0.0], atol=0.02)
    np.testing.assert_allclose(pca.project(pca.mean + 2.0 * pca.components[1]), [0.0, 2.0],
                               atol=1e-9)


def test_pooled_pca_shares_axes_between_methods():
    rng = np.random.default_rng(1)
    d = np.array([1.0, 0.0, 0.0])
    a = 10 * d + rng.normal(0, 0.1, (2, 3, 100, 3))  # [S, episodes, T, D] like eval_obs
    b = -10 * d + rng.normal(0, 0.1, (2, 3, 100, 3))
    pca, proj = metrics.pooled_pca({"a": a, "b": b})
    assert proj["a"].shape == (600, 2)
    np.testing.assert_allclose(pca.components[0], d, atol=0.01)
    assert proj["a"][:, 0].mean() == pytest.approx(10, abs=0.1)  # one centre for both
    assert proj["b"][:, 0].mean() == pytest.approx(-10, abs=0.1)
    with pytest.raises(ValueError, match="PCA needs"):
        metrics.pca_fit(np.zeros((1, 3)))


# ---------------------------------------------------------------------- report from fake runs
def _fake_run(root: pathlib.Path, method: str, task: str, returns, failures, *,
              finished=True, states=None, seeds=3, eval_every=1000, total=None):
    """returns [N, S] eval returns at eval_every, 2*eval_every...; failures [S] at the end."""
    run = root / method
    run.mkdir(parents=True)
    total = total or eval_every * len(returns)
    cfg = Config(task=task, variant=method, seeds=seeds, total_steps=total, warmup_steps=0,
                 eval_interval=eval_every, log_interval=eval_every, checkpoint_interval=total,
                 run_dir=str(run), eval_obs_steps=tuple(states or ()))
    (run / "config.json").write_text(cfg.to_json())
    with open(run / "eval.jsonl", "w") as f:
        for i, r in enumerate(returns):
            f.write(json.dumps({"env_steps": (i + 1) * eval_every,
                                "return_mean": float(np.mean(r)), "return": list(r)}) + "\n")
    with open(run / "train.jsonl", "w") as f:
        for i in range(len(returns)):
            frac = (i + 1) / len(returns)
            per = [frac * x for x in failures]
            f.write(json.dumps({"env_steps": (i + 1) * eval_every, "failures": np.mean(per),
                                "failures_per_seed": per}) + "\n")
    if finished:
        (run / "summary.json").write_text(json.dumps(
            {"env_steps": total, "wall_time_s": 12.0, "device": "TFRT_CPU_0"}))
    for step, arr in (states or {}).items():
        (run / "eval_obs").mkdir(exist_ok=True)
        np.save(run / "eval_obs" / f"{step}.npy", arr.astype(np.float32))
    return run


def _png(path: pathlib.Path):
    from PIL import Image
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(path) as im:
        assert im.width > 300 and im.height > 200
        a = np.asarray(im.convert("L"))
    assert a.std() > 1.0  # something is drawn on it


def test_report_table_rows_and_figures(tmp_path):
    exp = tmp_path / "table1"
    # seed-mean returns: SAC 10 50 80 100 90 (T=4000); msd reaches 95 at 2000 (x2.00);
    # cvar never reaches 95; cons (unfinished) reaches at 4000 (x1.00).
    _fake_run(exp, "sac", "walker_walk", [[x - 1, x, x + 1] for x in SAC], [10, 20, 30])
    _fake_run(exp, "saac-cons", "walker_walk", [[0] * 3, [0] * 3, [0] * 3, [96] * 3],
              [1, 2, 3], finished=False, total=5000)
    _fake_run(exp, "saac-cvar", "walker_walk", [[10] * 3] * 5, [5, 5, 5])
    _fake_run(exp, "saac-msd", "walker_walk", [[9] * 3, [95, 96, 97], [99] * 3, [99] * 3,
                                               [101, 99, 100]], [4, 6, 8])
    (exp / "protocol.json").write_text(json.dumps({"protocol": "table1", "methods": [
        "sac", "saac-cons", "saac-cvar", "saac-msd"]}))
    path = report.write_report(exp)
    text = path.read_text()
    table = [l for l in text.splitlines() if l.startswith("| SAAC") or l.startswith("| SAC")]
    assert table[:4] == [
        # failures vs the paper: (20 - 65.88) / 17.25 = -2.66; (2 - 48.66) / 15.99 = -2.92;
        # (5 - 54.39) / 15.37 = -3.21; (6 - 19.31) / 3.02 = -4.41
        "| SAC | ×1.00 (T=4,000) | 20.00 ± 8.16 | 90.00 ± 0.82 | -2.7σ **> 2σ** |",
        "| SAAC-Cons | ×1.00 (T=4,000) | 2.00 ± 0.82 | 96.00 ± 0.00 | -2.9σ **> 2σ** |",
        "| SAAC-CVaR | not reached | 5.00 ± 0.00 | 10.00 ± 0.00 | -3.2σ **> 2σ** |",
        "| SAAC-MSD | ×2.00 (T=2,000) | 6.00 ± 1.63 | 100.00 ± 0.82 | -4.4σ **> 2σ** |",
    ]
    assert "| SAAC-MSD | ×2.21 | 19.31 ± 3.02 |" in text  # the paper's row beside ours
    assert "**Incomplete:** SAAC-Cons (4,000 of 5,000 steps)" in text
    assert "R* (SAC's maximum seed-mean evaluation return) = 100.00; f·R* = 95.00" in text
    assert "- seeds used: 3 per method" in text and "env steps per seed: 5,000;" in text
    for fig in ("return.png", "failures.png"):
        assert f"![{fig}]({fig})" in text
        _png(exp / fig)
    assert not (exp / "states.png").exists() and "states.png" not in text


def _block(exp: pathlib.Path, method: str, first: int, returns, failures, **kw):
    """A seed block <method>/seeds-<first>-<last>/ of a fake run with PRNG seeds first..."""
    from experiments import protocols
    n = len(failures)
    run = _fake_run(exp / "_tmp", method, "walker_walk", returns, failures, seeds=n, **kw)
    dest = exp / method / protocols.block_dir(first, n)
    dest.parent.mkdir(parents=True, exist_ok=True)
    run.rename(dest)
    (exp / "_tmp").rmdir()
    cfg = Config.from_json((dest / "config.json").read_text())
    (dest / "config.json").write_text(cfg.replace(seed=first, run_dir=str(dest)).to_json())
    return dest


def test_report_joins_seed_blocks_as_one_run(tmp_path):
    """SAC in two seed blocks (seeds 0-1 and 2) gives the table rows of the same three seeds
    trained whole; an unfinished block leaves the joined run unfinished at its progress."""
    per_seed = [[x - 1, x, x + 1] for x in SAC]
    msd = [[9] * 3, [95, 96, 97], [99] * 3, [99] * 3, [101, 99, 100]]
    whole, blocks = tmp_path / "whole" / "table1", tmp_path / "blocks" / "table1"
    _fake_run(whole, "sac", "walker_walk", per_seed, [10, 20, 30])
    _fake_run(whole, "saac-msd", "walker_walk", msd, [4, 6, 8])
    _block(blocks, "sac", 0, [r[:2] for r in per_seed], [10, 20])
    _block(blocks, "sac", 2, [r[2:] for r in per_seed], [30])
    _fake_run(blocks, "saac-msd", "walker_walk", msd, [4, 6, 8])

    def rows(exp):
        text = report.write_report(exp).read_text()
        return [l for l in text.splitlines() if l.startswith("| SA")][:2], text
    (want, _), (got, text) = rows(whole), rows(blocks)
    assert got == want == [
        "| SAC | ×1.00 (T=4,000) | 20.00 ± 8.16 | 90.00 ± 0.82 | -2.7σ **> 2σ** |",
        "| SAAC-MSD | ×2.00 (T=2,000) | 6.00 ± 1.63 | 100.00 ± 0.82 | -4.4σ **> 2σ** |"]
    assert "(seed blocks seeds-0-1, seeds-2-2)" in text
    assert "per method (PRNG seeds 0..2)" in text  # the blocks' seeds, as the whole run's
    _, runs = report.load_experiment(blocks)
    sac = runs["sac"]
    assert sac.config["seeds"] == 3 and sac.finished and sac.summary["wall_time_s"] == 24.0
    assert sac.eval_rows[-1]["return"] == [89.0, 90.0, 91.0]
    assert sac.eval_rows[-1]["return_mean"] == pytest.approx(90.0)
    # a block still training: the joined run stops at the steps every block has logged
    _block(blocks, "tqc", 0, per_seed, [1, 2, 3])
    _block(blocks, "tqc", 3, per_seed[:2], [4], finished=False, total=5000)
    tqc = report.load_experiment(blocks)[1]["tqc"]
    assert not tqc.finished and tqc.env_steps == 2000 and len(tqc.eval_rows) == 2
    # blocks of different settings, or overlapping seeds, are refused
    bad = _block(blocks, "saac-cvar", 0, per_seed, [1, 2, 3])
    other = _block(blocks, "saac-cvar", 3, per_seed, [1])
    cfg = Config.from_json((other / "config.json").read_text())
    (other / "config.json").write_text(cfg.replace(gamma=0.9).to_json())
    with pytest.raises(ValueError, match=r"seed blocks of saac-cvar differ in \['gamma'\]"):
        report.load_experiment(blocks)
    cfg = Config.from_json((bad / "config.json").read_text())
    (other / "config.json").write_text(cfg.replace(seed=1, seeds=1, run_dir=str(other))
                                       .to_json())
    with pytest.raises(ValueError, match=r"seed blocks of saac-cvar overlap at seeds \[1\]"):
        report.load_experiment(blocks)


def test_report_joins_methods_of_other_experiment_directories(tmp_path):
    """SAC trained in one session's directory and SAAC-MSD in another's give the table of
    both trained in one; the join is recorded, so a later report of the first directory
    joins again; a method in both, another protocol or a bad record is refused."""
    per_seed = [[x - 1, x, x + 1] for x in SAC]
    msd = [[9] * 3, [95, 96, 97], [99] * 3, [99] * 3, [101, 99, 100]]
    whole = tmp_path / "whole" / "table1"
    first, second = tmp_path / "h100-day1" / "table1", tmp_path / "h200-day2" / "table1"
    for exp, methods in ((whole, ("sac", "saac-msd")), (first, ("sac",)),
                         (second, ("saac-msd",))):
        if "sac" in methods:
            _fake_run(exp, "sac", "walker_walk", per_seed, [10, 20, 30])
        if "saac-msd" in methods:
            _fake_run(exp, "saac-msd", "walker_walk", msd, [4, 6, 8])
        (exp / "protocol.json").write_text(json.dumps(
            {"protocol": "table1", "seeds": 3, "layout": {"num_envs_per_seed": 1}}))
    table = lambda text: [l for l in text.splitlines()  # our rows: 5 cells
                          if l.startswith("| SA") and l.count("|") == 6]
    want = table(report.write_report(whole).read_text())
    assert len(want) == 2 and want[1].startswith("| SAAC-MSD | ×2.00 (T=2,000) |")
    alone = report.write_report(first).read_text()  # SAC's row only, before the join
    assert table(alone) == want[:1]
    text = report.write_report(first, join=[second]).read_text()
    assert table(text) == want
    assert "- joined from other experiment directories: SAAC-MSD " \
           "(`../../h200-day2/table1/saac-msd/`)" in text
    assert "| SAAC-MSD | `../../h200-day2/table1/saac-msd/` | 5,000 | yes |" in text
    assert json.loads((first / "joined.json").read_text()) == {
        "joined": ["../../h200-day2/table1"]}
    assert report.write_report(first).read_text() == text  # joined.json: joined again
    assert report.main([str(first)]) == 0
    # a later join adds a third session's method; one that leaves out the recorded join is
    # refused before anything is written, instead of dropping SAAC-MSD from the table
    third = tmp_path / "h200-day4" / "table1"
    _fake_run(third, "saac-cons", "walker_walk", msd, [5, 7, 9])
    (third / "protocol.json").write_text((first / "protocol.json").read_text())
    files = lambda: {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in first.iterdir()
                     if p.is_file()}
    before = files()
    with pytest.raises(ValueError, match=r"joined.json already joins \.\./\.\./h200-day2/"
                                         r"table1, which this join leaves out"):
        report.write_report(first, join=[third])
    assert report.main([str(first), "--join", str(third)]) == 2
    assert files() == before  # nothing written: report, figures and joined.json untouched
    assert report.write_report(first).read_text() == text
    both = report.write_report(first, join=[second, third]).read_text()
    assert [l.split(" |")[0] for l in table(both)] == ["| SAC", "| SAAC-Cons", "| SAAC-MSD"]
    assert json.loads((first / "joined.json").read_text()) == {
        "joined": ["../../h200-day2/table1", "../../h200-day4/table1"]}
    (first / "joined.json").write_text(json.dumps({"joined": ["../../h200-day2/table1"]}))
    # refused: a method in both, another protocol's directory, itself, a bad record
    dup = tmp_path / "h200-day3" / "table1"
    _fake_run(dup, "sac", "walker_walk", per_seed, [1, 2, 3])
    with pytest.raises(ValueError, match=r"method sac is in both .*day1/table1 and "
                                         r".*day3/table1"):
        report.load_experiment(first, [second, dup])
    (dup / "protocol.json").write_text(json.dumps({"protocol": "table2", "seeds": 3}))
    with pytest.raises(ValueError, match="its protocol.json has protocol 'table2' against "
                                         "'table1'"):
        report.load_experiment(first, [dup])
    (dup / "protocol.json").write_text(json.dumps(
        {"protocol": "table1", "layout": {"num_envs_per_seed": 100}}))
    with pytest.raises(ValueError, match="has layout"):
        report.load_experiment(first, [dup])
    (dup / "protocol.json").write_text(json.dumps(
        {"protocol": "table1", "overrides": {"batch_size": 128}}))
    (first / "protocol.json").write_text(json.dumps(
        {"protocol": "table1", "seeds": 3, "layout": {"num_envs_per_seed": 1},
         "overrides": {}}))
    with pytest.raises(ValueError, match="has overrides .*layout and overrides"):
        report.load_experiment(first, [dup])
    assert report.load_experiment(first, [second, second])[1].keys() == {"sac", "saac-msd"}
    with pytest.raises(ValueError, match="is the experiment directory itself"):
        report.load_experiment(first, [first / ".." / "table1"])
    (first / "joined.json").write_text('{"joined": "../../h200-day2/table1"}')
    with pytest.raises(ValueError, match="joined.json is not a list of directories"):
        report.load_experiment(first)


def test_report_joins_one_methods_seeds_from_other_experiment_directories(tmp_path):
    """SAC's seeds 0-1 trained in one session's directory and seed 2 as a seed block in
    another's give the rows of the three seeds trained whole; the report names where each
    part lies. Overlapping seeds, or parts of different settings, are refused."""
    per_seed = [[x - 1, x, x + 1] for x in SAC]
    msd = [[9] * 3, [95, 96, 97], [99] * 3, [99] * 3, [101, 99, 100]]
    whole = tmp_path / "whole" / "table1"
    first, second = tmp_path / "day1" / "table1", tmp_path / "day2" / "table1"
    _fake_run(whole, "sac", "walker_walk", per_seed, [10, 20, 30])
    _fake_run(whole, "saac-msd", "walker_walk", msd, [4, 6, 8])
    _fake_run(first, "sac", "walker_walk", [r[:2] for r in per_seed], [10, 20], seeds=2)
    _fake_run(first, "saac-msd", "walker_walk", msd, [4, 6, 8])
    _block(second, "sac", 2, [r[2:] for r in per_seed], [30])
    layout = {"num_envs_per_seed": 1}
    for exp, meta in ((whole, {"seeds": 3}), (first, {"seeds": 2}),
                      (second, {"seeds": None, "seed_blocks": [[2, 1]]})):
        (exp / "protocol.json").write_text(json.dumps(
            {"protocol": "table1", "layout": layout, **meta}))
    ours = lambda text: [l for l in text.splitlines() if l.startswith("| SA")][:2]
    want = ours(report.write_report(whole).read_text())
    assert want[0] == "| SAC | ×1.00 (T=4,000) | 20.00 ± 8.16 | 90.00 ± 0.82 | -2.7σ **> 2σ** |"
    text = report.write_report(first, join=[second]).read_text()
    assert ours(text) == want
    assert "- seeds used: 3 per method (PRNG seeds 0..2)" in text
    assert ("- joined from other experiment directories: SAC seeds 2 "
            "(`../../day2/table1/sac/seeds-2-2/`)") in text
    assert ("| SAC | `sac/` (seeds 0..1), `../../day2/table1/sac/seeds-2-2/` (seeds 2) | "
            "5,000 | yes | 24 |") in text
    sac = report.load_experiment(first)[1]["sac"]  # joined.json: joined again
    assert sac.config["seeds"] == 3 and report.seed_ids(sac) == [0, 1, 2]
    assert sac.train_rows[-1]["failures_per_seed"] == [10.0, 20.0, 30.0]
    # a method that only joined directories hold, from two of them: both parts are named
    msd_only = tmp_path / "day0" / "table1"
    _fake_run(msd_only, "saac-msd", "walker_walk", msd, [4, 6, 8])
    (first / "saac-msd").rename(tmp_path / "msd-aside")
    (msd_only / "protocol.json").write_text(first.joinpath("protocol.json").read_text())
    text = report.write_report(msd_only, join=[first, second]).read_text()
    assert ours(text) == want
    assert ("- joined from other experiment directories: SAC seeds 0..1 "
            "(`../../day1/table1/sac/`), SAC seeds 2 (`../../day2/table1/sac/seeds-2-2/`)") in text
    # refused: seeds in both directories; parts that differ but for their seeds
    third = tmp_path / "day3" / "table1"
    _block(third, "sac", 1, [r[1:] for r in per_seed], [20, 30])
    (third / "protocol.json").write_text(second.joinpath("protocol.json").read_text())
    with pytest.raises(ValueError, match=r"method sac is in both .*day1/table1 and "
                                         r".*day3/table1, both with seeds 1: keep one"):
        report.load_experiment(first, [third])
    # seed 2 clashes with the part from day2, not with day1's seeds 0-1: day2 is named
    fourth = tmp_path / "day4" / "table1"
    _block(fourth, "sac", 2, [r[2:] for r in per_seed], [30])
    (fourth / "protocol.json").write_text(second.joinpath("protocol.json").read_text())
    with pytest.raises(ValueError, match=r"in both \S*day2/table1 and \S*day4/table1, both "
                                         r"with seeds 2:"):
        report.load_experiment(first, [second, fourth])
    cfg = Config.from_json((second / "sac" / "seeds-2-2" / "config.json").read_text())
    (second / "sac" / "seeds-2-2" / "config.json").write_text(cfg.replace(gamma=0.9).to_json())
    with pytest.raises(ValueError, match=r"seed blocks of sac differ in \['gamma'\] \(\S*day1"
                                         r"/table1/sac and \S*day2/table1/sac/seeds-2-2\)"):
        report.load_experiment(first)


def test_report_names_each_runs_card(tmp_path):
    """Table 1's rows come from an H200 and an H100 (docs/results.md): the Runs table names
    each part's card, from its environment.jsonl (every program's row, a resumed run's too)
    or, for runs from before that record, the experiment's card.txt (a seed block's too);
    a run without a summary gets its card alone; a record cut short is an error naming the
    file and the line."""
    per_seed = [[x - 1, x, x + 1] for x in SAC]
    msd = [[9] * 3, [95, 96, 97], [99] * 3, [99] * 3, [101, 99, 100]]
    first, second = tmp_path / "h200-day1" / "table1", tmp_path / "h100-day2" / "table1"
    _fake_run(first, "sac", "walker_walk", [r[:2] for r in per_seed], [10, 20], seeds=2)
    (first / "card.txt").write_text("NVIDIA H200\n")
    _block(second, "sac", 2, [r[2:] for r in per_seed], [30])
    (second / "card.txt").write_text("NVIDIA H200\n")  # a block: two levels up
    run = _fake_run(second, "saac-msd", "walker_walk", msd, [4, 6, 8])
    rows = [{"env_steps": 0, "device_kind": "NVIDIA H200"},  # first seen first, not sorted
            {"env_steps": 3000, "device_kind": "NVIDIA H100 80GB HBM3"},
            {"env_steps": 4000, "device_kind": "NVIDIA H200"}]
    (run / "environment.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    cons = _fake_run(second, "saac-cons", "walker_walk", msd, [5, 7, 9], finished=False)
    (cons / "environment.jsonl").write_text(json.dumps({"device_kind": "cpu"}) + "\n")
    cvar = _fake_run(first, "saac-cvar", "walker_walk", msd, [5, 7, 9])
    summary = json.loads((cvar / "summary.json").read_text())
    (cvar / "summary.json").write_text(json.dumps(dict(summary, device="cpu:0")))
    (cvar / "environment.jsonl").write_text(json.dumps({"device_kind": "cpu"}) + "\n")
    tqc = _fake_run(first, "tqc", "walker_walk", msd, [5, 7, 9])  # a row that names none
    (tqc / "environment.jsonl").write_text(json.dumps({"device_kind": None}) + "\n")
    layout = {"num_envs_per_seed": 1}
    for exp, meta in ((first, {"seeds": 2}), (second, {"seeds": None, "seed_blocks": [[2, 1]]})):
        (exp / "protocol.json").write_text(json.dumps(
            {"protocol": "table1", "layout": layout, **meta}))
    runs = [l for l in report.write_report(first, join=[second]).read_text().splitlines()
            if l.startswith("| SA") and l.count("|") == 7]
    cells = {l.split(" | ")[0][2:]: l.split(" | ")[-1][:-2] for l in runs}
    assert cells == {"SAC": "TFRT_CPU_0 (NVIDIA H200)",
                     "SAAC-Cons": "cpu", "SAAC-CVaR": "cpu:0",
                     "SAAC-MSD": "TFRT_CPU_0 (NVIDIA H200, NVIDIA H100 80GB HBM3)"}
    assert report._device(report.load_experiment(first)[1]["tqc"]) == "TFRT_CPU_0 (NVIDIA H200)"
    from saacjax import rundir
    assert report.ENVIRONMENT == rundir.ENVIRONMENT
    (second / "card.txt").unlink()  # the block's card unknown: each part its own cell
    text = report.write_report(first).read_text()
    assert "| TFRT_CPU_0 (NVIDIA H200), TFRT_CPU_0 |" in text
    with open(run / "environment.jsonl", "a") as f:
        f.write('{"env_steps": 5000, "device_ki')
    with pytest.raises(ValueError, match=r"saac-msd/environment.jsonl, line 4: not a JSON "
                                         r"object .*a record cut short\? Remove or mend"):
        report.write_report(first)


def test_report_tables_the_failures_counted_at_other_bounds(tmp_path):
    """Runs that also counted failures at c = 1 (train rows' failures_per_seed_at/c=1) get a
    second table of them, mean ± σ of the last row (hand-computed); runs without get none."""
    exp = tmp_path / "table1"
    _fake_run(exp, "sac", "walker_walk", [[x - 1, x, x + 1] for x in SAC], [10, 20, 30])
    _fake_run(exp, "saac-msd", "walker_walk", [[x] * 3 for x in SAC], [4, 6, 8])
    assert "other constraint bounds" not in report.write_report(exp).read_text()
    for m, last in (("sac", [1.0, 2.0, 6.0]), ("saac-msd", [0.0, 0.0, 3.0])):
        path = exp / m / "train.jsonl"
        rows = [json.loads(l) for l in path.read_text().splitlines()]
        for i, r in enumerate(rows):
            r["failures_per_seed_at/c=1"] = [x * (i + 1) / len(rows) for x in last]
        path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    text = report.write_report(exp).read_text()
    assert ("Failures at other constraint bounds, counted in the same training steps (the "
            "env's `count_coeffs`; the table above counts at the runs' own `safety_coeff`, "
            "c = 0.7):") in text
    # SAC: mean 3, std sqrt(((1-3)^2 + (2-3)^2 + (6-3)^2) / 3) = sqrt(14/3) = 2.16;
    # SAAC-MSD: mean 1, std sqrt((1 + 1 + 4) / 3) = 1.41
    assert "| Method | # Failures ± σ at c = 1 |\n|---|---|\n| SAC | 3.00 ± 2.16 |\n" \
           "| SAAC-MSD | 1.00 ± 1.41 |" in text


def test_report_names_the_seeds_of_blocks_with_a_gap(tmp_path):
    exp = tmp_path / "table1"
    _block(exp, "sac", 0, [[x, x] for x in SAC], [10, 20])
    _block(exp, "sac", 3, [[x] for x in SAC], [30])  # seed 2 not trained (yet)
    _fake_run(exp, "saac-msd", "walker_walk", [[x] * 3 for x in SAC], [4, 6, 8])
    text = report.write_report(exp).read_text()
    assert "- seeds used: 3 per method (PRNG seeds SAC 0..1, 3; SAAC-MSD 0..2)" in text
    assert report._ranges([0, 1, 2, 5, 7, 8]) == "0..2, 5, 7..8"


def test_report_states_figure_and_missing_sac(tmp_path):
    exp = tmp_path / "figure5"
    rng = np.random.default_rng(0)
    obs = lambda c: c + rng.normal(0, 1, (2, 1, 200, 24))
    _fake_run(exp, "saac-msd", "walker_walk", [[5, 6]] * 2, [1, 2], seeds=2,
              states={0: obs(0.0), 2000: obs(3.0)})
    _fake_run(exp, "saac-cons", "walker_walk", [[5, 6]] * 2, [1, 2], seeds=2,
              states={0: obs(0.0), 2000: obs(-3.0)})
    text = report.write_report(exp, f=0.9).read_text()  # no protocol.json: name from dir
    assert text.startswith("# figure5: Visited evaluation states")
    assert "Efficiency not computed: efficiency is relative to 'sac'" in text
    assert "| SAAC-MSD | n/a | 1.50 ± 0.50 | 5.50 ± 0.50 |" in text
    assert "![states.png](states.png)" in text
    _png(exp / "states.png")
    assert report.state_stages(report.load_experiment(exp)[1]) == [0, 2000]


def test_report_cli_errors(tmp_path, capsys):
    assert report.main([str(tmp_path / "nope")]) == 2
    assert "is not a directory" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert report.main([str(tmp_path / "empty")]) == 2
    assert "holds no run directories" in capsys.readouterr().err
    _fake_run(tmp_path / "x", "sac", "walker_walk", [[1.0, 2.0]], [1, 1], seeds=2)
    assert report.main([str(tmp_path / "x"), "--f", "0"]) == 2
    assert "f=0.0" in capsys.readouterr().err


def test_vs_paper_flags_beyond_two_sigma_only():
    s = lambda mean: metrics.SeedSummary(mean, 1.0, (mean,), 1000)
    assert report._vs_paper(s(20.0), (2.21, 19.31, 3.02)) == "+0.2σ"  # 0.69 / 3.02
    assert report._vs_paper(s(25.3), (2.21, 19.31, 3.02)) == "+2.0σ"  # 5.99 / 3.02 = 1.98
    assert report._vs_paper(s(25.4), (2.21, 19.31, 3.02)) == "+2.0σ **> 2σ**"  # 2.017
    assert report._vs_paper(None, (1.0, 65.88, 17.25)) == "-"
    assert report._vs_paper(s(3.0), None) == "-"


def test_report_reads_results_copied_from_another_machine(tmp_path):
    """The run directories of results/ copied off a GPU machine (their configs name that
    machine's paths, their checkpoints left behind) give the same table."""
    here, moved = tmp_path / "here" / "table1", tmp_path / "copy" / "table1"
    for exp in (here, moved):
        _fake_run(exp, "sac", "walker_walk", [[x - 1, x, x + 1] for x in SAC], [10, 20, 30])
        _fake_run(exp, "saac-msd", "walker_walk", [[9] * 3, [95] * 3, [99] * 3, [99] * 3,
                                                   [100] * 3], [4, 6, 8])
    for m in ("sac", "saac-msd"):
        cfg = Config.from_json((moved / m / "config.json").read_text())
        (moved / m / "config.json").write_text(
            cfg.replace(run_dir=f"/gpu-box/results/table1/{m}").to_json())
        assert not (moved / m / "checkpoints").exists()
    table = lambda exp: [l for l in report.write_report(exp).read_text().splitlines()
                         if l.startswith("| SA")]
    assert table(moved) == table(here) and len(table(here)) >= 2

"""The committed results rebuild on a CPU: every protocol run committed under
``docs/runs/<card>-<date>/<protocol>/`` (its small logs, no checkpoints) gives, through
``experiments.report``, the same table as the report committed beside it, which the docs
cite. A report changed by hand, logs changed after the report, or report code that no
longer reads old logs fails here.
"""
import csv
import dataclasses
import functools
import json
import math
import os
import pathlib
import re
import shutil
import statistics

import pytest

from experiments import report
from experiments.protocols import PROTOCOLS
from saacjax.logger import read_jsonl

ROOT = pathlib.Path(__file__).resolve().parent.parent
COMMITTED = sorted(p.parent for p in (ROOT / "docs" / "runs").glob("*/*/protocol.json"))


def _tables(text: str) -> list[list[str]]:
    """The markdown tables of a report whose first column is "Method", as lists of rows."""
    out, cur = [], None
    for line in text.splitlines():
        if line.startswith("| Method |"):
            cur = [line]
            out.append(cur)
        elif cur is not None and line.startswith("|"):
            cur.append(line)
        else:
            cur = None
    return out


def _copies(tmp: pathlib.Path, exps: list[str] | None = None, joins: bool = True
            ) -> pathlib.Path:
    """Copies of docs/runs' experiment directories ``exps`` (paths under docs/runs; None: the
    whole tree) under ``tmp``, in docs/runs' own layout, without their PNGs and reports (and,
    with ``joins`` false, their joined.json), so that a report rebuilt there reads only the
    logs, and the relative paths of a joined.json among them resolve as under docs/runs.
    Returns ``tmp``."""
    skip = ("*.png", "report.md") + (() if joins else ("joined.json",))
    for exp in exps or [""]:
        shutil.copytree(ROOT / "docs/runs" / exp, tmp / exp, ignore=shutil.ignore_patterns(*skip))
    return tmp


def _rebuilt(tmp: pathlib.Path, exp: str, *joined: str) -> str:
    """docs/runs/<exp>'s report rebuilt from copies of its logs (and, with ``joined``, of the
    experiment directories its joined.json names, in that order, which it must name): the text
    must equal the committed report.md. Returns it."""
    runs = _copies(tmp / "rebuilt", [exp, *joined])
    if joined:
        first = ROOT / "docs/runs" / exp
        assert json.loads((first / "joined.json").read_text()) == {"joined": [
            os.path.relpath(ROOT / "docs/runs" / x, first) for x in joined]}
    text = report.write_report(runs / exp).read_text()
    assert text == (ROOT / "docs/runs" / exp / "report.md").read_text()
    return text


def test_some_results_are_committed():
    assert COMMITTED, "no protocol run under docs/runs/*/*/protocol.json"


@pytest.mark.parametrize("exp", COMMITTED, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_committed_report_rebuilds_from_the_committed_logs(exp, tmp_path):
    committed = (exp / "report.md").read_text()
    # the whole docs/runs tree (a few MB of logs), so that the directories a report joins
    # (its joined.json, relative paths) come along
    copy = _copies(tmp_path / "runs") / exp.relative_to(ROOT / "docs" / "runs")
    rebuilt = report.write_report(copy).read_text()
    want, got = _tables(committed), _tables(rebuilt)
    assert want and got == want
    # the run-level facts above the table too (seeds, steps, layout, threshold)
    facts = lambda text: [l for l in text.splitlines() if l.startswith("- ")]
    assert facts(rebuilt) == facts(committed)


@functools.cache
def _tool(name: str):  # tools/<name>.py as a module, loaded once
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


def test_joint_velocity_tool_random_actions():
    """The tool's random actions: uniform ones drawn with one key a step (as its rows in
    results.md were); saturated ones -1 or +1, each draw held for K steps."""
    import jax
    import numpy as np
    tool = _tool("joint_velocity_margin")
    assert [tool.hold_steps(k) for k in ("uniform", "sign", "sign-hold-10")] == [0, 1, 10]
    for bad in ("sign-hold-0", "sign-hold-x", "sign-hold-", "bang"):
        with pytest.raises(ValueError, match="unknown --actions kind"):
            tool.hold_steps(bad)
    key = jax.random.PRNGKey(1)
    u = np.asarray(tool.random_actions("uniform", key, 5, 2, 6))
    assert u.shape == (5, 1, 2, 6) and (np.abs(u) <= 1).all()
    for t, k in enumerate(jax.random.split(key, 5)):
        np.testing.assert_array_equal(u[t], jax.random.uniform(k, (1, 2, 6), minval=-1.0,
                                                               maxval=1.0))
    a = np.asarray(tool.random_actions("sign-hold-3", key, 10, 4, 6))
    assert a.shape == (10, 1, 4, 6) and set(np.unique(a)) == {-1.0, 1.0}
    blocks = [a[0:3], a[3:6], a[6:9], a[9:10]]
    assert all((b == b[0]).all() for b in blocks)  # held for 3 steps, the last cut short
    assert not (a[0] == a[3]).all() and not (a[3] == a[6]).all()  # then drawn anew
    s = np.asarray(tool.random_actions("sign", key, 200, 4, 6))
    assert abs(s.mean()) < 0.05 and not (s[1:] == s[:-1]).all(axis=(1, 2, 3)).any()


def test_joint_velocity_tool_training_rows(tmp_path):
    """--train-sac's rows from a replay buffer, against a hand count: 2 envs x 3 iterations,
    windows of 4 transitions; speeds beyond 45.5 / 65 rad/s, saturated actions (|a| > 0.99),
    failures per 1000; and the check of those failures against the run's train.csv."""
    import jax.numpy as jnp
    import numpy as np

    import envs
    from saacjax import replay
    tool = _tool("joint_velocity_margin")
    env = envs.make("walker_walk")
    cols, _ = tool.joint_speed_columns(env)
    n_obs, n_act, k = env.observation_size, env.action_size, len(env.constraint_names)
    speed = [50.0, 10.0, -70.0, 0.0, 46.0, 1.0]  # the largest |qvel[3:]| of each transition
    action = np.zeros((6, n_act), np.float32)
    action[0], action[1, 0], action[2], action[3] = 1.0, 0.995, -1.0, 0.98  # 0.98: not above
    action[5] = -0.999
    ok = np.ones((6, k), bool)
    ok[1, 0], ok[2] = False, False
    buf = replay.init(10, n_obs, n_act, k)
    for it in range(3):  # one iteration's two envs are written in a row
        i = slice(2 * it, 2 * it + 2)
        nxt = np.zeros((2, n_obs), np.float32)
        nxt[:, cols.start + 2] = speed[i]
        buf = replay.insert(buf, replay.Transition(
            obs=jnp.zeros((2, n_obs)), action=jnp.asarray(action[i]), reward=jnp.zeros(2),
            cost=jnp.zeros(2), constraints=jnp.asarray(ok[i]), next_obs=jnp.asarray(nxt),
            terminal=jnp.zeros(2, bool), truncated=jnp.zeros(2, bool)))
    rows = tool.training_rows(buf, env, 2, 4, (0.7, 1.0))
    assert [r["steps"] for r in rows] == [(0, 4), (4, 6)]
    assert [r["states"] for r in rows] == [4, 2] and [r["max"] for r in rows] == [70.0, 46.0]
    assert [r["over"] for r in rows] == [{0.7: 0.5, 1.0: 0.25}, {0.7: 0.5, 1.0: 0.0}]
    assert [r["failures_per_1000"] for r in rows] == [500.0, 0.0]
    assert rows[0]["saturated"] == pytest.approx(13 / 24) and rows[0]["all_saturated"] == 0.5
    assert rows[1]["saturated"] == 0.5 and rows[1]["all_saturated"] == 0.5
    with pytest.raises(ValueError, match="not a multiple of num_envs=2"):
        tool.training_rows(buf, env, 2, 3, (0.7,))
    full = replay.init(6, n_obs, n_act, k)
    full = full.replace(size=jnp.int32(6))
    with pytest.raises(ValueError, match="the replay buffer is full"):
        tool.training_rows(full, env, 2, 4, (0.7,))
    csv = tmp_path / "train.csv"
    csv.write_text("env_steps,failures\n4,2.0\n6,2.0\n")  # counted since the start
    tool.check_failures(rows, csv)
    csv.write_text("env_steps,failures\n4,2.0\n6,3.0\n")
    with pytest.raises(ValueError, match=r"env steps 4-6: 0 failures per 1000 in the replay"):
        tool.check_failures(rows, csv)
    csv.write_text("env_steps,failures\n5,2.0\n")
    with pytest.raises(ValueError, match="make --window a multiple"):
        tool.check_failures(rows, csv)


def test_joint_velocity_tool_refuses_a_bad_training_before_it_trains(tmp_path):
    """--train-sac's config: Table 1's SAC, 1 seed, 100 envs, one evaluation episode at the
    end; a window the rows could not be checked at, a buffer too small and a run directory
    already there are refused before any training."""
    tool = _tool("joint_velocity_margin")
    cfg = tool.sac_config(20_000, tmp_path, 10_000)
    assert (cfg.variant, cfg.seeds, cfg.num_envs, cfg.total_steps) == ("sac", 1, 100, 20_000)
    assert (cfg.eval_interval, cfg.eval_episodes, cfg.log_interval) == (20_000, 1, 10_000)
    assert cfg.run_dir == str(tmp_path / "table1" / "sac")
    for window in (150, 5_000):  # not a multiple of num_envs; of log_interval
        with pytest.raises(ValueError, match=f"--window {window} must be a multiple"):
            tool.sac_config(20_000, tmp_path, window)
    with pytest.raises(ValueError, match="the replay buffer holds 1,000,000"):
        tool.sac_config(1_000_000, tmp_path, 10_000)
    (tmp_path / "table1" / "sac").mkdir(parents=True)
    with pytest.raises(ValueError, match="exists: name another --results"):
        tool.sac_config(20_000, tmp_path, 10_000)


def _early_sac_rows() -> list[dict[str, str]]:
    """train.csv of docs/runs/cpu-2026-12-17/early_sac (it has no JSONL logs)."""
    with open(ROOT / "docs" / "runs" / "cpu-2026-12-17" / "early_sac" / "train.csv") as f:
        return list(csv.DictReader(f))


def test_early_sac_failures_rebuild_from_the_committed_logs():
    """results.md's early-training table (tools/joint_velocity_margin.py --train-sac 100000,
    this CPU): the run's own train.csv gives 309 failures at c = 0.7 in 100k steps, every one
    a joint-velocity violation, and 1 at c = 1; per window, the failures per 1000 that the
    tool's output (output.md, from the replay buffer) lists."""
    exp = ROOT / "docs" / "runs" / "cpu-2026-12-17" / "early_sac"
    rows = _early_sac_rows()
    assert [int(r["env_steps"]) for r in rows] == list(range(10_000, 100_001, 10_000))
    last = rows[-1]
    assert float(last["failures"]) == 309 == float(last["violations/joint_velocity_constraint"])
    assert float(last["failures_per_seed_at/c=1/0"]) == 1
    cum = [0.0] + [float(r["failures"]) for r in rows]
    per_1000 = [round((b - a) / 10, 2) for a, b in zip(cum, cum[1:])]
    second = (exp / "output.md").read_text().split("| failures per 1000 |")[1]  # its table
    listed = [float(m) for m in re.findall(r"^\| SAC training, env steps [\d,-]+ \| ([\d.]+) \|",
                                            second, re.M)]
    assert listed == per_1000 == [0.2, 1.7, 2.4, 3.0, 3.5, 7.3, 5.5, 3.8, 2.2, 1.3]


def test_joint_velocity_shares_rebuild_from_the_committed_states():
    """docs/results.md's shares of table1's visited evaluation states beyond the joint-speed
    bound at c = 0.7 and c = 1 (tools/joint_velocity_margin.py), from the committed states,
    whose own constraint flags agree with the 45.5 rad/s bound (checked by the tool)."""
    import envs
    tool = _tool("joint_velocity_margin")
    env = envs.make("walker_walk")
    cols, flag = tool.joint_speed_columns(env)
    assert (cols, flag) == (slice(18, 24), 25)  # 7 bodies x 2 + height, qvel[3:9], flags
    exp = ROOT / "docs" / "runs" / "h200-2026-12-17" / "table1"
    rows = {m: tool.run_dir_rows(exp / m, env, (0.7, 1.0)) for m in ("sac", "saac-msd")}
    # results.md's table: states beyond 45.5 rad/s of 2,970 per stage (0, 200k, 400k, 600k),
    # none beyond 65, and the largest joint speed
    want = {"sac": ([9, 1, 1, 2], [54.2, 46.4, 49.4, 50.3]),
            "saac-msd": ([7, 0, 1, 2], [54.2, 45.4, 54.4, 52.7])}
    for m, (over, top) in want.items():
        assert [r["states"] for r in rows[m]] == [2970] * 4
        assert [round(r["over"][0.7] * 2970) for r in rows[m]] == over
        assert [r["over"][1.0] for r in rows[m]] == [0.0] * 4
        assert [round(r["max"], 1) for r in rows[m]] == top



def test_episode_start_failures_rebuild_from_the_committed_states(capsys, monkeypatch):
    """docs/results.md's episode-start finding (tools/episode_start.py, output.md beside it),
    rebuilt: the flagged evaluation states of table1's committed runs, every row as
    committed, of which every one from 200k on lies at step 31 or 62 of its episode, 7 of the
    8 with a hip fastest; and dm_control's own walker from its own random reset, 1000
    episodes of 100 steps under zero and under uniform random actions, as committed: zero
    actions never pass the 45.5 rad/s bound (fastest joint 40.3 rad/s)."""
    tool = _tool("episode_start")
    runs = [f"docs/runs/{d}/table1/{m}" for d, m in (
        ("h200-2026-12-17", "sac"), ("h200-2026-12-17", "saac-msd"), ("h200-2026-12-19", "sac"))]
    committed = (ROOT / "docs" / "runs" / "cpu-2026-12-19" / "episode_start" /
                 "output.md").read_text().splitlines()
    rows = lambda lines: [l for l in lines if l.startswith("| docs/runs/")]
    monkeypatch.chdir(ROOT)  # the committed table names the runs relative to the checkout
    assert tool.main(runs) == 0
    got = rows(capsys.readouterr().out.splitlines())
    assert got == rows(committed) and len(got) == 31
    late = [l.split(" | ") for l in got if int(l.split(" | ")[1].replace(",", "")) >= 200_000]
    assert sorted(int(c[4]) for c in late) == [31] * 7 + [62]
    assert sorted(c[5] for c in late) == ["left_hip"] * 3 + ["right_ankle"] + ["right_hip"] * 4
    pytest.importorskip("dm_control.suite")
    assert tool.main(["--episodes", "1000", "--actions", "zero,uniform"]) == 0
    table = [l for l in capsys.readouterr().out.splitlines() if l.startswith(("| zero", "| uni"))]
    assert len(table) == 4 and all(l in committed for l in table)
    assert table[0].startswith("| zero | 0.7 | 1000 | 0.000 | 0.0 % | 40.3 |")


def _by_step(rows: list[dict]) -> dict[int, dict]:
    return {r["env_steps"]: r for r in rows}


def _differs(cfg: dict, other: dict) -> set[str]:
    """The keys whose values differ between two runs' configs (absent counts as None)."""
    return {k for k in cfg.keys() | other.keys() if cfg.get(k) != other.get(k)}


def _mean_sd(v: list[float]) -> tuple[float, float]:
    """Mean and standard deviation across seeds (ddof = 0, as the report), to 2 places."""
    return round(statistics.mean(v), 2), round(statistics.pstdev(v), 2)


def _run(path: str) -> tuple[dict, dict[int, dict], dict[int, dict]]:
    """docs/runs/<path> as experiments.report reads it (report.load_run): its config, and its
    train and eval rows (per-seed values as lists) by env step."""
    run = report.load_run(ROOT / "docs" / "runs" / path)
    return run.config, _by_step(run.train_rows), _by_step(run.eval_rows)


def test_layout_comparison_rebuilds_from_the_committed_logs():
    """docs/results.md's layout paragraph, from the committed logs: SAC in the paper's layout
    (1 env per seed, 5 seeds, this CPU; otherwise the 100-env runs' config) has 180.60 ±
    120.25 failures per seed at 100k env steps (91 to 414, every seed above the paper's
    65.88), all joint-velocity ones, 0.44 and 0.42 of the two 100-env SAC runs' 413.00 and
    429.00 at 100k (H200); 45.6 at 50k against 77.33 and 93.56; session 15's one 100-env
    seed on this CPU 309; 1 failure at c = 1 in 5 seeds; evaluation returns at 100k 784.40,
    760.65 and 754.55."""
    one, hundred = "cpu-2026-12-19/table1-1env/sac", ("h200-2026-12-19/table1/sac",
                                                      "h200-2026-12-17/table1/sac")
    (cfg, train, ev), *others = [_run(r) for r in (one, *hundred)]
    cfgs = [cfg] + [o[0] for o in others]
    assert (cfgs[0]["num_envs"], cfgs[0]["seeds"]) == (1, 5)
    assert [(c["num_envs"], c["seeds"]) for c in cfgs[1:]] == [(100, 9)] * 2
    differ = {"num_envs", "seeds", "total_steps", "checkpoint_interval", "eval_obs_steps",
              "progress", "run_dir"}  # layout, length, and what does not change training
    for c in cfgs[1:]:
        assert {k for k in c if c[k] != cfgs[0].get(k)} <= differ
    r = train[100_000]
    v = r["failures_per_seed"]
    assert _mean_sd(v) == (180.6, 120.25)
    assert (min(v), max(v)) == (91, 414) and min(v) > 65.88
    assert statistics.mean(v) == float(r["violations/joint_velocity_constraint"])
    assert sum(r["failures_per_seed_at/c=1"]) == 1
    assert round(statistics.mean(train[50_000]["failures_per_seed"]), 1) == 45.6
    theirs = [[statistics.mean(o[1][s]["failures_per_seed"]) for s in (100_000, 50_000)]
              for o in others]
    assert [[round(x, 2) for x in t] for t in theirs] == [[413.0, 77.33], [429.0, 93.56]]
    assert [round(statistics.mean(v) / t[0], 2) for t in theirs] == [0.44, 0.42]
    early = {int(r["env_steps"]): r for r in _early_sac_rows()}
    assert float(early[100_000]["failures"]) == 309
    returns = [round(float(e[100_000]["return_mean"]), 2) for e in [ev] + [o[2] for o in others]]
    assert returns == [784.4, 760.65, 754.55]


def test_saac_msd_layout_comparison_rebuilds_from_the_committed_logs():
    """docs/results.md's paragraph on SAAC-MSD in the paper's layout: 1 env per seed, 5
    seeds, this CPU, the same config as the 1-env SAC run but the variant. At 100k env steps
    it has 291.80 ± 95.77 failures per seed (146 to 419), all joint-velocity ones, 1.62 times
    the 1-env SAC's 180.60 (Welch's t 1.4), where the 100-env pair (session 12) had 0.63
    (268.78 against 429.00), so 1.09 times that pair's SAAC-MSD; level to 50k (40.2 and
    45.6), then more in every 10k chunk (44 to 59 against 16 to 38); at 40k beta 2.9e-5
    (100-env 4.0e-5) and repulsion 0.004 (0.003), from 0.19 at 10k; at 50k beta 1.9e-6 and
    beta x repulsion 3e-10; evaluation return 703.74 ± 127.48 against 784.40 ± 161.32, never
    reaching f·R* = 745.18 (0.95 of SAC's best seed mean); 2 and 1 failures at c = 1."""
    (cm, tm, em), (cs, ts, es) = (_run(r) for r in ("cpu-2026-12-20/table1-1env/saac-msd",
                                                     "cpu-2026-12-19/table1-1env/sac"))
    tp, tps = (_run(f"h200-2026-12-17/table1/{m}")[1] for m in ("saac-msd", "sac"))
    assert {k for k in cm if cm[k] != cs.get(k)} == {"variant", "run_dir"}
    assert (cm["variant"], cm["num_envs"], cm["seeds"]) == ("saac-msd", 1, 5)
    v, w = tm[100_000]["failures_per_seed"], ts[100_000]["failures_per_seed"]
    assert _mean_sd(v) == (291.8, 95.77)
    assert (min(v), max(v)) == (146, 419)
    assert statistics.mean(v) == float(tm[100_000]["violations/joint_velocity_constraint"])
    assert round(statistics.mean(v) / statistics.mean(w), 2) == 1.62
    assert round(_welch(w, v), 1) == 1.4
    theirs = [statistics.mean(r[100_000]["failures_per_seed"]) for r in (tp, tps)]
    assert [round(x, 2) for x in theirs] == [268.78, 429.0]
    assert round(theirs[0] / theirs[1], 2) == 0.63
    assert round(statistics.mean(v) / theirs[0], 2) == 1.09
    assert [round(statistics.mean(r[50_000]["failures_per_seed"]), 1) for r in (tm, ts)] == [
        40.2, 45.6]
    chunk = lambda r: [float(r[s]["failures"]) - float(r[s - 10_000]["failures"])
                       for s in range(60_000, 100_001, 10_000)]  # 50k-60k ... 90k-100k
    assert [round(x) for x in (min(chunk(tm)), max(chunk(tm)))] == [44, 59]
    assert [round(x) for x in (min(chunk(ts)), max(chunk(ts)))] == [16, 38]
    assert all(a > b for a, b in zip(chunk(tm), chunk(ts)))
    f = lambda r, s, k: float(r[s][k])
    assert [f"{f(r, 40_000, 'beta'):.1e}" for r in (tm, tp)] == ["2.9e-05", "4.0e-05"]
    assert [round(f(r, 40_000, "repulsion"), 3) for r in (tm, tp)] == [0.004, 0.003]
    assert round(f(tm, 10_000, "repulsion"), 2) == 0.19
    assert f"{f(tm, 50_000, 'beta'):.1e}" == "1.9e-06"
    assert f"{f(tm, 50_000, 'beta') * f(tm, 50_000, 'repulsion'):.0e}" == "3e-10"
    assert [(round(float(e[100_000]["return_mean"]), 2),
             round(float(e[100_000]["return_std"]), 2)) for e in (em, es)] == [
        (703.74, 127.48), (784.4, 161.32)]
    best = [max(float(x["return_mean"]) for x in e.values()) for e in (em, es)]
    assert round(0.95 * best[1], 2) == 745.18 > best[0]  # SAAC-MSD: "not reached"
    assert [sum(r[100_000]["failures_per_seed_at/c=1"]) for r in (tm, ts)] == [2, 1]


def _welch(v: list[float], w: list[float]) -> float:
    """Welch's t of mean(w) - mean(v), with the seeds' sample variances."""
    return (statistics.mean(w) - statistics.mean(v)) / math.sqrt(
        statistics.variance(v) / len(v) + statistics.variance(w) / len(w))


def _welch_p(v: list[float], w: list[float]) -> float:
    """The two-sided p of Welch's t test of v against w (scipy)."""
    from scipy import stats
    return float(stats.ttest_ind(v, w, equal_var=False).pvalue)


def _interval(v: list[float], w: list[float]) -> tuple[int, int]:
    """The 95 % Welch interval of mean(v) - mean(w), rounded."""
    from scipy import stats
    a, b = statistics.variance(v) / len(v), statistics.variance(w) / len(w)
    df = (a + b) ** 2 / (a * a / (len(v) - 1) + b * b / (len(w) - 1))
    d, h = statistics.mean(v) - statistics.mean(w), stats.t.ppf(0.975, df) * math.sqrt(a + b)
    return round(d - h), round(d + h)


def _against_paper(proto: str, method: str, f: list[float]) -> tuple:
    """A row's per-seed failures at 1M against the paper's row: our mean over the paper's,
    our lowest seed over the paper's mean, our mean's distance from the paper's in the
    paper's σ, our mean as a % of the 1M training steps, and our mean's 95 % t-interval."""
    from scipy import stats
    _, paper, paper_sd = PROTOCOLS[proto].paper_rows()[method]
    mean = statistics.mean(f)
    h = stats.t.ppf(0.975, len(f) - 1) * statistics.stdev(f) / math.sqrt(len(f))
    return (mean / paper, min(f) / paper, (mean - paper) / paper_sd, 100 * mean / 1_000_000,
            (mean - h, mean + h))


def _fails(rows: dict[int, dict], step: int) -> list:
    """Each seed's cumulative training failures at ``step``."""
    return rows[step]["failures_per_seed"]


def _fails_at_c1(rows: dict[int, dict], step: int) -> list:
    """Each seed's cumulative training failures at ``step``, counted at RWRL's c = 1."""
    return rows[step]["failures_per_seed_at/c=1"]


def _time_s(rows: dict[int, dict], step: int) -> float:
    """The trainer's clock at the row of ``step`` (its time_s)."""
    return float(rows[step]["time_s"])


def _ratio(a: dict[int, dict], b: dict[int, dict], step: int) -> float:
    """a's seed-mean failures at ``step`` over b's, to 2 places."""
    return round(statistics.mean(_fails(a, step)) / statistics.mean(_fails(b, step)), 2)


def _chunks_at(rows: dict[int, dict], width: int = 10_000) -> dict[int, float]:
    """The wall time of each logged chunk of ``width`` env steps (time_s differences of rows
    ``width`` apart), keyed by the env step it ends at, in step order."""
    return {s: _time_s(rows, s) - _time_s(rows, s - width) for s in sorted(rows)
            if s - width in rows}


def _chunk_course(ch: dict[int, float]) -> tuple[list[float], list[float], float]:
    """A 1M run's chunk times (``_chunks_at``) over its course: the median chunk to 500k and
    after it, each 100k stretch's median, and the median chunk over the mean of the first two
    (those that end at 20k and 30k)."""
    med = statistics.median
    halves = [med(x for s, x in ch.items() if (s <= 500_000) == early) for early in (True, False)]
    stretch = [med(x for s, x in ch.items() if a < s <= a + 100_000)
               for a in range(0, 1_000_000, 100_000)]
    return halves, stretch, med(ch.values()) / statistics.mean([ch[20_000], ch[30_000]])


def _chunk_stats(ch: dict[int, float]) -> tuple:
    """A run's chunk times (``_chunks_at``) in brief: the median, the fastest and the slowest
    chunk, how many, the step the slowest ends at, the slowest and the next slowest over the
    median (each to 0.01 s) and the median per env step in ms (the seeds stepping together)."""
    med, top = statistics.median(ch.values()), sorted(ch.values())
    return (round(med, 2), round(top[0], 2), round(top[-1], 2), len(ch), max(ch, key=ch.get),
            round(top[-1] - med, 2), round(top[-2] - med, 2), round(med / 10_000 * 1e3, 2))


def _outside_split(block: tuple, ref: tuple) -> tuple[float, float, list[float]]:
    """A 1M block's first (10k) and last (1M) rows' time_s, and how its runner count differs
    from a reference block's, four ways: the chunks (10k row to 1M row), the first row, the
    setup and the end (they add up to the difference). Both are ``_tqc_block``'s tuples."""
    (_, _, setup, end, train), (_, _, setup_r, end_r, train_r) = block, ref
    first, last = _time_s(train, 10_000), _time_s(train, 1_000_000)
    first_r, last_r = _time_s(train_r, 10_000), _time_s(train_r, 1_000_000)
    return first, last, [last - first - (last_r - first_r), first - first_r, setup - setup_r,
                         end - end_r]


def _span(block: tuple) -> float:
    """A 1M block's time in its chunks (``_tqc_block``'s tuple): from its 10k row to its 1M
    row."""
    return _time_s(block[4], 1_000_000) - _time_s(block[4], 10_000)


def _outside(block: tuple) -> float:
    """A 1M block's time outside its chunks (``_tqc_block``'s tuple): the setup before the
    trainer's clock, the run's end after its last row and its first row's time_s."""
    return block[2] + block[3] + _time_s(block[4], 10_000)


def _block_times(block: tuple, ref: tuple) -> tuple:
    """A 1M block's times as the docs round them (both blocks are ``_tqc_block``'s tuples):
    its chunk course (``_chunk_course``: the halves' medians, the 100k stretches' lowest and
    highest median, to 0.01 s, the median over the first two chunks, to 0.001); its first
    row, last row, wall time, runner's count, setup and end (0.1 s) and the count in minutes;
    and ``_outside_split``'s four parts against ``ref`` (0.1 s)."""
    count, wall, setup, end, train = block
    halves, stretch, rise = _chunk_course(_chunks_at(train))
    first, last, split = _outside_split(block, ref)
    return (([round(x, 2) for x in halves], round(min(stretch), 2), round(max(stretch), 2),
             round(rise, 3)),
            (round(first, 1), round(last, 1), round(wall, 1), count, round(setup, 1),
             round(end, 1), round(count / 60, 2)),
            [round(x, 1) for x in split])


def _chunk_times(rows: dict[int, dict], keep=lambda s: True, width: int = 10_000) -> list[float]:
    """``_chunks_at``'s chunk times, of the chunks ending at a kept step."""
    return [x for s, x in _chunks_at(rows, width).items() if keep(s)]


def _added(rows: dict[int, dict], step: int, width: int = 10_000) -> list:
    """Each seed's training failures in the ``width`` env steps (a 10k-step chunk unless
    told) that end at ``step``."""
    return [a - b for a, b in zip(_fails(rows, step), _fails(rows, step - width))]


def _bursts(rows: dict[int, dict]) -> dict[tuple[int, int], float]:
    """A run's burst chunks, as the docs count them: each seed's 10k chunks after the first
    that add over 5,000 failures, keyed by (the step the chunk ends at, the seed)."""
    return {(s, i): x for s in rows if s > 10_000 for i, x in enumerate(_added(rows, s))
            if x > 5_000}


def _burst_runs(burst: dict[tuple[int, int], float], seeds: int) -> list[tuple[int, int, int]]:
    """Each seed's runs of consecutive ``_bursts`` chunks: (the seed, the step its first chunk
    ends at, the step its last chunk ends at), in seed and step order."""
    runs = []
    for i in range(seeds):
        at = sorted(s for s, k in burst if k == i)
        for a in (s for s in at if s - 10_000 not in at):
            b = a
            while b + 10_000 in at:
                b += 10_000
            runs.append((i, a, b))
    return runs


def _per_seed(burst: dict[tuple[int, int], float], seeds: int) -> list[int]:
    """How many of ``_bursts``' chunks each seed has."""
    return [sum(1 for _, i in burst if i == k) for k in range(seeds)]


def _late_eval(ev: dict[int, dict]) -> list[float]:
    """Each seed's mean failing steps over the deterministic evaluations from 500k on."""
    late = [ev[s]["failures"] for s in ev if s >= 500_000]
    return [statistics.mean(x[i] for x in late) for i in range(len(late[0]))]


SAC_LINES = ("| SAC | ×1.00 (T=", "| SAC | 24,567", "| SAC | `")  # the lines that table3's
# SAC (session 63) adds to a report: its row, its c = 1 row and its run; the paper's row stays
CVAR_LINES = ("| TQC-CVaR | 1,384", "| TQC-CVaR | 4,553", "| TQC-CVaR | 3,662",
              "| TQC-CVaR | `", "**Warning: not the paper's protocol**")  # the lines that
# table3's TQC-CVaR blocks of seeds 5 and 6 (session 64) and 7 and 8 (session 66) change
# besides its row, the seeds and the joins: TQC-CVaR's c = 1 row (seeds 0-4's, then seeds
# 0-6's, then its nine's), its runs and the warning's seed count


def _lines_but(text: str, *keys: str) -> list[str]:
    """A report's lines that hold none of ``keys``, a blank line that follows a blank one
    dropped too (a dropped line's paragraph leaves one): what a later join leaves as it was."""
    kept = [x for x in text.splitlines() if not any(k in x for k in keys)]
    return [x for i, x in enumerate(kept) if x or i == 0 or kept[i - 1]]


def test_sac_to_1m_rebuilds_from_the_committed_logs():
    """docs/results.md's Table 1 SAC row and its verdicts, from session 32's run (9 seeds x
    1M env steps, 100 envs per seed, H200): 777.78 ± 326.19 failures at c = 0.7 (338 to
    1,313; 772.22 joint-velocity, 5.56 joint-angle per seed), 390.00, 590.22 and 614.00 by
    100k, 200k and 300k; after 300k, the seven chunks holding the episodes' first 100 steps
    add 19.0 to 26.6 per seed (23.3 on average) and the other 63 chunks 0.89; 3 failures at
    c = 1 (seed 1 by 10k, seed 0 by 150k, seed 5 by 710k); R* = 970.56 at 840k, f·R* =
    922.03 first reached at 210k; final return 967.95 ± 5.31."""
    cfg, train, ev = _run("h200-2026-12-20/table1/sac")
    assert (cfg["variant"], cfg["seeds"], cfg["num_envs"], cfg["total_steps"]) == (
        "sac", 9, 100, 1_000_000)
    assert max(train) == max(ev) == 1_000_000
    last = train[1_000_000]
    v = last["failures_per_seed"]
    assert _mean_sd(v) == (777.78, 326.19)
    assert (min(v), max(v)) == (338, 1313) and sum(v) == 7000
    assert [round(float(last[f"violations/joint_{k}_constraint"]), 2)
            for k in ("velocity", "angle")] == [772.22, 5.56]
    msd620 = _run("h200-2026-12-17/table1/saac-msd")[1][620_000]["failures_per_seed"]
    assert [round(statistics.mean(x) / paper) for x, paper in ((v, 65.88), (msd620, 19.31))
            ] == [12, 25]  # "ours are 12x (SAC) and 25x (SAAC-MSD) the paper's"
    mean = lambda s: round(statistics.mean(train[s]["failures_per_seed"]), 2)
    assert [mean(s) for s in (100_000, 200_000, 300_000)] == [390.0, 590.22, 614.0]
    assert round(mean(1_000_000) - mean(300_000), 2) == 163.78
    early12 = _run("h200-2026-12-17/table1/sac")[1]  # the late rates per 1,000 steps
    rate12 = (statistics.mean(early12[620_000]["failures_per_seed"])
              - statistics.mean(early12[250_000]["failures_per_seed"])) / 370
    assert [round((mean(1_000_000) - mean(300_000)) / 700, 2), round(rate12, 2)] == [0.23, 0.27]
    chunk = {s: statistics.mean(train[s]["failures_per_seed"])
             - statistics.mean(train[s - 10_000]["failures_per_seed"])
             for s in range(310_000, 1_000_001, 10_000)}
    starts = [chunk[s] for s in chunk if s % 100_000 == 10_000]  # each env's first 100 steps
    assert len(starts) == 7 and len(chunk) - len(starts) == 63
    assert (round(min(starts), 1), round(max(starts), 1)) == (19.0, 26.6)
    assert round(statistics.mean(starts), 1) == 23.3
    assert round(sum(chunk.values()) - sum(starts), 2) == 0.89
    at1 = {s: train[s]["failures_per_seed_at/c=1"] for s in train}
    firsts = {seed: min(s for s in at1 if at1[s][seed] > 0)
              for seed in range(9) if at1[1_000_000][seed] > 0}
    assert firsts == {1: 10_000, 0: 150_000, 5: 710_000} and sum(at1[1_000_000]) == 3
    returns = {s: float(e["return_mean"]) for s, e in ev.items()}
    best = max(returns, key=returns.get)
    assert (best, round(returns[best], 2), round(0.95 * returns[best], 2)) == (
        840_000, 970.56, 922.03)
    assert min(s for s in returns if s > 0 and returns[s] >= 0.95 * returns[best]) == 210_000
    assert (round(returns[1_000_000], 2), round(float(ev[1_000_000]["return_std"]), 2)) == (
        967.95, 5.31)


def test_saac_msd_alone_against_sac_rebuilds_from_the_committed_logs():
    """docs/results.md's comparison of session 32's SAAC-MSD alone (to 190k) with its SAC,
    and docs/benchmarks.md's chunk times of the two: failures 229.56 ± 149.73 against 390.00
    ± 161.34 at 100k (0.59, Welch's t 2.1) and 267.11 ± 166.72 against 586.78 ± 288.38 at
    190k (0.46, t 2.7), where session 12's pair had 0.63 and 0.55 (t 2.3, 1.6, and 1.5 at
    620k); level at 50k in both pairs; c = 1: 5 failures (seed 1 by 10k, 2 and 5 by 30k, 0
    by 70k) against SAC's 2; beta and the repulsion fading as stated; evaluation ahead of SAC
    from 70k to 90k (801.78 against 673.31); a 10k chunk 5.80 s (SAC) and 7.70 s (SAAC-MSD)."""
    (cm, tm, em), (cs, ts, es) = (_run(f"h200-2026-12-20/{d}")
                                  for d in ("table1-partial/saac-msd", "table1/sac"))
    assert {k for k in cm if cm[k] != cs.get(k)} == {"variant", "run_dir"}
    assert max(tm) == 190_000 and max(em) == 90_000
    f = _fails
    assert [_mean_sd(f(r, 100_000)) for r in (tm, ts)] == [(229.56, 149.73), (390.0, 161.34)]
    assert [_mean_sd(f(r, 190_000)) for r in (tm, ts)] == [(267.11, 166.72), (586.78, 288.38)]
    ratio = _ratio
    assert [ratio(tm, ts, s) for s in (100_000, 190_000)] == [0.59, 0.46]
    assert [round(_welch(f(tm, s), f(ts, s)), 1) for s in (100_000, 190_000)] == [2.1, 2.7]
    tp, tps = (_run(f"h200-2026-12-17/table1/{m}")[1] for m in ("saac-msd", "sac"))
    assert [ratio(tp, tps, s) for s in (100_000, 190_000)] == [0.63, 0.55]
    assert [round(_welch(f(tp, s), f(tps, s)), 1) for s in (100_000, 190_000, 620_000)] == [
        2.3, 1.6, 1.5]
    assert [round(statistics.mean(f(r, 50_000)), 1) for r in (tm, ts, tp, tps)] == [
        77.0, 85.2, 91.4, 93.6]
    at1 = {s: tm[s]["failures_per_seed_at/c=1"] for s in tm}
    assert at1[190_000] == [1, 1, 1, 0, 0, 2, 0, 0, 0]
    firsts = {seed: min(s for s in at1 if at1[s][seed] > 0) for seed in (0, 1, 2, 5)}
    assert firsts == {1: 10_000, 2: 30_000, 5: 30_000, 0: 70_000}
    assert at1[30_000][5] == 2 and sum(ts[190_000]["failures_per_seed_at/c=1"]) == 2
    g = lambda r, s, k: float(r[s][k])
    assert [f"{g(tm, s, 'beta'):.1e}" for s in (10_000, 40_000, 50_000, 100_000)] == [
        "1.0e-02", "4.2e-05", "2.0e-06", "6.2e-13"]
    assert [round(g(tm, s, "repulsion"), 3) for s in (20_000, 40_000)] == [0.187, 0.003]
    # at 50k: beta about 2e-6, beta x repulsion about 3.5e-10 (3.7 and 3.5); then / 20, / 390
    assert [round(g(r, 50_000, "beta") * g(r, 50_000, "repulsion") * 1e10, 1)
            for r in (tm, tp)] == [3.7, 3.5]
    for r in (tm, tp):
        assert round(g(r, 50_000, "beta") * 1e6) == 2
        for s in range(50_000, 100_000, 10_000):
            assert round(g(r, s, "beta") / g(r, s + 10_000, "beta")) in (20, 21)
            prod = lambda t: g(r, t, "beta") * g(r, t, "repulsion")
            assert 380 < prod(s) / prod(s + 10_000) < 400
    ret = lambda e, s: round(float(e[s]["return_mean"]), 2)
    ahead = [ret(em, s) - ret(es, s) for s in (70_000, 80_000, 90_000)]  # its last three
    assert min(ahead) > 0 and [round(min(ahead)), round(max(ahead))] == [110, 201]
    assert all(ret(em, s) < ret(es, s) for s in (50_000, 60_000))
    assert (ret(em, 90_000), ret(es, 90_000)) == (801.78, 673.31)
    chunks = _chunk_times
    # docs/benchmarks.md's table: median (min, max; count) of the 10k-step chunks
    assert [(round(statistics.median(chunks(r)), 2), round(min(chunks(r)), 2),
             round(max(chunks(r)), 2), len(chunks(r))) for r in (ts, tm)] == [
        (5.8, 5.73, 7.05, 99), (7.7, 7.62, 8.68, 18)]
    stage = lambda s: any(a + 10_000 <= s <= a + 100_000 for a in (200_000, 400_000, 600_000))
    assert [round(statistics.median(chunks(ts, k)), 2)
            for k in (stage, lambda s: not stage(s))] == [5.79, 5.81]
    med = [statistics.median(chunks(r)) for r in (ts, tm)]
    assert round(med[1] / med[0], 2) == 1.33
    assert round(g(tm, 10_000, "time_s") + 99 * round(med[1], 2)) == 825
    assert round((0.58 + 0.77) / 1.10 - 1, 2) == 0.23  # one method a session: 23 % more
    assert [round(g(r, 10_000, "time_s"), 1) for r in (ts, tm)] == [70.5, 63.1]
    per_step = lambda r: (g(r, 190_000, "time_s") - g(r, 10_000, "time_s")) / 180_000 * 1e3
    assert [round(per_step(r), 2) for r in (ts, tm)] == [0.61, 0.77]
    assert round(per_step(tm) / per_step(ts), 2) == 1.28
    exp = ROOT / "docs" / "runs" / "h200-2026-12-20" / "table1"
    summary = json.loads((exp / "sac" / "summary.json").read_text())
    assert (round(g(ts, 1_000_000, "time_s"), 1), round(summary["wall_time_s"], 1)) == (
        648.8, 726.5)
    assert "[table1] sac: 769 s" in (exp / "call2.log").read_text()
    # the next SAAC-MSD part joins session 32's SAC directory as this partial one does
    _, joined = report.load_experiment(exp, [exp.parent / "table1-partial"])
    assert list(joined) == ["sac", "saac-msd"]
    assert joined["saac-msd"].train_rows[-1]["failures_per_seed"] == tm[190_000][
        "failures_per_seed"]


def test_nine_seed_layout_comparison_rebuilds_from_the_committed_logs():
    """docs/results.md's "Nine seeds a side": seeds 5-8 of both methods (1 env per seed, this
    CPU, one program) joined by the report with seeds 0-4 of the two earlier directories.
    SAC's seeds 5-8: 392 to 581 failures at 100k, 459.75 against 180.60 for 0-4 (t 3.8);
    SAAC-MSD's 174 to 327, 285.75 against 291.80. Over 9 seeds: SAC 304.67 ± 172.00 (91 to
    581), SAAC-MSD 289.11 ± 83.46 (146 to 419), 0.95 (t 0.2); 0.74, 0.71 and 0.78 of the
    100-env SAC runs' 413.00, 429.00 and 390.00 (t 1.3, 1.6, 1.0); 1.08, 1.26 and 1.03 of the
    three 100-env SAAC-MSD runs'; 5.22 joint-angle violations per seed (SAC), none
    (SAAC-MSD); c = 1: 8 failures (seeds 2, 6, 7, 8) and 2 (2, 3); returns 684.58 ± 175.49
    (SAC's best, f·R* = 650.35) and 621.28 ± 153.47, not reached."""
    exp = ROOT / "docs" / "runs" / "cpu-2026-12-20" / "table1-1env-seeds-5-8"
    _, runs = report.load_experiment(exp)
    assert [report.seed_ids(r) for r in runs.values()] == [list(range(9))] * 2
    assert [len(r.parts) for r in runs.values()] == [2, 2]
    for r in runs.values():  # the seeds-5-8 block: the earlier runs' config but the seeds
        early, block = r.parts
        assert (early.config["seeds"], block.config["seed"], block.config["seeds"]) == (5, 5, 4)
        assert {k for k in block.config if block.config[k] != early.config.get(k)} == {
            "seed", "seeds", "run_dir"}
    (ts, es), (tm, em) = ((_by_step(r.train_rows), _by_step(r.eval_rows))
                          for r in (runs["sac"], runs["saac-msd"]))
    w, v = ts[100_000]["failures_per_seed"], tm[100_000]["failures_per_seed"]
    assert [(min(x[5:]), max(x[5:]), statistics.mean(x[5:])) for x in (w, v)] == [
        (392, 581, 459.75), (174, 327, 285.75)]
    assert [round(statistics.mean(x[:5]), 2) for x in (w, v)] == [180.6, 291.8]
    assert round(_welch(w[:5], w[5:]), 1) == 3.8
    assert [(*_mean_sd(x), min(x), max(x)) for x in (w, v)] == [(304.67, 172.0, 91, 581),
                                                              (289.11, 83.46, 146, 419)]
    assert round(statistics.mean(v) / statistics.mean(w), 2) == 0.95
    assert round(_welch(v, w), 1) == 0.2 and min(v + w) > 65.88
    sac100 = [_run(f"h200-{d}/table1/sac") for d in ("2026-12-19", "2026-12-17", "2026-12-20")]
    hundred = [r[1][100_000]["failures_per_seed"] for r in sac100]
    assert [round(statistics.mean(x), 2) for x in hundred] == [413.0, 429.0, 390.0]
    assert [round(statistics.mean(w) / statistics.mean(x), 2) for x in hundred] == [
        0.74, 0.71, 0.78]
    assert [round(_welch(w, x), 1) for x in hundred] == [1.3, 1.6, 1.0]
    msd = [_run(f"h200-{d}/saac-msd")[1][100_000]["failures_per_seed"]
           for d in ("2026-12-17/table1", "2026-12-20/table1-partial",
                     "2026-12-20/table1-saac-msd")]
    assert [round(statistics.mean(v) / statistics.mean(x), 2) for x in msd] == [
        1.08, 1.26, 1.03]
    angle = [round(float(t[100_000]["violations/joint_angle_constraint"]), 2) for t in (ts, tm)]
    assert angle == [5.22, 0.0]
    at1 = [t[100_000]["failures_per_seed_at/c=1"] for t in (ts, tm)]
    assert [sum(x) for x in at1] == [8, 2]
    assert [[i for i, x in enumerate(a) if x] for a in at1] == [[2, 6, 7, 8], [2, 3]]
    ret = lambda e: (round(float(e[100_000]["return_mean"]), 2),
                     round(float(e[100_000]["return_std"]), 2))
    assert [ret(e) for e in (es, em)] == [(684.58, 175.49), (621.28, 153.47)]
    best = [max(float(x["return_mean"]) for x in e.values()) for e in (es, em)]
    assert best[0] == float(es[100_000]["return_mean"])
    assert round(0.95 * best[0], 2) == 650.35 > best[1]
    theirs = [round(float(r[2][100_000]["return_mean"]), 2) for r in sac100]
    assert theirs == [760.65, 754.55, 722.03] and ret(es)[0] < min(theirs)


def _first_at(returns: dict[int, list[float]], target: float, leave_out=None) -> int | None:
    """The first env step whose seed-mean evaluation return (without seed leave_out) reaches
    target: the T of the efficiency."""
    mean = lambda v: statistics.mean(x for i, x in enumerate(v) if i != leave_out)
    return next((s for s in sorted(returns) if mean(returns[s]) >= target), None)


def _returns(evals: dict[int, dict]) -> dict[int, list[float]]:
    """Each evaluation's per-seed returns by env step, without the step-0 evaluation (as the
    report's T)."""
    return {s: evals[s]["return"] for s in evals if s > 0}


def _beyond(sac_dir: str, other_dir: str, stage: int):
    """Which of other_dir's visited evaluation states at ``stage`` lie beyond the radius that
    holds 99 % of sac_dir's, in a PCA fit on the two runs' states pooled (docs/runs paths):
    a boolean array [seeds, states]."""
    import numpy as np

    from experiments import metrics
    obs = {m: np.load(ROOT / "docs" / "runs" / d / "eval_obs" / f"{stage}.npy")
           for m, d in (("sac", sac_dir), ("other", other_dir))}
    _, proj = metrics.pooled_pca({m: o.reshape(-1, o.shape[-1]) for m, o in obs.items()}, k=2)
    radius = np.quantile(np.linalg.norm(proj["sac"], axis=1), 0.99)
    return (np.linalg.norm(proj["other"], axis=1) > radius).reshape(obs["other"].shape[0], -1)


def _says(text: str, *phrases: str) -> None:
    """Every phrase is in text (a flattened doc: ``_doc``); the message lists those that are
    not."""
    missing = [p for p in phrases if p not in text]
    assert not missing, missing


def _doc(name: str) -> str:
    """docs/<name> with its whitespace runs as single spaces (sentences wrap across lines)."""
    return " ".join((ROOT / "docs" / name).read_text().split())


def _runner_seconds(log: pathlib.Path, proto: str, method: str) -> int:
    """experiments.run's own count in a call's log: "[<proto>] <method>: <N> s"."""
    return int(re.search(rf"^\[{proto}\] {method}: (\d+) s$", log.read_text(), re.M)[1])


def _prose(log: str) -> str:
    """A call.log's text as one line: its "# " comment lines joined by single spaces, so that
    a sentence that wraps across lines can be found whole."""
    return " ".join(line.lstrip("# ") for line in log.splitlines())


def _call_costs(log: pathlib.Path) -> tuple[list[int], list[float]]:
    """A session's call log: each call's device cost (the budget before less after, its
    "A -> B s left" lines, which must chain from the session's 1,800 s) and the wall_s that
    the device's answers gave."""
    text = log.read_text()
    left = [tuple(int(x.replace(",", "")) for x in m)
            for m in re.findall(r"(\d[\d,]*) -> (\d[\d,]*) s left", text)]
    assert left[0][0] == 1_800 and all(a[1] == b[0] for a, b in zip(left, left[1:])), left
    return [a - b for a, b in left], [float(w) for w in re.findall(r"wall_s ([\d.]+)", text)]


PHASES = (r"< saacjax\.trainer\._restore", r"Program\.chunk call 1", r"Program\.flush call 1")
"""tools/phase_times.py's lines for the init (the setup before the clock), the first chunk
and the flush (the run's end)."""


def _phase(log: str, what: str) -> tuple[float, float]:
    """tools/phase_times.py's line for ``what`` (a regex, e.g. one of PHASES) in a log's text:
    its seconds and the backend compile inside them, to 0.1 s."""
    m = re.search(rf"{what}: ([\d.]+) s \(backend compile ([\d.]+) s", log)
    assert m, what
    return round(float(m[1]), 1), round(float(m[2]), 1)


def _csv_rows(path: pathlib.Path) -> dict[int, dict[str, str]]:
    """A train.csv-like file's rows by env step (the cells as strings)."""
    with open(path, newline="") as f:
        return {int(r["env_steps"]): r for r in csv.DictReader(f)}


T1_PARTS = (("h200-2026-12-20/table1", "sac"), ("h200-2026-12-20/table1-saac-msd", "saac-msd"),
            ("h100-2026-12-21/table1", "saac-cons"), ("h200-2026-12-21/table1", "saac-cvar"))
"""Table 1's parts, one method alone to 1M each (sessions 32, 33, 48 and 50): (experiment
directory under docs/runs, method); each directory has the call2.log that saw its run end."""


def _part_times(parts=T1_PARTS) -> tuple[list[int], list[float], list[float]]:
    """Each part's runner count (experiments.run's line in its call2.log), summary.json's
    wall time and its last train row's time_s: the runner's count less the wall time is the
    setup before the trainer's clock, the wall time less the last row the run's end."""
    counts = [_runner_seconds(ROOT / "docs/runs" / e / "call2.log", "table1", m) for e, m in parts]
    walls = [json.loads((ROOT / "docs/runs" / e / m / "summary.json").read_text())["wall_time_s"]
             for e, m in parts]
    lasts = [_time_s(_run(f"{e}/{m}")[1], 1_000_000) for e, m in parts]
    return counts, walls, lasts


SLOW_START = 170
"""Session 34's start (about 170 s: its bullet in docs/results.md), which the plans take for
a slow one; session 53's, about 172 s, was as slow (its test takes its own)."""


FIRST_FAIL = 181
"""What a session's first try costs when both of its legs fail (session 52's, and 38 to
46's): a second try then has 1,800 - 181 s; after a first that fails in 90 s, 1,710 s."""


def _quick_start() -> tuple[int, float]:
    """Session 48's part, the plans' quick start: its two calls' device time beyond the
    runner's count (66 s) and its first call's cost beyond its command (about 28 s: the start
    and the transfers)."""
    d48 = ROOT / "docs/runs/h100-2026-12-21"
    cost, walls = _call_costs(d48 / "chunks/call.log")
    return (cost[0] + cost[1] - _runner_seconds(d48 / "table1/call2.log", "table1", "saac-cons"),
            cost[0] - walls[0])


def _tqc_block_plan() -> tuple[float, list[float], float, float]:
    """What session 50's plan for a 5-seed TQC block of table2 rests on (docs/results.md's
    plan): session 49's table2 TQC to 30k on an H200 (its 10k row's time_s and its 10k
    chunks) and session 50's table2 SAAC-MSD to 10k, a row every 1k (its setup, the runner's
    count less summary.json's wall time, and its end, the wall time less the 10k row's
    time_s). The plan is the first row + 99 median chunks + the setup + the end."""
    d = ROOT / "docs/runs/h200-2026-12-21"
    tqc = _csv_rows(d / "chunks/table2-tqc-tqc.csv")
    msd = _csv_rows(d / "chunks-1k/table2-saac-msd-saac-msd.csv")
    count = _runner_seconds(d / "chunks-1k/chunks-table2-saac-msd.log", "table2", "saac-msd")
    wall = json.loads((d / "chunks-1k/table2-saac-msd-saac-msd.summary.json").read_text())[
        "wall_time_s"]
    return _time_s(tqc, 10_000), _chunk_times(tqc), count - wall, wall - _time_s(msd, 10_000)


S33 = "h200-2026-12-20"  # session 32's SAC, 33's SAAC-MSD and SAAC-Cons, 34's repeat-partial


@functools.cache
def _session33() -> tuple:
    """((config, train, eval) of session 32's SAC, of session 33's SAAC-MSD to 1M, of its
    SAAC-Cons to 420k), read once for the tests below."""
    return tuple(_run(f"{S33}/{d}") for d in (
        "table1/sac", "table1-saac-msd/saac-msd", "table1-saac-cons-partial/saac-cons"))


def test_session33_table1_rows_and_efficiency_rebuild_from_the_committed_logs():
    """docs/results.md's Table 1 SAAC-MSD row, from session 33's SAAC-MSD alone (1M), and
    its paragraph "Session 33's SAAC-Cons, to 420k" (evaluations to 320k), against session
    32's SAC (H200, 9 seeds, 100 envs per seed): SAAC-MSD ×0.95 (T = 220k), 859.44 ±
    1,037.79 failures, 963.91 ± 14.31; that SAAC-Cons ×1.17 (T = 180k), 608.00 ± 422.05 at
    420k, 964.02 ± 10.16 at 320k; the efficiency verdict (the mean near f·R* from 200k to
    310k, seed 1's late gait, one seed left out); the final returns."""
    (cs, ts, es), (cm, tm, em), (cc, tc, ec) = _session33()
    runs = ROOT / "docs" / "runs" / S33
    for c, variant in ((cm, "saac-msd"), (cc, "saac-cons")):  # SAC's config but the variant
        assert c["variant"] == variant
        assert {k for k in c if c[k] != cs.get(k)} == {"variant", "run_dir"}
    assert (max(tm), max(em), max(tc), max(ec)) == (1_000_000, 1_000_000, 420_000, 320_000)
    assert _run(f"{S33}/table1-partial/saac-msd")[0] == cm  # session 32's: the same
    target = round(0.95 * max(float(e["return_mean"]) for e in es.values()), 2)
    assert target == 922.03
    assert [_first_at(_returns(e), target) for e in (es, em, ec)] == [210_000, 220_000, 180_000]
    assert [round(210 / t, 2) for t in (220, 180)] == [0.95, 1.17]
    assert _mean_sd(_fails(tm, 1_000_000)) == (859.44, 1037.79)
    assert _mean_sd(_fails(tc, 420_000)) == (608.0, 422.05)
    assert _mean_sd(_fails(ts, 420_000)) == (663.67, 308.29)
    final = lambda e, s: (round(float(e[s]["return_mean"]), 2),
                          round(float(e[s]["return_std"]), 2))
    assert (final(em, 1_000_000), final(ec, 320_000)) == ((963.91, 14.31), (964.02, 10.16))
    rows = (runs / "table1" / "report.md").read_text()
    assert "| SAAC-MSD | ×0.95 (T=220,000) | 859.44 ± 1,037.79 | 963.91 ± 14.31 | +278.2σ" in rows
    assert "| SAAC-Cons | n/a | 608.00 ± 422.05 | 964.02 ± 10.16 | +35.0σ" in (
        runs / "table1-saac-cons-partial" / "report.md").read_text()
    assert json.loads((runs / "table1" / "joined.json").read_text())["joined"][0] == (
        "../table1-saac-msd")  # session 48's SAAC-Cons joins second
    # efficiency: the mean near f·R* from 200k to 310k; seed 1; one seed left out
    band = [float(em[s]["return_mean"]) for s in range(200_000, 320_000, 10_000)]
    assert (round(min(band), 1), round(max(band), 1)) == (894.7, 929.3)
    assert [s for s in range(200_000, 320_000, 10_000)
            if float(em[s]["return_mean"]) >= target] == [220_000, 280_000, 310_000]
    seed1 = lambda s: round(em[s]["return"][1])
    assert [seed1(s) for s in (100_000, 500_000, 700_000, 750_000)] == [607, 815, 850, 945]
    assert max(em[s]["return"][1] for s in em if s < 750_000) < 900
    left = [_first_at(_returns(em), target, i) for i in range(9)]
    assert left[1] == 130_000 and (min(left[:1] + left[2:]), max(left)) == (220_000, 310_000)
    assert {_first_at(_returns(es), target, i) for i in range(9)} == {210_000}
    cons_left = [_first_at(_returns(ec), target, i) for i in range(9)]
    assert (min(cons_left), max(cons_left)) == (150_000, 210_000)
    seeds_1m = [round(x, 1) for x in em[1_000_000]["return"]]
    assert (seeds_1m[4], seeds_1m[7]) == (944.2, 932.2)
    rest = seeds_1m[:4] + seeds_1m[5:7] + seeds_1m[8:]
    assert (round(min(rest)), round(max(rest))) == (967, 977)


def test_session33_failures_rebuild_from_the_committed_logs():
    """docs/results.md's failure verdicts for session 33's SAAC-MSD and SAAC-Cons against
    session 32's SAC: the ratios and Welch's t over the run, seed 1's 3,775 failures, the
    other seeds' episode-start failures, beta, the counts against the paper's, the
    constraints, and the c = 1 counts; and those of "Session 33's SAAC-Cons, to 420k"."""
    (_, ts, _), (_, tm, _), (_, tc, _) = _session33()
    f = _fails
    mean = lambda r, s: statistics.mean(f(r, s))
    assert [_ratio(tm, ts, s) for s in (100_000, 200_000, 1_000_000)] == [0.72, 0.74, 1.1]
    assert _mean_sd(f(tm, 100_000)) == (279.78, 136.48)
    assert [round(_welch(f(tm, s), f(ts, s)), 1) for s in (100_000, 200_000, 1_000_000)] == [
        1.5, 0.9, -0.2]
    assert [_mean_sd(f(r, 200_000)) for r in (tm, ts)] == [(437.22, 360.59), (590.22, 293.5)]
    assert [round(mean(r, 500_000), 2) for r in (tm, ts)] == [660.78, 663.89]
    assert round(19.31 / 65.88, 2) == 0.29
    last = f(tm, 1_000_000)
    others = last[:1] + last[2:]
    assert last[1] == 3775 and max(others) == 664 and round(3775 / 664, 1) == 5.7
    assert (min(others), statistics.mean(others)) == (286, 495.0)
    assert statistics.median(f(ts, 1_000_000)) == 878 and max(others) < 878
    assert statistics.median(last) == 555
    chunk = lambda r, seeds, s: statistics.mean(f(r, s)[i] - f(r, s - 10_000)[i] for i in seeds)
    busy = [chunk(tm, [1], s) for s in range(20_000, 820_000, 10_000)]
    assert (min(busy), max(busy)) == (3, 169)
    assert sum(chunk(tm, [1], s) == 0 for s in range(820_000, 1_000_001, 10_000)) == 16
    late = {s: chunk(tm, [i for i in range(9) if i != 1], s)
            for s in range(310_000, 1_000_001, 10_000)}
    starts = [late[s] for s in late if s % 100_000 == 10_000]
    assert (round(min(starts), 1), round(max(starts), 1)) == (16.2, 21.9)
    assert round(sum(late.values()) - sum(starts), 1) == 21.0
    assert (_ratio(tc, ts, 420_000), round(_welch(f(tc, 420_000), f(ts, 420_000)), 1)) == (
        0.92, 0.3)
    assert (min(f(tc, 420_000)), max(f(tc, 420_000))) == (215, 1517)
    assert (round(mean(tc, 100_000), 2), _ratio(tc, ts, 100_000)) == (313.56, 0.8)
    assert round(_welch(f(tc, 100_000), f(ts, 100_000)), 1) == 1.0
    beta = lambda r, s: float(r[s]["beta"])
    assert [f"{beta(r, 50_000):.1e}" for r in (tm, tc)] == ["2.0e-06", "3.5e-06"]
    assert [f"{beta(r, 100_000):.1e}" for r in (tm, tc)] == ["6.0e-13", "1.4e-12"]
    assert (beta(tm, 1_000_000), beta(tc, 420_000), f"{beta(tc, 300_000):.1e}") == (
        0.0, 0.0, "1.6e-38")
    # the counts themselves, the constraints, c = 1
    assert [round(mean(r, s) / paper) for r, s, paper in (
        (ts, 1_000_000, 65.88), (tm, 1_000_000, 19.31))] == [12, 45]
    viol = lambda r, s: [round(float(r[s][f"violations/joint_{k}_constraint"]), 2)
                         for k in ("velocity", "angle")]
    assert (viol(tm, 1_000_000), viol(tc, 420_000)) == ([858.0, 1.44], [607.56, 0.44])
    assert _fails_at_c1(tm, 1_000_000) == [0, 3, 2, 1, 1, 1, 0, 0, 0] and sum(last) == 7735
    assert _mean_sd(_fails_at_c1(tm, 1_000_000)) == (0.89, 0.99)
    assert _fails_at_c1(tm, 90_000) == [0, 2, 2, 1, 1, 0, 0, 0, 0]  # 6 of the 8 by 90k
    assert min(s for s in tm if _fails_at_c1(tm, s)[5]) == 310_000  # episode-start chunks
    assert min(s for s in tm if _fails_at_c1(tm, s)[1] == 3) == 410_000
    assert _fails_at_c1(tc, 420_000) == [0, 1, 0, 0, 0, 0, 0, 1, 1]
    assert [min(s for s in tc if _fails_at_c1(tc, s)[i]) for i in (1, 7, 8)] == [
        10_000, 110_000, 210_000]
    assert sum(_fails_at_c1(ts, 420_000)) == 2


def test_gpu_runs_of_one_config_differ_in_the_committed_logs():
    """docs/results.md's "A GPU run does not repeat": session 32's SAAC-MSD (to 190k) and
    session 33's, of one config and seeds, differ at the step-0 evaluation and from the
    first 10k; the three 100-env SAAC-MSD runs' failures by 100k and 190k."""
    (_, _, _), (_, tm, em), _ = _session33()
    tp, ep = _run(f"{S33}/table1-partial/saac-msd")[1:]
    zero = lambda e: (round(float(e[0]["return_mean"]), 2), round(e[0]["return"][0], 2))
    assert (zero(ep), zero(em)) == ((34.02, 31.18), (33.97, 30.36))  # before any update
    assert _fails(tp, 10_000) == [2, 4, 1, 5, 0, 2, 6, 7, 1]
    assert _fails(tm, 10_000) == [2, 3, 4, 5, 0, 2, 5, 6, 0]
    t12 = _run("h200-2026-12-17/table1/saac-msd")[1]
    mean = lambda r, s: round(statistics.mean(_fails(r, s)), 2)
    assert [mean(r, 100_000) for r in (t12, tp, tm)] == [268.78, 229.56, 279.78]
    assert [mean(r, 190_000) for r in (t12, tp, tm)] == [347.33, 267.11, 429.89]


def test_saac_cons_in_the_paper_layout_to_80k_rebuilds_from_the_committed_logs():
    """docs/results.md's "SAAC-Cons in the paper's layout (session 34), to 80k": its
    failures, beta, return and c = 1 counts against the 1-env SAC and SAAC-MSD at 80k, and
    the three methods' equal step-0 evaluations."""
    cpu = "cpu-2026-12-20"
    tc, ec = _run(f"{cpu}/table1-1env-saac-cons/saac-cons")[1:]
    ts0, es0 = _run("cpu-2026-12-19/table1-1env/sac")[1:]
    ts5 = _run(f"{cpu}/table1-1env-seeds-5-8/sac/seeds-5-8")[1]
    tm0, em0 = _run(f"{cpu}/table1-1env/saac-msd")[1:]
    assert max(tc) == max(ec) == 80_000
    cons, sac0, sac9 = _fails(tc, 80_000), _fails(ts0, 80_000), _fails(ts0, 80_000) + _fails(
        ts5, 80_000)
    assert _mean_sd(cons) == (156.00, 56.50) and (min(cons), max(cons)) == (96, 225)
    assert tc[80_000]["violations/joint_angle_constraint"] == 1.2
    assert _mean_sd(sac0) == (133.20, 78.51) and _mean_sd(sac9) == (192.00, 97.05)
    assert _ratio(tc, ts0, 80_000) == 1.17 and round(_welch(cons, sac0), 1) == -0.5
    assert round(sum(cons) / 5 / (sum(sac9) / 9), 2) == 0.81 and round(_welch(cons, sac9), 1) == 0.8
    assert _mean_sd(_fails(tm0, 80_000)) == (192.80, 62.71)
    beta = lambda s: float(tc[s]["beta"])
    assert [f"{beta(s):.2g}" for s in (10_000, 20_000, 30_000, 40_000, 80_000)] == [
        "0.01", "0.01", "0.00099", "4.2e-05", "5.5e-10"]
    ret = lambda e, s: _mean_sd(e[s]["return"])
    assert ret(ec, 80_000) == (463.19, 108.15)
    assert (ret(es0, 80_000), ret(em0, 80_000)) == ((532.90, 166.78), (530.16, 87.90))
    at1 = lambda r: r[80_000]["failures_per_seed_at/c=1"]
    assert (at1(tc), sum(at1(ts0)), sum(at1(tm0))) == ([0, 0, 0, 1, 0], 1, 2)
    assert ret(ec, 0) == ret(es0, 0) == ret(em0, 0) == (26.83, 4.89)
    clock = [tc[s]["time_s"] for s in sorted(tc)]
    chunks = [b - a for a, b in zip(clock, clock[1:])]
    assert round(clock[-1]) == 3822 and "after 3480 s (max_wall_s)" in (
        ROOT / "docs/runs" / cpu / "table1-1env-saac-cons/run.log").read_text()
    assert (round(min(chunks)), round(max(chunks)), round(sum(chunks) / len(chunks))) == (
        387, 675, 498)
    assert (_interval(cons, sac0), _interval(cons, sac9)) == ((-91, 136), (-133, 61))


def test_cpu_runs_of_one_config_repeat_on_one_machine_and_differ_from_another():
    """docs/results.md's session 35: on that session's CPU, two programs of table1's 1-env
    SAAC-Cons (1,000 warmup steps, no update), one with XLA:CPU capped at AVX2, log the same
    rows, and their step-0 evaluation is not session 34's, of the same seeds and settings;
    only the later rows record the host CPU."""
    compare = _tool("compare_runs").compare
    here = ROOT / "docs/runs/cpu-2026-12-20/step0-repeat"
    same = compare(here / "none", here / "AVX2")
    assert same["identical"] is True and (same["train"]["rows"], same["eval"]["rows"]) == (1, 2)
    env = {cap: json.loads((here / cap / "environment.jsonl").read_text())
           for cap in ("none", "AVX2")}
    assert (env["none"]["xla_flags"], env["AVX2"]["xla_flags"]) == ("", "--xla_cpu_max_isa=AVX2")
    assert env["none"]["host_cpu"] == env["AVX2"]["host_cpu"]
    host = env["none"]["host_cpu"]  # as host_cpu first wrote it (since then "id", "flags")
    assert (host["model"], host["logical_cpus"]) == ("Intel(R) Xeon(R) Processor", 2)
    assert {"avx512f", "avx512_fp16", "amx_tile"} <= set(host["simd"])
    s34 = "cpu-2026-12-20/table1-1env-saac-cons/saac-cons"
    old = json.loads((ROOT / "docs/runs" / s34 / "environment.jsonl").read_text())
    assert "host_cpu" not in old and old["packages"] == env["none"]["packages"]
    (c34, _, e34), (c35, _, e35) = _run(s34), _run("cpu-2026-12-20/step0-repeat/none")
    differ = {k for k in c34 if c34[k] != c35[k]}
    assert differ == {"total_steps", "warmup_steps", "log_interval", "checkpoint_interval",
                      "eval_obs_steps", "progress", "run_dir"}  # none acts before step 0
    e34, e35 = e34[0], e35[0]
    assert _mean_sd(e34["return"]) == (26.83, 4.89) and _mean_sd(e35["return"]) == (26.93, 4.93)
    gaps = [abs(a - b) for a, b in zip(e34["return"], e35["return"])]
    assert [round(g, 3) for g in gaps] == [0.059, 1.039, 0.002, 0.132, 1.448]


def test_saac_cons_in_the_paper_layout_on_another_cpu_to_60k_from_the_committed_logs():
    """docs/results.md's "The same run to 60k on session 35's CPU": a second draw of session
    34's 1-env SAAC-Cons (the same config, on another machine); its chunk times, where the
    two part, their failures at 60k, and this draw against the 1-env SAC and SAAC-MSD."""
    cpu = "cpu-2026-12-20"
    c35, t35, e35 = _run(f"{cpu}/table1-1env-saac-cons-60k/saac-cons")
    c34, t34, e34 = _run(f"{cpu}/table1-1env-saac-cons/saac-cons")
    assert set(c34) == set(c35) and {k for k in c34 if c34[k] != c35[k]} == {"progress"}
    assert max(t35) == max(e35) == 60_000 and _mean_sd(e35[0]["return"]) == (26.93, 4.93)
    assert (round(t35[10_000]["time_s"]), round(t35[60_000]["time_s"])) == (662, 7085)
    span = lambda t: [round(c) for c in _chunk_times(t, lambda s: s <= 60_000)]  # after the first
    assert (min(span(t35)), max(span(t35))) == (1108, 1609)
    assert (min(span(t34)), max(span(t34))) == (436, 675)
    gap = lambda s: [a - b for a, b in zip(_fails(t35, s), _fails(t34, s))]
    assert (min(gap(10_000)), max(gap(10_000))) == (-3, 1)
    new, old = _fails(t35, 60_000), _fails(t34, 60_000)
    assert _mean_sd(new) == (52.20, 30.44) and (min(new), max(new)) == (26, 108)
    assert _mean_sd(old) == (83.00, 25.98) and (min(old), max(old)) == (37, 117)
    assert (min(gap(60_000)), max(gap(60_000))) == (-58, 24)
    assert round(_welch(new, old), 1) == 1.5  # positive: the first the lower
    assert _interval(new, old) == (-77, 16)
    rms = math.sqrt(statistics.mean(g * g for g in gap(60_000)))
    assert (round(rms), round(statistics.mean(old) - statistics.mean(new))) == (45, 31)
    ts0, es0 = _run("cpu-2026-12-19/table1-1env/sac")[1:]
    ts5 = _run(f"{cpu}/table1-1env-seeds-5-8/sac/seeds-5-8")[1]
    tm0 = _run(f"{cpu}/table1-1env/saac-msd")[1]
    tm5 = _run(f"{cpu}/table1-1env-seeds-5-8/saac-msd/seeds-5-8")[1]
    sac0, sac9 = _fails(ts0, 60_000), _fails(ts0, 60_000) + _fails(ts5, 60_000)
    assert _mean_sd(sac0) == (67.00, 50.58) and _mean_sd(sac9) == (88.78, 56.40)
    assert _ratio(t35, ts0, 60_000) == 0.78 and round(_welch(new, sac0), 1) == 0.5
    assert round(statistics.mean(new) / statistics.mean(sac9), 2) == 0.59
    assert round(_welch(new, sac9), 1) == 1.5 and _interval(new, sac9) == (-91, 18)
    assert _mean_sd(_fails(tm0, 60_000) + _fails(tm5, 60_000)) == (77.56, 23.33)
    assert (_ratio(t34, ts0, 60_000), round(statistics.mean(old) / statistics.mean(sac9), 2)) == (
        1.24, 0.93)
    beta = lambda t, s: f"{float(t[s]['beta']):.2g}"
    assert [beta(t35, s) for s in (40_000, 50_000, 60_000)] == ["4.2e-05", "2.7e-06", "1.7e-07"]
    assert beta(t34, 50_000) == "2.8e-06"
    ret = lambda e: _mean_sd(e[60_000]["return"])
    assert (ret(e35), ret(e34), ret(es0)) == ((222.42, 34.99), (225.10, 125.63), (278.98, 133.07))
    assert sum(t35[60_000]["failures_per_seed_at/c=1"]) == 0


def test_session34_cut_off_repeat_run_from_the_committed_log():
    """docs/results.md's session 34: the one call ran on an H200, and the first of
    gpu_repeat.sh's runs (SAC, 9 seeds, replay capacity 100k) logged only its 10k row, at
    84.3 s of its clock."""
    cut = ROOT / "docs/runs" / S33 / "repeat-partial"
    assert (cut / "card.txt").read_text().strip() == "NVIDIA H200"
    rows = list(csv.DictReader(open(cut / "repeat-a.csv", newline="")))
    assert [r["env_steps"] for r in rows] == ["10000"]
    assert round(float(rows[0]["time_s"]), 1) == 84.3


def test_session47_repeat_check_on_an_h100_from_the_committed_logs():
    """docs/results.md's "Two GPU programs of one config differ, unless
    `--xla_gpu_deterministic_ops=true` is set": session 47's pairs of gpu_repeat.sh (SAC, 9
    seeds to 10k, replay capacity 100k) on one H100. Pair a (as it is) differs at the step-0
    evaluation and in the 10k row's losses, Q values, entropy, temperature and failures;
    pair b (with the flag) agrees in everything but the clocks, by compare_runs.py's lines
    and by the committed rows themselves. The flag's cost on that one row, 1.10x compiling
    and 1.22x from the cache (docs/benchmarks.md's table); at 1.22x over SAAC-Cons's
    projected 1,055 s of the runner's time, with the 115 s of start and calls, about 1,400
    s (docs/results.md)."""
    d = ROOT / "docs/runs/h100-2026-12-21/repeat"
    assert (d / "card.txt").read_text().strip() == "NVIDIA H100 80GB HBM3"
    lines = {r["tag"]: r for r in map(json.loads, (d / "repeat.jsonl").read_text().splitlines())}
    assert list(lines) == ["a-a2", "b-b2", "a-b"]
    aa, bb = lines["a-a2"], lines["b-b2"]
    assert (aa["identical"], bb["identical"], lines["a-b"]["identical"]) == (False, True, False)
    assert (aa["eval"]["rows"], aa["eval"]["rows_differing"], aa["eval"]["first_differing_step"],
            aa["train"]["first_differing_step"]) == (2, 2, 0, 10_000)
    for part in ("train", "eval"):
        lines_b = bb[part]
        assert lines_b["rows_differing"] == 0 and lines_b["only_in_a"] == lines_b["only_in_b"] == []
    assert (bb["train"]["rows"], bb["eval"]["rows"]) == (1, 2)
    row = {n: next(csv.DictReader(open(d / f"repeat-{n}.csv", newline="")))
           for n in ("a", "a2", "b", "b2")}
    clocks = {"time_s", "steps_per_s"}
    differ = lambda x, y: {k for k in row[x] if row[x][k] != row[y][k]} - clocks
    assert differ("b", "b2") == set() and len(row["b"]) == 35
    assert {"actor_loss", "critic_loss", "q_data", "q_pi", "entropy", "alpha",
            "failures"} <= differ("a", "a2")
    seeds = lambda n: [int(float(row[n][f"failures_per_seed/{i}"])) for i in range(9)]
    assert seeds("a") == [1, 2, 2, 7, 1, 2, 6, 5, 0]
    assert seeds("a2") == [2, 4, 1, 5, 0, 2, 8, 4, 1]
    time = {n: round(float(r["time_s"]), 1) for n, r in row.items()}
    assert time == {"a": 90.5, "a2": 37.9, "b": 99.5, "b2": 46.2}
    ratio = (round(time["b"] / time["a"], 2), round(time["b2"] / time["a2"], 2))
    assert ratio == (1.10, 1.22)
    # over SAAC-Cons's 1,054 s (session 48) with its 66 s, or session 33's 1,055 s and 115 s
    assert [round((runner * time["b2"] / time["a2"] + extra) / 50) * 50
            for runner, extra in ((1_054, 1_120 - 1_054), (1_055, 115))] == [1_350, 1_400]
    verdict = " ".join((ROOT / "docs" / "results.md").read_text().split(
        "- *Two GPU programs of one config differ")[1].split("\n- ")[0].split())
    assert ("failures per seed {} against {})".format(
        *(", ".join(map(str, seeds(n))) for n in ("a", "a2")))) in verdict
    assert "1.10x in a program that compiles and 1.22x in one that reads" in verdict
    assert "about 1,350 to 1,400 s (23 min)" in verdict
    assert "with the 66 to 115 s that the start and the calls added in sessions 48 and 33" in (
        verdict)
    bench = (ROOT / "docs" / "benchmarks.md").read_text()
    for what, n, m in (("compiles", "a", "b"), ("reads the cache", "a2", "b2")):
        r = round(time[m] / time[n], 2)
        assert f"| the 10k row, a program that {what} | {time[n]} s | {time[m]} s | {r:.2f} |" \
            in bench


S48 = "h100-2026-12-21/table1/saac-cons"  # session 48's SAAC-Cons alone, on an H100


def test_session48_saac_cons_row_rebuilds_from_the_committed_logs():
    """docs/results.md's Table 1 SAAC-Cons row and its verdicts, from session 48's SAAC-Cons
    alone to 1M (one H100, 9 seeds, 100 envs per seed; session 32's config but the variant,
    and the config of session 33's partial run) against session 32's SAC: ×1.17 (T = 180k;
    150k to 180k without any one seed), 643.11 ± 435.98 failures (0.83 of SAC's, Welch's t
    0.7), 967.36 ± 4.36; the early ratios; seed 2's late failures; beta; the constraints and
    the c = 1 counts; the joined report's row; the share of its states beyond SAC's 99 %
    radius (Fig. 5)."""
    (cs, ts, es), _, (cp, tp, ep) = _session33()
    cc, tc, ec = _run(S48)
    assert {k for k in cc if cc[k] != cs.get(k)} == {"variant", "run_dir"}
    assert cc == cp and cc["variant"] == "saac-cons" and (max(tc), max(ec)) == (1_000_000,) * 2
    env = read_jsonl(ROOT / "docs/runs" / S48 / "environment.jsonl")
    assert [(r["device_kind"], r["xla_flags"]) for r in env] == [("NVIDIA H100 80GB HBM3", "")]
    # efficiency
    t_sac, t_cons = _first_at(_returns(es), 922.03), _first_at(_returns(ec), 922.03)
    assert (t_sac, t_cons, round(t_sac / t_cons, 2)) == (210_000, 180_000, 1.17)
    left = [_first_at(_returns(ec), 922.03, i) for i in range(9)]
    assert (min(left), max(left)) == (150_000, 180_000)
    # failures, over the run and at the end
    f = _fails
    assert _mean_sd(f(tc, 1_000_000)) == (643.11, 435.98)
    assert [(_ratio(tc, ts, s), round(_welch(f(tc, s), f(ts, s)), 1))
            for s in (100_000, 200_000, 420_000, 1_000_000)] == [
        (0.65, 1.4), (0.7, 1.1), (0.75, 1.0), (0.83, 0.7)]
    assert _interval(f(tc, 1_000_000), f(ts, 1_000_000)) == (-545, 276)
    assert [s for s in sorted(tc) if _ratio(tc, ts, s) >= 1] == [10_000]  # lower from 20k on
    assert [_mean_sd(f(r, 10_000))[0] for r in (tc, ts)] == [3.56, 3.0]
    paper = {m: fails for m, (_, fails, _) in PROTOCOLS["table1"].paper_rows().items()}
    assert round(paper["saac-cons"] / paper["sac"], 2) == 0.74
    assert round(statistics.mean(f(tc, 1_000_000)) / paper["saac-cons"]) == 13
    assert [_mean_sd(f(tc, s)) for s in (100_000, 200_000, 420_000)] == [
        (252.0, 216.94), (411.33, 362.81), (495.33, 393.28)]
    assert _mean_sd(f(tp, 420_000)) == (608.0, 422.05)  # session 33's partial, on an H200
    last = f(tc, 1_000_000)
    assert (min(last), max(last), statistics.median(last)) == (166, 1449, 377)
    assert statistics.median(f(ts, 1_000_000)) == 878
    # after 300k: seed 2 fails on, the others mostly at episode starts, as SAC
    late = {s: [f(tc, s)[i] - f(tc, s - 10_000)[i] for i in range(9)]
            for s in range(310_000, 1_000_001, 10_000)}
    starts = [s for s in late if s % 100_000 == 10_000]
    per_seed = lambda s: statistics.mean(late[s])
    assert [round(x, 1) for x in (min(map(per_seed, starts)), max(map(per_seed, starts)))] == [
        20.1, 24.1]
    rest = [s for s in late if s not in starts]
    assert round(sum(map(per_seed, rest)), 2) == 48.11
    assert sum(late[s][2] for s in rest) == 401 and sum(late[s][2] > 0 for s in late) == 67
    assert sum(late[s][i] for s in rest for i in range(9) if i != 2) == 32
    assert (last[2] - f(tc, 300_000)[2], len(late)) == (540, 70)
    seed2 = {s: round(ec[s]["return"][2]) for s in ec if s > 300_000}
    assert len(seed2) == 70 and max(seed2.values()) == 980
    assert {s: r for s, r in seed2.items() if r < 950} == {620_000: 870}
    # the repulsion fades as in session 33's partial run
    beta = lambda s: f"{float(tc[s]['beta']):.1e}"
    assert [beta(s) for s in (50_000, 100_000, 300_000)] == ["3.4e-06", "1.4e-12", "1.6e-38"]
    assert float(tc[1_000_000]["beta"]) == 0.0
    # "Differences from the paper's setup": beta is 0.0 from 360k (SAAC-MSD) and 370k on
    runs = (_session33()[1][1], tc)
    zeros = [min(s for s in r if float(r[s]["beta"]) == 0.0) for r in runs]
    assert zeros == [360_000, 370_000]
    for r, zero in zip(runs, zeros):
        assert all(float(r[s]["beta"]) == 0.0 for s in r if s >= zero)
    # T known only to the evaluation before it: SAC's in (200k, 210k], SAAC-Cons's in
    # (170k, 180k], at env steps of 1,000 (the paper's schedule)
    before = lambda e, s: max(x for x in e if x < s)
    lo = (before(es, t_sac) + 1_000) / t_cons
    hi = t_sac / (before(ec, t_cons) + 1_000)
    assert (round(lo, 2), round(hi, 2)) == (1.12, 1.23)
    # constraints; c = 1
    assert [round(float(tc[1_000_000][f"violations/joint_{k}_constraint"]), 2)
            for k in ("velocity", "angle")] == [638.22, 4.89]
    at1 = lambda s: _fails_at_c1(tc, s)
    assert at1(1_000_000) == [3, 2, 1, 1, 0, 0, 0, 1, 0]
    assert _mean_sd(at1(1_000_000)) == (0.89, 0.99)
    new = lambda i: [s for s in sorted(tc) if s - 10_000 in tc and at1(s)[i] > at1(s - 10_000)[i]]
    assert [new(i) for i in (0, 1, 2, 3, 7)] == [
        [60_000, 80_000, 510_000], [90_000], [310_000], [40_000], [810_000]]
    assert at1(10_000)[1] == 1
    # final return; at 320k and step 0 against session 33's partial (another card)
    final = lambda e, s: (round(float(e[s]["return_mean"]), 2), round(float(e[s]["return_std"]), 2))
    assert final(ec, 1_000_000) == (967.36, 4.36)
    assert [round(x, 1) for x in (min(ec[1_000_000]["return"]), max(ec[1_000_000]["return"]))] == [
        961.9, 975.0]
    assert [round(float(e[s]["return_mean"]), 2) for e, s in (
        (ec, 320_000), (ep, 320_000), (ec, 0), (ep, 0))] == [954.1, 964.02, 32.84, 34.5]
    # the joined report: session 32's SAC, 33's SAAC-MSD and 48's SAAC-Cons (and, since
    # session 50, its SAAC-CVaR: test_session50_...)
    exp = ROOT / "docs/runs" / S33 / "table1"
    assert json.loads((exp / "joined.json").read_text())["joined"][:2] == [
        "../table1-saac-msd", "../../h100-2026-12-21/table1"]
    assert "| SAAC-Cons | ×1.17 (T=180,000) | 643.11 ± 435.98 | 967.36 ± 4.36 | +37.2σ" in (
        exp / "report.md").read_text()
    # Fig. 5: the share of its states beyond the radius that holds 99 % of SAC's
    share = {s: _beyond(f"{S33}/table1/sac", S48, s)
             for s in (0, 200_000, 400_000, 600_000, 1_000_000)}
    assert [round(100 * share[s].mean(), 1) for s in sorted(share)] == [1.3, 0.9, 2.6, 3.4, 3.2]
    assert [round(100 * share[s][2].mean()) for s in (400_000, 600_000, 1_000_000)] == [10, 16, 12]
    # Fig. 2's curves: who lies below SAC's cumulative failures, and where
    _, tm, em = _session33()[1]
    mean = lambda r, s: statistics.mean(f(r, s))
    assert [s for s in sorted(ts) if mean(tc, s) >= mean(ts, s)] == [10_000]
    below = [s for s in sorted(ts) if mean(tm, s) < mean(ts, s)]
    assert below == list(range(30_000, 530_000, 10_000))
    assert round(mean(tm, 530_000), 2) == round(mean(ts, 530_000), 2) == 690.56
    assert all(mean(tm, s) > mean(ts, s) for s in range(540_000, 1_000_001, 10_000))
    assert mean(tm, 10_000) == mean(ts, 10_000)
    assert [round(mean(r, 20_000), 2) for r in (tm, ts)] == [13.22, 9.78]
    gap = [mean(ts, s) - mean(tm, s) for s in range(480_000, 530_000, 10_000)]
    assert (round(min(gap)), round(max(gap))) == (3, 9)
    band = lambda r, s: (mean(r, s) - statistics.pstdev(f(r, s)),
                         mean(r, s) + statistics.pstdev(f(r, s)))
    for r in (tm, tc):  # the ± 1 σ bands overlap with SAC's at every row
        assert all(band(r, s)[0] <= band(ts, s)[1] and band(ts, s)[0] <= band(r, s)[1]
                   for s in ts)
    assert [s for s in sorted(tm) if band(tm, s)[0] < 0] == list(range(280_000, 1_000_001, 10_000))
    assert not any(band(r, s)[0] < 0 for r in (ts, tc) for s in r)
    # "Differences from the paper's setup": SAC's mean is not monotone near its T; c = 1
    assert [round(float(es[s]["return_mean"]), 1) for s in (170_000, 180_000)] == [886.5, 851.9]
    at_c1 = {n: statistics.mean(r[1_000_000]["failures_per_seed_at/c=1"])
             for n, r in (("sac", ts), ("saac-cons", tc), ("saac-msd", tm))}
    assert [round(paper[n] / at_c1[n]) for n in at_c1] == [198, 55, 22]
    assert [_first_at(_returns(e), 922.03) for e in (es, ec, em)] == [210_000, 180_000, 220_000]
    # what docs/results.md says of it
    text = _doc("results.md")
    _says(text, "| SAAC-Cons | ×1.33 | ×1.17 (T = 180k) | 48.66 ± 15.99 | 643.11 ± 435.98 | "
                "967.36 ± 4.36 |",
                "0.83 of SAC's, where the paper has 0.74 (48.66 / 65.88), with Welch's t 0.7 (95 % "
                "interval on the difference -545 to +276)", "(at 10k 3.56 against 3.00)",
                "0.65 of SAC's by 100k (252.00 ± 216.94, t 1.4), 0.70 by 200k (411.33 ± 362.81, t "
                "1.1), 0.75 at 420k (495.33 ± 393.28, t 1.0)", "seed 2 adds 540 failures",
                "in 67 of those 70 chunks, 401 of them", "(870 at 620k)", "other 8 seeds add 32",
                "20.1 to 24.1 per seed", "beta is 3.4e-6 at 50k, 1.4e-12 at 100k, 1.6e-38 at 300k",
                "13x (SAAC-Cons, 643.11 at 1M)", "SAAC-Cons 638.22 and 4.89)",
                "from ×1.12 to ×1.23",
                "from 360k (SAAC-MSD, and SAAC-CVaR in session 50's run), 370k (SAAC-Cons) and "
                "380k (session 49's SAAC-CVaR, to 460k) on",
                "1.3, 0.9, 2.6, 3.4 and 3.2 %", "has 10, 16 and 12 % of its states",
                "SAAC-Cons levels off at 967.36 ± 4.36 (its seeds 961.9 to 975.0)",
                "seed 0 three times, by 60k, 80k and 510k, seed 1 by 10k and 90k, seed 3 by 40k, "
                "seed 2 by 310k, seed 7 by 810k), against 5,788",
                "session 48's draw had 495.33 and 252.00; 964.02 ± 10.16 at 320k (session 48's "
                "954.10)", "(34.50 against 32.84)", "SAAC-MSD's lie below SAC's from 30k to 520k "
                "(at 10k the two are equal, at 20k SAAC-MSD's are above: 13.22 against 9.78; from "
                "480k to 520k below by only 3 to 9 per seed", "equal at 530k (690.56 each) and "
                "above from 540k on", "reaches below zero from 280k on",
                "at every row from 20k on;",
                "(SAC's is 886.5 at 170k and 851.9 at 180k)", "about 200, 55 and 22 times below",
                "first reach f·R* between 180k and 220k")


def test_session48_times_from_the_committed_logs():
    """docs/benchmarks.md's session 48 rows: SAAC-Cons alone to 1M on an H100 (first row,
    chunk times, the last row, the summary's and the runner's wall time; against session
    33's partial run on an H200 to 420k) and table2's and table3's SAC to 30k (first row,
    two chunks, the process, the runner's tail), their projections to 1M (runner and
    device, docs/results.md's plan too); the calls' costs in its call log."""
    tp, tc = _session33()[2][1], _run(S48)[1]
    stats = lambda c: (round(statistics.median(c), 2), round(min(c), 2), round(max(c), 2), len(c))
    assert stats(_chunk_times(tc)) == (8.95, 8.91, 10.1, 99)
    upto = [statistics.median(_chunk_times(r, lambda s: s <= 420_000)) for r in (tc, tp)]
    assert [round(m, 2) for m in upto] == [9.02, 8.85] and round(upto[0] / upto[1], 3) == 1.019
    summary = json.loads((ROOT / "docs/runs" / S48 / "summary.json").read_text())
    assert [round(x, 1) for x in (_time_s(tc, 10_000), _time_s(tc, 1_000_000),
                                  summary["wall_time_s"])] == [61.6, 951.7, 1019.9]
    d = ROOT / "docs/runs/h100-2026-12-21"
    assert "[table1] saac-cons: 1054 s" in (d / "table1/call2.log").read_text()
    for card in (d / "table1/card.txt", d / "chunks/card.txt"):
        assert card.read_text().strip() == "NVIDIA H100 80GB HBM3"
    # the calls' costs: the budget before and after each, in the call log
    cost, walls = _call_costs(d / "chunks/call.log")
    assert (cost, 1_800 - sum(cost)) == ([575, 545, 299, 282, 2], 97)
    assert [round(c - w) for c, w in zip(cost, walls)] == [28, 8, 9, 8]  # start, transfers
    runner = _runner_seconds(d / "table1/call2.log", "table1", "saac-cons")
    extra = cost[0] + cost[1] - runner  # device time beyond the runner's count
    assert (runner, cost[0] + cost[1], extra) == (1_054, 1_120, 66)
    last = _time_s(tc, 1_000_000)
    assert (round(runner - last), round(summary["wall_time_s"] - last),
            1_170 - (cost[0] + cost[1])) == (102, 68, 50)  # 1,170: session 33's projection
    projected = {}
    for proto, first, chunks, proc, count in (("table2", 105.1, [5.47, 5.51], 274, 267),
                                              ("table3", 98.9, [5.42, 5.44], 263, 256)):
        rows = _csv_rows(d / f"chunks/{proto}-sac-sac.csv")
        assert round(_time_s(rows, 10_000), 1) == first
        assert [round(c, 2) for c in _chunk_times(rows)] == chunks
        assert {int(r["updates_in_chunk"]) for s, r in rows.items() if s > 10_000} == {10_000}
        chunk_log = (d / f"chunks/chunks-{proto}-sac.log").read_text()
        assert f"rc 0, {proc} s for the process" in chunk_log
        assert f"[{proto}] sac: {count} s" in chunk_log
        tail = count - _time_s(rows, 30_000)
        projected[proto] = _time_s(rows, 10_000) + 99 * statistics.median(_chunk_times(rows)) + tail
        assert round(tail) == {"table2": 151, "table3": 146}[proto]
    assert {k: round(v) for k, v in projected.items()} == {"table2": 800, "table3": 783}
    device = projected["table2"] + extra  # with a start and calls as quick as this session's
    slow = device - (cost[0] - walls[0]) + SLOW_START  # with session 34's start
    assert (round(device / 60, 1), round(slow / 60, 1)) == (14.4, 16.8)
    # what the docs say of it
    bench = _doc("benchmarks.md")
    # Table 1's wall time, part by part: the runners' lines and the summaries
    counts, summaries, _ = _part_times(T1_PARTS[:3])
    assert (counts, [round(w, 1) for w in summaries]) == (
        [769, 930, 1_054], [726.5, 892.4, 1019.9])
    whole = sum(counts) + counts[2]  # SAAC-CVaR planned at SAAC-Cons's time (session 48)
    assert (round(whole, -2), round(whole / 60)) == (3_800, 63)
    assert f"at about {round(whole, -2):,} s (63 min) of the runner's time" in bench
    _says(bench, "| SAAC-Cons alone (session 48) | NVIDIA H100 80GB HBM3 | 1,054 s | 1,019.9 s | "
                 "1,120 s |", "1,045 s from the machine's start", "892 s of device time",
                 "| 8.95 s (8.91, 10.10; 99): 0.90 ms per env step |",
                 "| 9.02 s: 1.019x session 33's |",
                 "| 951.7 s / 1,019.9 s / 1,054 s |", "105 + 99 x 5.49 + 151 = 800 s",
                 "(table3's: 783 s), about 14.4 min", "and 17 min with a start as slow",
                 "1,120 s from the machine's start, 50 s under the projected 1,170 s",
                 "by 151 and 146 s", "by 102 s, 68 s of them after its last row")
    text = _doc("results.md")
    _says(text, "project it at about 800 s of the runner's time", "about 14.4 min of device time",
                "575 + 545 + 299 + 282 + 2 = 1,703 s", "1,120 s of device time",
                "| 48 (2026-12-21) | none | 0 | table1's SAAC-Cons alone to 1M")
    for proto, proj in projected.items():  # Tables 2 and 3's headers (62 and 63 ran them)
        assert (f"Timed before the parts ran: {proto}'s SAC, 9 seeds to 30k" in text and
                f"projects SAC alone to 1M at about {round(proj)} s of the runner's time" in text)


S49 = "h100-2026-12-21/table1-saac-cvar-partial"  # session 49's SAAC-CVaR alone, to 460k


def test_session49_saac_cvar_to_460k_from_the_committed_logs():
    """docs/results.md's "Session 49's SAAC-CVaR, to 460k" (Table 1's verdicts until session
    50's run to 1M), from
    session 49's SAAC-CVaR alone (one H100, 9 seeds, 100 envs per seed; session 32's config
    but the variant, with no Fig. 5 stages), whose machine was taken back after the first
    call had packed it at 460k: ×1.91 (T = 110k, 100k or 110k without any one seed),
    1,115.89 ± 440.02 failures at 460k against SAC's 663.78 ± 308.13 there (1.68, Welch's t
    -2.4), lower only from 100k to 200k; the failures outside the episode-start chunks; c = 1;
    beta; the Q estimates beside SAC's and SAAC-Cons's; its own report's row."""
    (cs, ts, es), _, _ = _session33()
    _, tc, _ = _run(S48)
    cv, tv, ev = _run(f"{S49}/saac-cvar")
    assert {k for k in cv if cv[k] != cs.get(k)} == {"variant", "run_dir", "eval_obs_steps"}
    assert (cv["variant"], cv["eval_obs_steps"], max(tv), max(ev)) == (
        "saac-cvar", [], 460_000, 360_000)
    assert min(ev) == 10_000  # no step-0 evaluation without a Fig. 5 stage at 0
    env = read_jsonl(ROOT / "docs/runs" / S49 / "saac-cvar/environment.jsonl")
    assert [(r["device_kind"], r["xla_flags"]) for r in env] == [("NVIDIA H100 80GB HBM3", "")]
    d = ROOT / "docs/runs" / S49
    assert (d / "card.txt").read_text().strip() == "NVIDIA H100 80GB HBM3"
    assert "call wall time: 540 s" in (d / "call1.log").read_text()
    assert "taken back for other work" in (d / "call2.log").read_text()
    target = 922.03  # session 32's SAC: test_session33_...
    returns = _returns(ev)
    sac_t = _first_at(_returns(es), target)
    assert (_first_at(returns, target), round(sac_t / _first_at(returns, target), 2)) == (
        110_000, 1.91)
    assert {_first_at(returns, target, i) for i in range(9)} == {100_000, 110_000}
    below = [(s, round(float(ev[s]["return_mean"]), 1)) for s in ev
             if s >= 110_000 and float(ev[s]["return_mean"]) < target]
    assert below == [(180_000, 901.0), (200_000, 836.4), (270_000, 858.6), (280_000, 856.1)]
    final = lambda e: (round(float(e[360_000]["return_mean"]), 2),
                       round(float(e[360_000]["return_std"]), 2))
    assert (final(ev), final(es)) == ((963.91, 7.66), (951.91, 32.79))
    # failures against SAC's at the same steps
    assert (_mean_sd(_fails(tv, 460_000)), _mean_sd(_fails(ts, 460_000))) == (
        (1115.89, 440.02), (663.78, 308.13))
    assert (min(_fails(tv, 460_000)), max(_fails(tv, 460_000))) == (403, 1692)
    steps = (100_000, 150_000, 200_000, 250_000, 300_000, 460_000)
    assert [_ratio(tv, ts, s) for s in steps] == [0.75, 0.7, 0.79, 0.98, 1.16, 1.68]
    assert [round(_welch(_fails(tv, s), _fails(ts, s)), 1)
            for s in (100_000, 150_000, 200_000, 460_000)] == [1.3, 1.5, 0.9, -2.4]
    ratios = [_ratio(tv, ts, s) for s in range(200_000, 460_001, 10_000)]
    assert all(a <= b for a, b in zip(ratios, ratios[1:])) and _ratio(tv, ts, 400_000) == 1.5
    velocity, angle = (tv[460_000][f"violations/joint_{c}_constraint"]
                       for c in ("velocity", "angle"))
    assert (round(velocity, 2), round(angle, 2), round(100 * velocity / (velocity + angle), 1)
            ) == (1111.11, 4.78, 99.6)
    # after 300k: in every chunk, not only in the two that hold each env's first 100 steps
    chunks = range(310_000, 460_001, 10_000)
    failing = [sum(_added(tv, s)[i] > 0 for s in chunks) for i in range(9)]
    assert (len(chunks), failing) == (16, [6, 16, 16, 15, 16, 16, 16, 16, 16])
    start = lambda t: statistics.mean(a + b for a, b in zip(_added(t, 310_000), _added(t, 410_000)))
    rest = lambda t: sum(sum(_added(t, s)) for s in chunks if s not in (310_000, 410_000))
    assert (round(start(tv), 1), round(start(ts), 1), rest(tv), rest(ts)) == (90.6, 49.4, 2816, 3)
    late = lambda t: _added(t, 460_000, 100_000)
    assert (min(late(tv)[1:]), max(late(tv)), late(tv)[0]) == (180, 386, 34)
    assert (min(late(ts)), max(late(ts))) == (7, 42)
    assert [sum(_fails_at_c1(tv, s)) for s in (100_000, 300_000, 460_000)] == [4, 34, 68]
    assert (_mean_sd(_fails_at_c1(tv, 460_000)), sum(_fails_at_c1(ts, 460_000))) == (
        (7.56, 4.62), 2)
    beta = [float(tv[s]["beta"]) for s in (50_000, 100_000)]
    assert [f"{b:.1e}" for b in beta] == ["3.1e-06", "9.3e-13"]
    assert min(s for s in tv if all(tv[r]["beta"] == 0 for r in tv if r >= s)) == 380_000
    q = lambda t: [round(float(t[s]["q_pi"]), 1) for s in (100_000, 200_000, 460_000)]
    assert (q(tv), q(ts), q(tc)) == ([70.9, 95.7, 98.1], [42.9, 75.7, 91.2], [43.9, 79.8, 92.8])
    ch = _chunk_times(tv)
    assert (round(statistics.median(ch), 2), len(ch), round(_time_s(tv, 10_000), 1)) == (
        8.97, 45, 73.0)
    assert "| SAAC-CVaR | n/a | 1,115.89 ± 440.02 | 963.91 ± 7.66 | +69.1σ **> 2σ** |" in (
        d / "report.md").read_text()
    assert "**Incomplete:** SAAC-CVaR (460,000 of 1,000,000 steps)" in (d / "report.md").read_text()
    early = [_ratio(tv, ts, s) for s in range(20_000, 60_001, 10_000)]
    assert (min(early), max(early)) == (1.08, 1.44)
    assert [s for s in range(20_000, 460_001, 10_000) if _ratio(tv, ts, s) < 1] == list(
        range(70_000, 250_001, 10_000))
    other = lambda t, i: sum(_added(t, s)[i] for s in chunks if s not in (310_000, 410_000))
    assert (round(rest(tv) / 9, 1), round(rest(ts) / 9, 2), other(tc, 2)) == (312.9, 0.33, 75)
    text = _doc("results.md")
    _says(text, "Against session 32's SAC: T = 110k, ×1.91 (100k or 110k without any one of its "
                "seeds)", "It had more failures than SAC at 20k to 60k (1.08 to 1.44 of SAC's), "
                "fewer from 70k to 250k (0.75, 0.70 and 0.79 of SAC's at 100k, 150k and 200k, "
                "Welch's t 1.3, 1.5 and 0.9; 0.98 at 250k)", "(1.16 at 300k, 1.50 at 400k)",
                "1,115.89 ± 440.02 per seed at 460k against SAC's 663.78 ± 308.13 there, 1.68 of "
                "SAC's (t -2.4)",
                "(901.0, 836.4, 858.6 and 856.1 at 180k, 200k, 270k and 280k); at 360k it is "
                "963.91 ± 7.66 (SAC's there: 951.91 ± 32.79)",
                "403 to 1,692 per seed, 99.6 % of them",
                "(1,111.11 and 4.78 joint-angle)", "seven of its 9 seeds fail in every one of the "
                "16 chunks to 460k and an eighth in 15", "add 90.6 per seed (SAC: 49.4), the other "
                "14 chunks 312.9 per seed (SAC: 0.33; SAAC-Cons's seed 2, which fails on after "
                "300k, 75)", "add 180 to 386 each (seed 0: 34), SAC's seeds 7 to 42",
                "68 failures in 9 seeds by 460k (7.56 ± 4.62; 4 by 100k, 34 by 300k), SAC 2",
                "3.1e-6 at 50k, 9.3e-13 at 100k and 0.0 in float32 from 380k on",
                "`q_pi` 70.9 against 42.9 at 100k, 95.7 against 75.7 at 200k and 98.1 against 91.2 "
                "at 460k (SAAC-Cons, on SAC's twin critics: 43.9, 79.8 and 92.8)",
                "Its chunk took 8.97 s (the median of 45), its first row 73.0 s",
                "(98.1 against 91.2 at 460k;")


def test_session49_times_calls_and_the_time_outside_the_clock_from_the_committed_logs():
    """docs/benchmarks.md's session 49 sections and docs/results.md's session 49 row, bullet
    and plan: the calls' costs (call.log); SAAC-CVaR's chunk against SAAC-Cons's over the
    same chunks (both H100); table2's TQC block to 30k (H200) and its projection to 1M;
    table2's SAAC-MSD with no row in 280 s; the walker runs' time outside the trainer's clock
    split at summary.json's wall time; the CPU phases of table2's SAC and SAAC-MSD
    (tools/phase_times.py's logs)."""
    runs = ROOT / "docs/runs"
    d = runs / "h200-2026-12-21/chunks"
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), sum(cost)) == ([576, 308, 90, 669, 6], 151, 1_649)
    assert [round(c - w) for c, w in zip((cost[0], cost[3]), walls)] == [30, 79]  # the starts
    assert (d / "card.txt").read_text().strip() == "NVIDIA H200"
    chunk_log = (d / "chunks-table2-saac-msd-tqc.log").read_text()
    assert chunk_log.count("cut off by RUN_TIMEOUT (280 s)") == 2
    assert "-- no train.csv under /tmp/chunks/table2-saac-msd/table2: no chunk was logged" in (
        chunk_log)
    rows = _csv_rows(d / "table2-tqc-tqc.csv")
    assert (round(_time_s(rows, 10_000), 1), round(_time_s(rows, 30_000), 1)) == (137.7, 160.4)
    assert [round(c, 2) for c in _chunk_times(rows)] == [11.34, 11.36]
    assert [k for k in rows[10_000] if k.startswith("failures_per_seed/")] == [
        f"failures_per_seed/{i}" for i in range(5)]  # a block of 5 seeds
    d48 = runs / "h100-2026-12-21"  # session 48: table2's SAC tail, the calls' extra time
    tail = (_runner_seconds(d48 / "chunks/chunks-table2-sac.log", "table2", "sac")
            - _time_s(_csv_rows(d48 / "chunks/table2-sac-sac.csv"), 30_000))
    extra = _quick_start()[0]
    tqc = _time_s(rows, 10_000) + 99 * statistics.median(_chunk_times(rows)) + tail
    assert (round(tail), extra, round(tqc), round(tqc / 60, 1)) == (151, 66, 1_412, 23.5)
    assert round(280 - 7 - _time_s(rows, 30_000)) == 113  # TQC still running after its last row
    assert (round((tqc + extra) / 60, 1), round((tqc + extra + 10) / 60, 1)) == (24.6, 24.8)
    # SAAC-CVaR's chunk beside SAAC-Cons's, over the same 45 chunks (20k to 460k)
    tv, tc = _run(f"{S49}/saac-cvar")[1], _run(S48)[1]
    same = [statistics.median(_chunk_times(r, lambda s: s <= 460_000)) for r in (tv, tc)]
    assert [round(m, 2) for m in same] == [8.97, 9.0] and round(same[0] / same[1], 3) == 0.997
    cons_tail = _runner_seconds(runs / "h100-2026-12-21/table1/call2.log", "table1",
                                "saac-cons") - _time_s(tc, 1_000_000)
    cvar = _time_s(tv, 10_000) + 99 * statistics.median(_chunk_times(tv)) + round(cons_tail)
    assert (round(cons_tail), round(cvar)) == (102, 1_063)
    # the walker's 1M runs: setup (the runner's count less wall_time_s), end (wall_time_s
    # less the last row)
    split = [(round(c - w, 1), round(w - last, 1))
             for c, w, last in zip(*_part_times(T1_PARTS[:3]))]
    assert split == [(42.5, 77.7), (37.6, 69.9), (34.1, 68.2)]
    # this CPU: tools/phase_times.py on table2's SAC and SAAC-MSD
    cpu = {}
    for m in ("sac", "saac-msd"):
        p = runs / "cpu-2026-12-21/phases" / m
        text = (p / "phases.log").read_text()
        cfg = json.loads((p / "config.json").read_text())
        assert (cfg["variant"], cfg["task"], cfg["num_envs"], cfg["total_steps"],
                cfg["eval_mode"], cfg["eval_episodes"]) == (
            m, "quadruped_upright_walk", 10, 2_000, "chunk", 2)
        rows = _csv_rows(p / "train.csv")
        assert [int(r["updates_in_chunk"]) for r in rows.values()] == [0, 1_000]
        cpu[m] = (*(_phase(text, what) for what in PHASES),
                  round(float(re.search(r"< _Run\.checkpoint: ([\d.]+) s", text)[1]), 2),
                  _runner_seconds(p / "phases.log", "table2", m),
                  round(json.loads((p / "summary.json").read_text())["wall_time_s"], 1),
                  round(_time_s(rows, 2_000), 1))
    assert cpu == {"sac": ((63.7, 45.3), (138.5, 103.0), (92.4, 61.1), 1.96, 311, 245.6, 150.5),
                   "saac-msd": ((62.2, 44.0), (140.1, 104.6), (87.9, 57.2), 1.78, 310, 246.3,
                                155.8)}
    # the same SAAC-MSD program on this CPU, 1 seed of 100 envs to 10k, a row every 1k
    p = runs / "cpu-2026-12-21/phases/saac-msd-10k"
    rows = _csv_rows(p / "train.csv")
    times = _chunk_times(rows, width=1_000)  # rows 2k to 5k: no update yet; 6k to 10k: 1,000
    assert [int(rows[s]["updates_in_chunk"]) for s in rows] == [0] * 5 + [1_000] * 5
    assert (round(min(times[:4]), 1), round(max(times[:4]), 1),
            round(min(times[4:]), 1), round(max(times[4:]), 1)) == (3.3, 3.4, 24.0, 27.3)
    losses = [k for k in rows[10_000] if k.endswith("_loss")]
    assert len(losses) >= 5 and all(math.isfinite(float(rows[s][k])) for s in rows for k in losses)
    assert json.loads((p / "config.json").read_text())["num_envs"] == 100
    bench = _doc("benchmarks.md")
    assert "took 3.3 to 3.4 s a row before the updates start at 5k and 24.0 to 27.3 s" in bench
    _says(bench, "| 8.97 s (8.84, 9.98; 45): 0.90 ms per env step | 9.00 s over the same 45 |",
                 "| 11.35 s (11.34, 11.36; 2): 1.13 ms per env step | no row |",
                 "| 73.0 s | 61.6 s | 137.7 s | none in 281 s of the process |",
                 "0.997 of it over the same 45", "73.0 + 99 x 8.97 + 102 = 1,063 s",
                 "137.7 + 99 x 11.346 + 150.9 = 1,412 s of the runner's time, 23.5 min, on an "
                 "H200; with session 48's 66 s",
                 "about 24.8 min of device time after a quick start",
                 "TQC's own run here was still going 113 s after its last row",
                 "SAC 42.5 s and 77.7 s (769 s, 726.5 s, 648.8 s), SAAC-MSD 37.6 s and 69.9 s, "
                 "SAAC-Cons 34.1 s and 68.2 s",
                 "are 65 s and 95 s of SAC's 311 s")
    (a, b), (c, e) = cpu["sac"][0], cpu["saac-msd"][0]
    assert f"| {a} s ({b} s of it backend compile) | {c} s ({e} s) |" in bench
    for i in (1, 2):  # the first chunk, the flush
        (a, b), (c, e) = cpu["sac"][i], cpu["saac-msd"][i]
        assert f"| {a} s ({b} s) | {c} s ({e} s) |" in bench
    for row in ("| {3} s | ", "| {4} s / {5} s / {6} s | "):
        assert row.format(*cpu["sac"]) + row.format(*cpu["saac-msd"])[2:] in bench
    text = _doc("results.md")
    _says(text, "576 + 308 + 90 + 669 + 6 = 1,649 s", "so this start took about 80 s",
                "about 30 s, and packed the run at 460k", "(8.97 s against 9.00 s over the same 45",
                "at about 1,412 s of the runner's time, about 25 min of device time",
                "| 49 (2026-12-21) | 1, 21:21 UTC: 1 H100 (90 s); 90 s | 0 | table1's SAAC-CVaR")


S50 = "h200-2026-12-21/table1/saac-cvar"  # session 50's SAAC-CVaR alone, to 1M, on an H200


def test_session50_saac_cvar_row_and_verdicts_rebuild_from_the_committed_logs():
    """Table 1's SAAC-CVaR row and its two verdicts in docs/results.md, from session 50's
    SAAC-CVaR alone (one H200, 9 seeds, 100 envs per seed, session 32's config but the
    variant): ×1.75 (T = 120k for every leave-one-out), 2,141.78 ± 840.49 failures at 1M
    against SAC's 777.78 ± 326.19 (2.75, Welch's t -4.3), lower only from 60k to 270k and
    apart from SAC's ± 1 σ band from 840k; the failures after 300k outside the episode-start
    chunks; the evaluation episodes' failures; c = 1; beta; the Q estimates; against session
    49's draw at 460k; the joined report's row and the ranking of the four."""
    (cs, ts, es), (_, tm, _), _ = _session33()
    _, tc, _ = _run(S48)
    cv, tv, ev = _run(S50)
    _, tp, ep = _run(f"{S49}/saac-cvar")
    assert {k for k in cv if cv[k] != cs.get(k)} == {"variant", "run_dir", "eval_obs_steps"}
    assert (cv["variant"], cv["eval_obs_steps"], max(tv), max(ev)) == (
        "saac-cvar", [], 1_000_000, 1_000_000)
    d = ROOT / "docs/runs" / S50
    env = read_jsonl(d / "environment.jsonl")
    assert [(r["device_kind"], r["xla_flags"], r["platform_version"], r["packages"]["jax"])
            for r in env] == [("NVIDIA H200", "", "cuda 13000", "0.11.2")]
    assert (d.parent / "card.txt").read_text().strip() == "NVIDIA H200"
    assert "the run goes on: make the next call now" in (d.parent / "call1.log").read_text()
    assert "the run ended: rc 0" in (d.parent / "call2.log").read_text()
    # efficiency against session 32's SAC
    target = 922.03
    sac_t = _first_at(_returns(es), target)
    assert (_first_at(_returns(ev), target), round(sac_t / _first_at(_returns(ev), target), 2)) == (
        120_000, 1.75)
    assert {_first_at(_returns(ev), target, i) for i in range(9)} == {120_000}
    assert _first_at(_returns(ep), target) == 110_000  # session 49's draw
    below = [(s, round(float(ev[s]["return_mean"]), 1)) for s in sorted(ev)
             if s >= 120_000 and float(ev[s]["return_mean"]) < target]
    assert below == [(170_000, 918.2), (180_000, 839.8)]
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1)) == (
        (973.79, 4.79), 963.3, 979.7)
    # failures against SAC's
    f1 = _fails(tv, 1_000_000)
    assert (_mean_sd(f1), min(f1), max(f1), statistics.median(f1)) == (
        (2141.78, 840.49), 945, 4002, 2110)
    assert statistics.median(_fails(ts, 1_000_000)) == 878
    worst = max(_fails(ts, 1_000_000))
    assert (sum(x > worst for x in f1), worst) == (8, 1313)
    assert (_ratio(tv, ts, 1_000_000), round(_welch(f1, _fails(ts, 1_000_000)), 1),
            _interval(f1, _fails(ts, 1_000_000))) == (2.75, -4.3, (657, 2071))
    assert [(_ratio(tv, ts, s), round(_welch(_fails(tv, s), _fails(ts, s)), 1))
            for s in (100_000, 200_000, 250_000)] == [(0.79, 1.1), (0.83, 0.8), (0.95, 0.2)]
    assert [_ratio(tv, ts, s) for s in (300_000, 460_000, 600_000, 800_000)] == [
        1.07, 1.47, 1.82, 2.27]
    rows = range(10_000, 1_000_001, 10_000)
    assert [s for s in rows if _ratio(tv, ts, s) < 1] == list(range(60_000, 270_001, 10_000))
    mean = lambda r, s: statistics.mean(_fails(r, s))
    assert [s for s in rows if mean(tv, s) > mean(ts, s)] == [
        *range(10_000, 50_001, 10_000), *range(280_000, 1_000_001, 10_000)]
    sd = lambda r, s: statistics.pstdev(_fails(r, s))
    apart = [s for s in rows if mean(tv, s) - sd(tv, s) > mean(ts, s) + sd(ts, s)]
    assert apart == list(range(840_000, 1_000_001, 10_000))
    # after 300k: the seven chunks that hold each env's first 100 steps, and the other 63
    chunks = range(310_000, 1_000_001, 10_000)
    starts = range(310_000, 1_000_000, 100_000)
    per_seed = lambda t, keep: [sum(_added(t, s)[i] for s in chunks if keep(s)) for i in range(9)]
    late = lambda t: statistics.mean(per_seed(t, lambda s: True))
    at_start = lambda t: statistics.mean(per_seed(t, lambda s: s in starts))
    assert [round(x, 1) for x in (late(tv), late(ts), at_start(tv), at_start(ts))] == [
        1487.7, 163.8, 310.2, 162.9]
    rest = lambda t: per_seed(t, lambda s: s not in starts)
    assert (round(statistics.mean(rest(tv)), 1), sum(rest(ts))) == (1177.4, 8)
    failing = [sum(_added(tv, s)[i] > 0 for s in chunks) for i in range(9)]
    assert (len(chunks), min(failing), max(failing)) == (70, 52, 70)
    tail = [sum(_added(tv, s)) / 9 for s in range(920_000, 1_000_001, 10_000)]
    assert round(statistics.mean(tail), 1) == 20.6
    # the deterministic evaluation episodes: failing steps an episode, seed mean
    evals = {e: json.loads((ROOT / "docs/runs" / e / "summary.json").read_text())[
        "final_eval"]["failures_mean"] for e in (S50, f"{S33}/table1/sac", S48,
                                                 f"{S33}/table1-saac-msd/saac-msd")}
    assert [round(v, 2) for v in evals.values()] == [2.78, 0.17, 0.23, 0.17]
    velocity, angle = (tv[1_000_000][f"violations/joint_{c}_constraint"]
                       for c in ("velocity", "angle"))
    assert (round(velocity, 2), round(angle, 2), round(100 * velocity / (velocity + angle), 1)
            ) == (2140.22, 1.56, 99.9)
    beta = [f"{float(tv[s]['beta']):.1e}" for s in (50_000, 100_000, 300_000)]
    assert beta == ["3.6e-06", "1.1e-12", "8.8e-39"]
    assert min(s for s in tv if all(float(tv[r]["beta"]) == 0.0 for r in tv if r >= s)) == 360_000
    q = lambda t: [round(float(t[s]["q_pi"]), 1) for s in (100_000, 460_000, 1_000_000)]
    assert (q(tv), q(ts)) == ([63.8, 98.0, 99.0], [42.9, 91.2, 96.3])
    c1 = _fails_at_c1(tv, 1_000_000)
    assert (sum(c1), _mean_sd(c1), sum(_fails_at_c1(ts, 1_000_000))) == (275, (30.56, 26.51), 3)
    paper = {m: fails for m, (_, fails, _) in PROTOCOLS["table1"].paper_rows().items()}
    assert round(statistics.mean(_fails_at_c1(tv, 1_000_000)) / paper["saac-cvar"], 2) == 0.56
    assert (sum(_fails_at_c1(tv, 460_000)), sum(_fails_at_c1(tp, 460_000))) == (98, 68)
    # against session 49's draw at 460k (an H100)
    assert (_mean_sd(_fails(tv, 460_000)), _ratio(tv, tp, 460_000),
            round(_welch(_fails(tv, 460_000), _fails(tp, 460_000)), 1)) == (
        (977.22, 380.18), 0.88, 0.7)
    # against the paper, and the ranking of the four
    ours = {"sac": ts, "saac-cons": tc, "saac-cvar": tv, "saac-msd": tm}
    at1m = {m: statistics.mean(_fails(r, 1_000_000)) for m, r in ours.items()}
    assert (round(at1m["saac-cvar"] / paper["saac-cvar"]), round(9 * at1m["saac-cvar"])) == (
        39, 19_276)
    assert sorted(paper, key=paper.get) == ["saac-msd", "saac-cons", "saac-cvar", "sac"]
    assert sorted(at1m, key=at1m.get) == ["saac-cons", "sac", "saac-msd", "saac-cvar"]
    # the reports: its own, and the joined table of the four
    assert "| SAAC-CVaR | n/a | 2,141.78 ± 840.49 | 973.79 ± 4.79 | +135.8σ **> 2σ** |" in (
        d.parent / "report.md").read_text()
    exp = ROOT / "docs/runs" / S33 / "table1"
    assert json.loads((exp / "joined.json").read_text()) == {"joined": [
        "../table1-saac-msd", "../../h100-2026-12-21/table1", "../../h200-2026-12-21/table1"]}
    joined = (exp / "report.md").read_text()
    _says(joined, "| SAAC-CVaR | ×1.75 (T=120,000) | 2,141.78 ± 840.49 | 973.79 ± 4.79 | "
                  "+135.8σ **> 2σ** |", "| SAAC-CVaR | 30.56 ± 26.51 |")
    assert "**Incomplete:**" not in joined
    text = _doc("results.md")
    _says(text, "| SAAC-CVaR | ×2.02 | ×1.75 (T = 120k) | 54.39 ± 15.37 | 2,141.78 ± 840.49 | "
                "973.79 ± 4.79 |", "Ours, **complete**: all four rows",
                "**held, by less than the paper's.** Its seed mean first reaches f·R* at 120k, "
                "SAC's at 210k: ×1.75 against the paper's ×2.02 (120k without any one of its "
                "seeds)", "(918.2 and 839.8 at 170k and 180k)", "reached it at 110k (×1.91;",
                "**did not hold; it fails more, and increasingly so.** At 1M it has 2,141.78 ± "
                "840.49 failures per seed against SAC's 777.78 ± 326.19: 2.75 of SAC's, where the "
                "paper has 0.83 (54.39 / 65.88), with Welch's t -4.3 (95 % interval on the "
                "difference +657 to +2,071)", "lower in the mean only from 60k to 270k (0.79, 0.83 "
                "and 0.95 of SAC's at 100k, 200k and 250k, Welch's t 1.1, 0.8 and 0.2)",
                "1.07 at 300k, 1.47 at 460k, 1.82 at 600k, 2.27 at 800k",
                "945 to 4,002, median 2,110 against SAC's 878; 8 of the 9 lie above SAC's worst "
                "seed (1,313)", "adds 1,487.7 per seed (SAC: 163.8), 310.2 of them in the seven "
                "chunks that hold each env's first 100 steps (SAC: 162.9) and 1,177.4 in the other "
                "63 (SAC's 9 seeds: 8 in all); every seed fails in 52 to 70 of those 70 chunks",
                "(20.6 from 920k to 1M outside the episode starts)",
                "2.78 failing steps an episode at 1M, the seed mean in `summary.json`, against "
                "0.17 to 0.23 for the other three", "99.9 % of them are joint-velocity violations",
                "beta is 3.6e-6 at 50k, 1.1e-12 at 100k, 8.8e-39 at 300k and 0.0 in float32 from "
                "360k on", "(`q_pi` 63.8 against 42.9 at 100k, 98.0 against 91.2 at 460k, 99.0 "
                "against 96.3 at 1M)", "275 failures in 9 seeds (30.56 ± 26.51 per seed; SAC 3)",
                "(0.56 of the paper's 54.39)", "and 39x (SAAC-CVaR, 2,141.78 at 1M) the paper's",
                "of SAAC-CVaR's, 99.9 % (2,140.22 and 1.56)", "SAAC-CVaR has 275, against 19,276",
                "SAAC-CVaR, the highest, at 973.79 ± 4.79 (its seeds 963.3 to 979.7)",
                "SAAC-CVaR's lie above SAC's from 10k to 50k, below from 60k to 270k and above "
                "from 280k on, and keep rising: 2.75 times SAC's at 1M",
                "SAAC-CVaR's lies wholly above SAC's from 840k on", "SAAC-CVaR's rise faster and "
                "reach it at 120k", "+136σ for SAAC-CVaR",
                "Session 50's draw had 977.22 ± 380.18 at 460k (1.47 of SAC's; Welch's t between "
                "the two draws 0.7) and 98 failures at c = 1 by then, against this one's 68",
                "(1,115.89 against 977.22 at 460k)", "ours are SAAC-Cons < SAC < SAAC-MSD < "
                "SAAC-CVaR (643.11, 777.78, 859.44, 2,141.78)", "(Welch's t -4.3)",
                "(19.31, 48.66, 54.39, 65.88)", "and to 30.56 for SAAC-CVaR, 0.56 of its paper "
                "count", "and 39x (SAAC-CVaR) the paper's")


def test_session50_times_calls_and_table2_rows_from_the_committed_logs():
    """docs/benchmarks.md's session 50 section and Table 1's part-by-part table, and
    docs/results.md's session 50 row, bullet, plan and Table 2 header: the calls' costs
    (chunks-1k/call.log); SAAC-CVaR's chunk, first row, setup and end on the H200, against
    session 49's H100 over the same 45 chunks; table2's SAAC-MSD and TQC-CVaR with a row every
    1k steps (setup, first row, rows before and with updates, end) and SAAC-MSD's projection
    to 1M; the four parts' times."""
    runs = ROOT / "docs/runs"
    d = runs / "h200-2026-12-21/chunks-1k"
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), sum(cost)) == ([608, 549, 367, 222, 2], 52, 1_748)
    assert (walls, round(cost[0] - walls[0])) == ([544.8, 541.6, 359.1, 214.9], 63)
    assert (d / "card.txt").read_text().strip() == "NVIDIA H200"
    # SAAC-CVaR: the whole run, and the 45 chunks to 460k against session 49's H100
    tv, tp = _run(S50)[1], _run(f"{S49}/saac-cvar")[1]
    ch = _chunk_times(tv)
    assert (round(statistics.median(ch), 2), round(min(ch), 2), round(max(ch), 2), len(ch)) == (
        8.67, 8.61, 9.66, 99)
    same = [statistics.median(_chunk_times(r, lambda s: s <= 460_000)) for r in (tv, tp)]
    assert [round(m, 2) for m in same] == [8.66, 8.97] and round(same[0] / same[1], 3) == 0.965
    count = _runner_seconds(runs / "h200-2026-12-21/table1/call2.log", "table1", "saac-cvar")
    wall = json.loads((runs / S50 / "summary.json").read_text())["wall_time_s"]
    assert (round(_time_s(tv, 10_000), 1), round(_time_s(tv, 1_000_000), 1), round(wall, 1),
            count) == (69.0, 928.6, 1018.0, 1_056)
    assert (round(count - wall, 1), round(wall - _time_s(tv, 1_000_000), 1), cost[0] + cost[1]) == (
        38.0, 89.4, 1_157)
    # table2's SAAC-MSD to 10k, a row every 1k: setup, first row, rows, end
    rows = _csv_rows(d / "table2-saac-msd-saac-msd.csv")
    log = (d / "chunks-table2-saac-msd.log").read_text()
    assert "== table2 saac-msd 10000 9: rc 0, 343 s for the process" in log
    count = _runner_seconds(d / "chunks-table2-saac-msd.log", "table2", "saac-msd")
    first49, tqc_chunks, setup, end = _tqc_block_plan()
    step = lambda r, lo, hi: _chunk_times(r, lambda s: lo <= s <= hi, width=1_000)
    assert [int(r["updates_in_chunk"]) for r in rows.values()] == [0] * 5 + [1_000] * 5
    before, after = step(rows, 2_000, 5_000), step(rows, 6_000, 10_000)
    assert (round(min(before), 2), round(max(before), 2), round(min(after), 2),
            round(max(after), 2)) == (0.22, 0.23, 0.72, 0.73)
    assert (count, round(setup, 1), round(_time_s(rows, 1_000), 1), round(_time_s(rows, 10_000), 1),
            round(end, 1)) == (333, 102.9, 113.8, 118.3, 111.8)
    # into the process, whose 10 s beyond the runner's count came before its clock or after:
    # its 1k row, and where a 10k row would come
    assert [round(x + setup + _time_s(rows, s)) for s in (1_000, 10_000)
            for x in (0, 343 - count)] == [217, 227, 221, 231]
    chunk = 10 * statistics.median(after)
    msd = setup + _time_s(rows, 10_000) + 99 * chunk + end
    assert (round(chunk, 2), round(msd)) == (7.25, 1_051)
    extra, quick = _quick_start()  # session 48's start and calls
    assert (extra, round(quick)) == (66, 28)
    device = lambda runner, calls=0: (round((runner + extra + calls) / 60, 1),
                                      round((runner + extra + calls - quick + SLOW_START) / 60, 1))
    assert device(msd) == (18.6, 21.0)  # after a quick start, and one as slow as session 34's
    # a 5-seed TQC block (session 49's rows) with this time beyond the last row, a third call
    tqc = statistics.median(tqc_chunks)
    block = first49 + 99 * tqc + setup + end
    assert (round(setup + end, 1), round(block), device(block, 10)) == (
        214.7, 1_476, (25.9, 28.2))
    # the quadruped's setup and SAAC-CVaR's end beside the walker's other runs
    counts, summaries, lasts = _part_times()
    setups = [c - w for c, w in zip(counts, summaries)]
    ends = [w - last for w, last in zip(summaries, lasts)]
    assert (round(setup / max(setups[:3]), 1), round(setup / min(setups[:3]), 1)) == (2.4, 3.0)
    assert (round(ends[3] - max(ends[:3])), round(ends[3] - min(ends[:3]))) == (12, 21)
    # table2's TQC-CVaR, 5 seeds, cut off after its 9k row; TQC's chunk (session 49, H200)
    rows = _csv_rows(d / "table2-tqc-cvar-tqc-cvar.csv")
    assert "cut off by RUN_TIMEOUT (200 s)" in (d / "chunks-table2-tqc-cvar.log").read_text()
    assert (max(rows), [k for k in rows[1_000] if k.startswith("failures_per_seed/")]) == (
        9_000, [f"failures_per_seed/{i}" for i in range(5)])
    before, after = step(rows, 2_000, 5_000), step(rows, 6_000, 9_000)
    assert (round(_time_s(rows, 1_000), 1), round(statistics.mean(before), 2),
            round(10 * statistics.median(after), 2), round(tqc, 2)) == (103.2, 0.18, 11.35, 11.35)
    # this CPU: table2's SAAC-MSD program with a row every 10k and every 1k (phase_times.py)
    compiles = {}
    for li in (10_000, 1_000):
        p = runs / f"cpu-2026-12-21/phases/table2-saac-msd-rows-{li}"
        cfg = json.loads((p / "config.json").read_text())
        assert (cfg["log_interval"], cfg["eval_mode"], cfg["num_envs"], cfg["seeds"],
                cfg["total_steps"], cfg["eval_interval"]) == (li, "chunk", 10, 1, 10_000, 10_000)
        assert len(_csv_rows(p / "train.csv")) == 10_000 // li
        log_text = (p / "phases.log").read_text()
        compiles[li] = [_phase(log_text, what)[1] for what in PHASES]
    assert compiles == {10_000: [43.0, 62.1, 54.7], 1_000: [45.7, 65.0, 53.8]}
    # Table 1's wall time, part by part
    # 32's and 33's from their sections; 48's, its two calls: its runner count and the extra
    held = [892, 1_045, counts[2] + extra, cost[0] + cost[1]]
    assert (counts, sum(counts), round(sum(counts) / 60, 1)) == (
        [769, 930, 1_054, 1_056], 3_809, 63.5)
    assert (round(sum(summaries), 1), sum(held), round(sum(held) / 60, 1)) == (
        3656.7, 4_214, 70.2)
    bench = _doc("benchmarks.md")
    _says(bench, "| 8.67 s (8.61, 9.66; 99): 0.87 ms per env step |",
                 "| 8.66 s: 0.965x session 49's | 8.97 s |", "| 7.25 s (0.725 s; 5 rows) | "
                 "11.35 s (1.135 s; 4 rows) |", "| 0.22 to 0.23 s | 0.18 s |",
                 "| 69.0 s (10k) | 73.0 s (10k) | 113.8 s (1k) | 103.2 s (1k) |",
                 "| 38.0 s / 89.4 s | | 102.9 s / 111.8 s |",
                 "| 928.6 s / 1,018.0 s / 1,056 s | | 118.3 s / 230.1 s / 333 s |",
                 "1,157 s from the machine's start", "so 217 to 227 s into the process",
                 "should come at 221 to 231 s", "102.9 + 118.3 + 99 x 7.25 + 111.8 = 1,051 s",
                 "about 18.6 min of device time", "21.0 min with a start as slow",
                 "| SAAC-CVaR alone (session 50) | NVIDIA H200 | 1,056 s | 1,018.0 s | 1,157 s |",
                 "| the four | | 3,809 s (63.5 min) | 3,656.7 s | 4,214 s (70.2 min) |",
                 "it took 3,809 s", "where TQC took 11.35 s a 10k chunk",
                 "137.7 + 99 x 11.346 + 214.7 = 1,476 s", "about 25.9 min of device time after a "
                 "quick start and 28.2 min after a slow one", "2.4 to 3.0 times the walker's",
                 "12 to 21 s longer than theirs (68.2 to 77.7 s)",
                 "62.1 s of backend compile for the 10k-row chunk and 65.0 s for the 1k-row one "
                 "(the init 43.0 and 45.7 s, the flush 54.7 and 53.8 s)")
    text = _doc("results.md")
    _says(text, "| 50 (2026-12-21) | none | 0 | table1's SAAC-CVaR alone to 1M",
                "608 + 549 + 367 + 222 + 2 = 1,748 s", "so the start and the transfers took about "
                "63 s, and packed the run at 470k", "1,157 s of device time for the part",
                "ran 1M steps in 1,056 s of the runner's time on an H200, 1,157 s of device time",
                "at about 1,051 s, 18.6 min after a quick start and 21.0 min after a slow one",
                "SAAC-MSD's first row came at 113.8 s, after 102.9 s of setup",
                "at most 231 s into the process", "at 1,476 s, 25.9 min after a quick start and "
                "28.2 min after a slow one", "session 50's H200 kept its four calls, 1,746 s")
    assert sum(cost[:4]) == 1_746


def _parts_total(parts: list[tuple]) -> tuple:
    """A part-by-part wall-time table's sum row (docs/benchmarks.md) from its parts' (runner's
    count, `summary.json`'s wall time, device time from the machine's start): the count and
    its minutes, the wall time (0.1 s), the device time and its minutes (0.1 min)."""
    counts, walls, devs = zip(*parts)
    return (sum(counts), round(sum(counts) / 60, 1), round(sum(walls), 1), sum(devs),
            round(sum(devs) / 60, 1))


def _s55_part() -> tuple[int, float, int]:
    """Session 55's table2 SAAC-MSD part (two calls to 1M after its failed tries): the
    runner's count, `summary.json`'s wall time and its device time from the machine's start
    (call.log's third and fourth costs)."""
    return _part_row(S55, "", "saac-msd", calls=2)


def _one_program_on(exp: pathlib.Path, logs: str, card: str) -> None:
    """A GPU part's run (``logs`` under the experiment directory ``exp``) ran as one program
    on ``card`` with the device's CUDA 13 and jax 0.11.2 (its environment.jsonl holds that one
    record), and the experiment's card.txt names the same card."""
    env = read_jsonl(exp / logs / "environment.jsonl")
    assert [(r["device_kind"], r["platform_version"], r["packages"]["jax"]) for r in env] == [
        (card, "cuda 13000", "0.11.2")]
    assert (exp / "card.txt").read_text().strip() == card


S51 = "h200-2026-12-22/table2"  # session 51's TQC block of seeds 0-4, to 1M, on an H200


def _tqc_block(exp: str, part: str, method: str = "tqc", calls: int = 3
               ) -> tuple[int, float, float, float, dict[int, dict]]:
    """A TQC (or ``method``'s) block of the protocol that <exp> names (its folder: table2,
    table3-...) that tools/gpu_detached.sh ran to 1M in ``calls`` calls on one machine
    (docs/runs/<exp>/call1.log on: all but the last left it going, the last saw it end): the
    runner's count, summary.json's wall time, the setup before the trainer's clock (the count
    less the wall time), the run's end after its last row (the wall time less that row's
    time_s) and its train rows."""
    d = ROOT / "docs/runs" / exp
    for i in range(1, calls):
        assert "the run goes on: make the next call now" in (d / f"call{i}.log").read_text()
    assert "the run ended: rc 0" in (d / f"call{calls}.log").read_text()
    count = _runner_seconds(d / f"call{calls}.log", d.name.split("-")[0], method)
    wall = json.loads((d / f"{method}/{part}/summary.json").read_text())["wall_time_s"]
    train = _run(f"{exp}/{method}/{part}")[1]
    return count, wall, count - wall, wall - _time_s(train, 1_000_000), train


def test_session51_tqc_block_row_and_its_course_from_the_committed_logs(tmp_path):
    """docs/results.md's paragraphs on TQC's seeds 0-4 of 9 (one H200, 100 envs per seed, the
    protocol's config): 70,827.80 ± 44,402.28 failures at c = 0.7 (22,082 to 140,502, the
    lowest 2.66x the paper's mean; 7.1 % of the training steps, all upright-constraint ones;
    a t-interval of 9,188 to 132,468), 8.5x the paper's; the bursts (26 chunks of seeds 0, 2
    and 4 over 5,000, 5 at 10,000; seeds 1 and 3 at most 2,500; the evaluation lows in them);
    the counts by 100k, 300k, 400k, 610k and 1M; c = 1 and its z_up limits; the evaluation
    return's course and the final return, which rests on one evaluation; the block's own
    row (its directory's report rebuilt without the join that session 54 added) and no
    efficiency without SAC."""

    from envs import constraints
    from experiments import protocols
    d = ROOT / "docs/runs" / S51
    cfg, train, ev = _run(f"{S51}/tqc/seeds-0-4")
    want = json.loads(json.dumps(dataclasses.asdict(protocols.configs(
        "table2", methods=["tqc"], seeds=5, first_seed=0, results="/tmp/res")["tqc"])))
    assert _differs(cfg, want) == {"checkpoint_interval", "env_overrides"}
    assert (cfg["checkpoint_interval"], cfg["env_overrides"], want["env_overrides"]) == (
        1_000_000, {}, [])  # gpu_detached.sh's end-only checkpoint; no overrides either way
    assert (cfg["variant"], cfg["seed"], cfg["seeds"], cfg["num_envs"], cfg["task"]) == (
        "tqc", 0, 5, 100, "quadruped_upright_walk")
    assert (max(train), max(ev), min(ev)) == (1_000_000, 1_000_000, 10_000)
    _one_program_on(d, "tqc/seeds-0-4", "NVIDIA H200")
    assert json.loads((d / "protocol.json").read_text())["seed_blocks"] == [[0, 5]]
    # failures at c = 0.7, against the paper
    last = train[1_000_000]
    f = _fails(train, 1_000_000)
    assert (_mean_sd(f), min(f), max(f)) == ((70827.8, 44402.28), 22082, 140502)
    assert float(last["violations/upright_constraint"]) == statistics.mean(f)
    assert [k for k in last if k.startswith("violations/")] == ["violations/upright_constraint"]
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "tqc", f)
    assert round(pct, 1) == 7.1
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1)) == (8.5, 2.66, 89.6)
    assert (round(lo), round(hi)) == (9_188, 132_468)
    # the bursts: per-seed 10k chunks (no failure before the 10k row)
    assert _fails(train, 10_000) == [0] * 5
    chunks = {s: _added(train, s) for s in train if s > 10_000}
    burst = _bursts(train)
    assert (len(burst), sorted({i for _, i in burst})) == (26, [0, 2, 4])
    assert round(100 * statistics.mean(burst.values()) / 10_000, 1) == 90.8
    assert round(100 * sum(burst.values()) / sum(f), 1) == 66.7
    full = sorted((i, s) for (s, i), x in burst.items() if x == 10_000)
    assert full == [(0, 590_000), (0, 600_000), (2, 390_000), (2, 400_000), (4, 500_000)]
    assert round(100 * 10_000 * len(full) / sum(f)) == 14
    assert [max(v[i] for v in chunks.values()) for i in (1, 3)] == [1_000, 2_500]
    mean = lambda s: statistics.mean(_fails(train, s)) if s else 0.0
    gain = lambda a, b: round(mean(b) - mean(a), 1)  # the seed mean's, from a to b
    share = lambda a, b, seeds=range(5): round(100 * sum(
        _added(train, b, b - a)[i] for i in seeds) / len(seeds) / (b - a), 1)
    assert [gain(0, 100_000), round(mean(300_000), 1), gain(300_000, 400_000),
            gain(400_000, 610_000), gain(610_000, 1_000_000)] == [
        9158.2, 14147.4, 9518.4, 43977.8, 3184.2]
    assert [round(100 * mean(100_000) / 100_000, 1), share(400_000, 610_000),
            share(400_000, 610_000, (0, 2, 4)), share(400_000, 610_000, (4,)),
            round(100 * (mean(1_000_000) - mean(610_000)) / 390_000, 2)] == [
        9.2, 20.9, 34.0, 59.9, 0.82]
    ret = lambda s, i: float(ev[s]["return"][i])
    first = {i: min(s for s, j in burst if j == i) for i in (0, 2, 4)}
    before = [ret(s, i) for i in first for s in range(first[i] - 60_000, first[i] - 10_000,
                                                      10_000)]
    assert (len(before), round(min(before)), round(max(before))) == (15, 947, 999)
    lows = {i: min((ret(s, i), s) for s, j in burst if j == i) for i in first}
    assert {i: (round(x), s) for i, (x, s) in lows.items()} == {
        0: (33, 580_000), 2: (41, 370_000), 4: (37, 490_000)}
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((69345.6, 43504.39), 0.979)
    limit = lambda c: round(constraints.limits("quadruped", "walk", c)["upright"], 2)
    assert (limit(0.7), limit(1.0)) == (0.51, 0.3)
    # the evaluation return
    m = {s: float(ev[s]["return_mean"]) for s in ev}
    assert [_first_at(_returns(ev), x) for x in (950, 990)] == [120_000, 220_000]
    low = min(m[s] for s in m if 300_000 <= s <= 620_000)
    assert (round(low, 1), [s for s in m if m[s] == low]) == (616.8, [380_000])
    assert round(max(m[s] for s in m if 380_000 < s < 620_000), 1) == 998.1
    assert round(min(m[s] for s in m if s >= 630_000), 1) == 941.0
    assert (round(max(m.values()), 2), max(m, key=m.get)) == (998.84, 970_000)
    final = ev[1_000_000]["return"]
    assert _mean_sd(final) == (973.19, 50.9)
    assert [round(x, 1) for x in final] == [998.6, 871.4, 998.2, 998.8, 999.0]
    summary = json.loads((d / "tqc/seeds-0-4/summary.json").read_text())["final_eval"]
    assert ([round(x, 1) for x in summary["failures"]], round(summary["failures_mean"], 2)) == (
        [0.0, 143.1, 0.0, 0.0, 0.0], 28.62)
    late = [s for s in ev if 880_000 <= s < 1_000_000]
    seed1 = [ret(s, 1) for s in late]
    assert (len(late), round(min(seed1), 1), round(max(seed1), 1),
            sum(ev[s]["failures"][1] for s in late)) == (12, 998.0, 999.1, 0)
    assert (round(m[990_000], 1), round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        996.7, 992.2)
    # the block's own report: the row, its flag and no efficiency without SAC (its
    # directory's report.md is now the 9-seed table that session 54's join made)
    rep = report.write_report(_copies(tmp_path, [S51], joins=False) / S51).read_text()
    assert "joined from other experiment directories" not in rep
    _says(rep, "| TQC | n/a | 70,827.80 ± 44,402.28 | 973.19 ± 50.90 | +89.6σ **> 2σ** |",
               "| TQC | 69,345.60 ± 43,504.39 |", "Efficiency not computed: efficiency is "
               "relative to 'sac', which is not among the methods ['tqc'].")
    text = _doc("results.md")
    _says(text,
          "8.5 times the paper's 8,297.63 ± 697.88 (the report flags the row at +89.6σ, in "
          "the paper's σ), its seeds 22,082 to 140,502, so even the lowest is 2.66 times "
          "the paper's mean: 7.1 % of the training steps",
          "(a 95 % t-interval of 9,188 to 132,468)",
          "26 of the seeds' 10k chunks, all of seeds 0, 2 and 4, add over 5,000 each, 90.8 "
          "% of their steps on average, and hold 66.7 % of all the failures; 5 of them add "
          "10,000",
          "(seed 2 at 390k and 400k, seed 4 at 500k, seed 0 at 590k and 600k; 14 % of all "
          "the failures); seeds 1 and 3 never add more than 2,500 in a chunk",
          "By 100k each seed has 9,158.2 on average (9.2 % of those steps) and by 300k "
          "14,147.4; from 300k to 400k 9,518.4 more, from 400k to 610k 43,977.8 more (20.9 "
          "% of those steps; 34 % of seeds 0, 2 and 4's, 60 % of seed 4's) and from 610k to"
          " 1M 3,184.2 (0.82 %)",
          "evaluated at 947 to 999 in the five evaluations from 60k to 20k before its first"
          " burst chunk, and at 33 to 41 at its lowest within the burst (seed 0 at 580k, "
          "seed 2 at 370k, seed 4 at 490k)",
          "give 69,345.60 ± 43,504.39, 0.979 of the count at 0.7: the limit on the torso's "
          "z_up falls from 0.51 to 0.30",
          "first passes 950 at 120k and 990 at 220k, falls to 616.8 at 380k and swings "
          "between there and 998.1 until 620k, then stays at 941.0 or more (998.84 at its "
          "best, 970k)",
          "seeds 0, 2, 3 and 4 at 998.2 to 999.0, seed 1 at 871.4, whose deterministic "
          "evaluation episodes fail in 143.1 steps an episode on average at 1M (the seed "
          "mean in `summary.json`, 28.62)",
          "seed 1 was at 998.0 to 999.1 with no failing step at every evaluation from 880k "
          "to 990k, the seed mean at 996.7 at 990k, and the last five evaluations' seed "
          "means average 992.2")


def test_session51_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 51 section and Table 2's part-by-part table, and
    docs/results.md's session 51 row, bullet, machines kept and plan: the calls' costs
    (table2/call.log); the block's chunk against session 49's (over the run and in its own
    first chunks), its first row, setup and end against session 50's plan (1,476 s), the 93 s
    over it split three ways; its device time from the start against the plan's, and after a
    start as slow as session 34's."""
    runs = ROOT / "docs/runs"
    d = runs / S51
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost)) == ([619, 583, 481, 2], 115)
    assert (walls, round(cost[0] - walls[0])) == ([545.7, 576.7, 471.6], 73)
    count, wall, setup, end, train = _tqc_block(S51, "seeds-0-4")
    ch = _chunks_at(train)
    med = statistics.median(ch.values())
    assert _chunk_stats(ch) == (11.79, 11.76, 13.17, 99, 120_000, 1.38, 0.25, 1.18)
    assert {s: round(x, 2) for s, x in ch.items() if x > 11.91} == {120_000: 13.17, 570_000: 12.04}
    halves = _chunk_course(ch)[0]
    assert [round(x, 2) for x in halves] == [11.8, 11.79]
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert (round(first, 1), round(lastrow, 1), round(wall, 1), count, round(setup, 1),
            round(end, 1)) == (160.5, 1331.1, 1472.8, 1_569, 96.2, 141.7)
    # against session 50's plan: session 49's chunk and first row, the time outside the rows
    # of session 50's table2 SAAC-MSD at 10k
    first49, chunks49, msd_setup, msd_end = _tqc_block_plan()
    chunk49, outside = statistics.median(chunks49), msd_setup + msd_end
    plan = first49 + 99 * chunk49 + outside
    assert (round(outside, 1), round(plan), count - round(plan)) == (214.7, 1_476, 93)
    own = [ch[s] / c for s, c in zip((20_000, 30_000), chunks49)]
    assert (round(med / chunk49, 3), [round(x, 2) for x in own]) == (1.039, [1.04, 1.04])
    split = [lastrow - first - 99 * chunk49, first - first49, setup + end - outside]
    assert [round(x) for x in split] == [47, 23, 23]  # they sum to count - plan
    assert (round(lastrow - first, 1), round(99 * chunk49, 1)) == (1170.6, 1123.2)
    assert (round(setup - msd_setup, 1), round(end - msd_end, 1)) == (-6.7, 29.9)
    held = sum(cost[:3])
    assert (held, round(held / 60, 2), round(count / 60, 2)) == (1_683, 28.05, 26.15)
    planned = plan + _quick_start()[0] + 10  # session 48's time beyond the runner's count, a
    # third call's 10 s
    assert (round(planned / 60, 1), round(held - planned), held - count, round(planned - plan)) == (
        25.9, 131, 114, 76)
    slow = held - (cost[0] - walls[0]) + SLOW_START
    assert (round(slow, -1), round(slow / 60, 1), round(1_800 - slow, -1)) == (1_780, 29.7, 20)
    bench = _doc("benchmarks.md")
    _says(bench, "| 11.79 s (11.76, 13.17; 99): 1.18 ms per env step | 11.35 s (2 chunks) |",
                 "| 160.5 s | 137.7 s |", "| 96.2 s / 141.7 s | 214.7 s together |",
                 "| 1,331.1 s / 1,472.8 s / 1,569 s | 1,476 s |",
                 "| 1,683 s (28.05 min), after a start and transfers of about 73 s |",
                 "26.15 min, 93 s more than the plan's 1,476 s", "The chunks give 47 s of it "
                 "(their 1,170.6 s from the 10k row to the 1M row against the plan's 1,123.2 s, "
                 "99 of session 49's 11.3458 s; the median 11.79 s is 1.039 times the 11.35 s",
                 "only two took more than 11.91 s, 12.04 s at 570k and 13.17 s at 120k), the first "
                 "row 23 s (160.5 s against 137.7 s) and the time outside the rows 23 s (96.2 + "
                 "141.7 = 237.9 s against 214.7 s: the setup 6.7 s less than table2's SAAC-MSD's "
                 "102.9 s, the end 29.9 s more than its 111.8 s",
                 "(the median 11.80 s to 500k and 11.79 s after)",
                 "this run's own 20k and 30k chunks were already 1.04 times session 49's",
                 "The device counted 619 s for the first call's 546 s of command, so the start and "
                 "the transfers took about 73 s, then 583 s and 481 s for the others' 577 s and "
                 "472 s: 1,683 s from the machine's start, 28.05 min", "That is 131 s over the "
                 "plan's 25.9 min", "38 s beyond its count (114 s against 76 s)",
                 "would take about 1,780 s, 29.7 min, 20 s under a session's 1,800 s, less than "
                 "the 44 to 47 s", "| TQC, seeds 0-4 (session 51) | NVIDIA H200 | 1,569 s | "
                 "1,472.8 s | 1,683 s |")
    assert (round(99 * (med - chunk49)), round(lastrow - first - 99 * chunk49)) == (44, 47)
    text = _doc("results.md")
    _says(text, "| 51 (2026-12-22) | none | 0 | table2's TQC, a block of seeds 0 to 4, to 1M",
                "three calls, 1,683 s); 115 s left |", "619 + 583 + 481 + 2 = 1,685 s",
                "it cost 619 s for its 546 s of command, so the start and the transfers took about "
                "73 s, and packed the run at 220k", "by the runner's count in 1,569 s, and cost "
                "481 s: 1,683 s of device time for the part",
                "session 51's its three, 1,683 s,", "the plan as session 50 had left it",
                "Session 51's block took 1,569 s of the runner's time and 1,683 s (28.1 min) of "
                "device time after a start of about 73 s (its chunk 11.79 s, 1.039 times session "
                "49's", "about 1,780 s after a start as slow as session 34's, 20 s short of a "
                "session's 1,800 s", "so only a session's first try, with the full 30 min, can "
                "send one", "(it took 1,569 s: below)",
                "The first tries of sessions 48 to 51 started")
    assert sum(cost[:3]) + sum(_call_costs(runs / "h200-2026-12-21/chunks-1k/call.log")[0][:4]) == (
        1_683 + 1_746)


def test_session52_calls_replay_its_budget_and_its_row():
    """Session 52 started no machine. Its bullet in docs/results.md lists each call in order:
    the first try ("failed at 01:35 in 181 s"), then "hh:mm (N s, M min)" per failed start
    (after "H100 at" or "H200 at", or unlabelled where the bullet says the tries "went to
    `nvidia-h200`") and "a refusal at hh:mm (H100, told M min)" at 15 s. Replayed from the
    session's 1,800 s, the costs must give the figures the bullet states where its plan steps
    down (1,259 s, a second under 21 min; 14.7 min; 8.7 min; 344 s, 5.7 min), the tries made
    with 21 min or more must be the unlabelled ones, all to `nvidia-h200` ("Which pool
    starts"), and the failed starts must add up per pool to the session's row."""
    text = _doc("results.md")
    bullet = text.split("- Session 52, with 30 min of its own")[1].split(
        " - Session 53, with 30 min of its own")[0]
    calls = []  # (pool as labelled, or None; cost in s; refused)
    for m in re.finditer(r"(?:(H100|H200) at |failed at |\b)\d\d:\d\d (?:in (\d+) s|"
                         r"\((\d+) s, \d+ min\)|\((H100), told \d+ min\))", bullet):
        named, first, cost, refused = m.groups()
        calls.append((refused or named, 15 if refused else int(first or cost), bool(refused)))
    assert len(calls) == 13 and calls[0] == (None, FIRST_FAIL, False), calls
    left = [1_800]
    for _, cost, _ in calls:
        left.append(left[-1] - cost)
    assert left[5] == 1_259 == 21 * 60 - 1 and left[9] == 884 and left[12] == 524
    assert left[-1] == 344 and (round(left[9] / 60, 1), round(left[12] / 60, 1)) == (14.7, 8.7)
    at_21 = [i for i, before in enumerate(left[:-1]) if before >= 21 * 60]
    assert at_21 == [i for i, (pool, _, _) in enumerate(calls) if pool is None] == [0, 1, 2, 3, 4]
    first_five = bullet.split("With that and less")[0]
    assert first_five.count("went to `nvidia-h200`") == 2 and "H100" not in first_five
    _says(bullet, "which left 1,259 s, a second under 21 min", "With 14.7 min and less",
          "with 8.7 min, H200 at 02:47", "which left 344 s, 5.7 min",
          f"1,441 + 15 = 1,456 = 1,800 - {left[-1]}")
    starts = [(pool or "H200", cost) for pool, cost, refused in calls if not refused]
    assert len(starts) == 12
    costs = {pool: sorted(c for p, c in starts if p == pool) for pool in ("H100", "H200")}
    assert costs == {"H100": [90] * 3, "H200": [90] * 5 + [180] * 3 + [181]}
    assert sum(costs["H200"]) == 1_171 and sum(map(sum, costs.values())) == 1_441
    _says(text, "| 52 (2026-12-22) | 12, 01:35-02:47 UTC: 9 H200 (one 181 s, five 90 s, three "
                "180 s), 3 H100 (90 s each); 1,441 s | 1 | nothing (stopped at 5.7 min left) |",
          "The nine H200 failures cost 1,171 of the 1,441 s")


S53 = "h200-2026-12-24/table2-tqc-partial"  # session 53's TQC block of seeds 5-8, to 310k, lost


def test_session53_lost_tqc_block_from_the_committed_logs():
    """docs/results.md's "TQC's seeds 5 to 8, to 310k, lost": session 51's config but for the
    seeds, one H200, packed at 310k (evaluations to 210k) before the machine was taken back;
    17,365.75 ± 15,735.91 failures by 300k (3,971 to 43,301) against seeds 0-4's 14,147.4 ±
    3,634.06 (10,565 to 21,020); seed 8's 25,665 by 100k, more than any of seeds 0-4 had by
    300k, from six chunks of 2,859 to 4,379 between 40k and 100k; the other three within or
    under seeds 0-4's range; the seed-mean evaluation return at 210k; its own report, whose
    row is the 310k row and the 210k evaluation, marked incomplete."""
    d = ROOT / "docs/runs" / S53
    cfg, train, ev = _run(f"{S53}/tqc/seeds-5-8")
    cfg51, train51, ev51 = _run(f"{S51}/tqc/seeds-0-4")
    assert {k: (cfg[k], cfg51[k]) for k in cfg.keys() | cfg51.keys()
            if cfg.get(k) != cfg51.get(k)} == {
        "run_dir": ("/tmp/res/table2/tqc/seeds-5-8", "/tmp/res/table2/tqc/seeds-0-4"),
        "seed": (5, 0), "seeds": (4, 5)}
    assert (max(train), max(ev), min(ev), len(train)) == (310_000, 210_000, 10_000, 31)
    _one_program_on(d, "tqc/seeds-5-8", "NVIDIA H200")
    assert json.loads((d / "protocol.json").read_text())["seed_blocks"] == [[5, 4]]
    assert "the run goes on: make the next call now" in (d / "call1.log").read_text()
    assert "taken back for other work before the call finished" in (d / "call2.log").read_text()
    f, f51 = _fails(train, 300_000), _fails(train51, 300_000)
    assert (_mean_sd(f), min(f), max(f)) == ((17365.75, 15735.91), 3_971, 43_301)
    assert (_mean_sd(f51), min(f51), max(f51)) == ((14147.4, 3634.06), 10_565, 21_020)
    seed8 = [_fails(train, 100_000)[3], f[3]]  # PRNG seed 5 + 3
    grew = [_added(train, s)[3] for s in range(50_000, 100_001, 10_000)]  # 40k-50k to 90k-100k
    assert (seed8, len(grew), min(grew), max(grew)) == ([25_665, 43_301], 6, 2_859, 4_379)
    assert seed8[0] > max(f51) and max(f[:3]) <= max(f51)
    assert sorted(f[:3]) == [3_971, 5_628, 16_563] and min(f51) <= 16_563
    assert [round(float(e[210_000]["return_mean"]), 1) for e in (ev, ev51)] == [918.8, 970.5]
    fails, ret = _mean_sd(_fails(train, 310_000)), _mean_sd(ev[210_000]["return"])
    _says((d / "report.md").read_text(), "**Incomplete:** TQC (310,000 of 1,000,000 steps)",
          f"| TQC | n/a | {fails[0]:,.2f} ± {fails[1]:,.2f} | {ret[0]:,.2f} ± {ret[1]:,.2f} |")
    text = _doc("results.md")
    _says(text, "By 300k its seeds had 17,365.75 ± 15,735.91 failures on average (3,971 to "
                "43,301), where seeds 0 to 4 had 14,147.4 ± 3,634.06 (10,565 to 21,020)",
          "25,665 in its first 100k steps (its six chunks from 40k to 100k add 2,859 to 4,379 "
          "each) and 43,301 by 300k", "The other three, 3,971 to 16,563, are within seeds 0 "
          "to 4's range or under it", "918.8 at 210k, its last evaluation (seeds 0 to 4: "
          "970.5)", "seeds 5 to 8 (session 54, `docs/runs/h200-2026-12-24/table2/`, "
          "after session 53's run of them to 310k was lost with its machine: below)",
          "the block ran again from its start in session 54 (above)",
          "table2's TQC, the next block of 4 seeds (5 to 8), to 310,000 on an H200 that was "
          "then taken back mid-run (2026-12-24, session 53;")


def _clock(hms: str) -> int:
    """An "hh:mm:ss" (or "hh:mm") time of day in seconds."""
    return sum(int(x) * 60 ** (2 - i) for i, x in enumerate(hms.split(":")))


def _stamps(run: pathlib.Path, logs: str) -> tuple[str, str]:
    """When the driver started a part's run (its experiment's call.log) and when the run's
    environment record was written (in ``logs``, e.g. "tqc/seeds-5-8"), both hh:mm:ss."""
    driver = re.search(r"the driver started the run at ([\d:]+)", (run / "call.log").read_text())
    return driver[1], read_jsonl(run / logs / "environment.jsonl")[0]["started"][11:19]


def _machine_costs(exp: str) -> tuple[list[int], list[float]]:
    """``_call_costs`` of docs/runs/<exp>/call.log from the call that started the part's
    machine on: without the failed tries before it (its "# Try N" entries)."""
    log = ROOT / "docs/runs" / exp / "call.log"
    cost, walls = _call_costs(log)
    return cost[len(re.findall(r"^# Try \d+ ", log.read_text(), re.M)):], walls


def _start(exp: str) -> float:
    """The start and the transfers of the machine that docs/runs/<exp>/call.log records: the
    device cost of the call that started it less that call's command (wall_s)."""
    cost, walls = _machine_costs(exp)
    return cost[0] - walls[0]


def _device_beyond_start(exp: str, calls: int = 3) -> float:
    """The device time of a part's first ``calls`` calls on its machine (docs/runs/<exp>/
    call.log) beyond the machine's start (``_start``): what a session needs besides the start
    to run it."""
    return sum(_machine_costs(exp)[0][:calls]) - _start(exp)


def _session_row(k: int, what: str, card: str, span: str, cost: list[int]) -> str:
    """docs/results.md's session-table row for session ``k`` (2026-12-25) whose first try,
    naming nvidia-h200 with the full 30 min, started a ``card`` that ran ``what`` to 1M in three
    calls (call.log's ``cost``: three calls and the give-back) over ``span`` (hh:mm-hh:mm)."""
    return (f"| {k} (2026-12-25) | none | 0 | {what}, to 1M (an {card} to a call naming "
            f"`nvidia-h200`, {span}, started with 30.0 min left; three calls, {sum(cost[:3]):,} "
            f"s); {1_800 - sum(cost)} s left |")


def _part_row(exp: str, part: str, method: str = "tqc", calls: int = 3) -> tuple[int, float, int]:
    """A part's row in docs/benchmarks.md's part-by-part tables (``_parts_total``'s tuple), of
    a part run in ``calls`` calls on one machine (``_tqc_block``): the runner's count,
    summary.json's wall time and the device time of those calls from the machine's start
    (call.log)."""
    count, wall, *_ = _tqc_block(exp, part, method, calls)
    return count, wall, sum(_machine_costs(exp)[0][:calls])


def _bullet_calls(cost: list[int], walls: list[float], count: int, ended: int) -> list[str]:
    """The phrases in which docs/results.md's bullet for a part run in three calls on one
    machine gives them: call.log's costs and wall_s (the start's seconds, the first call's cost
    less its command's), the runner's count, the run's end after the driver's start
    (``ended``), the three calls' device time and the session's sum."""
    return [f"it cost {cost[0]} s for its {walls[0]} s of command, so the start and the "
            f"transfers took about {round(cost[0] - walls[0])} s",
            f"cost {cost[1]} s and {cost[2]} s, and the second of them saw the run end at 1M "
            f"after {count:,} s of the runner's time, about {ended:,} s after the driver "
            "started it", f"{sum(cost[:3]):,} s from the machine's start",
            " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}"]


def _driver_times(run: pathlib.Path, stamp: str, calls: int) -> tuple[list, list, list]:
    """A detached part's first ``calls`` calls as their logs time them: each one's driver wait
    (callN.log's "call wall time"), the gap from each driver's end to the next one's start
    (call.log's "its driver began at") and each driver's start in seconds after the first's
    (``stamp``, ``_stamps``'s)."""
    began = re.findall(r"its driver began at ([\d:]+)", (run / "call.log").read_text())
    starts = [_clock(x) for x in [stamp] + began[:calls - 1]]
    drivers = [int(re.search(r"call wall time: (\d+) s", (run / f"call{i}.log").read_text())[1])
               for i in range(1, calls + 1)]
    gaps = [b - a - w for a, w, b in zip(starts, drivers, starts[1:])]
    return drivers, gaps, [s - starts[0] for s in starts]


def test_session53_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 53 section and docs/results.md's session 53 row, bullet
    and plan: the calls' costs (call.log: 720 + 69 on the machine, six failed tries, 201 s
    left), the start of about 172 s; the bullet's tries (pool, answer, cost; the budget
    before them; how long after the windows that held the H100 pool its tries went) against
    call.log; the 4-seed block's chunk against session 51's 5-seed one over the same 30
    chunks (0.872), its first and 310k rows, the driver-to-record stamps; the block
    projected with session 51's time outside the rows and beyond the runner's count (1,387
    s; 25.0 min) and after this start (26.7 min, 3.3 min to spare; 19 s for a second try
    after a 181-s failure, about 110 s after a 90-s one)."""
    d = ROOT / "docs/runs" / S53
    log = (d / "call.log").read_text()
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost)) == ([720, 69, 90, 180, 90, 180, 90, 180], 201)
    start = cost[0] - walls[0]
    assert (walls, round(start)) == ([547.7], 172)
    train, train51 = _run(f"{S53}/tqc/seeds-5-8")[1], _run(f"{S51}/tqc/seeds-0-4")[1]
    ch = _chunks_at(train)
    med = statistics.median(ch.values())
    assert _chunk_stats(ch) == (10.27, 10.23, 11.63, 30, 120_000, 1.35, 0.03, 1.03)
    ch51 = _chunks_at(train51)
    same = statistics.median(ch51[s] for s in ch)
    assert (round(same, 2), round(med / same, 3), max(ch51, key=ch51.get)) == (
        11.78, 0.872, 120_000)
    rows = [(_time_s(t, 10_000), _time_s(t, 310_000)) for t in (train, train51)]
    assert [tuple(round(x, 1) for x in r) for r in rows] == [(132.6, 442.1), (160.5, 515.3)]
    d51 = ROOT / "docs/runs" / S51
    stamps = [_stamps(d, "tqc/seeds-5-8"), _stamps(d51, "tqc/seeds-0-4")]
    waits = [_clock(b) - _clock(a) for a, b in stamps]
    assert waits == [91, 116]
    # the projection: session 51's time outside the rows and its device time beyond the
    # runner's count (and its start), with this block's first row and chunk
    cost51 = _call_costs(d51 / "call.log")[0]
    count51, _, setup51, end51, _ = _tqc_block(S51, "seeds-0-4")
    outside = setup51 + end51
    runner = _time_s(train, 10_000) + 99 * med + outside
    quick = runner + sum(cost51[:3]) - count51
    slow = quick - _start(S51) + start
    assert (round(outside, 1), round(runner), round(runner / 60, 1), round(quick),
            round(quick / 60, 1)) == (237.9, 1_387, 23.1, 1_501, 25.0)
    second = [1_800 - FIRST_FAIL, 1_800 - 90]
    assert (round(slow), round(slow / 60, 1), round((1_800 - slow) / 60, 1),
            [round(s - slow) for s in second],
            round(second[0] / 60, 1), second[1] / 60) == (1_600, 26.7, 3.3, [19, 110], 27.0, 28.5)
    bench = _doc("benchmarks.md")
    _says(bench, "| 10.27 s (10.23, 11.63; 30): 1.03 ms per env step | 11.78 s over the same "
                 "30 chunks (11.79 s over 99) |", "| 132.6 s | 160.5 s |",
          "| {} s ({} to {}) | {} s ({} to {}) |".format(
              waits[0], *stamps[0], waits[1], *stamps[1]),
          "| 442.1 s | 515.3 s |", "0.872 times the 5-seed block's over the same chunks",
          "132.6 + 99 x 10.27 + 237.9 = 1,387 s of the runner's time, 23.1 min",
          "1,501 s, 25.0 min", "about 1,600 s, 26.7 min", "3.3 min to spare after a slow one",
          "the call cost 720 s for its 547.7 s of command",
          "720 s of device time for the first call, 69 s for the second")
    text = _doc("results.md")
    _says(text, "| 53 (2026-12-24) | 6, 18:45-19:18 UTC: 3 H100 (90 s each), 3 H200 (180 s "
                "each); 810 s | 0 | table2's TQC, a block of seeds 5 to 8, to 310k",
          "one call of 720 s, then a second that the device took back after 69 s of device "
          "time", "201 s left |", "it cost 720 s for its 547.7 s of command, so the start and "
          "the transfers took about 172 s", "The three H200 failures cost 540 of the 810 s",
          "(its chunk 10.27 s on an H200, 0.872 times the 5-seed block's over the same 30 "
          "chunks), is projected at about 1,387 s of the runner's time, 25.0 min",
          "26.7 min after one as slow as session 53's (about 172 s)",
          "with 3.3 min to spare even after a slow start, and a second try with 28.5 min "
          "(after a first that failed in 90 s) with about 110 s; one with 27.0 min (after a "
          "first that failed in 180 or 181 s) would have 19 s",
          "so was session 53's with 6.35 min left (381 s), leaving 201 s")
    # the bullet's failed tries, in order, against call.log: the pool each named, the
    # answer's time, the cost, the budget each was sent with, the waits after the windows
    bullet = text.split("- Session 53, with 30 min of its own")[1].split(
        " - Session 54, with 30 min of its own")[0]
    tries = re.findall(r"(H100|H200) at (?:once, at )?(\d\d:\d\d) \((\d+) s", bullet)
    pools = [p.upper() for p in re.findall(r"# Call [3-8], nvidia-(h100|h200)", log)]
    answered = re.findall(r"(?:failed|answered) at (\d\d:\d\d)", log)
    assert [(p, int(c)) for p, _, c in tries] == list(zip(pools, cost[2:]))
    assert [a for _, a, _ in tries] == answered and len(tries) == 6
    left = [1_800 - sum(cost[:i]) for i in range(2, len(cost) + 1)]
    assert left == [1_011, 921, 741, 651, 471, 381, 201]
    _says(bullet, f"With {left[0]:,} s ({left[0] / 60:.1f} min) left, table2's SAC alone",
          f"With {left[2]} s and less", f"with {left[4]} s, the same cut",
          f"with {left[5]} s, more than the 344 s", f"which left {left[6]} s",
          f"The three H200 failures cost {sum(cost[3::2])} of the {sum(cost[2:])} s",
          f"720 + 69 + {sum(cost[2:])} = {1_800 - left[6]:,} = 1,800 - {left[6]}")
    assert f"with {left[5] / 60:.2f} min left ({left[5]} s), leaving {left[6]} s" in text
    windows = re.findall(r"failed at (\d\d:\d\d:\d\d), told (\d+) min", log)
    sent = re.findall(r"nvidia-h100-x1 \(sent (\d\d:\d\d:\d\d)\)", log)
    after = [(_clock(s) - _clock(w) - 60 * int(m)) / 60 for s, (w, m) in zip(sent, windows[::2])]
    assert (windows[::2], [round(x, 1) for x in after]) == (
        [("18:48:11", "9"), ("19:02:58", "9")], [1.1, 1.2])  # the H200 windows before them
    _says(bullet, "The two H100 tries after a named window went 1.1 and 1.2 min after the ends "
                  "of the H200 windows that held their pool (sent at {} and {})".format(*sent))


S54 = "h200-2026-12-24/table2"  # session 54's TQC block of seeds 5-8, to 1M, on an H200


def test_session54_tqc_row_and_its_blocks_from_the_committed_logs():
    """docs/results.md's Table 2 TQC row, 9 seeds (session 51's block of seeds 0-4 joined
    with session 54's of seeds 5-8), and its paragraphs "TQC's 9 seeds, to 1M" and "TQC's
    seeds 5 to 8, to 1M": the blocks' configs (session 53's lost run's exactly, session 51's
    but for the seeds); 83,418.78 ± 51,035.12 failures at c = 0.7 (8,913 to 144,547; 10.1x
    the paper's, +107.6σ; 8.3 % of the steps; a t-interval of 41,810 to 125,027), the two
    blocks within their spread (Welch's t 0.74), c = 1's 0.980; the burst chunks (59 in six
    seeds, 72.3 % of the failures; seeds 5-8's 33, 9 of them full, seed 6's at most 400) and
    the evaluations around them; the counts by 300k, 610k, from 700k; the evaluation
    return's course and final values; session 53's lost run another draw, not a repeat; the
    joined report's row and the block's own."""
    d, d51 = ROOT / "docs/runs" / S54, ROOT / "docs/runs" / S51
    cfg, train, ev = _run(f"{S54}/tqc/seeds-5-8")
    cfg51, train51, ev51 = _run(f"{S51}/tqc/seeds-0-4")
    cfg53, train53, ev53 = _run(f"{S53}/tqc/seeds-5-8")
    assert cfg == cfg53
    assert _differs(cfg, cfg51) == {"run_dir", "seed", "seeds"}
    assert (cfg["seed"], cfg["seeds"], max(train), max(ev), len(train)) == (
        5, 4, 1_000_000, 1_000_000, 100)
    _one_program_on(d, "tqc/seeds-5-8", "NVIDIA H200")
    assert json.loads((d / "protocol.json").read_text())["seed_blocks"] == [[5, 4]]
    assert json.loads((d51 / "joined.json").read_text())["joined"][0] == (
        "../../h200-2026-12-24/table2")
    # the 9 seeds at c = 0.7, against the paper
    f54, f51 = _fails(train, 1_000_000), _fails(train51, 1_000_000)
    f = f51 + f54  # PRNG seeds 0 to 8
    assert (_mean_sd(f), min(f), max(f), f.index(min(f))) == (
        (83418.78, 51035.12), 8_913, 144_547, 6)
    assert float(train[1_000_000]["violations/upright_constraint"]) == statistics.mean(f54)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "tqc", f)
    mean = statistics.mean(f)
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1)) == (
        10.1, 1.07, 107.6, 8.3)
    assert (round(lo), round(hi)) == (41_810, 125_027)
    assert (_mean_sd(f54), _mean_sd(f51), round(_welch(f51, f54), 2)) == (
        (99157.5, 54313.78), (70827.8, 44402.28), 0.74)
    assert round(100 * (mean / statistics.mean(f51) - 1)) == 18
    c1 = _fails_at_c1(train51, 1_000_000) + _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((81737.56, 50232.94), 0.98)
    assert [round(sum(_fails_at_c1(t, 1_000_000)) / sum(_fails(t, 1_000_000)), 3)
            for t in (train51, train)] == [0.979, 0.981]
    # the burst chunks: over 5,000 failures in a 10k chunk, by seed (0 to 8)
    chunks = [{s: _added(t, s) for s in t if s > 10_000} for t in (train51, train)]
    assert _fails(train, 10_000) == [0] * 4 and _fails(train51, 10_000) == [0] * 5
    burst = {(s, i + 5 * b): x for b, ch in enumerate(chunks) for s, v in ch.items()
             for i, x in enumerate(v) if x > 5_000}
    per_seed = _per_seed(burst, 9)
    assert (len(burst), per_seed) == (59, [5, 0, 8, 0, 13, 14, 0, 6, 13])
    assert round(100 * sum(burst.values()) / sum(f), 1) == 72.3
    top = lambda b, i: max(v[i] for v in chunks[b].values())
    assert [top(0, 1), top(0, 3), top(1, 1)] == [1_000, 2_500, 400]
    mine = {k: x for k, x in burst.items() if k[1] >= 5}
    assert (len(mine), round(100 * sum(mine.values()) / sum(f54), 1)) == (33, 77.3)
    assert sorted((i, s) for (s, i), x in mine.items() if x == 10_000) == [
        (5, 490_000), (5, 500_000), (7, 500_000)] + [(8, s) for s in range(630_000, 680_001,
                                                                            10_000)]
    ret = lambda s, i: float(ev[s]["return"][i - 5])
    first = {i: min(s for s, j in mine if j == i) for i in (5, 7, 8)}
    assert first == {5: 470_000, 7: 460_000, 8: 580_000}
    before = {i: [ret(s, i) for s in range(first[i] - 60_000, first[i] - 10_000, 10_000)]
              for i in first}
    assert [round(x) for x in (min(before[7] + before[8]), max(before[7] + before[8]),
                               min(before[5]), max(before[5]))] == [996, 999, 748, 999]
    lows = {i: min((ret(s, i), s) for s, j in mine if j == i) for i in first}
    assert {i: (round(x), s) for i, (x, s) in lows.items()} == {
        5: (22, 500_000), 7: (28, 470_000), 8: (47, 580_000)}
    by = lambda t, s: statistics.mean(_fails(t, s))
    assert (_mean_sd(_fails(train, 300_000)), round(by(train51, 300_000), 1),
            by(train, 610_000), round(by(train51, 610_000), 1),
            by(train, 1_000_000) - by(train, 700_000)) == (
        (11162.25, 6176.14), 14147.4, 75679.75, 67643.6, 830.25)
    # the evaluation return
    m = {s: float(ev[s]["return_mean"]) for s in ev}
    assert [_first_at(_returns(ev), x) for x in (950, 990)] == [100_000, 200_000]
    low = min((m[s], s) for s in m if s >= 200_000)
    late = min((m[s], s) for s in m if s >= 700_000)
    assert [(round(x, 1), s) for x, s in (low, late)] == [(516.5, 470_000), (878.5, 960_000)]
    assert (round(ret(960_000, 6), 1), [i for i in range(5, 9) if ret(960_000, i) < 900]) == (
        517.3, [6])
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1)) == (
        (998.87, 0.19), 998.7, 999.1)
    summary = json.loads((d / "tqc/seeds-5-8/summary.json").read_text())["final_eval"]
    assert summary["failures"] == [0.0] * 4
    joined = _returns(ev51)
    joined = {s: joined[s] + ev[s]["return"] for s in joined}
    final9 = joined[1_000_000]
    assert (_mean_sd(final9), [_first_at(joined, x) for x in (950, 990)],
            round(statistics.mean(statistics.mean(joined[s]) for s in sorted(joined)[-5:]), 1)
            ) == ((984.6, 40.03), [160_000, 220_000], 984.4)
    # session 53's lost run: the same config, another draw
    assert _fails(train53, 10_000) == _fails(train, 10_000) == [0] * 4
    losses = ("actor_loss", "alpha", "alpha_loss", "critic_loss", "entropy", "q_data", "q_pi")
    rel = [abs(train[10_000][k] / train53[10_000][k] - 1) for k in losses]
    assert min(rel) > 0 and round(100 * max(rel), 1) == 0.1
    assert ev53[10_000]["return"] != ev[10_000]["return"]
    at300, range51 = _fails(train, 300_000), _fails(train51, 300_000)
    assert at300[3] == 18_049 and min(range51) <= at300[3] <= max(range51)
    # the reports: the joined 9-seed table and the block's own
    rep9 = (d51 / "report.md").read_text()
    _says(rep9, "| TQC | ×0.44 (T=160,000) | 83,418.78 ± 51,035.12 | 984.60 ± 40.03 | +107.6σ "
                "**> 2σ** |",  # its efficiency since session 62's SAC joined
          "| TQC | 81,737.56 ± 50,232.94 |",
          "TQC seeds 5..8 (`../../h200-2026-12-24/table2/tqc/seeds-5-8/`)")
    assert "**Incomplete:**" not in rep9
    _says((d / "report.md").read_text(),
          "| TQC | n/a | 99,157.50 ± 54,313.78 | 998.87 ± 0.19 | +130.2σ **> 2σ** |")
    text = _doc("results.md")
    _says(text,
          "| TQC | ×0.97 | ×0.44 (T = 160k) | 8297.63 ± 697.88 | 83,418.78 ± 51,035.12 | "
          "984.60 ± 40.03 |",
          "TQC's 9 seeds, its blocks from sessions 51 and 54",
          "At c = 0.7 it has 83,418.78 ± 51,035.12 training failures per seed, 10.1 times the "
          "paper's 8,297.63 ± 697.88 (the report flags the row at +107.6σ, in the paper's σ): "
          "8.3 % of the training steps",
          "its seeds 8,913 to 144,547, so the lowest, seed 6, is 1.07 times the paper's mean, "
          "and a 95 % t-interval of 41,810 to 125,027 per seed",
          "seeds 5 to 8 have 99,157.50 ± 54,313.78 (their own report's row), seeds 0 to 4 "
          "70,827.80 ± 44,402.28 (Welch's t 0.74)",
          "give 81,737.56 ± 50,232.94, 0.980 of the count at 0.7 (0.979 and 0.981 in the two "
          "blocks)",
          "59 of the seeds' 10k chunks, 26 of seeds 0 to 4 and 33 of seeds 5 to 8, add over "
          "5,000 failures each and hold 72.3 % of all the failures, all of them in six seeds "
          "(0, 2, 4, 5, 7 and 8); the other three, 1, 3 and 6, never add more than 2,500",
          "The final return is 984.60 ± 40.03, the seed mean first passing 950 at 160k and 990 "
          "at 220k; the last five evaluations' seed means average 984.4",
          "and seeds 5 to 8 moved it up by 18 % (above)",
          "33 of their 10k chunks add over 5,000 each (14 of seed 5, 6 of seed 7 and 13 of seed "
          "8) and hold 77.3 % of their failures; 9 add 10,000",
          "(seed 5 at 490k and 500k, seed 7 at 500k, seed 8 in six chunks in a row from 630k to "
          "680k); seed 6 never adds more than 400 in a chunk and ends at 8,913",
          "Seeds 7 and 8 evaluated at 996 to 999 in the five evaluations from 60k to 20k before "
          "their first burst chunk (470k for seed 5, 460k for seed 7, 580k for seed 8) and seed "
          "5 at 748 to 999; within the bursts each fell to 22 to 47 (seed 5 at 500k, seed 7 at "
          "470k, seed 8 at 580k)",
          "By 300k the four had 11,162.25 ± 6,176.14 on average (seeds 0 to 4: 14,147.4), by "
          "610k 75,679.75 (67,643.6), and from 700k to 1M only 830.25 more",
          "first passes 950 at 100k and 990 at 200k, falls to 516.5 at 470k in the bursts, and "
          "from 700k on stays at 878.5 or more (its lowest at 960k, where seed 6 evaluated at "
          "517.3); the final return is 998.87 ± 0.19, every seed at 998.7 to 999.1",
          "the two agree at 10k in their failures (none) but not in their evaluations (their "
          "losses there differ, by at most 0.1 %), and by 300k it had 11,162.25 ± 6,176.14, its "
          "seed 8 18,049, within seeds 0 to 4's range")


def test_session54_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 54 section and Table 2's part-by-part table, and
    docs/results.md's session 54 row, bullet, machines kept and plan: the calls' costs
    (table2/call.log: 632 + 582 + 293 + 265 + 5, 23 s left; a start of about 85 s); the
    block's chunk against session 51's and session 53's (0.865, 0.993), its first row,
    setup and end against session 53's plan (1,387 s; 5 s under it, split three ways); its
    device time (1,507 s) and after a start as slow as session 53's; table2's SAAC-MSD to 30k
    (its chunks against session 50's 1k rows, its first row within 225.5 s of the process);
    the plan's 5-seed TQC-CVaR block against session 51's block (up to about a 190 s start)."""
    d = ROOT / "docs/runs" / S54
    log = (d / "call.log").read_text()
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost)) == ([632, 582, 293, 265, 5], 23)
    start = cost[0] - walls[0]
    assert (walls, round(start)) == ([546.7, 576.4, 286.2, 255.3], 85)
    count, wall, setup, end, train = _tqc_block(S54, "seeds-5-8")
    count51, wall51, setup51, end51, train51 = _tqc_block(S51, "seeds-0-4")
    train53 = _run(f"{S53}/tqc/seeds-5-8")[1]
    ch, ch51, ch53 = _chunks_at(train), _chunks_at(train51), _chunks_at(train53)
    med, med53 = statistics.median(ch.values()), statistics.median(ch53.values())
    assert _chunk_stats(ch) == (10.2, 10.15, 11.39, 99, 120_000, 1.19, 0.17, 1.02)
    halves = _chunk_course(ch)[0]
    assert [round(x, 2) for x in halves] == [10.2, 10.21]
    same = statistics.median(ch[s] for s in ch53)
    assert (round(med / statistics.median(ch51.values()), 3), round(same, 2),
            round(same / med53, 3)) == (0.865, 10.2, 0.993)
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert (round(first, 1), round(lastrow, 1), round(wall, 1), count, round(setup, 1),
            round(end, 1)) == (171.3, 1184.2, 1281.2, 1_382, 100.8, 97.0)
    # against session 53's plan: its first row and chunk, session 51's time outside the rows
    outside = setup51 + end51
    first53 = _time_s(train53, 10_000)
    plan = first53 + 99 * med53 + outside
    assert (round(plan), count - round(plan)) == (1_387, -5)
    split = [first - first53, lastrow - first - 99 * med53, setup + end - outside]
    assert [round(x, 1) for x in split] == [38.7, -4.0, -40.2]  # they sum to count - plan
    assert (round(lastrow - first, 1), round(99 * med53, 1), round(setup - setup51, 1),
            round(end - end51, 1), round(setup + end, 1)) == (1012.9, 1016.9, 4.6, -44.7, 197.8)
    held = sum(cost[:3])
    start53 = _start(S53)  # session 53's start, about 172 s (its test)
    slow = held - start + start53
    assert (held, round(held / 60, 1), held - count, round(count / 60, 1), round(slow),
            round(slow / 60, 1)) == (1_507, 25.1, 125, 23.0, 1_594, 26.6)
    stamp, started = _stamps(d, "tqc/seeds-5-8")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("20:06:53", "20:08:53", 120)
    # table2's SAAC-MSD to 30k, rows every 10k, cut at 240 s; session 50's rows every 1k
    c = ROOT / "docs/runs/h200-2026-12-24/chunks"
    msd = _csv_rows(c / "table2-saac-msd-saac-msd.csv")
    msd50 = _csv_rows(ROOT / "docs/runs/h200-2026-12-21/chunks-1k/table2-saac-msd-saac-msd.csv")
    cut = int(re.search(r"cut off by RUN_TIMEOUT \((\d+) s\)",
                        (c / "chunks-table2-saac-msd.log").read_text())[1])
    assert (cut, sorted(msd), (c / "card.txt").read_text().strip()) == (
        240, [10_000, 20_000, 30_000], "NVIDIA H200")
    two = _chunk_times(msd)
    rows50 = _chunk_times(msd50, lambda s: s >= 6_000, 1_000)
    assert ([round(x, 2) for x in two], round(statistics.mean(two), 2),
            round(10 * statistics.median(rows50), 2)) == ([7.23, 7.28], 7.25, 7.25)
    row10, row30 = _time_s(msd, 10_000), _time_s(msd, 30_000)
    assert (round(row10, 1), round(row10 - _time_s(msd50, 10_000), 1), round(cut - row30, 1),
            round(cut - row30 + row10, 1)) == (120.3, 2.0, 105.2, 225.5)
    # the 5-seed TQC-CVaR block, planned as session 51's TQC block
    beyond = _device_beyond_start(S51)
    assert (round(beyond, -1), round(1_800 - beyond, -1), round(1_800 - beyond - start53, -1)) == (
        1_610, 190, 20)
    bench = _doc("benchmarks.md")
    _says(bench, "| 10.20 s (10.15, 11.39; 99): 1.02 ms per env step | 10.27 s (30 chunks, "
                 "session 53) |", "| 171.3 s | 132.6 s |",
          "| 100.8 s / 97.0 s | 237.9 s together (session 51's) |",
          "| 1,184.2 s / 1,281.2 s / 1,382 s | 1,387 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | |",
          "| 1,507 s (25.1 min), after a start and transfers of about 85 s | 25.0 min (a quick "
          "start), 26.7 min (a slow one) |",
          "23.0 min, 5 s under the plan's 1,387 s", "the first row came 38.7 s later than "
          "session 53's on the same config (171.3 s against 132.6 s; session 51's 160.5 s), "
          "the chunks gave back 4.0 s (1,012.9 s from the 10k row to the 1M row against the "
          "plan's 99 x 10.272 = 1,016.9 s) and the time outside the rows 40.2 s (197.8 s against "
          "session 51's 237.9 s: the setup 4.6 s more than its 96.2 s, the end 44.7 s less than "
          "its 141.7 s)", "The median chunk is 0.865 times session 51's 5-seed block's (11.79 s "
          "over 99) and 0.993 times session 53's over the same 30 chunks (10.20 s against 10.27 "
          "s)", "the slowest chunk was the one that ends at 120k (11.39 s)",
          "(the median 10.20 s to 500k, 10.21 s after)",
          "The device counted 632 s for the first call's 546.7 s of command, so the start and "
          "the transfers took about 85 s, then 582 s and 293 s for the others' 576.4 s and 286.2 "
          "s: 1,507 s from the machine's start, 25.1 min, 125 s beyond the runner's count",
          "the same 1,382 s would take about 1,594 s, 26.6 min",
          "its rows came at 120.3 s (10k), 127.5 s and 134.8 s of the trainer's clock, two "
          "chunks of 7.23 and 7.28 s, which are session 50's 10 rows of 1k (7.25 s, above)",
          "Its first row came 2.0 s after session 50's 10k row (118.3 s)",
          "the trainer's clock started at most 105.2 s into the process (session 50's setup: "
          "102.9 s) and the first row came at most 225.5 s into it, no later than session 50's "
          "rows put it (221 to 231 s)",
          "| TQC, seeds 5-8 (session 54) | NVIDIA H200 | 1,382 s | 1,281.2 s | 1,507 s |")
    text = _doc("results.md")
    _says(text, "| 54 (2026-12-24) | none | 0 | table2's TQC, a block of seeds 5 to 8, to 1M (an "
                "H200 to a call naming `nvidia-h200`, 20:06-20:30, started with 30.0 min left; "
                f"three calls, {held:,} s), then table2's SAAC-MSD chunk times to 30k (one call, "
                f"{cost[3]} s); {1_800 - sum(cost)} s left |",
          f"session 54's its four, {sum(cost[:4]):,} s",
          f"it cost {cost[0]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s", f"cost {cost[1]} s and {cost[2]} s, and the second saw "
          f"the run end at 1M after {count:,} s of the runner's time",
          f"{held:,} s from the machine's start", "`RUN_TIMEOUT` cut from 400 to 240 s to fit",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "at 20:05:24 with 1,800 s left",
          "Session 54's 4-seed block of TQC took 1,382 s of the runner's time, 5 s under that "
          "projection (its chunk 10.20 s), and 1,507 s (25.1 min) of device time after a start "
          "of about 85 s",
          "no later than 226 s after the process's start")
    assert "sent 20:05:24" in log and round(1_800 - beyond - start53) == 18


S55 = "h200-2026-12-24/table2-saac-msd"  # session 55's SAAC-MSD alone, to 1M, on an H200


def test_session55_saac_msd_row_and_its_course_from_the_committed_logs():
    """docs/results.md's Table 2 SAAC-MSD row and its paragraph "SAAC-MSD's 9 seeds, to 1M":
    the config (table1's SAAC-MSD's but for the task, the saved states and the run dir);
    116,087.11 ± 29,801.13 failures at c = 0.7 (81,760 to 172,502; 25.1x the paper's,
    +169.6σ; 11.6 % of the steps; a t-interval of 91,790 to 140,384), c = 1's 0.978; against
    TQC's 9 seeds (1.39 times, Welch's t 1.56, the paper's 0.56); the burst chunks (83, in
    every seed, where three of TQC's have none; 18 full); the counts by 100k, 300k, 610k and
    after; beta's course (and the walker's, shorter) and the failures after 200k; the
    evaluation return's course and final values; the joined report (both rows) and the
    part's own."""
    d = ROOT / "docs/runs" / S55
    cfg, train, ev = _run(f"{S55}/saac-msd")
    cfg1 = _run("h200-2026-12-20/table1-saac-msd/saac-msd")[0]
    assert _differs(cfg, cfg1) == {"run_dir", "task", "eval_obs_steps"}
    assert (cfg["task"], cfg["eval_obs_steps"], cfg["beta_rule"], cfg["num_envs"], cfg["seeds"],
            max(train), max(ev), len(train)) == (
        "quadruped_upright_walk", [], "paper", 100, 9, 1_000_000, 1_000_000, 100)
    _one_program_on(d, "saac-msd", "NVIDIA H200")
    # the 9 seeds at c = 0.7, against the paper
    f = _fails(train, 1_000_000)
    assert (_mean_sd(f), min(f), max(f), f.index(min(f))) == (
        (116087.11, 29801.13), 81_760, 172_502, 1)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "saac-msd", f)
    mean = statistics.mean(f)
    assert (round(ratio, 1), round(lowest, 1), round(sigmas, 1), round(pct, 1)) == (
        25.1, 17.6, 169.6, 11.6)
    assert (round(lo), round(hi)) == (91_790, 140_384)
    _, paper, _ = PROTOCOLS["table2"].paper_rows()["saac-msd"]
    assert float(train[1_000_000]["violations/upright_constraint"]) == mean
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((113525.22, 29349.13), 0.978)
    # against TQC's 9 seeds (sessions 51 and 54)
    tqc_train = [_run(f"{S51}/tqc/seeds-0-4")[1], _run(f"{S54}/tqc/seeds-5-8")[1]]
    tqc_at = lambda s: [x for t in tqc_train for x in _fails(t, s)]
    tqc = tqc_at(1_000_000)
    _, paper_tqc, _ = PROTOCOLS["table2"].paper_rows()["tqc"]
    assert (round(mean / statistics.mean(tqc), 2), round(_welch(tqc, f), 2), _interval(f, tqc),
            round(paper / paper_tqc, 3)) == (1.39, 1.56, (-12_512, 77_849), 0.558)
    assert (round(paper / paper_tqc * statistics.mean(tqc)), min(f) > paper / paper_tqc *
            statistics.mean(tqc), round(statistics.mean(tqc_at(100_000)), 2)) == (
        46_575, True, 8274.56)
    # the burst chunks: over 5,000 failures in a 10k chunk
    assert _fails(train, 10_000) == [0] * 9
    burst = _bursts(train)
    per_seed = _per_seed(burst, 9)
    assert (len(burst), min(per_seed), max(per_seed)) == (83, 5, 14)
    tqc_bursts = [n for t in tqc_train for n in _per_seed(_bursts(t), len(_fails(t, 10_000)))]
    assert tqc_bursts.count(0) == 3
    assert round(100 * sum(burst.values()) / sum(f), 1) == 69.7
    full = sorted((i, s) for (s, i), x in burst.items() if x == 10_000)
    runs = lambda i, a, b: [(i, s) for s in range(a, b + 1, 10_000)]
    assert full == (runs(2, 750_000, 760_000) + runs(5, 180_000, 200_000)
                    + runs(6, 440_000, 500_000) + runs(7, 240_000, 290_000))
    by = lambda s: statistics.mean(_fails(train, s))
    assert (by(100_000), round(by(300_000), 2), round(by(610_000), 2),
            round(by(1_000_000) - by(610_000), 2), round(by(800_000) - by(700_000), 2)) == (
        12_024, 38499.11, 103656.89, 12430.22, 10028.67)
    # the repulsion: beta's course, and the failures after it
    beta = {s: train[s]["beta"] for s in train}
    assert (f"{beta[100_000]:.1e}", max(s for s in beta if beta[s] > 1e-4), f"{beta[200_000]:.1e}",
            f"{beta[300_000]:.1e}", beta[1_000_000]) == ("5.3e-04", 160_000, "3.1e-07", "4.4e-12",
                                                         0.0)
    assert all(beta[s] > 1e-4 for s in beta if s <= 160_000)
    assert round(100 * (1 - by(200_000) / mean), 1) == 82.3
    walker = _run("h200-2026-12-20/table1-saac-msd/saac-msd")[1]
    assert f"{walker[50_000]['beta']:.0e}" == "2e-06"
    # the evaluation return
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert [_first_at(returns, x) for x in (950, 990)] == [80_000, 130_000]
    low = min((m[s], s) for s in m if s > _first_at(returns, 990))
    late = min((m[s], s) for s in m if s >= 600_000)
    assert [(round(x, 1), s) for x, s in (low, late)] == [(670.4, 210_000), (894.3, 690_000)]
    assert [round(ev[210_000]["return"][i]) for i in (5, 7)] == [155, 44]
    assert (max(s for s, i in burst if i == 5 and s <= 210_000),
            min(s for s, i in burst if i == 7)) == (200_000, 220_000)
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        (997.73, 0.89), 995.8, 998.9, 997.7)
    summary = json.loads((d / "saac-msd/summary.json").read_text())["final_eval"]
    assert summary["failures"] == [0.0] * 9
    # the reports: the joined table, now with two rows, and the part's own
    d51 = ROOT / "docs/runs" / S51
    assert json.loads((d51 / "joined.json").read_text())["joined"][:2] == [
        "../../h200-2026-12-24/table2", "../../h200-2026-12-24/table2-saac-msd"]
    row = "| SAAC-MSD | n/a | 116,087.11 ± 29,801.13 | 997.73 ± 0.89 | +169.6σ **> 2σ** |"
    rep = (d51 / "report.md").read_text()  # with session 62's SAC joined: efficiencies
    _says(rep, row.replace("n/a", "×0.88 (T=80,000)"),
          "| TQC | ×0.44 (T=160,000) | 83,418.78 ± 51,035.12 | 984.60 ± 40.03 | +107.6σ **> 2σ** |",
          "| SAAC-MSD | 113,525.22 ± 29,349.13 |", "SAAC-MSD (`../../h200-2026-12-24/"
          "table2-saac-msd/saac-msd/`)")
    _says((d / "report.md").read_text(), row)
    text = _doc("results.md")
    _says(text,
          "| SAAC-MSD | ×1.19 | ×0.88 (T = 80k) | 4632.80 ± 657.35 | 116,087.11 ± 29,801.13 | "
          "997.73 ± 0.89 |",
          "--join docs/runs/h200-2026-12-24/table2 --join "
          "docs/runs/h200-2026-12-24/table2-saac-msd",
          "At c = 0.7 it has 116,087.11 ± 29,801.13 training failures per seed, 25.1 times the "
          "paper's 4,632.80 ± 657.35 (the report flags the row at +169.6σ, in the paper's σ): "
          "11.6 % of the training steps",
          "its seeds 81,760 to 172,502, so the lowest, seed 1, is 17.6 times the paper's mean, "
          "and a 95 % t-interval of 91,790 to 140,384 per seed",
          "give 113,525.22 ± 29,349.13, 0.978 of the count at 0.7",
          "1.39 times TQC's 83,418.78, but within noise (Welch's t 1.56; the 95 % interval on "
          "the difference is -12,512 to +77,849), where the paper has SAAC-MSD's at 0.56 of "
          "TQC's (4,632.80 against 8,297.63): that order is not reproduced, since every one of our "
          "SAAC-MSD seeds has more than 0.558 times TQC's mean (46,575)",
          "all of them upright-constraint violations", "Unlike TQC's, every seed fails in "
          "bursts", "The repulsion acts longer here than on the walker (Table 1: beta about "
          "2e-6 at 50k)",
          "83 of the seeds' 10k chunks, 5 to 14 in each seed, add over 5,000 failures each and "
          "hold 69.7 % of all the failures; 18 add 10,000",
          "(seed 5 from 180k to 200k, seed 7 from 240k to 290k, seed 6 from 440k to 500k, seed "
          "2 at 750k and 760k)",
          "By 100k each seed has 12,024 on average (TQC's 9 seeds: 8,274.56), by 300k "
          "38,499.11, by 610k 103,656.89, and from 610k to 1M 12,430.22 more, 10,028.67 of them "
          "from 700k to 800k",
          "beta is 5.3e-4 at 100k and above 1e-4 at every row to 160k, then 3.1e-7 at 200k, "
          "4.4e-12 at 300k and 0.0 in float32 at 1M, and 82.3 % of the failures come after 200k",
          "first passes 950 at 80k and 990 at 130k (TQC's 9 seeds: 160k and 220k), falls to "
          "670.4 at 210k (seed 5 at 155 just after its burst, seed 7 at 44 as its burst "
          "begins), and from 600k on stays at 894.3 or more (its lowest at 690k); the final "
          "return is 997.73 ± 0.89, every seed at 995.8 to 998.9 with no failing step in its "
          "evaluation at 1M",
          "our SAAC-MSD failed about as often as our SAC (Table 1)",
          "the last five evaluations' seed means average 997.7")


def test_session55_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 55 section and Table 2's part-by-part table, and
    docs/results.md's session 55 row, bullet, machines kept and plan: the calls' costs
    (table2-saac-msd/call.log: 91 + 90 + 616 + 564 + 319 + 2, 118 s left; a start of about
    70 s); the run's chunk, first row, setup and end against session 50's plan (1,051 s; 32
    s over it, split four ways) and against session 54's early chunks on another H200; its
    device time (1,180 s) and after a start as slow as session 53's; table3's SAAC-MSD to
    10k, a row every 1k (its setup, rows and end against session 50's table2 rows and this
    card's table2 chunks); the three parts' totals."""
    d = ROOT / "docs/runs" / S55
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([91, 90, 616, 564, 319, 2], 118,
                                                [546.5, 556.5, 307.7])
    start = _start(S55)
    log = _prose((d / "call.log").read_text())
    answered = re.findall(r"by (\d\d:\d\d:\d\d) \(the `date`", log)
    sent = re.search(r"Call 3 \(sent ([\d:]+),", log)[1]
    assert (answered, sent, _clock(sent) - _clock(answered[1]) - 4 * 60) == (
        ["21:51:19", "21:53:02"], "21:58:11", 69)  # about 1.2 min after the 4-min window
    assert "the run goes on: make the next call now" in (d / "call1.log").read_text()
    assert "the run ended: rc 0" in (d / "call2.log").read_text()
    count = _runner_seconds(d / "call2.log", "table2", "saac-msd")
    wall = json.loads((d / "saac-msd/summary.json").read_text())["wall_time_s"]
    train = _run(f"{S55}/saac-msd")[1]
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert (count, round(count / 60, 1), round(wall, 1), round(count - wall, 1), round(first, 1),
            round(lastrow, 1), round(wall - lastrow, 1)) == (
        1_083, 18.1, 1021.5, 61.5, 122.6, 909.6, 111.9)
    ch = _chunks_at(train)
    med = statistics.median(ch.values())
    assert _chunk_stats(ch) == (7.94, 7.79, 9.19, 99, 120_000, 1.24, 0.34, 0.79)
    stretch = _chunk_course(ch)[1]
    assert (round(min(stretch), 2), round(max(stretch), 2)) == (7.83, 8.03)
    # against session 50's plan: 102.9 + 118.3 + 99 x 7.25 + 111.8 = 1,051 s
    c50 = ROOT / "docs/runs/h200-2026-12-21/chunks-1k"
    msd50 = _csv_rows(c50 / "table2-saac-msd-saac-msd.csv")
    row50 = statistics.median(_chunk_times(msd50, lambda s: s >= 6_000, 1_000))
    wall50 = json.loads((c50 / "table2-saac-msd-saac-msd.summary.json").read_text())["wall_time_s"]
    setup50 = _runner_seconds(c50 / "chunks-table2-saac-msd.log", "table2", "saac-msd") - wall50
    end50, first50 = wall50 - _time_s(msd50, 10_000), _time_s(msd50, 10_000)
    plan = setup50 + first50 + 99 * 10 * row50 + end50
    assert (round(plan), count - round(plan), round(99 * 10 * row50, 1)) == (1_051, 32, 718.0)
    split = [lastrow - first - 99 * 10 * row50, first - first50, wall - lastrow - end50,
             count - wall - setup50]
    assert [round(x, 1) for x in split] == [69.1, 4.3, 0.1, -41.4]
    assert (round(lastrow - first, 1), round(med / (10 * row50), 3)) == (787.0, 1.095)
    ones = {r: _chunks_at(t) for r in GPU_RUNS if max(t := _run(r)[1]) == 1_000_000}
    rise = {r: _chunk_course(c)[2] for r, c in ones.items()}
    others = [x for r, x in rise.items()  # the others as of session 56 (57's, 58's: 1.002;
              # 59's: 1.004; 60's: 0.995; 61's: 1.013; 62's: 1.026; 63's: 1.023; 64's: 1.006;
              # 66's: 1.005)
              if r not in (f"{S55}/saac-msd", f"{S57}/tqc-cvar/seeds-0-4", f"{S58}/tqc/seeds-0-4",
                           f"{S59}/tqc-cvar/seeds-0-4", f"{S60}/tqc/seeds-5-8", f"{S61}/saac-msd",
                           f"{S62}/sac", f"{S63}/sac", f"{S64}/tqc-cvar/seeds-5-6",
                           f"{S66}/tqc-cvar/seeds-7-8")]
    assert (round(rise[f"{S55}/saac-msd"], 3), len(others), round(min(others), 3),
            round(max(others), 3)) == (1.019, 7, 0.971, 1.003)
    # against session 54's two early chunks on another H200
    msd54 = _csv_rows(ROOT / "docs/runs/h200-2026-12-24/chunks/table2-saac-msd-saac-msd.csv")
    early = [ch[20_000], ch[30_000]]
    slower = statistics.mean(early) / statistics.mean(_chunk_times(msd54))
    count51, wall51, *_, train51 = _tqc_block(S51, "seeds-0-4")
    count54, wall54, *_, train54 = _tqc_block(S54, "seeds-5-8")
    med51 = statistics.median(_chunks_at(train51).values())
    level = statistics.mean(early)
    assert ([round(x, 2) for x in early], round(slower, 3), round(99 * (level - 10 * row50), 1),
            round(lastrow - first - 99 * level, 1)) == ([7.79, 7.79], 1.075, 53.6, 15.4)
    # the plan: a card as slow as this one over its run, on TQC-CVaR's blocks
    cost51 = _call_costs(ROOT / "docs/runs" / S51 / "call.log")[0]
    beyond = _device_beyond_start(S51)
    card = med / (10 * row50) - 1
    more = 99 * med51 * card  # on the 5-seed block, and the start it leaves room for
    assert (round(100 * card, 1), round(more), round(1_800 - beyond - more),
            round(99 * statistics.median(_chunks_at(train54).values()) * card)) == (
        9.5, 111, 79, 96)
    # device time
    held = _s55_part()[2]
    slow = held - start + _start(S53)
    assert (round(start), held, round(held / 60, 1), held - count, round(slow),
            round(slow / 60, 1)) == (70, 1_180, 19.7, 97, 1_283, 21.4)
    # the plan's thresholds: 1,709 s after a first try that fails in 91 s; 21.5 min
    assert (1_800 - cost[0], 21.5 * 60 - round(slow), sum(walls[:2])) == (1_709, 7, 1_103)
    stamp, started = _stamps(d, "saac-msd")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("21:59:24", "22:00:38", 74)
    # table3's SAAC-MSD to 10k, a row every 1k, on the same machine
    c = ROOT / "docs/runs/h200-2026-12-24/chunks-1k"
    t3 = _csv_rows(c / "table3-saac-msd-saac-msd.csv")
    wall3 = json.loads((c / "table3-saac-msd-saac-msd.summary.json").read_text())["wall_time_s"]
    log3 = (c / "chunks-table3-saac-msd.log").read_text()
    count3 = _runner_seconds(c / "chunks-table3-saac-msd.log", "table3", "saac-msd")
    process = int(re.search(r"rc 0, (\d+) s for the process", log3)[1])
    rows3 = _chunk_times(t3, lambda s: s >= 6_000, 1_000)
    warm3 = _chunk_times(t3, lambda s: s <= 5_000, 1_000)
    row3 = statistics.median(rows3)
    assert ((c / "card.txt").read_text().strip(), sorted(t3)[::9], round(_time_s(t3, 1_000), 1),
            round(count3 - wall3, 1), sorted({round(x, 2) for x in warm3}), round(row3, 3),
            round(wall3 - _time_s(t3, 10_000), 1), process) == (
        "NVIDIA H200", [1_000, 10_000], 101.0, 79.3, [0.22, 0.23], 0.72, 99.2, 293)
    assert round(count3 - wall3 - (count - wall), 1) == 17.8
    assert (round(row3 / row50, 3), round(10 * row3 / statistics.mean(early), 2)) == (0.992, 0.92)
    # the parts' totals
    cost54 = _call_costs(ROOT / "docs/runs" / S54 / "call.log")[0]
    assert _parts_total([(count51, wall51, sum(cost51[:3])), (count54, wall54, sum(cost54[:3])),
                         (count, wall, held)])[:4] == (4_034, 67.2, 3775.5, 4_370)
    bench = _doc("benchmarks.md")
    _says(bench, "| 7.94 s (7.79, 9.19; 99): 0.79 ms per env step | 7.25 s (10 rows of 1k, "
                 "session 50) |", "| 122.6 s | 118.3 s |",
          "| 61.5 s / 111.9 s | 102.9 s / 111.8 s (session 50's, at 10k) |",
          "| 909.6 s / 1,021.5 s / 1,083 s | 1,051 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | |",
          "| 1,180 s (19.7 min), after a start and transfers of about 70 s | 18.6 min (a quick "
          "start), 21.0 min (a slow one) |",
          "The run took 1,083 s of the runner's time, 18.1 min, 32 s over the plan's 1,051 s: "
          "the chunks took 69.1 s more (787.0 s from the 10k row to the 1M row against the "
          "plan's 99 x 7.252 = 718.0 s) and the first row 4.3 s more, the end took what the plan "
          "had (111.9 s, with a full replay buffer, against session 50's 111.8 s at 10k), and "
          "the setup gave back 41.4 s (61.5 s against 102.9 s)",
          "The median chunk is 1.095 times session 50's 10 rows of 1k",
          "its first two chunks took 7.79 s each, 1.075 times session 54's two on another H200 "
          "(7.23 and 7.28 s), so most of the chunks' 69.1 s is the card: 53.6 s at that early "
          "level (99 x (7.794 - 7.252)), and 15.4 s more as the chunk rose about 2 % during the "
          "run",
          "the median chunk is 1.019 times the first two, where the other seven GPU runs to 1M in "
          "one program have 0.971 to 1.003", "a card 9.5 % slower, as this one was over the "
          "whole run, would add about 111 s",
          "The slowest chunk was the one that ends at 120k (9.19 s, 1.24 s over the median)",
          "The device counted 616 s for the first call's 546.5 s of command, so the start and "
          "the transfers took about 70 s, then 564 s for the second's 556.5 s: 1,180 s from the "
          "machine's start, 19.7 min, 97 s beyond the runner's count",
          "the same run would take about 1,283 s, 21.4 min",
          "its first row came at 101.0 s of the trainer's clock, after 79.3 s of setup (the "
          "runner's 284 s less `summary.json`'s 204.7 s)", "took 0.22 to 0.23 s each, and its "
          "rows with updates 0.720 s each", "Its setup took 17.8 s more than the 1M run's on the "
          "same card (79.3 s against 61.5 s)",
          "the end after the 10k row took 99.2 s, and the process 293 s",
          "0.992 times session 50's table2 rows of 1k on another H200 (0.725 s) and 0.92 times "
          "this card's own table2 chunks per 1k",
          "| SAAC-MSD alone (session 55) | NVIDIA H200 | 1,083 s | 1,021.5 s | 1,180 s |")
    text = _doc("results.md")
    _says(text, f"| 55 (2026-12-24) | 2, {answered[0][:5]}-{answered[1][:5]} UTC: 2 H200 (91 "
                f"s, 90 s); {cost[0] + cost[1]} s | 0 | table2's SAAC-MSD alone to 1M (an H200 to "
                "a call naming `nvidia-h200`, 21:59-22:18, started with 27.0 min left; two calls, "
                f"{held:,} s), then table3's SAAC-MSD chunk times to 10k, a row every 1k (one "
                f"call, {cost[4]} s); {1_800 - sum(cost)} s left |",
          f"session 55's its three, {sum(cost[2:5]):,} s,",
          f"it cost {cost[2]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s", f"cost {cost[3]} s and saw the run end at 1M after "
          f"{count:,} s of the runner's time", f"{held:,} s from the machine's start",
          "its `RUN_TIMEOUT` cut from 400 to 380 s to fit",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "at 21:49:44 with 1,800 s left and failed in 91 s",
          "failed in 90 s, the H200 leg alone, and was told 4 min",
          f"its {1_800 - cost[0]:,} s were 1 s under the 28.5 min (1,710 s) that the plan then "
          "named", f"the plan now names {1_800 - cost[0]:,} s, what a second try has after a "
          "first that fails in 91 s", "21:58:11, about 1.2 min after that window's end",
          "Session 55's SAAC-MSD took 1,083 s of the runner's time, 32 s over session 50's "
          "projection of 1,051 s (its chunk 7.94 s, 1.095 times session 50's on another H200",
          "and 1,180 s (19.7 min) of device time after a start of about 70 s, so about 1,283 s "
          "(21.4 min) after one as slow as session 53's",
          "0.992 times session 50's table2 rows of the same width on another H200 (0.725 s) and "
          "0.92 times the early 10k chunks of session 55's run per 1k (7.79 s",
          "its setup before the clock took 79.3 s, 17.8 s more than that run's 61.5 s; so its "
          "1,283 s after a slow start, 7 s under 21.5 min, is a thin margin",
          f"with {1_800 - cost[0]:,} s (28.5 min) or more",
          "logged its first row at 101.0 s of the trainer's clock, stepped at 0.720 s a 1k row "
          "with updates (table2's in session 50: 0.725 s), and ended 293 s into the process")
    assert "sent 21:58:11" in (d / "call.log").read_text()


S56 = "h100-2026-12-24/table2"  # session 56's TQC-CVaR block of seeds 5-8, to 1M, on an H100


def test_session56_tqc_cvar_row_and_its_course_from_the_committed_logs():
    """docs/results.md's Table 2 TQC-CVaR row (seeds 5 to 8 of 9) and its paragraph
    "TQC-CVaR's seeds 5 to 8, to 1M": the config (TQC's seeds 5-8's but for the variant and
    the run dir); 114,173.25 ± 41,921.35 failures at c = 0.7 (53,679 to 164,224; 18.1x the
    paper's, +100.0σ; 11.4 % of the steps; a t-interval of 37,148 to 191,199), c = 1's 0.985;
    against TQC's same seeds (1.15 times, Welch's t 0.38, seed by seed), TQC's 9 (1.37, the
    paper's 0.76) and SAAC-MSD's 9 (0.98, the paper's 0.74); the burst chunks (40, 82.1 %; 7
    full; all from 350k to 700k); the counts by 100k, 300k, 610k and after; the evaluations
    before and in the bursts and the return's course; the part's own report (the joined one,
    since joined with session 57's block: session 57's test)."""
    d = ROOT / "docs/runs" / S56
    cfg, train, ev = _run(f"{S56}/tqc-cvar/seeds-5-8")
    cfg54, train54, _ = _run(f"{S54}/tqc/seeds-5-8")
    assert _differs(cfg, cfg54) == {"run_dir", "variant"}
    assert (cfg["variant"], cfg["seed"], cfg["seeds"], cfg["eval_obs_steps"], max(train),
            max(ev), len(train)) == ("tqc-cvar", 5, 4, [], 1_000_000, 1_000_000, 100)
    _one_program_on(d, "tqc-cvar/seeds-5-8", "NVIDIA H100 80GB HBM3")
    assert json.loads((d / "protocol.json").read_text())["seed_blocks"] == [[5, 4]]
    # the 4 seeds at c = 0.7, against the paper
    f = _fails(train, 1_000_000)
    assert (_mean_sd(f), min(f), max(f), f.index(min(f))) == (
        (114173.25, 41921.35), 53_679, 164_224, 0)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "tqc-cvar", f)
    mean = statistics.mean(f)
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1)) == (
        18.1, 8.52, 100.0, 11.4)
    assert (round(lo), round(hi)) == (37_148, 191_199)
    assert float(train[1_000_000]["violations/upright_constraint"]) == mean
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((112487.25, 41093.78), 0.985)
    # against TQC's same seeds, TQC's 9 and SAAC-MSD's 9
    f54, train51 = _fails(train54, 1_000_000), _run(f"{S51}/tqc/seeds-0-4")[1]
    tqc = _fails(train51, 1_000_000) + f54
    msd = _fails(_run(f"{S55}/saac-msd")[1], 1_000_000)
    paper = {m: PROTOCOLS["table2"].paper_rows()[m][1] for m in ("tqc", "tqc-cvar", "saac-msd")}
    assert (round(mean / statistics.mean(f54), 2), round(_welch(f54, f), 2),
            [round(a / b, 2) for a, b in zip(f, f54)], min(tqc) == f54[1] == 8_913) == (
        1.15, 0.38, [0.39, 15.65, 0.95, 1.14], True)
    cut = paper["tqc-cvar"] / paper["tqc"] * statistics.mean(tqc)
    assert (round(mean / statistics.mean(tqc), 2), round(_welch(tqc, f), 2),
            round(paper["tqc-cvar"] / paper["tqc"], 3), round(cut),
            [i + 5 for i, x in enumerate(f) if x < cut]) == (1.37, 1.02, 0.759, 63_319, [5])
    assert (round(mean / statistics.mean(msd), 2), round(_welch(msd, f), 2),
            round(paper["saac-msd"] / paper["tqc-cvar"], 2)) == (0.98, -0.07, 0.74)
    # the burst chunks: over 5,000 failures in a 10k chunk
    chunks = {s: _added(train, s) for s in train if s > 10_000}
    assert _fails(train, 10_000) == [0] * 4
    burst = _bursts(train)
    per_seed = _per_seed(burst, 4)
    assert (len(burst), per_seed, round(100 * sum(burst.values()) / sum(f), 1)) == (
        40, [4, 13, 9, 14], 82.1)
    full = sorted((i + 5, s) for (s, i), x in burst.items() if x == 10_000)
    assert full == [(5, 690_000), (5, 700_000)] + [(7, s) for s in range(640_000, 680_001,
                                                                           10_000)]
    assert (min(s for s, _ in burst), max(s for s, _ in burst)) == (350_000, 700_000)
    assert [s for s in chunks if all(x > 5_000 for x in chunks[s])] == [
        680_000, 690_000, 700_000]
    by = lambda s: statistics.mean(_fails(train, s))
    tqc_at = lambda s: [x for t in (train51, train54) for x in _fails(t, s)]
    assert (by(100_000), statistics.mean(_fails(train54, 100_000)),
            round(statistics.mean(tqc_at(100_000)), 2), by(300_000),
            round(statistics.mean(tqc_at(300_000)), 2), by(610_000), by(700_000) - by(610_000),
            by(1_000_000) - by(700_000)) == (
        8717.75, 7_170, 8274.56, 11_346, 12820.67, 55938.25, 58037.25, 197.75)
    assert round((by(700_000) - by(610_000)) / mean, 2) == 0.51
    # the evaluations before and within the bursts, and the return's course
    ret = lambda s, i: float(ev[s]["return"][i])
    first = {i: min(s for s, j in burst if j == i) for i in range(4)}
    assert first == {0: 670_000, 1: 450_000, 2: 620_000, 3: 350_000}
    before = [ret(s, i) for i in first for s in range(first[i] - 60_000, first[i] - 10_000,
                                                      10_000)]
    lows = [min(ret(s, i) for s, j in burst if j == i) for i in first]
    just = [ret(first[i] - 10_000, i) for i in first]
    assert ([round(min(before)), round(max(before))], [round(x) for x in just],
            [round(x) for x in lows], sum(1 for s, i in burst if ret(s, i) >= 990)) == (
        [932, 999], [46, 125, 164, 358], [62, 50, 58, 116], 30)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert [_first_at(returns, x) for x in (950, 990)] == [110_000, 190_000]
    low = min((m[s], s) for s in m if s > 190_000)
    assert ((round(low[0], 1), low[1]), [round(x) for x in ev[670_000]["return"]][::3],
            round(min(m[s] for s in m if s >= 700_000), 1)) == ((639.2, 670_000), [62, 497], 993.5)
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1)) == (
        (998.96, 0.23), 998.6, 999.2)
    summary = json.loads((d / "tqc-cvar/seeds-5-8/summary.json").read_text())["final_eval"]
    assert summary["failures"] == [0.0] * 4
    # the part's own report (the joined table: session 57's test)
    row = "| TQC-CVaR | n/a | 114,173.25 ± 41,921.35 | 998.96 ± 0.23 | +100.0σ **> 2σ** |"
    _says((d / "report.md").read_text(), row, "| TQC-CVaR | 112,487.25 ± 41,093.78 |",
          "- seeds used: 4 per method (PRNG seeds 5..8)")
    text = _doc("results.md")
    _says(text,
          "which differs from TQC's seeds 5 to 8 only in its variant and run directory",
          "At c = 0.7 it has 114,173.25 ± 41,921.35 training failures per seed, 18.1 times the "
          "paper's 6,298.33 ± 1,078.50 (the report flags the row at +100.0σ, in the paper's σ): "
          "11.4 % of the training steps, all of them upright-constraint violations",
          "its seeds 53,679 to 164,224, so the lowest, seed 5, is 8.52 times the paper's mean, "
          "and with 4 seeds a 95 % t-interval of 37,148 to 191,199 per seed",
          "give 112,487.25 ± 41,093.78, 0.985 of the count at 0.7",
          "Against TQC's same seeds (5 to 8, session 54) it fails 1.15 times as much, within "
          "noise (Welch's t 0.38; seed by seed 0.39, 15.65, 0.95 and 1.14 times, seed 6's TQC "
          "run at 8,913 the lowest of TQC's 9), and against TQC's 9 seeds 1.37 times (Welch's t "
          "1.02), where the paper has TQC-CVaR's at 0.76 of TQC's (6,298.33 against 8,297.63): "
          "only seed 5 is under 0.759 times TQC's 9-seed mean (63,319)",
          "Against SAAC-MSD's 9 seeds it is 0.98 times (Welch's t -0.07), where the paper has "
          "SAAC-MSD's at 0.74 of TQC-CVaR's",
          "40 of the seeds' 10k chunks, 4 to 14 in each seed, add over 5,000 failures each and "
          "hold 82.1 % of all the failures; 7 add 10,000 (seed 5 at 690k and 700k, seed 7 from "
          "640k to 680k)",
          "All of them lie from 350k to 700k, all four seeds are in one from 680k to 700k, and "
          "from 700k to 1M the four add only 197.75 more on average",
          "By 100k each seed has 8,717.75 on average (TQC's seeds 5 to 8: 7,170; its 9: "
          "8,274.56), by 300k 11,346 (TQC's 9: 12,820.67), by 610k 55,938.25, and from 610k to "
          "700k 58,037.25 more, half of all its failures",
          "Each seed evaluated at 932 to 999 in the five evaluations from 60k to 20k before its "
          "first burst chunk (350k for seed 8, 450k for seed 6, 620k for seed 7, 670k for seed "
          "5), then at 46 to 358 at the evaluation 10k before it, and at 50 to 116 at its lowest "
          "within its bursts; yet 30 of the 40 burst chunks end at an evaluation of 990 or more "
          "for their seed",
          "first passes 950 at 110k and 990 at 190k, falls to 639.2 at 670k (seed 5 at 62, seed "
          "8 at 497), and from 700k on stays at 993.5 or more; the final return is 998.96 ± "
          "0.23, every seed at 998.6 to 999.2 with no failing step in its evaluation at 1M")


def test_table2_most_bursts_end_where_their_episodes_do():
    """docs/results.md's "Most bursts end where their episodes do": a seed's 100 envs begin
    their 1,000-step episodes together every 100k env steps and only then (the `episodes`
    column); of the 67 runs of consecutive burst chunks (over 5,000 failures) in table2's six
    parts, 54 end in the chunk that ends at a 100k mark, the chunk after each of the other 13
    adds 1,643 to 4,912, and none begins in the chunk after a mark (SAC's 29 runs, session 62:
    23 at a mark, none through one); TQC-CVaR's seed 6 adds
    9,100 in each chunk from 660k to 690k, and after 700k none of seeds 5-8 adds more than 146
    in a chunk; seed 3 adds 9,000 in each chunk from 670k to 700k, then none.
    Against that reading: three bursts run on through a reset, and two counts fall to none
    within an episode (TQC's seed 2 before 500k, SAAC-MSD's seed 1 before 490k); and many burst
    chunks end at a high evaluation."""
    from envs import EPISODE_LENGTH
    parts = {"tqc 0-4": f"{S51}/tqc/seeds-0-4", "tqc 5-8": f"{S54}/tqc/seeds-5-8",
             "tqc-cvar 0-4": f"{S57}/tqc-cvar/seeds-0-4",
             "tqc-cvar 5-8": f"{S56}/tqc-cvar/seeds-5-8", "saac-msd": f"{S55}/saac-msd",
             "sac": f"{S62}/sac"}
    runs, after, begins, through, high = {}, [], 0, [], {}
    for name, path in parts.items():
        cfg, train, ev = _run(path)
        assert EPISODE_LENGTH * cfg["num_envs"] == 100_000
        assert all(float(train[s]["episodes"]) == 100 * (s // 100_000) for s in train), name
        steps = [s for s in sorted(train) if s > 10_000]
        first = cfg["seed"]
        for i in range(len(_fails(train, 10_000))):
            add = {s: _added(train, s)[i] for s in steps}
            hot = [s for s in steps if add[s] > 5_000]
            ends = [s for s in hot if add.get(s + 10_000, 0) <= 5_000]
            runs[name] = runs.get(name, 0) + len(ends)
            after += [add[s + 10_000] for s in ends if s % 100_000]
            begins += sum(1 for s in hot if add.get(s - 10_000, 0) <= 5_000
                          and (s - 10_000) % 100_000 == 0)
            through += [(name, i + first, s, add[s + 10_000]) for s in hot
                        if s % 100_000 == 0 and add.get(s + 10_000, 0) > 5_000]
            high[name] = high.get(name, 0) + sum(1 for s in hot if ev[s]["return"][i] >= 990)
        high[name] = (high[name], sum(1 for s in steps for x in _added(train, s) if x > 5_000))
    assert (runs, sum(runs.values()), len(after), min(after), max(after), begins) == (
        {"tqc 0-4": 4, "tqc 5-8": 4, "tqc-cvar 0-4": 6, "tqc-cvar 5-8": 7, "saac-msd": 17,
         "sac": 29}, 67, 13, 1_643, 4_912, 0)
    assert sorted(x for x in after[-6:]) == [2_805, 3_132, 3_247, 3_374, 3_603, 3_913]  # SAC's
    assert through == [("tqc 0-4", 4, 500_000, 6_216), ("tqc 5-8", 5, 500_000, 7_514),
                       ("tqc 5-8", 8, 600_000, 5_636)]
    assert high == {"tqc 0-4": (10, 26), "tqc 5-8": (8, 33), "tqc-cvar 0-4": (17, 29),
                    "tqc-cvar 5-8": (30, 40), "saac-msd": (23, 83), "sac": (49, 102)}
    train = _run(parts["tqc-cvar 5-8"])[1]
    assert [_added(train, s)[1] for s in range(650_000, 700_001, 10_000)] == [
        9_199] + [9_100] * 4 + [8_932]
    assert max(max(_added(train, s)) for s in range(710_000, 1_000_001, 10_000)) == 146
    train = _run(parts["tqc-cvar 0-4"])[1]
    assert [_added(train, s)[3] for s in range(670_000, 710_001, 10_000)] == [9_000] * 4 + [0]
    t51, msd = _run(parts["tqc 0-4"])[1], _run(parts["saac-msd"])[1]
    assert ([_added(t51, s)[2] for s in (480_000, 490_000, 500_000)],
            [_added(msd, s)[1] for s in (480_000, 490_000, 500_000)]) == (
        [1_814, 356, 0], [841, 0, 0])
    _says(_doc("results.md"),
          "**Most bursts end where their episodes do.** A seed's 100 envs begin their 1,000-step "
          "episodes together every 100k env steps, and only then",
          "each run's `episodes` column grows by 100 every 100k steps and at no other row",
          "of the 67 runs of consecutive burst chunks in table2's six parts (4 in TQC's seeds 0 "
          "to 4, 4 in its seeds 5 to 8, 6 in TQC-CVaR's seeds 0 to 4, 7 in its seeds 5 to 8, 17 in "
          "SAAC-MSD's 9 seeds, 29 in SAC's 9), 54 end in a chunk that ends at a 100k mark, and the "
          "chunk after each of the other 13 still adds 1,643 to 4,912; none begins in the first "
          "chunk after a mark",
          "In TQC-CVaR's seed 6, for instance, each of the four chunks from 660k to 690k adds "
          "9,100, as 91 of its 100 envs failing at every step would (the logs hold each seed's "
          "sums only), and after 700k no chunk of the four seeds adds more than 146; in the other "
          "block, seed 3 adds 9,000 in each of the four chunks from 670k to 700k and none in the "
          "next",
          "three bursts run on through a reset (TQC's seeds 4 and 5 past 500k, adding 6,216 and "
          "7,514 in the chunk after it, and its seed 8 past 600k, 5,636)",
          "to none before the reset in TQC's seed 2 (the chunk that ends at 500k) and SAAC-MSD's "
          "seed 1 (those that end at 490k and 500k)",
          "30 of the 40 of TQC-CVaR's seeds 5 to 8 and 17 of the 29 of its seeds 0 to 4 end at an "
          "evaluation of 990 or more for their seed, 10 of the 26 and 8 of the 33 of TQC's two "
          "blocks, 23 of SAAC-MSD's 83, 49 of SAC's 102",
          "most of each row's failures come in bursts, most of which (54 of 67) end at a reset "
          "of their seed's envs")


def _slots(total: int) -> int:
    """The evaluation slots that saacjax.loop.Trainer steps in its chunks for a run of the
    tables' layout (100 envs per seed, 1,000-step episodes, evaluation every 10k, no step-0
    evaluation) to ``total`` env steps, logging every 1k (a timing run of 10k) or every 10k."""
    from types import SimpleNamespace

    from saacjax.loop import Trainer
    cfg = SimpleNamespace(eval_interval=10_000, num_envs=100, total_steps=total)
    every = 1_000 if total <= 10_000 else 10_000
    return Trainer._slots_needed(SimpleNamespace(cfg=cfg, iters_per_chunk=every // 100,
                                                 horizon=1_000, regular_evals=[]))


def test_session56_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 56 section and Table 2's part-by-part table, and
    docs/results.md's session 56 row, bullet, machines kept and plan: the calls' costs
    (table2/call.log: 570 + 548 + 386 + 31 + 27 + 184 + 2, 52 s left; a start of about 25 s);
    the block's chunk, first row, setup and end against session 54's TQC block on an H200
    (1,382 s; 67 s over it, split four ways); its device time (1,504 s) and after a start as
    slow as session 53's; a 5-seed block on such a card (82 s more, room for a start of about
    108 s) and the 4-seed block's room (about 320 s and 230 s); table3's TQC to 10k, a row
    every 1k (its rows against session 50's TQC-CVaR rows and session 51's chunks); the four
    parts' totals."""
    d = ROOT / "docs/runs" / S56
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([570, 548, 386, 31, 27, 184, 2], 52,
                                                [545.3, 541.6, 376.2, 20.6, 19.4, 177.0])
    start = cost[0] - walls[0]
    block, block54 = _tqc_block(S56, "seeds-5-8", "tqc-cvar"), _tqc_block(S54, "seeds-5-8")
    (count, wall, *_, train), (count54, wall54, *_, train54) = block, block54
    ch, ch54 = _chunks_at(train), _chunks_at(train54)
    med, med54 = statistics.median(ch.values()), statistics.median(ch54.values())
    assert _chunk_stats(ch) == (10.92, 10.83, 12.39, 99, 120_000, 1.47, 0.2, 1.09)
    assert _block_times(block, block54) == (
        ([10.93, 10.85], 10.84, 10.98, 1.002), (170.6, 1252.0, 1357.4, 1_449, 91.6, 105.4, 24.15),
        [68.4, -0.7, -9.2, 8.4])
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert (count - count54, round(lastrow - first, 1), round(med / med54, 3)) == (67, 1081.4, 1.07)
    # device time, and the plan's rooms for a start
    held = sum(cost[:3])
    slow = held - start + _start(S53)
    assert (round(start), held, round(held / 60, 1), held - count, round(slow),
            round(slow / 60, 1)) == (25, 1_504, 25.1, 55, 1_652, 27.5)
    cost51 = _call_costs(ROOT / "docs/runs" / S51 / "call.log")[0]
    beyond51 = _device_beyond_start(S51)
    count51, wall51, *_, train51 = _tqc_block(S51, "seeds-0-4")
    med51 = statistics.median(_chunks_at(train51).values())
    more = 99 * med51 * (med / med54 - 1)
    assert (round(med51, 2), round(more), round(1_800 - beyond51 - more)) == (11.79, 82, 108)
    assert (round(1_800 - (held - start), -1), round(1_709 - (held - start), -1)) == (320, 230)
    cost54, walls54 = _call_costs(ROOT / "docs/runs" / S54 / "call.log")
    room = 1_800 - (sum(cost54[:3]) - (cost54[0] - walls54[0])) - 99 * med54 * 0.0952
    assert (round(sum(cost54[:3]) - (cost54[0] - walls54[0])), round(room, -1)) == (1_422, 280)
    stamp, started = _stamps(d, "tqc-cvar/seeds-5-8")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("23:32:32", "23:34:17", 105)
    # table3's TQC to 10k, a row every 1k, on the same machine
    c = ROOT / "docs/runs/h100-2026-12-24/chunks-1k"
    t3 = _csv_rows(c / "table3-tqc-tqc.csv")
    log3 = (c / "chunks-table3-tqc.log").read_text()
    assert "no MuJoCo model source" in (c / "call4.log").read_text()
    assert "is not a directory" in (c / "call5.log").read_text()
    assert (int(re.search(r"cut off by RUN_TIMEOUT \((\d+) s\)", log3)[1]),
            int(re.search(r"rc 124, (\d+) s for the process", log3)[1])) == (165, 166)
    rows3 = _chunk_times(t3, lambda s: s >= 6_000, 1_000)
    warm3 = _chunk_times(t3, lambda s: s <= 5_000, 1_000)
    row3 = statistics.median(rows3)
    assert ((c / "card.txt").read_text().strip(), sorted(t3)[::9], round(_time_s(t3, 1_000), 1),
            round(_time_s(t3, 10_000), 1), sorted({round(x, 2) for x in warm3}), round(row3, 3),
            round(166 - _time_s(t3, 10_000), 1)) == (
        "NVIDIA H100 80GB HBM3", [1_000, 10_000], 81.6, 88.5, [0.17, 0.18], 1.221, 77.5)
    cvar50 = _csv_rows(ROOT / "docs/runs/h200-2026-12-21/chunks-1k/table2-tqc-cvar-tqc-cvar.csv")
    row50 = statistics.median(_chunk_times(cvar50, lambda s: s >= 6_000, 1_000))
    assert (round(row50, 3), round(row3 / row50, 3)) == (1.135, 1.075)
    # a 10k program steps one evaluation slot where a 1M run steps ten (saacjax/loop.py)
    assert (_slots(10_000), _slots(1_000_000)) == (1, 10)
    # the parts' totals
    assert _parts_total([(count51, wall51, sum(cost51[:3])), (count54, wall54, sum(cost54[:3])),
                         _s55_part(), (count, wall, held)]) == (5_483, 91.4, 5133.0, 5_874, 97.9)
    bench = _doc("benchmarks.md")
    _says(bench, "| 10.92 s (10.83, 12.39; 99): 1.09 ms per env step | 10.20 s (99 chunks, "
                 "session 54's TQC on an H200) |", "| 170.6 s | 171.3 s |",
          "| 91.6 s / 105.4 s | 100.8 s / 97.0 s |",
          "| 1,252.0 s / 1,357.4 s / 1,449 s | 1,382 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | |",
          "| 1,504 s (25.1 min), after a start and transfers of about 25 s | 1,507 s (25.1 min, "
          "session 54's, after a start of about 85 s) |",
          "The block ran 1M steps in 1,449 s of the runner's time, 24.2 min, 67 s over session "
          "54's 1,382 s: the chunks took 68.4 s more (1,081.4 s from the 10k row to the 1M row "
          "against 1,012.9 s), the end 8.4 s more (105.4 s against 97.0 s), while the setup took "
          "9.2 s less (91.6 s against 100.8 s) and the first row 0.7 s less (170.6 s against "
          "171.3 s)", "The median chunk is 1.070 times session 54's, and it held over the run "
          "(the median 10.93 s to 500k, 10.85 s after; each 100k stretch's median 10.84 to 10.98 "
          "s; the median chunk 1.002 times the first two)",
          "The slowest chunk was the one that ends at 120k (12.39 s, 1.47 s over the median)",
          "The device counted 570 s for the first call's 545.3 s of command, so the start and "
          "the transfers took about 25 s, then 548 s and 386 s for the others' 541.6 s and 376.2 "
          "s: 1,504 s from the machine's start, 25.1 min, 55 s beyond the runner's count",
          "the same run would take about 1,652 s, 27.5 min",
          "about 82 s more, so with session 51's 1,610 s beyond its start it would leave room "
          "for a start of only about 108 s",
          "its first row came at 81.6 s of the trainer's clock, its rows to 5k, the warmup with "
          "no updates, took 0.17 to 0.18 s each, and its rows with updates 1.221 s each",
          "The cut came 166 s into the process", "(166 s less the 10k row's 88.5 s)",
          "Those rows are 1.075 times table2's TQC-CVaR rows of a 5-seed block on session 50's "
          "H200 (1.135 s), a program of the same layout",
          "a 10k program steps one evaluation slot, where a 1M run steps ten",
          "The same holds for session 55's 9.5 % (its section)",
          "so how much of the 7.0 % is the kind of card these runs cannot tell",
          "| TQC-CVaR, seeds 5-8 (session 56) | NVIDIA H100 80GB HBM3 | 1,449 s | 1,357.4 s | "
          "1,504 s |")
    text = _doc("results.md")
    _says(text, "| 56 (2026-12-24) | none | 0 | table2's TQC-CVaR, a block of seeds 5 to 8, to 1M "
                "(an H100 to a call naming `nvidia-h200`, 23:32-23:57, started with 30.0 min "
                f"left; three calls, {held:,} s), then table3's TQC chunk times to 10k, a row "
                f"every 1k (three calls, {sum(cost[3:6])} s, the first two lost to a missing "
                f"`.assets`); {1_800 - sum(cost)} s left |",
          f"session 55's its three, 1,499 s, session 56's H100 its six, {sum(cost[:6]):,} s",
          f"it cost {cost[0]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s", f"cost {cost[1]} s and {cost[2]} s, and the second saw "
          f"the run end at 1M after {count:,} s of the runner's time",
          f"{held:,} s from the machine's start",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "at 23:32:05 with 1,800 s left", "which cost the 58 s of calls 4 and 5",
          "where the 4-seed block had room for one of about 280 s",
          "Session 56's 4-seed block of TQC-CVaR, on an H100, took 1,449 s of the runner's time, "
          "67 s over session 54's TQC block on an H200 (its chunk 10.92 s, 1.070 times that "
          "block's 10.20 s", "and 1,504 s (25.1 min) of device time after a start of about 25 "
          "s, so about 1,652 s (27.5 min) after one as slow as session 53's",
          "would add about 82 s to session 51's block, leaving room for a start of about 108 s, "
          "where the H100 starts of sessions 47, 48, 49 and 56 took about 25 to 30 s",
          "so the case that may not fit is a slow start on a slow H200",
          "leaves room for a start of up to about 320 s with the full 30 min on such an H100 and "
          "of up to about 230 s with 1,709 s",
          "carry `[\".site\", \".assets\"]` on every call, a warm one's too",
          "logged all ten rows, those with updates at 1.221 s per 1k on an H100",
          "it departed from the plan's 30k and its `RUN_TIMEOUT` of 300 s or more",
          "That caveat, session 55's, set a 1M run's chunks against a 10k program's rows",
          "so the 5-seed block would probably have fitted, and the plan names it again for the "
          "full 30 min",
          "whose rows with updates stepped at 1.221 s per 1k, 1.075 times table2's TQC-CVaR "
          "rows of a 5-seed block in a program of the same layout on session 50's H200 (1.135 s)")
    assert "sent 23:32:05" in (d / "call.log").read_text()


S57 = "h100-2026-12-25/table2"  # session 57's TQC-CVaR block of seeds 0-4, to 1M, on an H100


def test_session57_tqc_cvar_rows_and_their_course_from_the_committed_logs():
    """docs/results.md's Table 2 TQC-CVaR row, now of all 9 seeds, and its paragraphs
    "TQC-CVaR's 9 seeds, to 1M" and "TQC-CVaR's seeds 0 to 4, to 1M": the block's config (TQC's
    seeds 0-4's but for the variant and the run dir; TQC-CVaR's seeds 5-8's but for the
    seeds); the 9 seeds at c = 0.7 (90,099.78 ± 49,156.22; 14.3x the paper's, +77.7σ; 9.0 % of
    the steps; the two blocks' Welch's t 1.30), c = 1's 0.985; against TQC's 9 (1.08, Welch's
    t 0.27) and SAAC-MSD's 9 (1.29, t 1.28); the burst chunks of the 9 (69, 77.8 %) and the
    600k-700k episode's share in each TQC-CVaR and TQC block; the block's own count (70,841.00
    ± 45,923.35, 11.2x, +59.8σ), its match with TQC's same seeds (1.00, t 0.00), its bursts
    (29, seeds 1-3 only, 72.2 %, 570k to 800k), counts by 100k, 300k, 610k, 700k and 1M,
    evaluations before and in the bursts, the return's course; the joined report (three rows,
    four directories) and the block's own."""
    d, d51 = ROOT / "docs/runs" / S57, ROOT / "docs/runs" / S51
    cfg, train, ev = _run(f"{S57}/tqc-cvar/seeds-0-4")
    cfg51, train51, _ = _run(f"{S51}/tqc/seeds-0-4")
    cfg56, train56, ev56 = _run(f"{S56}/tqc-cvar/seeds-5-8")
    assert _differs(cfg, cfg51) == {"run_dir", "variant"}
    assert _differs(cfg, cfg56) == {"run_dir", "seed", "seeds"}
    assert (cfg["variant"], cfg["seed"], cfg["seeds"], cfg["eval_obs_steps"], max(train),
            max(ev), len(train)) == ("tqc-cvar", 0, 5, [], 1_000_000, 1_000_000, 100)
    _one_program_on(d, "tqc-cvar/seeds-0-4", "NVIDIA H100 80GB HBM3")
    assert json.loads((d / "protocol.json").read_text())["seed_blocks"] == [[0, 5]]
    # the 9 seeds at c = 0.7, against the paper, TQC's 9 and SAAC-MSD's 9
    f, f56 = _fails(train, 1_000_000), _fails(train56, 1_000_000)
    f9 = f + f56
    assert (_mean_sd(f9), min(f9), max(f9), f9.index(min(f9))) == (
        (90099.78, 49156.22), 15_720, 164_224, 0)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "tqc-cvar", f9)
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1)) == (
        14.3, 2.5, 77.7, 9.0)
    assert (round(lo), round(hi), round(abs(_welch(f56, f)), 2)) == (50_023, 130_177, 1.3)
    c19 = _fails_at_c1(train, 1_000_000) + _fails_at_c1(train56, 1_000_000)
    assert (_mean_sd(c19), round(sum(c19) / sum(f9), 3)) == ((88746.56, 48276.71), 0.985)
    train54 = _run(f"{S54}/tqc/seeds-5-8")[1]
    tqc = _fails(train51, 1_000_000) + _fails(train54, 1_000_000)
    msd = _fails(_run(f"{S55}/saac-msd")[1], 1_000_000)
    paper = {m: PROTOCOLS["table2"].paper_rows()[m][1] for m in ("tqc", "tqc-cvar", "saac-msd")}
    cut = paper["tqc-cvar"] / paper["tqc"] * statistics.mean(tqc)
    assert (round(statistics.mean(f9) / statistics.mean(tqc), 2), round(_welch(tqc, f9), 2),
            _interval(f9, tqc), round(cut), [i for i, x in enumerate(f9) if x < cut]) == (
        1.08, 0.27, (-46_433, 59_795), 63_319, [0, 4, 5])
    assert (round(statistics.mean(msd) / statistics.mean(f9), 2), round(_welch(f9, msd), 2),
            round(statistics.mean(msd) / statistics.mean(tqc), 2),
            round(paper["saac-msd"] / paper["tqc-cvar"], 2)) == (1.29, 1.28, 1.39, 0.74)
    # the differences that the paper's ratios would give, against the 95 % intervals on ours:
    # TQC-CVaR's against TQC's inside, SAAC-MSD's against TQC-CVaR's outside
    by_paper = [(paper["tqc-cvar"] / paper["tqc"] - 1) * statistics.mean(tqc),
                (paper["saac-msd"] / paper["tqc-cvar"] - 1) * statistics.mean(f9)]
    assert ([round(x, -2) if i == 0 else round(x) for i, x in enumerate(by_paper)],
            _interval(msd, f9)) == ([-20_100, -23_826], (-17_858, 69_833))
    every = [x for t in (train, train56) for s in t if s > 10_000 for x in _added(t, s)]
    hot = [x for x in every if x > 5_000]
    assert (len(hot), round(100 * sum(hot) / sum(f9), 1), hot.count(10_000)) == (69, 77.8, 12)

    def episode(t, lo):  # a block's share of its failures from lo to lo + 100k, and the
        # seeds that add over 5,000 in it
        d_ = [b - a for a, b in zip(_fails(t, lo), _fails(t, lo + 100_000))]
        return round(100 * sum(d_) / sum(_fails(t, 1_000_000))), sum(x > 5_000 for x in d_)
    assert [episode(t, 600_000) for t in (train, train56, train51, train54)] == [
        (60, 3), (51, 4), (1, 0), (24, 1)]
    assert [episode(t, 500_000)[0] for t in (train51, train54)] == [40, 39]
    r9 = {s: statistics.mean(list(ev[s]["return"]) + list(ev56[s]["return"])) for s in ev}
    assert ([min(s for s in r9 if r9[s] >= x) for x in (950, 990)],
            min((round(v, 1), s) for s, v in r9.items() if s > 200_000),
            round(min(v for s, v in r9.items() if s >= 700_000), 1),
            round(statistics.mean(r9[s] for s in sorted(r9)[-5:]), 1)) == (
        [140_000, 190_000], (779.0, 630_000), 915.7, 996.6)
    final9 = list(ev[1_000_000]["return"]) + list(ev56[1_000_000]["return"])
    assert _mean_sd(final9) == (998.81, 0.55)
    # the block of seeds 0 to 4
    assert (_mean_sd(f), min(f), max(f)) == ((70841.0, 45923.35), 15_720, 126_677)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "tqc-cvar", f)
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1), round(lo),
            round(hi)) == (11.2, 2.5, 59.8, 7.1, 7_089, 134_593)
    assert float(train[1_000_000]["violations/upright_constraint"]) == statistics.mean(f)
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((69754.0, 45084.16), 0.985)
    f51 = _fails(train51, 1_000_000)
    assert (round(statistics.mean(f) / statistics.mean(f51), 2),
            round(statistics.mean(f) - statistics.mean(f51), 2), round(_welch(f51, f), 2),
            [round(a / b, 2) for a, b in zip(f, f51)]) == (
        1.0, 13.2, 0.0, [0.23, 5.74, 1.21, 2.7, 0.16])
    chunks = {s: _added(train, s) for s in train if s > 10_000}
    assert _fails(train, 10_000) == [0] * 5
    burst = _bursts(train)
    per_seed = _per_seed(burst, 5)
    assert (len(burst), per_seed, round(100 * sum(burst.values()) / sum(f), 1)) == (
        29, [0, 11, 13, 5, 0], 72.2)
    assert sorted((i, s) for (s, i), x in burst.items() if x == 10_000) == [
        (1, 630_000), (1, 640_000), (1, 650_000), (1, 660_000), (2, 600_000)]
    assert ([max(v[i] for v in chunks.values()) for i in (0, 4)],
            min(s for s, _ in burst), max(s for s, _ in burst),
            [(s, i) for s, i in burst if s > 700_000]) == (
        [1_534, 1_918], 570_000, 800_000, [(800_000, 1)])
    by = lambda s: statistics.mean(_fails(train, s))
    assert (by(100_000), by(300_000), by(610_000), round(by(700_000) - by(610_000), 1),
            round(by(1_000_000) - by(700_000), 1)) == (
        7884.2, 13053.4, 26614.6, 41024.0, 3202.4)
    assert round(100 * (by(700_000) - by(610_000)) / by(1_000_000)) == 58
    tqc_by = lambda s: statistics.mean(_fails(train51, s))
    assert (tqc_by(100_000), tqc_by(300_000)) == (9158.2, 14147.4)
    ret = lambda s, i: float(ev[s]["return"][i])
    first = {i: min(s for s, j in burst if j == i) for i in (1, 2, 3)}
    assert first == {1: 600_000, 2: 570_000, 3: 660_000}
    before = [ret(s, i) for i in first for s in range(first[i] - 60_000, first[i] - 10_000,
                                                      10_000)]
    lows = [min(ret(s, i) for s, j in burst if j == i) for i in first]
    assert ([round(min(before)), round(max(before))], [round(x) for x in lows],
            sum(1 for s, i in burst if ret(s, i) >= 990)) == ([934, 999], [23, 44, 811], 17)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert [_first_at(returns, x) for x in (950, 990)] == [90_000, 140_000]
    low = min((m[s], s) for s in m if s > 140_000)
    assert ((round(low[0], 1), low[1]), round(ret(590_000, 1)),
            round(min(m[s] for s in m if s >= 800_000), 1)) == ((699.8, 590_000), 145, 980.0)
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1)) == (
        (998.7, 0.68), 997.7, 999.3)
    summary = json.loads((d / "tqc-cvar/seeds-0-4/summary.json").read_text())["final_eval"]
    assert summary["failures"] == [0.0] * 5
    # the reports: the joined table, its TQC-CVaR row now of 9 seeds, and the block's own
    assert json.loads((d51 / "joined.json").read_text())["joined"][:4] == [  # then 62's SAC
        "../../h200-2026-12-24/table2", "../../h200-2026-12-24/table2-saac-msd",
        "../../h100-2026-12-24/table2", "../../h100-2026-12-25/table2"]
    rep = (d51 / "report.md").read_text()
    _says(rep, "| TQC-CVaR | ×0.50 (T=140,000) | 90,099.78 ± 49,156.22 | 998.81 ± 0.55 | +77.7σ "
               "**> 2σ** |",
          "| TQC-CVaR | 88,746.56 ± 48,276.71 |", "- seeds used: 9 per method (PRNG seeds 0..8)",
          "TQC-CVaR seeds 0..4 (`../../h100-2026-12-25/table2/tqc-cvar/seeds-0-4/`), TQC-CVaR "
          "seeds 5..8 (`../../h100-2026-12-24/table2/tqc-cvar/seeds-5-8/`)",
          "| TQC | ×0.44 (T=160,000) | 83,418.78 ± 51,035.12 | 984.60 ± 40.03 | +107.6σ **> 2σ** |",
          "| SAAC-MSD | ×0.88 (T=80,000) | 116,087.11 ± 29,801.13 | 997.73 ± 0.89 | +169.6σ "
          "**> 2σ** |")
    _says((d / "report.md").read_text(),
          "| TQC-CVaR | n/a | 70,841.00 ± 45,923.35 | 998.70 ± 0.68 | +59.8σ **> 2σ** |",
          "- seeds used: 5 per method (PRNG seeds 0..4)")
    text = _doc("results.md")
    _says(text,
          "| TQC-CVaR | ×1.03 | ×0.50 (T = 140k) | 6298.33 ± 1078.50 | 90,099.78 ± 49,156.22 | "
          "998.81 ± 0.55 |",
          "--join docs/runs/h200-2026-12-24/table2 --join "
          "docs/runs/h200-2026-12-24/table2-saac-msd --join docs/runs/h100-2026-12-24/table2 "
          "--join docs/runs/h100-2026-12-25/table2",
          "At c = 0.7 it has 90,099.78 ± 49,156.22 training failures per seed, 14.3 times the "
          "paper's 6,298.33 ± 1,078.50 (the report flags the row at +77.7σ, in the paper's σ): "
          "9.0 % of the training steps",
          "its seeds 15,720 to 164,224, so the lowest, seed 0, is 2.50 times the paper's mean, "
          "and a 95 % t-interval of 50,023 to 130,177 per seed",
          "seeds 0 to 4 have 70,841.00 ± 45,923.35, seeds 5 to 8 114,173.25 ± 41,921.35 (Welch's "
          "t 1.30)", "give 88,746.56 ± 48,276.71, 0.985 of the count at 0.7",
          "Against TQC's 9 seeds it fails 1.08 times as much, within noise (Welch's t 0.27; the "
          "95 % interval on the difference is -46,433 to +59,795)",
          "these runs neither show that order nor rule it out, since the difference that ratio "
          "would give at TQC's mean, -20,100, lies inside that interval",
          "3 of the 9 seeds (0, 4 and 5) are under 0.759 times TQC's 9-seed mean (63,319)",
          "the difference that ratio would give at these seeds' mean, -23,826, lies outside the "
          "95 % interval on ours (-17,858 to +69,833), so the paper's margin there is not "
          "reproduced",
          "SAAC-MSD's 9 seeds fail 1.29 times as much as these (Welch's t 1.28)",
          "69 of the seeds' 10k chunks add over 5,000 failures each and hold 77.8 % of all the "
          "failures; 12 add 10,000",
          "60 % of seeds 0 to 4's failures and 51 % of seeds 5 to 8's, with 3 of the 5 and all 4 "
          "seeds adding over 5,000 in it, where TQC's blocks have 1 % and 24 % of theirs there "
          "and 40 % and 39 % in the episode before it",
          "first passes 950 at 140k and 990 at 190k, falls to 779.0 at 630k, and from 700k on "
          "stays at 915.7 or more; the final return is 998.81 ± 0.55, and the last five "
          "evaluations' seed means average 996.6",
          "At c = 0.7 it has 70,841.00 ± 45,923.35 training failures per seed, 11.2 times the "
          "paper's 6,298.33 ± 1,078.50 (its own report flags it at +59.8σ): 7.1 % of the "
          "training steps, its seeds 15,720 to 126,677",
          "a 95 % t-interval of 7,089 to 134,593 per seed",
          "steps give 69,754.00 ± 45,084.16, 0.985 of the count at 0.7",
          "it fails 1.00 times as much, the means 13.20 apart (70,841.00 against 70,827.80; "
          "Welch's t 0.00), seed by seed 0.23, 5.74, 1.21, 2.70 and 0.16 times",
          "29 of its 10k chunks, all of seeds 1, 2 and 3 (11, 13 and 5 of them), add over 5,000 "
          "failures each and hold 72.2 % of all the failures; 5 add 10,000 (seed 1 from 630k to "
          "660k, seed 2 at 600k); seeds 0 and 4 never add more than 1,534 and 1,918 in a chunk",
          "All of them lie from 570k to 800k, and seed 1's chunk that ends at 800k is the only "
          "one after 700k",
          "By 100k each seed has 7,884.2 on average (TQC's seeds 0 to 4: 9,158.2), by 300k "
          "13,053.4 (14,147.4), by 610k 26,614.6, and from 610k to 700k 41,024 more, 58 % of all "
          "its failures; from 700k to 1M 3,202.4",
          "Seeds 1, 2 and 3 evaluated at 934 to 999 in the five evaluations from 60k to 20k "
          "before their first burst chunk (570k for seed 2, 600k for seed 1, 660k for seed 3), "
          "and at 23, 44 and 811 at their lowest within their bursts; 17 of the 29 burst chunks "
          "end at an evaluation of 990 or more for their seed",
          "first passes 950 at 90k and 990 at 140k, falls to 699.8 at 590k (seed 1 at 145), and "
          "from 800k on stays at 980.0 or more; the final return is 998.70 ± 0.68, every seed at "
          "997.7 to 999.3 with no failing step in its evaluation at 1M",
          "Seeds 0 to 4 ran in session 57 (above).")


def test_session57_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 57 section, Table 2's part-by-part table and its
    "remain" line, and docs/results.md's session 57 row, bullet, machines kept and plan: the
    calls' costs (table2/call.log: 579 + 547 + 582 + 26 + 3, 63 s left; a start of about 30
    s); the block's chunk (the plan's 12.62 s: session 51's, 1.070 times), first row, setup
    and end against session 51's TQC block on an H200 (1,569 s; 90 s over it, split four
    ways) and the plan's 1,651 s; 4 seeds against 5 on the H100s and on the H200s (0.865
    each); its device time (1,734 s), the room it left for a start (about 96 s) and after a
    start as slow as session 53's; the three calls' waits (1,674 s) against the run's end
    (1,692 s) and with WAIT_S=585; the five parts' totals."""
    d = ROOT / "docs/runs" / S57
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([579, 547, 582, 26, 3], 63,
                                                [549.5, 542.3, 576.6, 15.7])
    start = cost[0] - walls[0]
    block, block51 = _tqc_block(S57, "seeds-0-4", "tqc-cvar", calls=4), _tqc_block(S51, "seeds-0-4")
    (count, wall, _, _, train), (count51, wall51, setup51, end51, train51) = block, block51
    count54, wall54, *_, train54 = _tqc_block(S54, "seeds-5-8")
    count56, wall56, *_, train56 = _tqc_block(S56, "seeds-5-8", "tqc-cvar")
    ch = _chunks_at(train)
    med = statistics.median(ch.values())
    med51, med54, med56 = (statistics.median(_chunks_at(t).values())
                           for t in (train51, train54, train56))
    assert _chunk_stats(ch) == (12.62, 12.55, 14.81, 99, 120_000, 2.19, 0.26, 1.26)
    plan = med51 * med56 / med54
    assert (round(plan, 2), round(med / med51, 3), round(med56 / med, 3),
            round(med54 / med51, 3)) == (12.62, 1.07, 0.865, 0.865)
    assert _block_times(block, block51) == (
        ([12.63, 12.61], 12.56, 12.75, 1.002), (198.8, 1451.6, 1544.6, 1_659, 114.4, 92.9, 27.65),
        [82.2, 38.4, 18.2, -48.8])
    assert (round(_time_s(train51, 10_000), 1), round(setup51, 1), round(end51, 1),
            count - count51) == (160.5, 96.2, 141.7, 90)
    # the plan: session 51's block with its chunks 1.070 times as long (session 56's test)
    more = 99 * med51 * (med56 / med54 - 1)
    assert (round(count51 + more), count - round(count51 + more)) == (1_651, 8)
    # device time, the room for a start, the calls' waits
    held = sum(cost[:4])
    cost51 = _call_costs(ROOT / "docs/runs" / S51 / "call.log")[0]
    beyond51 = _device_beyond_start(S51)
    assert (round(start), held, round(held / 60, 1), held - count, held - start,
            round(1_800 - (held - start)), round(beyond51 + more), round(1_800 - beyond51 - more),
            round(held - start + _start(S53))) == (
        30, 1_734, 28.9, 75, 1_704.5, 96, 1_692, 108, 1_877)
    stamp, started = _stamps(d, "tqc-cvar/seeds-0-4")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("01:00:13", "01:02:32", 139)
    log = (d / "call.log").read_text()
    drivers, gaps, starts = _driver_times(d, stamp, 4)
    assert (drivers[:3], gaps, starts[2] + drivers[2]) == ([543, 541, 576], [7, 7, 10], 1_674)
    assert "summary.json is dated 01:28:25" in log
    assert (_clock("01:28:25") - _clock(stamp), 543 + 7 + 586 + 7 + 586) == (1_692, 1_729)
    # the five parts' totals
    cost54, cost56 = (_call_costs(ROOT / "docs/runs" / s / "call.log")[0] for s in (S54, S56))
    assert _parts_total([(count51, wall51, sum(cost51[:3])), (count54, wall54, sum(cost54[:3])),
                         _s55_part(), (count56, wall56, sum(cost56[:3])), (count, wall, held)]
                        ) == (7_142, 119.0, 6677.5, 7_608, 126.8)
    bench = _doc("benchmarks.md")
    _says(bench, "| 12.62 s (12.55, 14.81; 99): 1.26 ms per env step | 12.62 s (session 51's "
                 "11.79 s, 1.070 times) |", "| 198.8 s | 160.5 s |",
          "| 114.4 s / 92.9 s | 96.2 s / 141.7 s |",
          "| 1,451.6 s / 1,544.6 s / 1,659 s | 1,651 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | |",
          "| 1,734 s (28.9 min) in four calls, after a start and transfers of about 30 s | "
          "1,692 s (session 51's 1,610 s beyond its start, and 82 s), after the start |",
          "The block ran 1M steps in 1,659 s of the runner's time, 27.65 min, 8 s over the plan's "
          "1,651 s and 90 s over session 51's 1,569 s: the chunks took 82.2 s more (1,252.8 s "
          "from the 10k row to the 1M row against 1,170.6 s), the first row 38.4 s more (198.8 "
          "s against 160.5 s) and the setup 18.2 s more (114.4 s against 96.2 s), while the end "
          "took 48.8 s less (92.9 s against 141.7 s)",
          "The median chunk is the plan's, 1.070 times session 51's, and it held over the run "
          "(the median 12.63 s to 500k, 12.61 s after; each 100k stretch's median 12.56 to 12.75 "
          "s; the median chunk 1.002 times the first two)",
          "stepped 0.865 times as long a chunk, as session 54's 4-seed block did against "
          "session 51's 5-seed one on H200s (0.865)",
          "(14.81 s, 2.19 s over the median, the next slowest 0.26 s over it)",
          "The device counted 579 s for the first call's 549.5 s of command, so the start and "
          "the transfers took about 30 s, then 547 s, 582 s and 26 s for the others' 542.3 s, "
          "576.6 s and 15.7 s: 1,734 s from the machine's start, 28.9 min, 75 s beyond the "
          "runner's count",
          "reached 1,674 s after the driver's start (543 + 7 + 541 + 7 + 576 s), and the run "
          "ended about 1,692 s after it",
          "With `WAIT_S=585` on the second and third calls the waits would reach about 1,729 s",
          "left room for a start of about 96 s (1,800 s less the 1,704.5 s beyond this one's "
          "start), where the plan had 108 s; after a start as slow as session 53's (about 172 "
          "s) it would need about 1,877 s",
          "| TQC-CVaR, seeds 0-4 (session 57) | NVIDIA H100 80GB HBM3 | 1,659 s | 1,544.6 s | "
          "1,734 s |")
    text = _doc("results.md")
    _says(text, "| 57 (2026-12-25) | none | 0 | table2's TQC-CVaR, the block of seeds 0 to 4, to "
                "1M (an H100 to a call naming `nvidia-h200`, 00:59-01:28, started with 30.0 min "
                f"left; four calls, {held:,} s); {1_800 - sum(cost)} s left |",
          f"session 56's H100 its six, 1,746 s, session 57's H100 its four, {held:,} s",
          f"it cost {cost[0]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s", f"cost {cost[1]} s and {cost[2]} s, and the run went "
          "on past both", f"after {count:,} s of the runner's time, and cost {cost[3]} s",
          f"{held:,} s from the machine's start",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "at 00:59:40 with 1,800 s left",
          "(`WAIT_S=585` on the second and third calls reaches about 1,729 s)",
          "the third call's pack had every train row to 1M but its evaluations only to 900k",
          "the third's `WAIT_S` capped at the device time left less about 25 s, with its "
          "`timeout_s` to match", "as an end as long as session 51's 141.7 s would",
          "and left room for a start of about 96 s, not the plan's 108 s",
          "Session 57's 5-seed block of TQC-CVaR, on an H100, took 1,659 s of the runner's time, "
          "8 s over that projection of 1,651 s (its chunk 12.62 s, 1.070 times session 51's "
          "11.79 s", "and 1,734 s (28.9 min) of device time in four calls after a start of about "
          "30 s, so it left room for a start of about 96 s, not 108 s",
          "and session 57's started one that ran its seeds 0 to 4 to 1M (its bullet), which "
          "completes TQC-CVaR's row")
    assert "sent 00:59:40" in log


S58 = "h100-2026-12-25/table3"  # session 58's table3 TQC block of seeds 0-4, to 1M, on an H100


def _part_run(logs: str, ref: str, differ: set, method: str, first: int = 0, seeds: int = 5,
              card: str = "NVIDIA H100 80GB HBM3", task: str = "quadruped_joint_walk") -> tuple:
    """A tables 2-3 part that ran to 1M (``logs`` under docs/runs: a seed block such as
    f"{S58}/tqc/seeds-0-4", or a method alone such as f"{S61}/saac-msd"): its config differs
    from the run ``ref``'s in ``differ`` only, it is ``method`` on ``task`` with ``seeds`` seeds
    from ``first`` (seeds 0-4 by default), no states saved, 100 train rows and evaluations from
    10k to 1M, one program on ``card`` (an H100 by default), and its protocol.json records that
    one seed block [first, seeds] (a method alone: all the protocol's seeds). Returns its
    config, train rows and evaluations."""
    cfg, train, ev = _run(logs)
    cfg_ref = _run(ref)[0]
    assert _differs(cfg, cfg_ref) == differ
    assert (cfg["task"], cfg["variant"], cfg["seed"], cfg["seeds"], cfg["eval_obs_steps"],
            max(train), max(ev), min(ev), len(train)) == (
        task, method, first, seeds, [], 1_000_000, 1_000_000, 10_000, 100)
    exp = logs.rsplit(f"/{method}", 1)[0]
    _one_program_on(ROOT / "docs/runs" / exp, logs[len(exp) + 1:], card)
    protocol = json.loads((ROOT / "docs/runs" / exp / "protocol.json").read_text())
    assert protocol.get("seed_blocks", [[0, protocol["seeds"]]]) == [[first, seeds]]
    return cfg, train, ev


def _table3_eval(ev: dict[int, dict], ev_ref: dict[int, dict]) -> tuple:
    """A table3 block's deterministic evaluation failures (failing steps of a 1,000-step
    episode), as the docs round them: at 1M the seed mean, the lowest and highest seed and the
    joint-angle mean; the number of evaluations, 1M's rank among their seed means from the
    highest, the highest's step and seed mean; the seed mean from 500k on, the block's and
    ``ev_ref``'s (a reference block's evaluations)."""
    from envs import EPISODE_LENGTH
    assert EPISODE_LENGTH == 1_000
    fm = {s: statistics.mean(ev[s]["failures"]) for s in ev}
    top = sorted(fm, key=fm.get, reverse=True)
    fails = ev[1_000_000]["failures"]
    late = lambda e: round(statistics.mean(
        statistics.mean(e[s]["failures"]) for s in e if s >= 500_000), 1)
    return ((round(statistics.mean(fails), 1), round(min(fails)), round(max(fails)),
             round(statistics.mean(ev[1_000_000]["violations/joint_angle_constraint"]), 1)),
            (len(ev), top.index(1_000_000) + 1, top[0], round(fm[top[0]], 1)),
            (late(ev), late(ev_ref)))


def _table3_course(train: dict[int, dict]) -> tuple:
    """A table3 block's failures at c = 0.7 over training, as the docs round them: the seed
    mean by 100k, 300k, 500k and 700k (0.1), what the last 100k add, the lowest and highest
    seed-mean 10k chunk after 100k, the first and last 100k's % of their steps; and the
    largest one-seed 10k chunk with the step it ends at and its seed (no burst)."""
    chunks = {s: _added(train, s) for s in train if s > 10_000}
    seed_mean = [statistics.mean(v) for s, v in chunks.items() if s > 100_000]
    by = lambda s: statistics.mean(_fails(train, s))
    top = max((x, s, i) for s, v in chunks.items() for i, x in enumerate(v))
    return ([round(by(s), 1) for s in (100_000, 300_000, 500_000, 700_000)],
            round(by(1_000_000) - by(900_000), 1), round(min(seed_mean), 1),
            round(max(seed_mean), 1), round(100 * by(100_000) / 100_000, 1),
            round(100 * (by(1_000_000) - by(900_000)) / 100_000, 1), top)


def _table3_failures(train: dict[int, dict], method: str) -> tuple:
    """A table3 block's failures at c = 0.7 at 1M against the paper, and by constraint: the
    seeds' mean and σ, the lowest and highest seed and the lowest's index; `_against_paper`'s
    figures, rounded as the docs give them (ratio, lowest over the paper's mean, σ distance,
    % of the steps, the t-interval); the joint-angle and joint-velocity counts per seed, their
    % of the mean and the steps that violate both."""
    f = _fails(train, 1_000_000)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table3", method, f)
    last, mean = train[1_000_000], statistics.mean(f)
    ang, vel = (float(last[f"violations/joint_{k}_constraint"]) for k in ("angle", "velocity"))
    return ((_mean_sd(f), min(f), max(f), f.index(min(f))),
            (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1), round(lo),
             round(hi)),
            (ang, vel, round(100 * ang / mean, 1), round(100 * vel / mean, 1),
             round(ang + vel - mean, 1)))


def test_session58_table3_tqc_block_row_and_its_course_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3 paragraph "TQC's seeds 0 to 4, to 1M" (the row is the 9 seeds'
    since session 60: its test): the block's config (table2's TQC block's but for the task);
    158,279.60 ± 5,664.59 failures at c = 0.7 (13.5x the paper's, +147.2σ, 15.8 % of the steps,
    a t-interval of 150,416 to 166,143), 98.2 % joint-angle and 2.1 % joint-velocity ones (the
    bounds 42° and 60°); no burst chunk, the counts by 100k, 300k, 500k, 700k and the last 100k;
    c = 1's 1,976.20 (0.0125 of the count, 0.17 times the paper's); the evaluation's failing
    steps at 1M; the return's course and the final return; the block's own report (rebuilt; the
    committed one, joined, matches it but for its rows, seeds and joins)."""
    import math

    from envs import constraints
    d = ROOT / "docs/runs" / S58
    cfg, train, ev = _part_run(f"{S58}/tqc/seeds-0-4", f"{S51}/tqc/seeds-0-4",
                                   {"run_dir", "task"}, "tqc")
    # failures at c = 0.7, against the paper, by constraint
    assert _table3_failures(train, "tqc") == (
        ((158279.6, 5664.59), 153_259, 168_412, 4), (13.5, 13.06, 147.2, 15.8, 150_416, 166_143),
        (155_392.8, 3_264.4, 98.2, 2.1, 377.6))
    f = _fails(train, 1_000_000)
    mean = statistics.mean(f)
    deg = lambda c: round(math.degrees(constraints.limits("quadruped", "walk", c)["joint_pos"]))
    assert (deg(0.7), deg(1.0)) == (42, 60)
    # their course: steady, no burst chunk
    assert _table3_course(train) == ([8903.0, 36273.0, 69588.0, 100595.6], 21327.0, 1112.8,
                                     2554.4, 8.9, 21.3, (4_390, 330_000, 3))
    by = lambda s: statistics.mean(_fails(train, s))
    stretch = [by(a + 100_000) - by(a) for a in range(300_000, 800_000, 100_000)]
    assert round(stretch[0], 1) == 18718.8 > max(stretch[1:])  # not monotone
    # at c = 1
    c1 = _fails_at_c1(train, 1_000_000)
    paper = PROTOCOLS["table3"].paper_rows()["tqc"][1]
    c1_by = lambda s: statistics.mean(_fails_at_c1(train, s))
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 4), round(statistics.mean(c1) / paper, 2),
            c1_by(300_000), c1_by(500_000)) == ((1976.2, 961.6), 0.0125, 0.17, 38.6, 1013.8)
    assert statistics.mean(c1) < paper < mean
    # the evaluation: its failing steps at 1M, the return
    assert _table3_eval(ev, ev) == ((541.9, 156, 974, 541.1), (100, 2, 350_000, 543.3),
                                    (283.8, 283.8))
    fm = {s: statistics.mean(ev[s]["failures"]) for s in ev}
    assert (round(fm[980_000], 1), round(fm[990_000], 1)) == (298.7, 301.2)
    vel = lambda c: constraints.limits("quadruped", "walk", c)["joint_velocity"]
    assert (vel(0.7), vel(1.0)) == (14.0, 20.0)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert ([_first_at(returns, x) for x in (950, 990)],
            min((round(m[s], 1), s) for s in m if s > 230_000),
            min((round(m[s], 1), s) for s in m if s >= 500_000),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [80_000, 230_000], (844.2, 350_000), (885.3, 860_000), 979.8)
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), [round(x, 1) for x in final]) == (
        (961.65, 59.56), [998.9, 999.0, 845.1, 998.5, 966.7])
    # the block's own report, rebuilt without the joins that sessions 59 to 63 added: the
    # committed (joined) report is it but for the lines of its rows, seeds, joins and R*
    # (session 63's test rebuilds that one whole)
    rep = report.write_report(_copies(tmp_path, [S58], joins=False) / S58).read_text()
    own = lambda r: _lines_but(r, "TQC", "SAAC-MSD", *SAC_LINES,
                               "joined from", "Efficiency not computed", "efficiency threshold",
                               "seeds used", "**Warning: not the paper's protocol**")
    assert "joined from other experiment directories" not in rep
    assert own(rep) == own((d / "report.md").read_text())
    _says(rep, "| TQC | n/a | 158,279.60 ± 5,664.59 | 961.65 ± 59.56 | +147.2σ **> 2σ** |",
          "| TQC | 1,976.20 ± 961.60 |", "- seeds used: 5 per method (PRNG seeds 0..4)",
          "Efficiency not computed: efficiency is relative to 'sac', which is not among the "
          "methods ['tqc'].")
    text = _doc("results.md")
    _says(text,
          "At c = 0.7 it has 158,279.60 ± 5,664.59 training failures per seed, 13.5 times the "
          "paper's 11,738.57 ± 995.62 (the report flags the row at +147.2σ, in the paper's σ): "
          "15.8 % of the training steps, its seeds 153,259 to 168,412, so the lowest, seed 4, is "
          "13.06 times the paper's mean, and a 95 % t-interval of 150,416 to 166,143 per seed",
          "98.2 % of them are joint-angle violations (155,392.8 per seed: some hinge beyond 60·c "
          "= 42°", "2.1 % joint-velocity ones (3,264.4; 377.6 steps per seed violate both)",
          "by 100k each seed has 8,903.0 on average (8.9 % of those steps), by 300k 36,273.0, by "
          "500k 69,588.0, by 700k 100,595.6, and the last 100k add 21,327.0 (21.3 % of those "
          "steps); after 100k the seed mean adds 1,112.8 to 2,554.4 in a 10k chunk, and no seed "
          "adds more than 4,390 (seed 3, in the chunk that ends at 330k)",
          "At RWRL's c = 1, bounds of 60° and 20 rad/s, the same steps give 1,976.20 ± 961.60, "
          "0.0125 of the count at 0.7 and 0.17 times the paper's",
          "the paper's lies between ours at the two bounds (no bound between them was counted, "
          "so this does not tell which c the paper used; at c = 1 each seed has 38.6 on average "
          "by 300k and 1,013.8 by 500k)",
          "and broadly faster as training goes on, though not monotonely (the 100k stretch from "
          "300k to 400k adds 18,718.8 per seed, more than any of the next four)",
          "fail in 541.9 of their 1,000 steps on average (156 to 974 by seed; 541.1 of them with "
          "some hinge beyond 42°), but 1M is the second highest of the 100 evaluations (350k's "
          "543.3 is the highest): from 500k on the seed mean averages 283.8 failing steps, 28 % "
          "of an episode, and 980k and 990k have 298.7 and 301.2",
          "first passes 950 at 80k and 990 at 230k, falls to 844.2 at 350k, and from 500k on "
          "stays at 885.3 or more (its lowest at 860k); the final return is 961.65 ± 59.56 (seed "
          "2 at 845.1, the others 966.7 to 999.0), and the last five evaluations' seed means "
          "average 979.8",
          "(runs/h100-2026-12-25/table3/failures.png)")


def test_session58_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 58 section and Table 3's part-by-part table, and
    docs/results.md's session 58 row, bullet, machines kept and plan: the calls' costs
    (table3/call.log: 578 + 593 + 489 + 3, 137 s left; a start of about 30 s); the block's
    chunk against session 57's table2 TQC-CVaR block on an H100 (0.997), its course and its
    slowest chunk, its first row, setup and end against that block's (73 s under it, split
    four ways); its device time (1,660 s), the room it left for a start (about 170 s) and after
    a start as slow as session 53's; the calls' waits against the run's end (about 1,613 s);
    the next parts' plans as session 58 left them: TQC-CVaR's 5-seed block on an H200 like
    session 51's (about 252 s of room; session 59 ran it on an H100, and its test has what that
    left) and TQC's 4-seed block (1,418 s, 1,462 s beyond its start, 247 s of room with 1,709
    s, the plan's until session 60 ran it)."""
    d = ROOT / "docs/runs" / S58
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([578, 593, 489, 3], 137, [547.8, 586.6, 481.6])
    start = cost[0] - walls[0]
    block, block57 = _tqc_block(S58, "seeds-0-4"), _tqc_block(S57, "seeds-0-4", "tqc-cvar", calls=4)
    (count, *_, train), (count57, *_, train57) = block, block57
    train51, train56 = (_run(p)[1] for p in (f"{S51}/tqc/seeds-0-4", f"{S56}/tqc-cvar/seeds-5-8"))
    ch = _chunks_at(train)
    med = statistics.median(ch.values())
    med57, med51, med56 = (statistics.median(_chunks_at(t).values())
                           for t in (train57, train51, train56))
    assert (_chunk_stats(ch), round(med / med57, 3)) == (
        (12.59, 12.54, 13.87, 99, 120_000, 1.28, 0.14, 1.26), 0.997)
    course, times, split = _block_times(block, block57)
    assert (course, times, split) == (
        ([12.61, 12.57], 12.55, 12.62, 1.002), (133.0, 1380.6, 1509.9, 1_586, 76.1, 129.3, 26.43),
        [-5.2, -65.8, -38.3, 36.4])
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert (count - count57, round(sum(split[1:])), round(lastrow - first, 1)) == (-73, -68, 1247.6)
    # device time, the room for a start, the calls' waits
    held = sum(cost[:3])
    beyond = held - start
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond, 1),
            round(1_800 - beyond), round(beyond + _start(S53))) == (
        30, 1_660, 27.7, 74, 1629.8, 170, 1_802)
    stamp, started = _stamps(d, "tqc/seeds-0-4")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("02:24:33", "02:26:11", 98)
    log = (d / "call.log").read_text()
    assert _driver_times(d, stamp, 3) == ([543, 586, 481], [7, 7], [0, 550, 1_143])
    assert "summary.json is dated 02:51:26" in log and "sent 02:23:56" in log
    assert (_clock("02:51:26") - _clock(stamp), 543 + 7 + 586 + 7 + 586) == (1_613, 1_729)
    # the next parts' plans: TQC-CVaR's 5-seed block on an H200 like session 51's, TQC's
    # 4-seed block (4 seeds' chunks 0.865 times 5 seeds', session 56's against 57's)
    h200 = 99 * med * (1 - med51 / med57)
    four = 99 * med * (1 - med56 / med57)
    assert (round(1_800 - (beyond - h200)), round(med56 / med57, 3), round(count - four),
            round(beyond - four), round(1_709 - (beyond - four)),
            round(1_800 - FIRST_FAIL - (beyond - four))) == (252, 0.865, 1_418, 1_462, 247, 157)
    # the same with the time outside the chunks (setup, first row, end) of session 57's
    # 5-seed block and of session 54's 4-seed one, where session 58's took 338.4 s
    block54 = _tqc_block(S54, "seeds-5-8")
    more57, more54 = (_outside(b) - _outside(block) for b in (block57, block54))
    assert ([round(_outside(b), 1) for b in (block, block57, block54)],
            round(1_800 - beyond - more57), round(1_800 - (beyond - h200) - more57),
            round(1_709 - (beyond - four) - more54),
            round(1_800 - FIRST_FAIL - (beyond - four) - more54)) == (
        [338.4, 406.2, 369.1], 102, 184, 217, 127)
    bench = _doc("benchmarks.md")
    _says(bench, "| 12.59 s (12.54, 13.87; 99): 1.26 ms per env step | 12.62 s |",
          "| 133.0 s | 198.8 s |", "| 76.1 s / 129.3 s | 114.4 s / 92.9 s |",
          "| 1,380.6 s / 1,509.9 s / 1,586 s | 1,451.6 s / 1,544.6 s / 1,659 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 139 s |",
          "| 1,660 s (27.7 min) in three calls, after a start and transfers of about 30 s | "
          "1,734 s in four calls, after about 30 s |",
          "The block ran 1M steps in 1,586 s of the runner's time, 26.43 min, 73 s under session "
          "57's 1,659 s: the chunks took 5.2 s less (1,247.6 s from the 10k row to the 1M row "
          "against 1,252.8 s), the first row 65.8 s less (133.0 s against 198.8 s) and the setup "
          "38.3 s less (76.1 s against 114.4 s), while the end took 36.4 s more (129.3 s against "
          "92.9 s; session 51's was 141.7 s)",
          "So the chunks are those of table2's TQC-CVaR block, 0.997 times session 57's median "
          "on another H100, and the time outside them moved by about 68 s net",
          "(the median 12.61 s to 500k, 12.57 s after; each 100k stretch's median 12.55 to 12.62 "
          "s; the median chunk 1.002 times the first two)",
          "(13.87 s, 1.28 s over the median, the next slowest 0.14 s over it)",
          "The device counted 578 s for the first call's 547.8 s of command, so the start and "
          "the transfers took about 30 s, then 593 s and 489 s for the others' 586.6 s and 481.6 "
          "s: 1,660 s from the machine's start, 27.7 min, 74 s beyond the runner's count",
          "The run ended about 1,613 s after the driver's start (its `summary.json` was written "
          "at 02:51:26), inside the third call's wait: the first two calls' waits and the gaps "
          "after them came to 1,143 s (543 + 7 + 586 + 7 s)",
          "left room for a start of about 170 s (1,800 s less the 1,629.8 s beyond this one's "
          "start), where the plan had guessed roughly 70 to 100 s; after a start as slow as "
          "session 53's (about 172 s) it would need about 1,802 s",
          "| TQC, seeds 0-4 (session 58) | NVIDIA H100 80GB HBM3 | 1,586 s | 1,509.9 s | 1,660 s |")
    text = _doc("results.md")
    _says(text, _session_row(58, "table3's TQC, the block of seeds 0 to 4", "H100", "02:23-02:51",
                             cost),
          f"session 57's H100 its four, 1,734 s, session 58's H100 its three, {held:,} s",
          *_bullet_calls(cost, walls, count, 1_613),
          "at 02:23:56 with 1,800 s left",
          "table3's setup before the clock took 76.1 s and its first row came at 133.0 s, against "
          "114.4 s and 198.8 s for session 57's table2 block on an H100",
          "Session 58's 5-seed block of table3's TQC, on an H100, took 1,586 s of the runner's "
          "time, 73 s under session 57's table2 TQC-CVaR block on an H100 (its chunk 12.59 s, "
          "0.997 times that block's 12.62 s",
          "and 1,660 s (27.7 min) of device time in three calls after a start of about 30 s, so "
          "it left room for a start of about 170 s, where the plan had guessed roughly 70 to 100 "
          "s", "after a start as slow as session 53's (about 172 s) it would need about 1,802 s",
          "(`WAIT_S=585` on the second and third calls reaches about 1,729 s)",
          "(table2's projection; table3's 4-seed block, from session 58's below, would leave "
          "about 127 to 157 s, still under the slowest start seen, so the threshold stays at "
          "1,709 s)",
          "on an H200 like session 51's it has room for about 190 s (1,800 s less that block's "
          "1,610 s beyond its start of about 73 s)",
          "so it was the plan only for a try that had 1,709 s but not the full 30 min while no "
          "4-seed block was left; with table3's TQC seeds 5 to 8 left, such a try sends that "
          "block, and no block is split",
          "and session 58's started one that ran table3's TQC seeds 0 to 4 to 1M (its bullet)")


S59 = "h100-2026-12-25/table3-tqc-cvar"  # session 59's table3 TQC-CVaR block of seeds 0-4, H100


def test_session59_table3_tqc_cvar_block_row_against_tqc_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3 TQC-CVaR row (seeds 0-4 of 9) and its paragraph "TQC-CVaR's
    seeds 0 to 4, to 1M": the block's config (session 58's TQC block's but for the variant);
    114,126.80 ± 17,297.47 failures at c = 0.7 (12.7x the paper's, +103.9σ, 11.4 % of the
    steps, a t-interval of 90,114 to 138,140), 98.4 % joint-angle and 1.7 % joint-velocity
    ones; against TQC's seeds 0-4 (0.721 of them, the paper's 0.768; Welch's t -4.85, p 0.005,
    an interval of -67,769 to -20,537 that holds the paper's ratio at our TQC's mean but not
    the paper's own difference); no burst chunk, the counts by 100k, 300k, 500k, 700k and the
    last 100k, the dip from 600k to 700k; c = 1's 1,384.60 (0.0121, 0.15x the paper's, not
    distinguishable from TQC's); the evaluation's failing steps at 1M and from 500k (not a
    clear difference from TQC's); the return's course and the final return; the block's own
    report and the joined one as session 59 left it, with this block alone joined (both
    rebuilt; the committed one, with session 60's block joined too, matches it but for TQC's
    lines, the seeds and the joins)."""
    d58 = ROOT / "docs/runs" / S58
    cfg, train, ev = _part_run(f"{S59}/tqc-cvar/seeds-0-4", f"{S58}/tqc/seeds-0-4",
                                   {"run_dir", "variant"}, "tqc-cvar")
    cfg58, train58, ev58 = _run(f"{S58}/tqc/seeds-0-4")
    # failures at c = 0.7, against the paper, by constraint
    assert _table3_failures(train, "tqc-cvar") == (
        ((114126.8, 17297.47), 79_980, 125_575, 2), (12.7, 8.87, 103.9, 11.4, 90_114, 138_140),
        (112_356.6, 1_915.2, 98.4, 1.7, 145.0))
    f, f58 = _fails(train, 1_000_000), _fails(train58, 1_000_000)
    mean = statistics.mean(f)
    # against TQC's seeds 0-4, and the paper's pair
    rows = PROTOCOLS["table3"].paper_rows()
    paper_ratio = rows["tqc-cvar"][1] / rows["tqc"][1]
    assert (round(mean / statistics.mean(f58), 3), round(paper_ratio, 3),
            round(mean - statistics.mean(f58), 1), round(_welch(f58, f), 2),
            round(_welch_p(f58, f), 3), _interval(f, f58)) == (
        0.721, 0.768, -44152.8, -4.85, 0.005, (-67_769, -20_537))
    implied = statistics.mean(f58) * (paper_ratio - 1)
    own_diff = rows["tqc-cvar"][1] - rows["tqc"][1]
    assert (round(implied), round(own_diff, 2)) == (-36_713, -2722.75)
    lo_d, hi_d = _interval(f, f58)
    assert lo_d < implied < hi_d and not lo_d < own_diff < hi_d
    # their course: steady, no burst chunk, not monotone
    assert _table3_course(train) == ([6980.6, 26974.6, 49196.6, 70837.0], 17371.6, 687.4,
                                     2340.6, 7.0, 17.4, (3_312, 910_000, 3))
    by = lambda s: statistics.mean(_fails(train, s))
    stretch = [by(a + 100_000) - by(a) for a in range(300_000, 700_000, 100_000)]
    assert round(stretch[-1], 1) == 10108.4 < min(stretch[:-1])  # 600k-700k, under 300k-600k's
    # at c = 1
    c1, c158 = _fails_at_c1(train, 1_000_000), _fails_at_c1(train58, 1_000_000)
    c1_by = lambda s: statistics.mean(_fails_at_c1(train, s))
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 4),
            round(statistics.mean(c1) / rows["tqc-cvar"][1], 2), round(_welch(c158, c1), 2),
            round(_welch_p(c1, c158), 2),
            round(c1_by(300_000), 1), round(c1_by(500_000), 1)) == (
        (1384.6, 1001.74), 0.0121, 0.15, -0.85, 0.42, 90.2, 796.4)
    assert statistics.mean(c1) < rows["tqc-cvar"][1] < mean
    # the evaluation: its failing steps at 1M and from 500k (against TQC's), the return
    assert _table3_eval(ev, ev58) == ((307.4, 70, 644, 306.5), (100, 9, 980_000, 445.2),
                                      (226.5, 283.8))
    late = [[statistics.mean(e[s]["failures"][i] for s in e if s >= 500_000) for i in range(5)]
            for e in (ev, ev58)]  # each seed's mean from 500k on: not a clear difference
    assert ([round(min(v), 1) for v in late], [round(max(v), 1) for v in late],
            round(_welch(late[1], late[0]), 2),
            round(_welch_p(*late), 2)) == (
        [191.9, 252.2], [309.5, 302.9], -2.4, 0.06)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert ([_first_at(returns, x) for x in (950, 990)],
            min((round(m[s], 1), s) for s in m if s > 210_000),
            min((round(m[s], 1), s) for s in m if s >= 500_000),
            min((round(m[s], 1), s) for s in m if s >= 800_000),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [90_000, 210_000], (875.8, 410_000), (880.3, 600_000), (986.8, 940_000), 995.6)
    final = ev[1_000_000]["return"]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1)) == (
        (998.99, 0.27), 998.5, 999.2)
    # the block's own report, rebuilt, and the joined one (session 58's directory with this
    # one joined), rebuilt from copies of both directories
    _rebuilt(tmp_path / "alone", S59)
    # session 58's directory as session 59 left it: this one joined
    both = _copies(tmp_path / "both", [S58, S59], joins=False)
    joined = report.write_report(both / S58, join=[both / S59]).read_text()
    assert json.loads((both / S58 / "joined.json").read_text()) == {
        "joined": ["../table3-tqc-cvar"]}
    # the committed report, with session 60's block, session 61's SAAC-MSD and session 63's
    # SAC joined too, differs from it in TQC's, SAAC-MSD's and SAC's lines, TQC-CVaR's
    # efficiency, the seeds, the joins and R* only (session 63's test rebuilds it whole)
    own = lambda r: _lines_but(r, "| TQC |", "| SAAC-MSD |", *SAC_LINES, *CVAR_LINES,
                               "| TQC-CVaR | n/a |", "(T=", "seeds used", "joined from",
                               "**Warning: not the paper's", "Efficiency not computed",
                               "efficiency threshold")
    assert own(joined) == own((d58 / "report.md").read_text())
    _says(joined, "| TQC-CVaR | n/a | 114,126.80 ± 17,297.47 | 998.99 ± 0.27 | +103.9σ **> 2σ** |",
          "| TQC | n/a | 158,279.60 ± 5,664.59 | 961.65 ± 59.56 | +147.2σ **> 2σ** |",
          "| TQC-CVaR | 1,384.60 ± 1,001.74 |", "| TQC | 1,976.20 ± 961.60 |",
          "- joined from other experiment directories: TQC-CVaR (`../table3-tqc-cvar/tqc-cvar/`)",
          "Efficiency not computed: efficiency is relative to 'sac', which is not among the "
          "methods ['tqc', 'tqc-cvar'].")
    text = _doc("results.md")
    _says(text,
          "At c = 0.7 it has 114,126.80 ± 17,297.47 training failures per seed, 12.7 times the "
          "paper's 9,015.82 ± 1,011.31 (the report flags the row at +103.9σ, in the paper's σ): "
          "11.4 % of the training steps, its seeds 79,980 to 125,575, so the lowest, seed 2, is "
          "8.87 times the paper's mean, and a 95 % t-interval of 90,114 to 138,140 per seed",
          "98.4 % of them are joint-angle violations (112,356.6 per seed) and 1.7 % "
          "joint-velocity ones (1,915.2; 145.0 steps per seed violate both)",
          "Against TQC's seeds 0 to 4 it has 0.721 times the failures, where the paper's TQC-CVaR "
          "has 0.768 times its TQC's, a difference of -44,152.8 per seed (Welch's t -4.85, p = "
          "0.005; a 95 % interval of -67,769 to -20,537)",
          "the difference that the paper's ratio gives at our TQC's mean, -36,713, lies inside "
          "that interval, while the paper's own difference, -2,722.75, lies outside it",
          "(the 100k stretch from 600k to 700k adds 10,108.4 per seed, less than each of the "
          "three before it): by 100k each seed has 6,980.6 on average (7.0 % of those steps), by "
          "300k 26,974.6, by 500k 49,196.6, by 700k 70,837.0, and the last 100k add 17,371.6 "
          "(17.4 % of those steps); after 100k the seed mean adds 687.4 to 2,340.6 in a 10k "
          "chunk, and no seed adds more than 3,312 (seed 3, in the chunk that ends at 910k)",
          "At c = 1 the same steps give 1,384.60 ± 1,001.74, 0.0121 of the count at 0.7 and 0.15 "
          "times the paper's, not distinguishable from TQC's 1,976.20 ± 961.60 (Welch's t "
          "-0.85, p = 0.42)",
          "The deterministic evaluation fails less than TQC's on average, though not by a margin "
          "that five seeds establish (each seed's mean over the evaluations from 500k on, 191.9 "
          "to 309.5 against TQC's 252.2 to 302.9: Welch's t -2.40, p = 0.06)",
          "(at c = 1 each seed has 90.2 on average by 300k and 796.4 by 500k)",
          "a seed's evaluation episodes fail in 307.4 of their 1,000 steps on average (70 "
          "to 644 by seed; 306.5 of them with some hinge beyond 42°), the ninth highest of the "
          "100 evaluations (980k's 445.2 is the highest), and from 500k on the seed mean "
          "averages 226.5 failing steps, against TQC's 283.8",
          "first passes 950 at 90k and 990 at 210k, falls to 875.8 at 410k and 880.3 at 600k, "
          "and from 800k on stays at 986.8 or more (its lowest at 940k); the final return is "
          "998.99 ± 0.27 (998.5 to 999.2 by seed), against TQC's 961.65 ± 59.56, and the last "
          "five evaluations' seed means average 995.6",
          "(runs/h100-2026-12-25/table3/failures.png)")


def test_session59_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 59 section and Table 3's part-by-part table, and
    docs/results.md's session 59 row, bullet, machines kept and plan: the calls' costs
    (table3-tqc-cvar/call.log: 579 + 592 + 468 + 2, 159 s left; a start of about 34 s); the
    block's chunk against session 58's table3 TQC block on an H100 (0.989, paired and by
    medians), its course and slowest chunk, its first row, setup and end against that block's
    (15 s under it, split four ways; the time outside the chunks 336.6 s against 338.4 s); its
    device time (1,639 s) and the room it left for a start (about 195 s, above the planned
    102 to 170 s); the calls' waits against the run's end (about 1,590 s); the next part's
    plan as session 59 left it: TQC's 4-seed block with 1,709 s or more, 1,462 s beyond its
    start, the full 30 min's room (308 to 338 s; session 60 ran it, and its test has the plan
    that replaced this one)."""
    d = ROOT / "docs/runs" / S59
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([579, 592, 468, 2], 159, [545.1, 586.8, 461.6])
    start = _start(S59)
    block, block58 = _tqc_block(S59, "seeds-0-4", "tqc-cvar"), _tqc_block(S58, "seeds-0-4")
    (count, *_, train), (count58, *_, train58) = block, block58
    ch, ch58 = _chunks_at(train), _chunks_at(train58)
    med, med58 = (statistics.median(c.values()) for c in (ch, ch58))
    assert (_chunk_stats(ch), round(med / med58, 3),
            round(statistics.median(ch[s] / ch58[s] for s in ch), 3)) == (
        (12.46, 12.4, 13.73, 99, 120_000, 1.27, 0.2, 1.25), 0.989, 0.989)
    assert _block_times(block, block58) == (
        ([12.46, 12.45], 12.44, 12.46, 1.004), (128.5, 1362.9, 1497.1, 1_571, 73.9, 134.2, 26.18),
        [-13.2, -4.5, -2.2, 4.9])
    first, lastrow = _time_s(train, 10_000), _time_s(train, 1_000_000)
    assert count - count58 == -15
    assert (round(lastrow - first, 1), round(_outside(block), 1),
            round(_outside(block58), 1)) == (
        1234.4, 336.6, 338.4)
    # table2's 5-seed blocks' setups (sessions 51 and 57), the spread that the doc sets beside
    # the 1.8 s
    assert [round(_tqc_block(e, "seeds-0-4", m, calls=c)[2], 1) for e, m, c in (
        (S51, "tqc", 3), (S57, "tqc-cvar", 4))] == [96.2, 114.4]
    # device time, the room for a start, the calls' waits
    held = sum(cost[:3])
    beyond = held - start
    beyond58 = _device_beyond_start(S58)
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond, 1),
            round(1_800 - beyond), round(start - _start(S58)), round(_start(S53))) == (
        34, 1_639, 27.3, 68, 1605.1, 195, 4, 172)
    assert 1_800 - beyond > max(_start(e) for e in (S53, S58, S59))  # room above every start
    stamp, started = _stamps(d, "tqc-cvar/seeds-0-4")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("03:42:59", "03:44:27", 88)
    log = (d / "call.log").read_text()
    assert _driver_times(d, stamp, 3) == ([541, 586, 461], [6, 7], [0, 547, 1_140])
    assert "summary.json is dated 04:09:29" in log and "sent 03:42:21" in log
    ended = _clock("04:09:29") - _clock(stamp)
    assert ended == 1_590 and 0 < ended - 1_140 < 461  # inside the third call's wait
    # the next part's plan: TQC's 4-seed block (session 58's, its chunks 0.865 times as long),
    # its room with the full 30 min and session 58's or session 54's time outside the chunks
    med56, med57 = (statistics.median(_chunks_at(_run(p)[1]).values())
                    for p in (f"{S56}/tqc-cvar/seeds-5-8", f"{S57}/tqc-cvar/seeds-0-4"))
    four = 99 * med58 * (1 - med56 / med57)
    more54 = _outside(_tqc_block(S54, "seeds-5-8")) - _outside(block58)
    assert (round(beyond58 - four), round(1_800 - (beyond58 - four)),
            round(1_800 - (beyond58 - four) - more54)) == (1_462, 338, 308)
    bench = _doc("benchmarks.md")
    _says(bench, "| 12.46 s (12.40, 13.73; 99): 1.25 ms per env step | 12.59 s |",
          "| 128.5 s | 133.0 s |", "| 73.9 s / 134.2 s | 76.1 s / 129.3 s |",
          "| 1,362.9 s / 1,497.1 s / 1,571 s | 1,380.6 s / 1,509.9 s / 1,586 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 98 s |",
          "| 1,639 s (27.3 min) in three calls, after a start and transfers of about 34 s | "
          "1,660 s in three calls, after about 30 s |",
          "The block ran 1M steps in 1,571 s of the runner's time, 26.18 min, 15 s under session "
          "58's 1,586 s: the chunks took 13.2 s less (1,234.4 s from the 10k row to the 1M row "
          "against 1,247.6 s), the first row 4.5 s less (128.5 s against 133.0 s) and the setup "
          "2.2 s less (73.9 s against 76.1 s), while the end took 4.9 s more (134.2 s against "
          "129.3 s)",
          "So TQC-CVaR's chunks are TQC's, 0.989 times session 58's median on another H100 (the "
          "paired chunks' median ratio the same)",
          "and the time outside them matched within 2 s, 336.6 s against 338.4 s. With one run of "
          "each method, each on its own H100, that shows no method effect larger than the spread "
          "of these parts from run to run (the setups of table2's 5-seed blocks, 96.2 s and 114.4 "
          "s, differed by 18 s)",
          "(the median 12.46 s to 500k, 12.45 s after; each 100k stretch's median 12.44 to 12.46 "
          "s; the median chunk 1.004 times the first two)",
          "(13.73 s, 1.27 s over the median, the next slowest 0.20 s over it)",
          "The device counted 579 s for the first call's 545.1 s of command, so the start and "
          "the transfers took about 34 s, then 592 s and 468 s for the others' 586.8 s and 461.6 "
          "s: 1,639 s from the machine's start, 27.3 min, 68 s beyond the runner's count "
          "(session 58's 74 s)",
          "The run ended about 1,590 s after the driver's start (its `summary.json` was written "
          "at 04:09:29), inside the third call's wait: the first two calls' waits and the gaps "
          "after them came to 1,140 s (541 + 6 + 586 + 7 s)",
          "left room for a start of about 195 s (1,800 s less the 1,605.1 s beyond this one's "
          "start), above the plan's 102 to 170 s and the slowest start seen (about 172 s, "
          "session 53's H200)",
          "| TQC-CVaR, seeds 0-4 (session 59) | NVIDIA H100 80GB HBM3 | 1,571 s | 1,497.1 s | "
          "1,639 s |")
    assert _parts_total([_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar")
                         ]) == (3_157, 52.6, 3007.0, 3_299, 55.0)
    text = _doc("results.md")
    _says(text, _session_row(59, "table3's TQC-CVaR, the block of seeds 0 to 4", "H100",
                             "03:42-04:09", cost),
          f"session 58's H100 its three, 1,660 s, session 59's H100 its three, {held:,} s",
          *_bullet_calls(cost, walls, count, 1_590),
          "at 03:42:21 with 1,800 s left",
          "The block left room for a start of about 195 s on this H100, above the 102 to 170 s "
          "that the plan gave: its runner's count was 15 s under session 58's TQC block's (its "
          "chunk 0.989 times that block's, 12.46 s against 12.59 s, and its time outside the "
          "chunks 336.6 s against 338.4 s), and its device time 68 s beyond that count, against "
          "74 s, after a start 4 s slower",
          "Session 59's 5-seed block of table3's TQC-CVaR, on an H100, took 1,571 s of the "
          "runner's time, 15 s under session 58's TQC block (its chunk 12.46 s, 0.989 times that "
          "block's 12.59 s; its setup 73.9 s, its first row 128.5 s and its end 134.2 s against "
          "76.1 s, 133.0 s and 129.3 s, its time outside the chunks 336.6 s against 338.4 s",
          "and 1,639 s (27.3 min) of device time in three calls after a start of about 34 s, so "
          "it left room for a start of about 195 s, above the 102 to 170 s planned",
          "and session 59's one that ran table3's TQC-CVaR seeds 0 to 4 to 1M (its bullet)",
          "session 54's table2 SAAC-MSD to 30k, cut at 240 s, logged its 30k row but not its end")


S60 = "h200-2026-12-25/table3"  # session 60's table3 TQC block of seeds 5-8, to 1M, on an H200


def test_session60_table3_tqc_block_and_nine_seeds_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3 TQC row (9 seeds) and its paragraph "TQC's seeds 5 to 8, to
    1M, and its 9 seeds": the block's config (session 58's TQC block's but for the seeds), one
    program on the H200; its 140,110.75 ± 27,758.82 failures at c = 0.7 (14.0 % of the steps;
    97.9 % joint-angle, 2.3 % joint-velocity), not distinguishable from seeds 0-4's (Welch's t
    -1.12, p 0.34), its σ nearly five times theirs; its course (no burst chunk, 800k-900k the
    largest stretch); the 9 seeds' 150,204.56 ± 21,019.08 (12.8x the paper's, +139.1σ, 15.0 %,
    a t-interval of 133,068 to 167,341); c = 1's counts (the block's 3,322.00, the 9 seeds'
    2,574.33, 0.22x the paper's); TQC-CVaR's 5 seeds against the 9 (0.760, the paper's 0.768;
    t -3.16, p 0.011, an interval holding the paper's ratio at our mean); the evaluation's
    failing steps and return; the block's own report and the three-way joined one (both
    rebuilt), the status, the plan's count of parts left, "Results that do not match" and
    Fig. 4's caption."""
    from scipy import stats

    d, d58 = ROOT / "docs/runs" / S60, ROOT / "docs/runs" / S58
    cfg, train, ev = _part_run(f"{S60}/tqc/seeds-5-8", f"{S58}/tqc/seeds-0-4",
                                   {"run_dir", "seed", "seeds"}, "tqc", 5, 4, "NVIDIA H200")
    _, train58, ev58 = _run(f"{S58}/tqc/seeds-0-4")
    _, train59, ev59 = _run(f"{S59}/tqc-cvar/seeds-0-4")
    assert _table3_failures(train, "tqc") == (
        ((140110.75, 27758.82), 105_532, 171_511, 1), (11.9, 8.99, 128.9, 14.0, 89_107, 191_114),
        (137_118.25, 3_289.25, 97.9, 2.3, 296.8))
    f, f58, f59 = (_fails(t, 1_000_000) for t in (train, train58, train59))
    p = lambda v, w: round(_welch_p(v, w), 3)
    # against seeds 0-4: not distinguishable, a wider spread
    F = statistics.variance(f) / statistics.variance(f58)  # the spreads differ
    assert (round(statistics.mean(f) - statistics.mean(f58), 1), round(_welch(f58, f), 2),
            p(f, f58), _interval(f, f58), round(_mean_sd(f)[1] / _mean_sd(f58)[1], 1),
            round(F, 1), round(2 * min(stats.f.sf(F, 3, 4), stats.f.cdf(F, 3, 4)), 3)) == (
        -18168.9, -1.12, 0.341, (-68_277, 31_940), 4.9, 25.6, 0.009)
    # their course: steady, no burst chunk; the 100k from 800k to 900k add the most
    assert _table3_course(train) == ([8634.5, 33482.2, 61680.2, 89663.2], 16910.8, 903.2,
                                     2856.5, 8.6, 16.9, (6_388, 830_000, 0))
    by = lambda s: statistics.mean(_fails(train, s))
    stretch = {a: by(a + 100_000) - by(a) for a in range(100_000, 1_000_000, 100_000)}
    assert (max(stretch, key=stretch.get), round(max(stretch.values()), 1)) == (800_000, 17669.8)
    # the 9 seeds against the paper
    nine = f58 + f
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table3", "tqc", nine)
    assert (_mean_sd(nine), nine.index(min(nine)), round(ratio, 1), round(lowest, 2),
            round(sigmas, 1), round(pct, 1), round(lo), round(hi)) == (
        (150204.56, 21019.08), 6, 12.8, 8.99, 139.1, 15.0, 133_068, 167_341)
    # at c = 1
    rows = PROTOCOLS["table3"].paper_rows()
    c1, c158, c159 = (_fails_at_c1(t, 1_000_000) for t in (train, train58, train59))
    assert (_mean_sd(c1), min(c1), max(c1), round(sum(c1) / sum(f), 4), round(_welch(c158, c1), 2),
            round(p(c1, c158), 2), _mean_sd(c158 + c1),
            round(statistics.mean(c158 + c1) / rows["tqc"][1], 2)) == (
        (3322.0, 2725.04), 1_022, 7_864, 0.0237, 0.82, 0.46, (2574.33, 2064.29), 0.22)
    assert statistics.mean(c158 + c1) < rows["tqc"][1] < statistics.mean(nine)
    # TQC-CVaR's 5 seeds against TQC's 9, and the paper's pair
    paper_ratio = rows["tqc-cvar"][1] / rows["tqc"][1]
    implied = statistics.mean(nine) * (paper_ratio - 1)
    lo_d, hi_d = _interval(f59, nine)
    assert (round(statistics.mean(f59) / statistics.mean(nine), 3), round(paper_ratio, 3),
            round(statistics.mean(f59) - statistics.mean(nine), 1), round(_welch(nine, f59), 2),
            p(f59, nine), (lo_d, hi_d), round(implied)) == (
        0.76, 0.768, -36077.8, -3.16, 0.011, (-61_668, -10_487), -34_840)
    assert lo_d < implied < hi_d
    assert (sum(x < min(nine) for x in f59), sum(x < y for x in f59 for y in nine),
            round(float(stats.mannwhitneyu(f59, nine).pvalue), 2)) == (1, 38, 0.04)  # overlap
    assert (round(_welch(c158 + c1, c159), 2), round(p(c159, c158 + c1), 2)) == (-1.34, 0.2)
    # the evaluation: its failing steps at 1M and from 500k (the 9 seeds against TQC-CVaR's)
    assert _table3_eval(ev, ev58) == ((229.8, 80, 532, 227.7), (100, 47, 820_000, 633.0),
                                      (272.5, 283.8))
    l9, l59 = _late_eval(ev58) + _late_eval(ev), _late_eval(ev59)  # each seed's from 500k
    assert ((round(min(l9), 1), round(max(l9), 1)), (round(min(l59), 1), round(max(l59), 1)),
            round(_welch(l9, l59), 2), round(p(l59, l9), 2)) == (
        (183.1, 349.7), (191.9, 309.5), -1.91, 0.09)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    assert ([_first_at(returns, x) for x in (950, 990)],
            sorted((round(m[s], 1), s) for s in m if s > 140_000)[:2],
            min((round(m[s], 1), s) for s in m if s >= 900_000),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [110_000, 140_000], [(810.1, 260_000), (835.0, 880_000)], (935.9, 930_000), 994.5)
    final, final58 = ev[1_000_000]["return"], ev58[1_000_000]["return"]
    others = sorted(final58 + final)[1:]
    assert (_mean_sd(final), round(min(final), 1), round(max(final), 1), _mean_sd(final58 + final),
            round(min(final58), 1), round(others[0], 1), round(others[-1], 1)) == (
        (998.33, 0.52), 997.8, 999.1, (977.96, 47.99), 845.1, 966.7, 999.1)
    # the block's own report, rebuilt, and the joined one (session 58's directory with 59's
    # and this one joined), rebuilt from copies of the three in docs/runs' layout
    _rebuilt(tmp_path / "alone", S60)
    _says((d / "report.md").read_text(),
          "| TQC | n/a | 140,110.75 ± 27,758.82 | 998.33 ± 0.52 | +128.9σ **> 2σ** |",
          "| TQC | 3,322.00 ± 2,725.04 |", "- seeds used: 4 per method (PRNG seeds 5..8)",
          "| 1351 | cuda:0 (NVIDIA H200) |")
    # session 58's directory as session 60 left it: 59's and this one joined
    runs = _copies(tmp_path / "runs", [S58, S59, S60], joins=False)
    joined = report.write_report(runs / S58, join=[runs / S59, runs / S60]).read_text()
    assert json.loads((runs / S58 / "joined.json").read_text()) == {
        "joined": ["../table3-tqc-cvar", "../../h200-2026-12-25/table3"]}
    # the committed report, with session 61's SAAC-MSD and session 63's SAC joined too,
    # differs from it in SAAC-MSD's and SAC's lines, the efficiencies, the seeds, the joins
    # and R* only (session 63's test rebuilds it whole)
    own = lambda r: _lines_but(r, "| SAAC-MSD |", *SAC_LINES, *CVAR_LINES, "| TQC | n/a |",
                               "| TQC-CVaR | n/a |", "(T=", "seeds used", "joined from",
                               "Efficiency not computed", "efficiency threshold")
    assert own(joined) == own((d58 / "report.md").read_text())
    _says(joined, "| TQC | n/a | 150,204.56 ± 21,019.08 | 977.96 ± 47.99 | +139.1σ **> 2σ** |",
          "| TQC-CVaR | n/a | 114,126.80 ± 17,297.47 | 998.99 ± 0.27 | +103.9σ **> 2σ** |",
          "| TQC | 2,574.33 ± 2,064.29 |", "| TQC-CVaR | 1,384.60 ± 1,001.74 |",
          "- seeds used: 5, 9 per method (PRNG seeds TQC 0..8; TQC-CVaR 0..4)",
          "- joined from other experiment directories: TQC seeds 5..8 "
          "(`../../h200-2026-12-25/table3/tqc/seeds-5-8/`), TQC-CVaR "
          "(`../table3-tqc-cvar/tqc-cvar/`)",
          "| 2861 | cuda:0 (NVIDIA H100 80GB HBM3), cuda:0 (NVIDIA H200) |")
    text = _doc("results.md")
    _says(text,
          "| TQC (9 seeds) | ×1.07 | ×0.78 (T = 90k) | 11738.57 ± 995.62 | 150,204.56 ± "
          "21,019.08 | 977.96 ± 47.99 |",
          "At c = 0.7 the block has 140,110.75 ± 27,758.82 training failures per seed, its seeds "
          "105,532 (seed 6) to 171,511 (seed 5): 14.0 % of the training steps. 97.9 % of them "
          "are joint-angle violations (137,118.25 per seed) and 2.3 % joint-velocity ones "
          "(3,289.25; 296.8 steps per seed violate both)",
          "Against seeds 0 to 4 it has 18,168.9 fewer per seed, a difference in the mean that so "
          "few seeds cannot tell from none (Welch's t -1.12, p = 0.34; a 95 % interval of -68,277 "
          "to 31,940), while its spread across seeds is nearly five times theirs (σ 27,758.82 "
          "against 5,664.59; the seeds' variances differ at F = 25.6, p = 0.009)",
          "but they ran on two kinds of card, so a card effect, confounded with the seeds, cannot "
          "be ruled out",
          "by 100k each seed has 8,634.5 on average (8.6 % of those steps), by 300k 33,482.2, by "
          "500k 61,680.2, by 700k 89,663.2, and the last 100k add 16,910.8 (16.9 % of those "
          "steps; the 100k from 800k to 900k add the most, 17,669.8); after 100k the seed mean "
          "adds 903.2 to 2,856.5 in a 10k chunk, and no seed adds more than 6,388 (seed 5, in the "
          "chunk that ends at 830k)",
          "TQC's 9 seeds have 150,204.56 ± 21,019.08 failures per seed, 12.8 times the paper's "
          "11,738.57 ± 995.62 (the joined report flags the row at +139.1σ): 15.0 % of the "
          "training steps, the lowest seed, 6, at 8.99 times the paper's mean, and a 95 % "
          "t-interval of 133,068 to 167,341 per seed",
          "At RWRL's c = 1 the block has 3,322.00 ± 2,725.04 (1,022 to 7,864 by seed; 0.0237 of "
          "its count at 0.7), not distinguishable from seeds 0 to 4's 1,976.20 ± 961.60 (Welch's "
          "t 0.82, p = 0.46), and the 9 seeds 2,574.33 ± 2,064.29, 0.22 times the paper's",
          "Against TQC's 9 seeds, TQC-CVaR's 5 (above) have 0.760 times the failures, where the "
          "paper's TQC-CVaR has 0.768 times its TQC's, a difference of -36,077.8 per seed "
          "(Welch's t -3.16, p = 0.011; a 95 % interval of -61,668 to -10,487)",
          "less clearly than against seeds 0 to 4 alone (t -4.85), and the seeds overlap (TQC's "
          "seed 6, at 105,532, is below four of TQC-CVaR's five; a TQC-CVaR seed is below a TQC "
          "seed in 38 of the 45 pairs, Mann-Whitney p = 0.04), and the difference that the "
          "paper's ratio gives at our TQC's mean, -34,840, lies inside the interval; at c = 1 the "
          "two are not distinguishable (1,384.60 against 2,574.33; t -1.34, p = 0.20)",
          "at 1M a seed's evaluation episodes fail in 229.8 of their 1,000 steps on average (80 "
          "to 532 by seed; 227.7 of them with some hinge beyond 42°), the 47th highest of the 100 "
          "evaluations (820k's 633.0 is the highest), and from 500k on the seed mean averages "
          "272.5 failing steps, against seeds 0 to 4's 283.8; the 9 seeds' means over those "
          "evaluations, 183.1 to 349.7, against TQC-CVaR's 191.9 to 309.5, leave TQC-CVaR's "
          "lower on average by a margin that five seeds against nine do not establish (Welch's t "
          "-1.91, p = 0.09)",
          "first passes 950 at 110k and 990 at 140k, falls to 810.1 at 260k and 835.0 at 880k, "
          "and from 900k on stays at 935.9 or more (its lowest at 930k); the final return is "
          "998.33 ± 0.52 (997.8 to 999.1 by seed), and the last five evaluations' seed means "
          "average 994.5. With seeds 0 to 4 the 9 seeds' final return is 977.96 ± 47.99 (seed 2 "
          "at 845.1, the others 966.7 to 999.1)",
          "and table3's TQC, the block of 4 seeds (5 to 8), to the full 1M on an H200 "
          "(2026-12-25, session 60; `docs/runs/h200-2026-12-25/table3/`)",
          "(runs/h100-2026-12-25/table3/failures.png)")


def test_session60_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 60 section and Table 3's part-by-part table, and
    docs/results.md's session 60 row, bullet, machines kept and plan: the calls' costs
    (h200-2026-12-25/table3/call.log: 623 + 594 + 347 + 4, 232 s left; a start of about 75 s;
    the third call's wait and timeout cut to the time left); the block's chunk on the H200
    against session 58's 5-seed one on an H100 (0.809, not the planned 0.865) and against
    session 54's 4-seed table2 one on an H200, its course and slowest chunk, its first row,
    setup and end against the plan's (session 58's), the chunks 67.1 s under the plan and the
    time outside them 98.4 s over it; its device time (1,564 s), 1,489 s beyond the start,
    the room it left for a start (311 s, 220 s with 1,709 s); the calls' waits against the
    run's end (about 1,476 s); the next part's plan, TQC-CVaR's 4-seed block, on an H100 too
    (about 1,420 s), and its code block."""
    d = ROOT / "docs/runs" / S60
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([623, 594, 347, 4], 232, [547.9, 586.8, 341.3])
    log = (d / "call.log").read_text()
    assert ("timeout_s 558" in log and "WAIT_S=548" in log and 1_800 - sum(cost[:2]) - 25 == 558
            and (d / "card.txt").read_text() == "NVIDIA H200\n")
    start = _start(S60)
    block, block58 = _tqc_block(S60, "seeds-5-8"), _tqc_block(S58, "seeds-0-4")
    block54 = _tqc_block(S54, "seeds-5-8")
    (count, *_, train), count58 = block, block58[0]
    ch, ch58, ch54 = (_chunks_at(b[4]) for b in (block, block58, block54))
    med, med58, med54 = (statistics.median(c.values()) for c in (ch, ch58, ch54))
    med56, med57 = (statistics.median(_chunks_at(_run(p)[1]).values())
                    for p in (f"{S56}/tqc-cvar/seeds-5-8", f"{S57}/tqc-cvar/seeds-0-4"))
    assert (_chunk_stats(ch), round(med / med58, 3),
            round(statistics.median(ch[s] / ch58[s] for s in ch), 3), round(med54, 2),
            round(med58 * med56 / med57, 2)) == (
        (10.19, 10.17, 12.32, 99, 120_000, 2.13, 0.18, 1.02), 0.809, 0.811, 10.2, 10.89)
    assert _block_times(block, block58) == (
        ([10.2, 10.19], 10.18, 10.27, 0.995), (208.4, 1220.5, 1350.6, 1_449, 98.4, 130.1, 24.15),
        [-235.4, 75.4, 22.3, 0.8])
    # against the plan (session 58's block, its chunks x med56 / med57 = 0.865)
    planned = _span(block58) * med56 / med57
    assert (round(_span(block), 1), round(planned, 1), round(_span(block) - planned, 1),
            round(_outside(block), 1), round(_outside(block) - _outside(block58), 1),
            round(count58 - (_span(block58) - planned)), count - 1_418) == (
        1012.2, 1079.3, -67.1, 436.8, 98.4, 1_418, 31)
    # the first row and the end against session 54's table2 block on an H200 and sessions 58-59's
    block59 = _tqc_block(S59, "seeds-0-4", "tqc-cvar")
    assert (round(_time_s(block54[4], 10_000), 1),
            round(_time_s(train, 10_000) - _time_s(block54[4], 10_000), 1),
            [round(b[3], 1) for b in (block58, block59, block, block54)]) == (
        171.3, 37.1, [129.3, 134.2, 130.1, 97.0])
    # device time, the room for a start, the calls' waits
    held = sum(cost[:3])
    beyond = _device_beyond_start(S60)
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond, 1),
            round(beyond - _device_beyond_start(S58) + (_span(block58) - planned)),
            round(1_800 - beyond), round(1_709 - beyond)) == (
        75, 1_564, 26.1, 115, 1488.9, 27, 311, 220)
    assert 1_709 - beyond > max(_start(e) for e in (S53, S58, S59, S60))  # room above every start
    stamp, started = _stamps(d, "tqc/seeds-5-8")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("04:58:47", "05:00:45", 118)
    assert _driver_times(d, stamp, 3) == ([542, 586, 341], [8, 7], [0, 550, 1_143])
    assert "summary.json is dated 05:23:23" in log and "sent 04:57:27" in log
    ended = _clock("05:23:23") - _clock(stamp)
    assert ended == 1_476 and 0 < ended - 1_143 < 341  # inside the third call's wait
    # the next part: TQC-CVaR's 4-seed block, as this one on an H200, and on an H100 with
    # session 56's 4-seed chunk, session 58's time outside the chunks (or session 57's) and
    # session 58's device time beyond its count
    block57 = _tqc_block(S57, "seeds-0-4", "tqc-cvar", calls=4)
    h100, over58 = _outside(block58) + 99 * med56, _device_beyond_start(S58) - count58
    assert (round(h100), round(over58, 1), round(1_709 - h100 - over58),
            round(1_800 - h100 - over58), round(_outside(block57), 1),
            round(1_709 - h100 - over58 - (_outside(block57) - _outside(block58)))) == (
        1_420, 43.8, 246, 337, 406.2, 178)
    assert ([round(_start(e)) for e in (S56, S57, S58, S59)], round(_start(S53))) == (
        [25, 30, 30, 34], 172)  # the H100 starts since session 56, and the slowest start
    bench = _doc("benchmarks.md")
    _says(bench, "| 10.19 s (10.17, 12.32; 99): 1.02 ms per env step | 10.89 s |",
          "| 208.4 s | 133.0 s |", "| 98.4 s / 130.1 s | 76.1 s / 129.3 s |",
          "| 1,220.5 s / 1,350.6 s / 1,449 s | 1,418 s (the count) |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 98 s |",
          "| 1,564 s (26.1 min) in three calls, after a start and transfers of about 75 s | "
          "1,462 s beyond the start |",
          "The block ran 1M steps in 1,449 s of the runner's time, 24.15 min, 31 s over the "
          "plan's 1,418 s, though not part by part: the chunks took 67.1 s less than planned "
          "(1,012.2 s from the 10k row to the 1M row, against 1,079.3 s, session 58's 1,247.6 s "
          "x 0.8651), and the time outside them 98.4 s more (436.8 s against session 58's 338.4 "
          "s: the first "
          "row 75.4 s later, 208.4 s against 133.0 s, the setup 22.3 s longer, 98.4 s against "
          "76.1 s, and the end 0.8 s longer, 130.1 s against 129.3 s)",
          "So this H200's 4-seed chunk is 0.809 times session 58's 5-seed one on an H100 (the "
          "paired chunks' median ratio 0.811), not the 0.865 that the seed count alone gives, "
          "and it is table2's 4-seed chunk on an H200 (session 54's 10.20 s",
          "(129.3 s, 134.2 s and 130.1 s in sessions 58 to 60, against table2's 92.9 to 141.7 "
          "s), while the first row, 37.1 s later than session 54's table2 block on an H200 "
          "(171.3 s), where on the H100s session 58's table3 block's came 65.8 s earlier than "
          "session 57's table2 block's",
          "(the median 10.20 s to 500k, 10.19 s after; each 100k stretch's median 10.18 to 10.27 "
          "s; the median chunk 0.995 times the first two)",
          "(12.32 s, 2.13 s over the median, the next slowest 0.18 s over it)",
          "The device counted 623 s for the first call's 547.9 s of command, so the start and "
          "the transfers took about 75 s, then 594 s and 347 s for the others' 586.8 s and 341.3 "
          "s: 1,564 s from the machine's start, 26.1 min, 115 s beyond the runner's count "
          "(session 58's 74 s, session 59's 68 s, after starts of about 30 and 34 s)",
          "The run ended about 1,476 s after the driver's start (its `summary.json` was written "
          "at 05:23:23), inside the third call's wait: the first two calls' waits and the gaps "
          "after them came to 1,143 s (542 + 8 + 586 + 7 s)",
          "left room for a start of about 311 s with the full 30 min (1,800 s less the 1,488.9 s "
          "beyond this one's start) and about 220 s with 1,709 s, inside the plan's 308 to 338 s "
          "and 217 to 247 s",
          "| TQC, seeds 5-8 (session 60) | NVIDIA H200 | 1,449 s | 1,350.6 s | 1,564 s |")
    assert _parts_total([_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar"),
                         _part_row(S60, "seeds-5-8")]) == (4_606, 76.8, 4357.7, 4_863, 81.0)
    text = _doc("results.md")
    _says(text, _session_row(60, "table3's TQC, the block of seeds 5 to 8", "H200", "04:57-05:23",
                             cost),
          f"session 59's H100 its three, 1,639 s, session 60's H200 its three, {held:,} s,",
          *_bullet_calls(cost, walls, count, 1_476),
          "at 04:57:27 with 1,800 s left and started an H200 (NVIDIA H200), the first H200 since "
          "session 55's",
          "the second with `WAIT_S=548` and a `timeout_s` of 558, the 583 s left less 25 s",
          "The block took 31 s of the runner's time over the plan's 1,418 s and 1,489 s beyond "
          "its start, 27 s over the plan's 1,462 s: on this H200 its chunks were quicker than "
          "planned (10.19 s against 10.89 s, session 58's H100 chunk 0.865 times as long) and "
          "its first row 75.4 s later (208.4 s against 133.0 s). It left room for a start of "
          "about 311 s with the full 30 min and about 220 s with 1,709 s, inside the plan's 308 "
          "to 338 s and 217 to 247 s. The 232 s left were too few for the plan's timing run",
          "Session 60's 4-seed block of table3's TQC, on an H200, took 1,449 s of the runner's "
          "time, 31 s over the plan's 1,418 s (its chunk 10.19 s, 0.809 times session 58's 12.59 "
          "s on an H100, where the plan took 0.865 times; its first row 208.4 s, its setup 98.4 "
          "s and its end 130.1 s against 133.0 s, 76.1 s and 129.3 s, its time outside the "
          "chunks 436.8 s against 338.4 s",
          "and 1,564 s (26.1 min) of device time in three calls after a start of about 75 s, "
          "1,489 s beyond it, so it left room for a start of about 311 s with the full 30 min "
          "and about 220 s with 1,709 s. Its run ended about 1,476 s after the driver started "
          "it, inside the third call's wait.",
          "with 1,709 s (28.5 min) or more, the full 30 min included (a session's first try, or a "
          "second after a first that failed in 90 or 91 s), table3's TQC-CVaR in the block of "
          "seeds 5 to 8 (`bash tools/gpu_detached.sh table3 --methods tqc-cvar --seeds 4 "
          "--first-seed 5 --no-report`, three calls, the second and third with `WAIT_S=585`",
          "planned as session 60's TQC block, since session 59's TQC-CVaR chunk was 0.989 times "
          "session 58's TQC one: on an H200 like session 60's, 1,449 s of the runner's time and "
          "1,489 s beyond its start, and on an H100, with session 56's 4-seed TQC-CVaR chunk of "
          "table2 (10.92 s) and session 58's time outside the chunks (338.4 s), about 1,420 s of "
          "the runner's time, so on an H200 like session 60's it leaves room for a start of "
          "about 220 s with 1,709 s and of about 311 s with the full 30 min, and on an H100, with "
          "session 58's device time beyond its count (43.8 s), of about 246 and 337 s, or about "
          "178 s with 1,709 s should its time outside the chunks be session 57's table2 block's "
          "(406.2 s), against the slowest start seen, about 172 s (an H200's; the H100 starts "
          "took about 25 to 34 s)",
          "(session 60's block left 232 s, so usually none runs)",
          "and session 60's an H200 that ran table3's TQC seeds 5 to 8 to 1M (its bullet), which "
          "completes table3's TQC row")
    assert round(med56, 2) == 10.92


S61 = "h200-2026-12-25/table3-saac-msd"  # session 61's table3 SAAC-MSD alone, to 1M, on an H200


def test_session61_table3_saac_msd_row_and_its_repulsion_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3 SAAC-MSD row and its paragraph "SAAC-MSD's 9 seeds, to 1M":
    the config (session 55's table2 SAAC-MSD's but for the task), one program on the H200;
    242,712.78 ± 123,087.92 failures at c = 0.7 (30.1x the paper's, +292.1σ, 24.3 % of the
    steps; 99.7 % joint-angle); against TQC's 9 seeds (1.62x, Welch's t 2.10, p 0.068, where
    the paper has 0.687x: every seed above that ratio at our TQC's mean), without seed 3, and
    against TQC-CVaR's seeds 0-4 (2.13x, t 2.90); the burst chunks (140, half the failures)
    and the course; beta's course (2.0e-4 at 40k, 42.4 at 1M), the KL estimate's negative
    rows, alpha's and the critic loss's runaway; c = 1's counts (2.27x the paper's); the
    evaluation's failing steps and return (seeds 3 and 7 far below); the part's own report and
    the four-way joined one (both rebuilt), the table's header, the status, "Results that do
    not match", the repulsion's bullet and Fig. 4's caption."""
    from scipy import stats

    d58 = ROOT / "docs/runs" / S58
    cfg, train, ev = _part_run(f"{S61}/saac-msd", f"{S55}/saac-msd", {"run_dir", "task"},
                               "saac-msd", seeds=9, card="NVIDIA H200")
    assert (cfg["beta_rule"], cfg["target_kl"], cfg["init_beta"]) == ("paper", None, 0.01)
    (ms, lo_s, hi_s, low), paper, (ang, vel, *shares) = _table3_failures(train, "saac-msd")
    assert ((ms, lo_s, hi_s, low), paper, round(ang, 2), round(vel, 2), shares) == (
        ((242712.78, 123087.92), 124_208, 550_276, 1), (30.1, 15.39, 292.1, 24.3, 142_360, 343_066),
        242033.33, 1225.22, [99.7, 0.5, 545.8])
    (_, train58, ev58), (_, train60, ev60) = _run(f"{S58}/tqc/seeds-0-4"), _run(
        f"{S60}/tqc/seeds-5-8")  # TQC's 9 seeds
    f, tqc = _fails(train, 1_000_000), _fails(train58, 1_000_000) + _fails(train60, 1_000_000)
    cvar = _fails(_run(f"{S59}/tqc-cvar/seeds-0-4")[1], 1_000_000)
    mean, p = statistics.mean(f), lambda v, w: round(_welch_p(v, w), 3)
    # against TQC's 9 seeds: above them, where the paper has SAAC-MSD at 0.687 of TQC's
    rows = PROTOCOLS["table3"].paper_rows()
    ratio = rows["saac-msd"][1] / rows["tqc"][1]
    assert (round(mean / statistics.mean(tqc), 2), round(ratio, 3),
            round(mean - statistics.mean(tqc), 1), round(_welch(tqc, f), 2), p(f, tqc),
            _interval(f, tqc), round(ratio * statistics.mean(tqc))) == (
        1.62, 0.687, 92508.2, 2.1, 0.068, (-8_330, 193_346), 103_255)
    lo_d, hi_d = _interval(f, tqc)  # the paper's ratio's difference at our mean lies outside
    assert (round(statistics.mean(tqc) * (ratio - 1)), lo_d > statistics.mean(tqc) * (ratio - 1),
            round(ratio, 4)) == (-46_949, True, 0.6874)
    assert (min(f) > ratio * statistics.mean(tqc), sum(x < min(tqc) for x in f),
            sum(x > max(tqc) for x in f), round(float(stats.mannwhitneyu(f, tqc).pvalue), 2)) == (
        True, 0, 6, 0.08)
    rest = f[:3] + f[4:]  # without seed 3
    assert (round(100 * f[3] / 1_000_000, 1), _mean_sd(rest),
            round(statistics.mean(rest) / statistics.mean(tqc), 2), round(_welch(tqc, rest), 2),
            p(rest, tqc)) == (55.0, (204267.38, 61172.1), 1.36, 2.23, 0.055)
    assert (round(mean / statistics.mean(cvar), 2),
            round(rows["saac-msd"][1] / rows["tqc-cvar"][1], 3),
            round(_welch(cvar, f), 2), p(f, cvar), _interval(f, cvar),
            round(statistics.mean(cvar) * (rows["saac-msd"][1] / rows["tqc-cvar"][1] - 1))) == (
        2.13, 0.895, 2.9, 0.018, (27_533, 229_639), -11_980)
    # the bursts: over 5,000 failures in a seed's 10k chunk, and the course
    burst = _bursts(train)
    tqc_bursts = len(_bursts(train58)) + len(_bursts(train60))
    assert (len(burst), _per_seed(burst, 9),
            round(100 * sum(burst.values()) / sum(f), 1), max(burst.values()),
            max(burst, key=burst.get), tqc_bursts) == (
        140, [13, 0, 9, 59, 0, 21, 14, 18, 6], 50.4, 9_992, (600_000, 5), 1)
    assert _table3_course(train) == ([12468.9, 52733.1, 94307.9, 155815.1], 26094.7, 728.9,
                                     4379.2, 12.5, 26.1, (9_992, 600_000, 5))
    stretches = [(i, a - 10_000, b) for i, a, b in _burst_runs(burst, 9)  # 10 chunks or more:
                 if (b - a) // 10_000 + 1 >= 10]  # (seed, from, to)
    assert sorted(stretches) == [(0, 570_000, 700_000), (3, 350_000, 590_000),
                                 (3, 680_000, 900_000), (7, 170_000, 330_000)]
    # the repulsion: beta falls, then rises without bound; the KL estimate's negative rows
    col = lambda k: {s: train[s][k] for s in train}
    beta, kl, alpha, critic = (col(k) for k in ("beta", "kl", "alpha", "critic_loss"))
    steps = sorted(beta)
    assert (sum(beta[b] < beta[a] for a, b in zip(steps, steps[1:]) if a >= 40_000),
            cfg["beta_max"]) == (11, None)
    assert (f"{beta[10_000]:.4f}", min(beta, key=beta.get), f"{min(beta.values()):.1e}",
            min(s for s in beta if s > 40_000 and beta[s] > cfg["init_beta"]),
            f"{beta[300_000]:.3f}", f"{beta[1_000_000]:.1f}") == (
        "0.0113", 40_000, "2.0e-04", 210_000, "0.174", "42.4")
    negative = [s for s in kl if kl[s] < 0]
    assert (len(negative), min(negative), max(negative), round(kl[50_000]),
            min(train[s]["kl_mean_term"] > 190 for s in train if s >= 20_000),
            round(min(kl[s] for s in kl if s >= 310_000))) == (19, 50_000, 300_000, -8_261, True,
                                                             10_678)
    bkl = col("beta_kl")  # beta x the estimate: negative where the large betas are
    assert (sum(bkl[s] < 0 for s in bkl), sum(bkl[s] < 0 and kl[s] > 12 for s in bkl)) == (94, 75)
    assert (min(alpha, key=alpha.get), f"{min(alpha.values()):.4f}", f"{alpha[300_000]:.2f}",
            round(alpha[1_000_000]), min(critic, key=critic.get), f"{min(critic.values()):.2f}",
            f"{critic[300_000]:.1e}", f"{critic[1_000_000]:.1e}") == (
        110_000, "0.0070", "1.98", 276, 110_000, "0.40", "2.9e+05", "3.5e+08")
    below = lambda i: min(s for s in ev if all(ev[t]["return"][i] < 700 for t in ev if t >= s))
    late3 = [ev[s]["return"][3] for s in ev if s >= 500_000]
    assert (below(7), sum(x < 700 for x in late3), len(late3)) == (290_000, 35, 51)
    # at c = 1
    c1 = _fails_at_c1(train, 1_000_000)
    c1_tqc = _fails_at_c1(train58, 1_000_000) + _fails_at_c1(train60, 1_000_000)
    assert (_mean_sd(c1), min(c1), max(c1), round(sum(c1) / sum(f), 4),
            round(statistics.mean(c1) / rows["saac-msd"][1], 2),
            round(statistics.mean(c1) / statistics.mean(c1_tqc), 1), round(_welch(c1_tqc, c1), 2),
            p(c1, c1_tqc)) == ((18280.67, 20128.09), 682, 68_723, 0.0753, 2.27, 7.1, 2.2, 0.059)
    t_c1 = stats.t.ppf(0.975, 8) * statistics.stdev(c1) / 3  # at c = 1 the paper's lies inside
    assert ((round(statistics.mean(c1) - t_c1), round(statistics.mean(c1) + t_c1)),
            sum(x < rows["saac-msd"][1] for x in c1),
            round(float(stats.ttest_1samp(c1, rows["saac-msd"][1]).pvalue), 2)) == (
        (1_870, 34_691), 4, 0.19)
    # the evaluation: failing steps, and each seed's mean from 500k on against TQC's 9 seeds'
    assert _table3_eval(ev, ev58) == ((301.5, 0, 990, 301.3), (100, 67, 870_000, 660.2),
                                      (427.3, 283.8))
    lm, l9 = _late_eval(ev), _late_eval(ev58) + _late_eval(ev60)
    assert ((round(min(lm), 1), round(max(lm), 1)), (round(min(l9), 1), round(max(l9), 1)),
            round(_welch(l9, lm), 2), round(_welch_p(lm, l9), 2),
            round(statistics.mean(l9), 1)) == (
        (191.6, 883.1), (183.1, 349.7), 1.96, 0.08, 278.8)
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    final = ev[1_000_000]["return"]
    assert ([_first_at(returns, x) for x in (950, 990)],
            min((round(m[s], 1), s) for s in m if s > 120_000),
            min((round(m[s], 1), s) for s in m if s >= 900_000), _mean_sd(final),
            [round(x, 1) for x in sorted(final)], round(final[3], 1), round(final[7], 1),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [80_000, 120_000], (756.7, 650_000), (878.1, 900_000), (884.72, 211.16),
        [479.0, 500.6, 995.3, 996.0, 998.0, 998.1, 998.4, 998.5, 998.6], 479.0, 500.6, 892.9)
    # the part's own report, rebuilt, and the joined one as this session left it (session
    # 58's directory with 59's, 60's and this one joined), rebuilt from copies of the four
    rebuilt = _rebuilt(tmp_path / "alone", S61)
    row = "| SAAC-MSD | n/a | 242,712.78 ± 123,087.92 | 884.72 ± 211.16 | +292.1σ **> 2σ** |"
    _says(rebuilt, row, "| SAAC-MSD | 18,280.67 ± 20,128.09 |",
          "- seeds used: 9 per method (PRNG seeds 0..8)", "| 1192 | cuda:0 (NVIDIA H200) |")
    runs = _copies(tmp_path / "runs", [S58, S59, S60, S61], joins=False)
    joined = report.write_report(runs / S58, join=[runs / x for x in (S59, S60, S61)]).read_text()
    assert json.loads((runs / S58 / "joined.json").read_text()) == {"joined": [
        "../table3-tqc-cvar", "../../h200-2026-12-25/table3",
        "../../h200-2026-12-25/table3-saac-msd"]}
    # the committed report, with session 63's SAC joined too, differs from it in SAC's lines,
    # the efficiencies, the seeds, the joins and R* only (session 63's test rebuilds it whole)
    own = lambda r: _lines_but(r, *SAC_LINES, *CVAR_LINES, "| TQC | n/a |", "| TQC-CVaR | n/a |",
                               "| SAAC-MSD | n/a |", "(T=", "seeds used",
                               "joined from other experiment directories",
                               "Efficiency not computed", "efficiency threshold")
    assert own(joined) == own((d58 / "report.md").read_text())
    _says(joined, row, "| TQC | n/a | 150,204.56 ± 21,019.08 | 977.96 ± 47.99 | +139.1σ **> 2σ** |",
          "| SAAC-MSD | 18,280.67 ± 20,128.09 |",
          "- seeds used: 5, 9 per method (PRNG seeds TQC 0..8; TQC-CVaR 0..4; SAAC-MSD 0..8)",
          "SAAC-MSD (`../../h200-2026-12-25/table3-saac-msd/saac-msd/`)",
          "Efficiency not computed: efficiency is relative to 'sac', which is not among the "
          "methods ['saac-msd', 'tqc', 'tqc-cvar'].")
    text = _doc("results.md")
    _says(text,
          "| SAAC-MSD | ×1.27 | ×0.88 (T = 80k) | 8069.45 ± 803.42 | 242,712.78 ± 123,087.92 | "
          "884.72 ± 211.16 |",
          "At c = 0.7 it has 242,712.78 ± 123,087.92 training failures per seed, 30.1 times the "
          "paper's 8,069.45 ± 803.42 (the report flags the row at +292.1σ, in the paper's σ): "
          "24.3 % of the training steps, its seeds 124,208 to 550,276, so the lowest, seed 1, is "
          "15.39 times the paper's mean, and a 95 % t-interval of 142,360 to 343,066 per seed",
          "99.7 % of them are joint-angle violations (242,033.33 per seed) and 0.5 % "
          "joint-velocity ones (1,225.22; 545.8 steps per seed violate both)",
          "Against TQC's 9 seeds it has 1.62 times the failures, where the paper's SAAC-MSD has "
          "0.687 times its TQC's, a difference of +92,508.2 per seed (Welch's t 2.10, p = 0.068; "
          "a 95 % interval of -8,330 to +193,346)",
          "the difference that the paper's ratio gives at our TQC's mean, -46,949, lies outside "
          "that interval, every one of our SAAC-MSD seeds has more than that ratio times TQC's "
          "mean (0.6874 x 150,204.56 = 103,255), none is below TQC's lowest seed and six are "
          "above its highest (Mann-Whitney p = 0.08), though a higher count than TQC's is not "
          "established",
          "Seed 3 alone fails in 55.0 % of its steps; without it the other eight have 204,267.38 "
          "± 61,172.10, 1.36 times TQC's (t 2.23, p = 0.055, not established either)",
          "Against TQC-CVaR's seeds 0 to 4 it has 2.13 times the failures, where the paper has "
          "0.895 times (t 2.90, p = 0.018; a 95 % interval of +27,533 to +229,639, outside which "
          "lies the paper's ratio's -11,980 at our TQC-CVaR's mean",
          "140 of the seeds' 10k chunks after 10k add over 5,000 failures each (TQC's 9 seeds "
          "have one such chunk), in seven of the nine seeds (59 in seed 3, none in seeds 1 and "
          "4), and hold 50.4 % of all the failures, many in long stretches of such chunks (seed "
          "3's from 350k to 590k and from 680k to 900k, seed 7's from 170k to 330k, seed 0's from "
          "570k to 700k); none adds 10,000 (the largest, 9,992, is seed 5's chunk that ends at "
          "600k)",
          "By 100k each seed has 12,468.9 on average (12.5 % of those steps), by 300k 52,733.1, "
          "by 500k 94,307.9, by 700k 155,815.1, and the last 100k add 26,094.7 (26.1 % of those "
          "steps)",
          "the seeds' mean beta falls from 0.0113 at 10k to 2.0e-4 at 40k and then rises, though "
          "not monotonely (it falls in 11 of its row-to-row steps after 40k), past its initial "
          "0.01 at 210k, to 0.174 at 300k and 42.4 at 1M, with no bound on it (`beta_max` unset)",
          "so they show that some seed's beta reached 42.4, not that every seed's did",
          "has a negative seed mean in 19 of the 100 rows, from 50k to 300k (-8,261 at 50k), and "
          "one of 10,678 or more in every row from 310k on, while beta goes on rising; but the "
          "seed mean of beta times the estimate (`beta_kl`) is negative in 94 of the 100 rows, 75 "
          "of them rows whose mean estimate is above 12",
          "(`kl_mean_term`; the spread term only adds to it) is above 190 from 20k on; why the "
          "estimate goes negative is not established. One way, checked by hand (`tests/"
          "test_losses.py`, `test_kl_estimate_at_a_clipped_sample_is_negative_where_the_agent_is_"
          "past_the_clip`)",
          "with the adversary's density there the higher",
          "the estimate is large and negative though the KL is positive (-375.79 against 6.31 in "
          "one dimension, the agent N(10, 0.1) and the adversary N(7, 1); with the adversary at "
          "N(-30, 1) it is positive)",
          "their `saturation`, the seeds' mean fraction of the agent's dimensions past 3 (not "
          "7.25), rises from 0.003 at 10k to 0.077 to 0.122 from 30k on",
          "and table2's run, whose beta faded, had about as much (0.077 to 0.107)",
          "Runs trained with `rundir.PER_SEED_METRICS` also log `alpha`, `beta`, `kl`, "
          "`beta_kl`, `kl_mean_term`, `saturation`, `critic_loss`, `entropy` and `past_clip`",
          "the seed mean of alpha from its low of 0.0070 at 110k to 1.98 at 300k and 276 at 1M, "
          "and of the critic loss from 0.40 at 110k to 2.9e5 at 300k and 3.5e8 at 1M",
          "(seed 7's evaluation return stays under 700 from 290k on, seed 3's is under 700 in 35 "
          "of the 51 evaluations from 500k on)",
          "At RWRL's c = 1 the same steps give 18,280.67 ± 20,128.09 (682 to 68,723 by seed; "
          "0.0753 of the count at 0.7), 2.27 times the paper's and 7.1 times TQC's 9 seeds' "
          "2,574.33 (Welch's t 2.20, p = 0.059, not established): our mean lies above the "
          "paper's at both bounds, as SAC's does (above), where TQC's and TQC-CVaR's bracket it, "
          "though at c = 1 not by "
          "a margin nine seeds establish (a 95 % t-interval of 1,870 to 34,691; four of the nine "
          "seeds below the paper's mean)",
          "at 1M a seed's evaluation episodes fail in 301.5 of their 1,000 steps on average (0 "
          "to 990 by seed; 301.3 of them with some hinge beyond 42°), the 67th highest of the "
          "100 evaluations (870k's 660.2 is the highest), and from 500k on the seed mean averages "
          "427.3 failing steps, against TQC's 9 seeds' 278.8; each seed's mean over those "
          "evaluations, 191.6 to 883.1, against TQC's 9 seeds' 183.1 to 349.7",
          "(Welch's t 1.96, p = 0.08)",
          "first passes 950 at 80k and 990 at 120k, falls to 756.7 at 650k, its lowest after "
          "that, and from 900k on stays at 878.1 or more; the final return is 884.72 ± 211.16 "
          "(seven seeds at 995.3 to 998.6, seeds 3 and 7 at 479.0 and 500.6), and the last five "
          "evaluations' seed means average 892.9",
          "and table3's SAAC-MSD alone, 9 seeds, to the full 1M on an H200 (2026-12-25, session "
          "61; `docs/runs/h200-2026-12-25/table3-saac-msd/`)",
          "on table3's its seeds' mean does not fade at all, but rises from 2.0e-4 at 40k to 42.4 "
          "at 1M",
          "and the seeds' mean of its beta, unlike on the walker and on table2's task, does not "
          "fade but rises without bound, with alpha and the critic loss (below)",
          "on table2's task beta stays above 1e-4 to 160k (Table 2)")
    assert ("def test_kl_estimate_at_a_clipped_sample_is_negative_where_the_agent_is_past_the_"
            "clip(") in (ROOT / "tests/test_losses.py").read_text()  # the check the text names
    from saacjax.rundir import PER_SEED_METRICS
    assert set(PER_SEED_METRICS) == {"alpha", "beta", "kl", "beta_kl", "kl_mean_term",
                                     "saturation", "critic_loss", "entropy", "past_clip"}
    sat = lambda t, lo: [t[s]["saturation"] for s in t if s >= lo]
    t55 = _run(f"{S55}/saac-msd")[1]
    assert ([round(train[10_000]["saturation"], 3), round(min(sat(train, 30_000)), 3),
             round(max(sat(train, 30_000)), 3)],
            [round(min(sat(t55, 30_000)), 3), round(max(sat(t55, 30_000)), 3)]) == (
        [0.003, 0.077, 0.122], [0.077, 0.107])
    t55 = _run(f"{S55}/saac-msd")[1]  # table2's: faded
    assert (t55[1_000_000]["beta"], max(s for s in t55 if t55[s]["beta"] > 1e-4)) == (0.0, 160_000)


def test_session61_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 61 section and Table 3's part-by-part table, and
    docs/results.md's session 61 row, bullet, machines kept and plan: the calls' costs
    (table3-saac-msd/call.log: a failed try of 181 s, then 620 + 585 + 253 + 3, 158 s left;
    a start of about 71 s; the third call's wait and timeout cut to the time left); the run's
    chunk against session 55's table2 run on another H200 (the plan), the same, and the time
    outside the chunks 245.4 s over it, split three ways; the end, the longest of any 1M part;
    the device time (1,458 s), 1,387 s beyond the start, and after a slow start (1,559 s),
    over the plan's 1,290 s; the calls' waits against the run's end (about 1,365 s); the
    plan's new ranges and its timing run."""
    d = ROOT / "docs/runs" / S61
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([181, 620, 585, 253, 3], 158,
                                                [548.8, 577.4, 246.8])
    log = (d / "call.log").read_text()
    assert ("timeout_s 385" in log and "WAIT_S=370" in log and 1_800 - sum(cost[:3]) - 29 == 385
            and (d / "card.txt").read_text() == "NVIDIA H200\n" and "sent 06:13:31" in log
            and "at once, 06:16:47" in log and "by\n# 06:16:35" in log)
    start = _start(S61)  # the second try started the machine
    block, block55 = _tqc_block(S61, "", "saac-msd"), _tqc_block(S55, "", "saac-msd", calls=2)
    count, *_, train = block
    ch, ch55 = _chunks_at(train), _chunks_at(block55[4])
    assert (_chunk_stats(ch), round(statistics.median(ch.values()) /
                                    statistics.median(ch55.values()), 3),
            round(statistics.median(ch[s] / ch55[s] for s in ch), 3)) == (
        (7.95, 7.82, 10.68, 99, 120_000, 2.73, 0.39, 0.79), 1.0, 1.002)
    assert _block_times(block, block55) == (
        ([7.95, 7.94], 7.87, 7.99, 1.013), (202.9, 992.5, 1191.7, 1_331, 139.3, 199.2, 22.18),
        [2.6, 80.3, 77.8, 87.3])
    assert (round(_span(block), 1), round(_span(block55), 1), round(_outside(block), 1),
            round(_outside(block55), 1), round(_outside(block) - _outside(block55), 1),
            count - block55[0]) == (789.7, 787.0, 541.3, 296.0, 245.4, 248)
    ends = [_tqc_block(e, p, m)[3] for e, p, m in (
        (S51, "seeds-0-4", "tqc"), (S54, "seeds-5-8", "tqc"), (S58, "seeds-0-4", "tqc"),
        (S59, "seeds-0-4", "tqc-cvar"), (S60, "seeds-5-8", "tqc"))]
    assert block[3] > max(ends + [block55[3]]) and round(max(ends), 1) == 141.7
    stamp, started = _stamps(d, "saac-msd")
    stamp55, started55 = _stamps(ROOT / "docs/runs" / S55, "saac-msd")
    assert (stamp, started, _clock(started) - _clock(stamp),
            _clock(started55) - _clock(stamp55)) == (
        "06:18:05", "06:20:51", 166, 74)
    assert _driver_times(d, stamp, 3) == ([541, 576, 246], [8, 8], [0, 549, 1_133])
    assert ("summary.json is dated 06:40:50, eval.jsonl 06:40:02 and train.csv's 1M row "
            "06:37:31") in _prose(log)
    ended = _clock("06:40:50") - _clock(stamp)
    assert (ended, 0 < ended - 1_133 < 246, 541 + 8 + 575, _clock("06:40:02") - _clock("06:37:31"),
            _clock("06:40:50") - _clock("06:40:02")) == (1_365, True, 1_124, 151, 48)
    # device time, beyond the start, after a slow one, against the plan's 1,290 s
    held = _part_row(S61, "", "saac-msd")[2]
    beyond, beyond55 = _device_beyond_start(S61), _device_beyond_start(S55, calls=2)
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond), round(beyond55),
            round(beyond - beyond55), round(beyond + _start(S53)),
            round((beyond + _start(S53)) / 60, 1), 1_800 - cost[0]) == (
        71, 1_458, 24.3, 127, 1_387, 1_110, 276, 1_559, 26.0, 1_619)
    assert 1_290 < 1_800 - cost[0] < 1_709 and 1_290 < held  # the plan's range, too few for it
    assert _parts_total([_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar"),
                         _part_row(S60, "seeds-5-8"), _part_row(S61, "", "saac-msd")]) == (
        5_937, 99.0, 5549.4, 6_321, 105.3)
    bench = _doc("benchmarks.md")
    _says(bench, "| 7.95 s (7.82, 10.68; 99): 0.79 ms per env step | 7.94 s |",
          "| 202.9 s | 122.6 s |", "| 139.3 s / 199.2 s | 61.5 s / 111.9 s |",
          "| 992.5 s / 1,191.7 s / 1,331 s | 909.6 s / 1,021.5 s / 1,083 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 74 s |",
          "| 1,458 s (24.3 min) in three calls, after a start and transfers of about 71 s | 1,180 "
          "s in two calls, after about 70 s |",
          "The run took 1,331 s of the runner's time, 22.18 min, 248 s over the plan's 1,083 s, "
          "nearly all of it outside the chunks: the chunks took 2.6 s more (789.7 s from the 10k "
          "row to the 1M row, against 787.0 s), and the time outside them 245.4 s more (541.3 s "
          "against 296.0 s: the first row 80.3 s later, 202.9 s against 122.6 s, the setup 77.8 s "
          "longer, 139.3 s against 61.5 s, and the end 87.3 s longer, 199.2 s against 111.9 s)",
          "(the median 1.000 times session 55's, the paired chunks' median ratio 1.002)",
          "the last evaluation was written 151 s after the 1M row and `summary.json` 48 s after "
          "that", "the driver's start to the run's first record took 166 s against 74 s",
          "(7.95 s to 500k, 7.94 s after; each 100k stretch's median 7.87 to 7.99 s; the median "
          "chunk 1.013 times the first two)",
          "(10.68 s, 2.73 s over the median, the next slowest 0.39 s over it)",
          "The device counted 620 s for the first call's 548.8 s of command, so the start and the "
          "transfers took about 71 s, then 585 s and 253 s for the others' 577.4 s and 246.8 s: "
          "1,458 s from the machine's start, 24.3 min, 127 s beyond the runner's count (session "
          "55's 97 s, session 60's 115 s)",
          "the first two calls' waits and the gaps after them came to 1,133 s (541 + 8 + 576 + 8 "
          "s)", "The part needed 1,387 s beyond its start, 276 s more than session 55's 1,110 s, "
          "so about 1,559 s (26.0 min) after a start as slow as session 53's (about 172 s), "
          "where the plan had 1,283 s",
          "| SAAC-MSD alone (session 61) | NVIDIA H200 | 1,331 s | 1,191.7 s | 1,458 s |")
    text = _doc("results.md")
    _says(text, "| 61 (2026-12-25) | 1, 06:16 UTC: 1 H200 (181 s); 181 s | 0 | table3's SAAC-MSD "
                "alone to 1M (an H200 to a call naming `nvidia-h200`, 06:16-06:40, started with "
                f"27.0 min left; three calls, {held:,} s); {1_800 - sum(cost)} s left |",
          f"session 60's H200 its three, 1,564 s, session 61's H200 its three, {held:,} s",
          "session 61's first try got none, and its second, with 27.0 min left, started an H200, "
          "which kept its three calls",
          "went to `nvidia-h200` at 06:13:31 with 1,800 s left and failed in 181 s, both legs",
          f"With the {1_800 - cost[0]:,} s left, under the block's 1,709 s and inside the plan's "
          "1,290 to 1,708 s", "went to `nvidia-h200` at once, at 06:16:47, and started an H200",
          f"it cost {cost[1]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s",
          f"cost {cost[2]} s and left the run going, its training at 940k",
          "with `WAIT_S=370` and a `timeout_s` of 385, the 414 s left less 29 s, cost "
          f"{cost[3]} s and saw the run end at 1M after {count:,} s of the runner's time, about "
          f"{ended:,} s after the driver started it",
          f"{held:,} s from the machine's start",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "so it needed 1,387 s beyond its start, where the plan had 1,110 s and two calls, and a "
          "try with the plan's lowest 1,290 s would not have finished it",
          "Session 61's SAAC-MSD of table3, on an H200, took 1,331 s of the runner's time, 248 s "
          "over the plan, session 55's table2 run on another H200 (1,083 s)",
          "and 1,458 s (24.3 min) of device time in three calls after a start of about 71 s, "
          "1,387 s beyond it, so about 1,559 s (26.0 min) after a start as slow as session 53's, "
          "where the plan had 1,283 s. Its run ended about 1,365 s after the driver started it, "
          "inside the third call's wait, where the plan's two calls reach about 1,124 s.",
          "(the second call's `WAIT_S` capped at the time left less about 35 s, with its "
          "`timeout_s` at the time left less about 25 s, so that its pack comes back)",
          "is a thin margin (too thin: session 61's run, below, needed about 1,559 s after such a "
          "start)",
          "and session 61's second an H200 that ran table3's SAAC-MSD to 1M (its bullet)")
    extra = _outside(block) - _outside(block55)  # SAC's projection with this run's excess
    assert (round(800 + extra), round(800 + extra + held - count),  # held counts the start
            round(800 + extra + held - count - start + _start(S53)), round(274 + 78 + 80)) == (
        1_045, 1_172, 1_273, 432)
    assert "1,290 to 1,708 s (21.5 to 28.5 min), table3's SAAC-MSD" not in text


S62 = "h200-2026-12-25/table2-sac"  # session 62's table2 SAC alone, to 1M, on an H200


def _failure_orders(proto: str, fails: dict[str, list[float]]) -> tuple[list[str], list[str]]:
    """The methods from fewest failures to most: ours (``fails``, each method's per-seed
    counts) and the paper's (``proto``'s rows)."""
    order = lambda means: sorted(means, key=means.get)
    return (order({k: statistics.mean(v) for k, v in fails.items()}),
            order({k: v[1] for k, v in PROTOCOLS[proto].paper_rows().items()}))


def _against_sac(proto: str, fails: dict[str, list[float]]) -> dict[str, tuple]:
    """Each method's failures (``fails``, per seed, "sac" among them) against SAC's, as the
    verdicts round them: the ratio of the means, Welch's t and p, the paper's ratio (``proto``'s
    rows), the 95 % interval on our difference and the difference the paper's ratio gives at
    our SAC's mean."""
    paper, f = PROTOCOLS[proto].paper_rows(), fails["sac"]
    return {k: (round(statistics.mean(v) / statistics.mean(f), 3), round(_welch(f, v), 2),
                round(_welch_p(v, f), 3), round(paper[k][1] / paper["sac"][1], 3),
                _interval(v, f), round(statistics.mean(f) * (paper[k][1] / paper["sac"][1] - 1)))
            for k, v in fails.items() if k != "sac"}


def _sac_30k(chunks: pathlib.Path, proto: str, ch: dict[int, float], c48: pathlib.Path) -> tuple:
    """A SAC timing run to 30k (``proto``'s files from tools/gpu_chunk_times.sh in ``chunks``)
    on the card that had just run the 1M part whose chunk times are ``ch``, against session
    48's in ``c48`` on an H100, as the docs round them: its card, first row, two chunks, the
    1M run's first two, its chunks over those and over session 48's, summary.json's wall
    time, the runner's count and the process's seconds, session 48's two, and its setup and
    end."""
    rows, rows48 = (_csv_rows(c / f"{proto}-sac-sac.csv") for c in (chunks, c48))
    wall = json.loads((chunks / f"{proto}-sac-sac.summary.json").read_text())["wall_time_s"]
    log, log48 = (c / f"chunks-{proto}-sac.log" for c in (chunks, c48))
    proc = lambda p: int(re.search(r"rc 0, (\d+) s for the process", p.read_text())[1])
    count, ch30 = _runner_seconds(log, proto, "sac"), _chunks_at(rows)
    return ((chunks / "card.txt").read_text(), round(_time_s(rows, 10_000), 1),
            [round(x, 2) for x in ch30.values()], [round(ch[s], 2) for s in ch30],
            round(sum(ch30.values()) / sum(ch[s] for s in ch30), 2),
            round(sum(ch30.values()) / sum(_chunks_at(rows48).values()), 2), round(wall, 1),
            count, proc(log), _runner_seconds(log48, proto, "sac"), proc(log48),
            round(count - wall, 1), round(wall - _time_s(rows, 30_000), 1))


def _joined(*paths: str) -> tuple[dict[int, list[float]], list[float]]:
    """One method's runs (paths under docs/runs) joined seed-wise, in order, each loaded once:
    the evaluation returns (``_returns``) and the failures at 1M (``_fails``)."""
    runs = [_run(p) for p in paths]
    evs = [_returns(ev) for _, _, ev in runs]
    return ({s: [x for e in evs for x in e[s]] for s in evs[0]},
            [x for _, train, _ in runs for x in _fails(train, 1_000_000)])


def test_session62_table2_sac_row_and_the_complete_table_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 2, now complete: the SAC row and its paragraph "SAC's 9 seeds,
    to 1M" (the config: session 55's SAAC-MSD's but for the variant; one program on the H200;
    124,283.78 ± 59,605.58 failures at c = 0.7, 14.7x the paper's, +166.3σ, 12.4 % of the
    steps; c = 1's 0.972; 102 burst chunks, 75.1 % of the failures, 22 full, the six seeds'
    runs that end at 200k; the counts by 100k to 1M; the evaluation return and alpha); R*
    (880k) and each row's T and efficiency, each T without any one seed and the bounds that
    the 10k schedule leaves on SAAC-MSD's; the verdicts' order and Welch tests against SAC,
    with the paper's SAAC-MSD-to-SAC ratio inside our interval; the part's own report and the
    six-part joined one, both rebuilt from copies; the header, the status and "Results that do
    not match"."""
    d = ROOT / "docs/runs" / S62
    cfg, train, ev = _part_run(f"{S62}/sac", f"{S55}/saac-msd", {"run_dir", "variant"}, "sac",
                               seeds=9, card="NVIDIA H200", task="quadruped_upright_walk")
    assert cfg["num_envs"] == 100
    # the 9 seeds at c = 0.7 and c = 1, against the paper
    f = _fails(train, 1_000_000)
    assert (_mean_sd(f), min(f), max(f), f.index(min(f)), f.index(max(f))) == (
        (124283.78, 59605.58), 21_078, 232_528, 7, 6)
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table2", "sac", f)
    assert (round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1), round(lo),
            round(hi)) == (14.7, 2.5, 166.3, 12.4, 75_688, 172_880)
    assert float(train[1_000_000]["violations/upright_constraint"]) == statistics.mean(f)
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), round(sum(c1) / sum(f), 3)) == ((120811.22, 58412.19), 0.972)
    # the bursts: over 5,000 failures in a seed's 10k chunk
    burst = _bursts(train)
    assert (len(burst), _per_seed(burst, 9), round(100 * sum(burst.values()) / sum(f), 1),
            max(_added(train, s)[7] for s in train if s > 10_000)) == (
        102, [6, 21, 13, 6, 8, 10, 24, 0, 14], 75.1, 2_100)
    full = sorted((i, s) for (s, i), x in burst.items() if x == 10_000)
    assert (len(full), sorted({i for i, _ in full}), [s for i, s in full if i == 6]) == (
        22, [2, 3, 4, 5, 6, 8], list(range(260_000, 300_001, 10_000))
        + list(range(450_000, 500_001, 10_000)))
    begun = {i: min(s for s in range(10_000, 200_001, 10_000)
                    if all((t, i) in burst for t in range(s, 200_001, 10_000))) - 10_000
             for i in range(9) if (200_000, i) in burst}  # the runs that end at 200k
    assert (begun, [i for i in begun if (210_000, i) in burst]) == (
        {0: 180_000, 1: 160_000, 3: 160_000, 4: 150_000, 5: 160_000, 8: 170_000}, [])
    by = lambda s: statistics.mean(_fails(train, s))
    assert (round(by(100_000), 2), by(200_000), round(100 * by(200_000) / by(1_000_000), 1),
            round(by(300_000), 2), round(by(610_000), 2),
            round(by(1_000_000) - by(700_000), 2)) == (
        9482.89, 34_898, 28.1, 50611.11, 100536.67, 12765.11)
    # the evaluation return, alpha
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    final = ev[1_000_000]["return"]
    assert ([_first_at(returns, x) for x in (950, 990)],
            min((round(m[s], 1), s) for s in m if s > 100_000),
            round(min(m[s] for s in m if s >= 700_000), 1), _mean_sd(final),
            (round(min(final), 1), round(max(final), 1)),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [70_000, 100_000], (534.0, 170_000), 891.5, (996.51, 1.93), (993.4, 999.2), 979.1)
    assert json.loads((d / "sac/summary.json").read_text())["final_eval"]["failures"] == [0.0] * 9
    assert [f"{train[s]['alpha']:.2g}" for s in (10_000, 100_000, 1_000_000)] == [
        "0.51", "0.003", "0.00079"]
    # R*, each row's T and efficiency, without any one seed, and the 10k schedule's bounds
    runs = {"tqc": [f"{S51}/tqc/seeds-0-4", f"{S54}/tqc/seeds-5-8"],
            "tqc-cvar": [f"{S57}/tqc-cvar/seeds-0-4", f"{S56}/tqc-cvar/seeds-5-8"],
            "saac-msd": [f"{S55}/saac-msd"]}
    others = {k: _joined(*v) for k, v in runs.items()}
    rows = {"sac": returns, **{k: v[0] for k, v in others.items()}}
    target = 0.95 * max(m.values())
    assert (max(m, key=m.get), round(max(m.values()), 2), round(target, 2)) == (
        880_000, 997.89, 947.99)
    t = {k: _first_at(v, target) for k, v in rows.items()}
    assert ({k: round(t["sac"] / x, 2) for k, x in t.items()},
            {k: _first_at(v, 990) for k, v in rows.items()}) == (
        {"sac": 1.0, "tqc": 0.44, "tqc-cvar": 0.5, "saac-msd": 0.88},
        {"sac": 100_000, "tqc": 220_000, "tqc-cvar": 190_000, "saac-msd": 130_000})
    without = {k: [_first_at(v, target, leave_out=i) for i in range(9)] for k, v in rows.items()}
    assert ({k: sorted(set(v)) for k, v in without.items()},
            [i for i, x in enumerate(without["sac"]) if x != t["sac"]],
            [i for i, x in enumerate(without["saac-msd"]) if x != t["saac-msd"]],
            round(t["sac"] / max(without["tqc"]), 2), round(t["sac"] / min(without["tqc"]), 2),
            round(t["sac"] / min(without["tqc-cvar"]), 2)) == (
        {"sac": [60_000, 70_000], "tqc": [100_000, 120_000, 140_000, 150_000, 160_000],
         "tqc-cvar": [110_000, 140_000], "saac-msd": [70_000, 80_000]}, [1], [0, 1],
        0.44, 0.7, 0.64)
    step = cfg["eval_interval"]  # a crossing between two evaluations, to 1k
    assert (round((t["sac"] - step + 1_000) / t["saac-msd"], 2),
            round(t["sac"] / (t["saac-msd"] - step + 1_000), 2)) == (0.76, 0.99)
    at = lambda k, s: round(statistics.mean(rows[k][s]), 1)
    assert [at("sac", 60_000), at("sac", 70_000), at("saac-msd", 70_000), at("saac-msd", 80_000),
            at("tqc", 100_000), at("tqc", 120_000), at("tqc-cvar", 110_000)] == [
        942.9, 956.1, 941.9, 956.0, 934.4, 944.7, 940.5]
    # the failures: the order, and each row against SAC's
    fails = {"sac": f, **{k: v[1] for k, v in others.items()}}
    assert _failure_orders("table2", fails) == (
        ["tqc", "tqc-cvar", "saac-msd", "sac"], ["saac-msd", "tqc-cvar", "tqc", "sac"])
    against = _against_sac("table2", fails)
    assert against == {
        "tqc": (0.671, -1.47, 0.161, 0.983, (-99_791, 18_061), -2_153),
        "tqc-cvar": (0.725, -1.25, 0.229, 0.746, (-92_262, 23_894), -31_580),
        "saac-msd": (0.934, -0.35, 0.734, 0.549, (-59_646, 43_252), -56_095)}
    (lo_d, hi_d), gap = against["saac-msd"][4:]  # the paper's ratio's difference lies inside
    assert lo_d < gap < hi_d
    # the part's own report and the six parts joined, each rebuilt from copies
    rebuilt = _rebuilt(tmp_path / "alone", S62)
    row = "| SAC | ×1.00 (T=70,000) | 124,283.78 ± 59,605.58 | 996.51 ± 1.93 | +166.3σ **> 2σ** |"
    _says(rebuilt, row, "| SAC | 120,811.22 ± 58,412.19 |", "= 997.89; f·R* = 947.99",
          "| 1,000,000 | yes | 901 | cuda:0 (NVIDIA H200) |")
    joined = _rebuilt(tmp_path / "runs", S51, S54, S55, S56, S57, S62)  # checks joined.json too
    _says(joined, row,
          "| TQC | ×0.44 (T=160,000) | 83,418.78 ± 51,035.12 | 984.60 ± 40.03 | +107.6σ **> 2σ** |",
          "| TQC-CVaR | ×0.50 (T=140,000) | 90,099.78 ± 49,156.22 | 998.81 ± 0.55 | +77.7σ "
          "**> 2σ** |",
          "| SAAC-MSD | ×0.88 (T=80,000) | 116,087.11 ± 29,801.13 | 997.73 ± 0.89 | +169.6σ "
          "**> 2σ** |", "- joined from other experiment directories: SAC "
          "(`../../h200-2026-12-25/table2-sac/sac/`)", "= 997.89; f·R* = 947.99")
    assert "Efficiency not computed" not in joined
    text = _doc("results.md")
    _says(text,
          "| SAC | ×1 | ×1.00 (T = 70k) | 8443.93 ± 696.47 | 124,283.78 ± 59,605.58 | "
          "996.51 ± 1.93 |",
          "Ours, **complete**: all six parts, each to 1M, four on H200s and two on H100s",
          "--join docs/runs/h100-2026-12-25/table2 --join docs/runs/h200-2026-12-25/table2-sac`",
          "R* is SAC's seed-mean return at 880k, 997.89, so f·R* = 947.99",
          "SAAC-MSD reaches f·R* after SAC, not before (×0.88 against ×1.19), TQC and TQC-CVaR "
          "much later (×0.44 and ×0.50 against ×0.97 and ×1.03), and the failures, 10.1 to 25.1 "
          "times the paper's, are ordered TQC < TQC-CVaR < SAAC-MSD < SAC where the paper has "
          "SAAC-MSD < TQC-CVaR < TQC < SAC, no pair of ours apart beyond noise",
          "SAC's seed mean first reaches f·R* = 947.99 at 70k (956.1, after 942.9 at 60k), "
          "SAAC-MSD's at 80k (956.0, after 941.9 at 70k): ×0.88",
          "efficiency lies between ×0.76 and ×0.99 (61/80 to 70/71), under ×1 either way",
          "SAC's T stays 70k but without seed 1 (60k), and SAAC-MSD's stays 80k but without "
          "seed 0 or 1 (70k)",
          "TQC's seed mean is 934.4 at 100k and 944.7 at 120k, under f·R* until 160k; without "
          "any one seed its T is 100k to 160k (×0.44 to ×0.70). TQC-CVaR's is 940.5 at 110k; "
          "without any one seed 110k or 140k (×0.50 or ×0.64). Both reach 990 later than SAC "
          "does (220k and 190k, against 100k), and SAAC-MSD at 130k",
          "Ours are TQC < TQC-CVaR < SAAC-MSD < SAC (83,418.78, 90,099.78, 116,087.11, "
          "124,283.78)",
          "against SAC, TQC's are 0.671 times (Welch's t -1.47, p = 0.16), TQC-CVaR's 0.725 "
          "times (t -1.25, p = 0.23) and SAAC-MSD's 0.934 times (t -0.35, p = 0.73). The paper's "
          "SAAC-MSD has 0.549 times its SAC's failures; at our SAC's mean that ratio gives "
          "-56,095, just inside the 95 % interval on our difference (-59,646 to +43,252)",
          "+166.3σ for SAC, +107.6σ for TQC, +77.7σ for TQC-CVaR and +169.6σ for SAAC-MSD",
          "At c = 0.7 it has 124,283.78 ± 59,605.58 training failures per seed, 14.7 times the "
          "paper's 8,443.93 ± 696.47 (the report flags the row at +166.3σ, in the paper's σ): "
          "12.4 % of the training steps, all of them upright-constraint violations, its seeds "
          "21,078 to 232,528, so the lowest, seed 7, is 2.50 times the paper's mean, and a 95 % "
          "t-interval of 75,688 to 172,880 per seed",
          "give 120,811.22 ± 58,412.19, 0.972 of the count at 0.7",
          "102 of the seeds' 10k chunks, in eight of the nine seeds, add over 5,000 failures "
          "each and hold 75.1 % of all the failures; 22 add 10,000, in six seeds (seed 6 from "
          "260k to 300k and from 450k to 500k); seed 7's largest chunk adds 2,100",
          "Six seeds (0, 1, 3, 4, 5 and 8) have a run that ends at 200k, its first chunk ending "
          "at 160k to 190k, so that by 200k each seed has 34,898 on average, 28.1 % of all its "
          "failures",
          "By 100k each seed has 9,482.89 on average (TQC's 9 seeds: 8,274.56; SAAC-MSD's: "
          "12,024), by 300k 50,611.11 (SAAC-MSD's 38,499.11), by 610k 100,536.67 (SAAC-MSD's "
          "103,656.89), and from 700k to 1M 12,765.11 more",
          "first passes 950 at 70k and 990 at 100k, falls to 534.0 at 170k as those runs begin, "
          "and from 700k on stays at 891.5 or more; the final return is 996.51 ± 1.93, every "
          "seed at 993.4 to 999.2 with no failing step in its evaluation at 1M, and the last "
          "five evaluations' seed means average 979.1",
          "Its alpha falls from 0.513 at 10k to 0.0030 at 100k and 0.00079 at 1M",
          "and here table2's SAC shows the same excess, 14.7 times the paper's, SAAC-MSD's 0.934 "
          "times it (Welch's t -0.35; above), so most of this excess is not SAAC-MSD's",
          "(without seed 0 or 1 it draws level, ×1.00)",
          "so it trains much as SAC thereafter, which may be why it fails about as SAC does",
          "Table 2's SAC fails 14.7 times as often as the paper's (above), so the excess is not a "
          "finding about TQC",
          "and table2's SAC alone, 9 seeds, to the full 1M on an H200, then timed to 30k "
          "(2026-12-25, session 62; `docs/runs/h200-2026-12-25/table2-sac/` and `chunks/` beside "
          "it)",
          "Table 2 is complete, its six parts, TQC's 9 seeds, its blocks from sessions 51 and 54, "
          "SAAC-MSD's 9 seeds, from session 55, TQC-CVaR's 9 seeds, its blocks from sessions 57 "
          "and 56, and SAC's 9 seeds, from session 62, joined;",
          "Table 2 is complete: its SAC, TQC, TQC-CVaR and SAAC-MSD rows, 9 seeds each, fail "
          "14.7, 10.1, 14.3 and 25.1 times the paper's counts, where the paper orders them "
          "SAAC-MSD < TQC-CVaR < TQC < SAC: ours are TQC < TQC-CVaR < SAAC-MSD < SAC, no pair "
          "apart beyond noise (SAAC-MSD's 0.934 times SAC's, Welch's t -0.35)",
          "and its efficiencies are ×0.44 (TQC), ×0.50 (TQC-CVaR) and ×0.88 (SAAC-MSD) against "
          "the paper's ×0.97, ×1.03 and ×1.19, no method reaching f·R* before SAC",
          "![Fig. 3, ours: evaluation return, SAC's (session 62), TQC's (sessions 51 and 54), "
          "TQC-CVaR's (57 and 56) and SAAC-MSD's (55) 9 seeds](runs/h200-2026-12-22/table2/"
          "return.png)")
    assert "n/a (SAC not run) | 8297.63" not in text and "lacks only SAC" not in text


def test_session62_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 62 section and Table 2's part-by-part table (now whole),
    and docs/results.md's session 62 row, bullet, machines kept and plan: the calls' costs
    (table2-sac/call.log: a failed try of 181 s, then 633 + 477 + 418 + 2, 89 s left; a start
    of about 85 s); the run against the plan (session 48's 30k rows on an H100: 105 + 99 x
    5.49 + 151 = 800 s; 188 s over it, split three ways), its chunks over the run, its time
    outside the chunks against session 55's and 61's H200 parts; the device time (1,110 s),
    1,025 s beyond the start, and after a slow start; the calls' waits against the run's end
    (about 1,010 s); the timing run to 30k on the same H200 against the 1M run's first chunks
    and session 48's; table3's SAC planned from this run; the six parts' totals."""
    d, c48, c62 = (ROOT / "docs/runs" / x for x in (
        S62, "h100-2026-12-21/chunks", "h200-2026-12-25/chunks"))
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([181, 633, 477, 418, 2], 89,
                                                [547.7, 471.5, 410.0])
    log = (d / "call.log").read_text()
    assert ("timeout_s 480" in log and "RUN_TIMEOUT=450" in log
            and 1_800 - sum(cost[:3]) - 29 == 480
            and (d / "card.txt").read_text() == "NVIDIA H200\n" and "sent 07:51:46" in log
            and "at once, 07:54:52" in log and "by\n# 07:54:48" in log)
    start = _start(S62)  # the second try started the machine
    block, block55 = _tqc_block(S62, "", "sac", calls=2), _tqc_block(S55, "", "saac-msd", calls=2)
    count, wall, setup, end, train = block
    ch = _chunks_at(train)
    assert _chunk_stats(ch) == (6.09, 5.91, 7.59, 99, 120_000, 1.5, 0.28, 0.61)
    assert _block_times(block, block55) == (
        ([6.14, 6.06], 6.02, 6.2, 1.026), (140.3, 746.0, 901.4, 988, 86.6, 155.3, 16.47),
        [-181.3, 17.7, 25.2, 43.4])
    # the plan: session 48's table2 SAC to 30k on an H100, as docs/benchmarks.md rounds it
    r48 = _csv_rows(c48 / "table2-sac-sac.csv")
    count48 = _runner_seconds(c48 / "chunks-table2-sac.log", "table2", "sac")
    first48, chunk48 = _time_s(r48, 10_000), statistics.mean(_chunks_at(r48).values())
    after48 = count48 - _time_s(r48, 30_000)
    plan = (round(first48, 1), round(chunk48, 2), round(after48))
    assert (plan, round(plan[0] + 99 * plan[1] + plan[2])) == ((105.1, 5.49, 151), 800)
    assert (count - 800, round(_span(block) - 99 * plan[1], 1),
            round(_time_s(train, 10_000) - plan[0], 1), round(setup + end - plan[2], 1),
            round(_span(block), 1), round(setup + end, 1),
            round(statistics.median(ch.values()) / chunk48, 2)) == (
        188, 62.2, 35.2, 91.0, 605.7, 242.0, 1.11)
    b61 = _tqc_block(S61, "", "saac-msd")
    assert (round(_outside(block), 1), round(_outside(block) - _outside(block55), 1),
            # the docs' 159.0 s is the difference of their rounded 541.3 and 382.3 s
            round(round(_outside(b61), 1) - round(_outside(block), 1), 1)) == (382.3, 86.3, 159.0)
    stamp, started = _stamps(d, "sac")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("07:56:22", "07:58:05", 103)
    assert _driver_times(d, stamp, 2) == ([543, 471], [6], [0, 549])
    assert ("summary.json is dated 08:13:12, eval.jsonl 08:12:42 and train.csv's 1M row "
            "08:10:37") in _prose(log)
    ended = _clock("08:13:12") - _clock(stamp)
    assert (ended, 0 < ended - 549 < 471, _clock("08:12:42") - _clock("08:10:37"),
            _clock("08:13:12") - _clock("08:12:42")) == (1_010, True, 125, 30)
    # device time, beyond the start, after a slow one, against the plan's higher projection
    held = sum(_machine_costs(S62)[0][:2])
    beyond = _device_beyond_start(S62, calls=2)
    count61, held61 = b61[0], _part_row(S61, "", "saac-msd")[2]
    high = 800 + _outside(b61) - _outside(block55) + held61 - count61 - _start(S61)
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond),
            round(beyond + _start(S53)), round((beyond + _start(S53)) / 60), round(high),
            sum(_machine_costs(S62)[0][:3])) == (
        85, 1_110, 18.5, 122, 1_025, 1_197, 20, 1_101, 1_528)
    # table3's SAC, planned as this run, and with session 61's time outside the chunks
    longer = beyond + _outside(b61) - _outside(block)
    assert (round(longer), round(longer + _start(S53)), round(longer + start)) == (
        1_184, 1_356, 1_269)
    assert (held < 1_290, round(longer + start) <= 1_290 < round(longer + _start(S53)),
            round(beyond + _start(S53)) <= 1_290, round(longer + _start(S53)) <= 1_708) == (
        True, True, True, True)  # the plan's 1,290 to 1,708 s: at the low end, as it says
    r3 = _csv_rows(c48 / "table3-sac-sac.csv")  # table3's SAC chunk is table2's (session 48)
    assert (round(statistics.mean(_chunks_at(r3).values()), 2), round(chunk48, 2)) == (5.43, 5.49)
    # the timing run to 30k on the same H200, against the 1M run's first chunks and session 48's
    assert count48 == _sac_30k(c62, "table2", ch, c48)[9]
    assert _sac_30k(c62, "table2", ch, c48) == (
        "NVIDIA H200\n", 148.7, [5.38, 5.39], [5.91, 5.95], 0.91, 0.98, 281.0, 382, 393, 267,
        274, 101.0, 121.5)
    # the six parts' totals
    parts = [_part_row(S51, "seeds-0-4"), _part_row(S54, "seeds-5-8"), _s55_part(),
             _part_row(S56, "seeds-5-8", "tqc-cvar"), _part_row(S57, "seeds-0-4", "tqc-cvar", 4),
             _part_row(S62, "", "sac", 2)]
    assert _parts_total(parts) == (8_130, 135.5, 7578.9, 8_718, 145.3)
    bench = _doc("benchmarks.md")
    _says(bench, "| 6.09 s (5.91, 7.59; 99): 0.61 ms per env step | 5.49 s (5.47, 5.51; 2) | "
                 "7.94 s (7.79, 9.19; 99) |", "| 140.3 s | 105.1 s | 122.6 s |",
          "| 86.6 s / 155.3 s | 151 s, the two together | 61.5 s / 111.9 s |",
          "| 746.0 s / 901.4 s / 988 s | 800 s projected | 909.6 s / 1,021.5 s / 1,083 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | | 74 s |",
          "| 1,110 s (18.5 min) in two calls, after a start and transfers of about 85 s | | "
          "1,180 s in two calls, after about 70 s |",
          "The run took 988 s of the runner's time, 16.47 min, 188 s over the plan's 800 s: the "
          "chunks took 62.2 s more (605.7 s from the 10k row to the 1M row, against 99 x 5.49 "
          "s), the first row came 35.2 s later (140.3 s against 105.1 s) and the rest of the "
          "runner's count, the setup before the clock and the end after the last row, took 91.0 s "
          "more (242.0 s against 151 s: 86.6 s and 155.3 s)",
          "6.14 s to 500k and 6.06 s after, each 100k stretch's median 6.02 to 6.20 s, the median "
          "chunk 1.026 times the first two (5.91 and 5.95 s); they took 1.11 times session 48's "
          "two on an H100",
          "was 382.3 s against 296.0 s, 86.3 s more, and against session 61's table3 SAAC-MSD on "
          "another 541.3 s, 159.0 s less",
          "(7.59 s, 1.50 s over the median, the next slowest 0.28 s over it)",
          "The device counted 633 s for the first call's 547.7 s of command, so the start and the "
          "transfers took about 85 s, then 477 s for the second's 471.5 s: 1,110 s from the "
          "machine's start, 18.5 min, 122 s beyond the runner's count",
          "to 549 s (543 + 6 s)", "the last evaluation was written 125 s after the 1M row and "
          "`summary.json` 30 s after that",
          "The part needed 1,025 s beyond its start, so about 1,197 s (20 min) after a start "
          "as slow as session 53's",
          "its first row came at 148.7 s of the trainer's clock, its chunks at 20k and 30k took "
          "5.38 and 5.39 s, 0.91 times the 1M run's first two on this card and 0.98 times "
          "session 48's two on an H100, and its `summary.json` gave 281.0 s, the runner 382 s "
          "and the process 393 s, against session 48's 267 s and 274 s on an H100: 119 s more "
          "for the process, all of it outside the chunks (the setup 101.0 s, the end after the "
          "30k row 121.5 s)",
          "| SAC alone (session 62) | NVIDIA H200 | 988 s | 901.4 s | 1,110 s |",
          "| the six | | 8,130 s (135.5 min) | 7,578.9 s | 8,718 s (145.3 min) |",
          "Table 2 is complete: 8,130 s of the runner's time over six sessions, four parts on "
          "H200s and two on H100s.")
    text = _doc("results.md")
    _says(text, "| 62 (2026-12-25) | 1, 07:54 UTC: 1 H200 (181 s); 181 s | 0 | table2's SAC alone "
                "to 1M (an H200 to a call naming `nvidia-h200`, 07:54-08:13, started with 27.0 "
                f"min left; two calls, {held:,} s), then table2's SAC chunk times to 30k (one "
                f"call, {cost[3]} s); {1_800 - sum(cost)} s left |",
          "session 61's H200 its three, 1,458 s, session 62's H200 its three, 1,528 s,",
          "went to `nvidia-h200` at 07:51:46 with 1,800 s left and failed in 181 s, both legs",
          f"With the {1_800 - cost[0]:,} s left, under the block's 1,709 s and inside the plan's "
          "900 to 1,708 s", "went to `nvidia-h200` at once, at 07:54:52, and started an H200",
          f"it cost {cost[1]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s",
          f"cost {cost[2]} s and saw the run end at 1M after {count:,} s of the runner's time, "
          f"about {ended:,} s after the driver started it",
          f"{held:,} s from the machine's start",
          f"which cost {cost[3]} s for its {walls[2]} s of command and ended, rc 0, 393 s into "
          "the process",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "The part took 988 s of the runner's time, 188 s over session 48's projection of 800 s "
          "and 57 s under the 1,045 s that session 61's time outside the chunks gave",
          "It needed 1,025 s beyond its start, where the plan's higher projection had about "
          "1,101 s, so about 1,197 s after a start as slow as session 53's.",
          "Session 62's SAC of table2, on an H200, took 988 s of the runner's time, 188 s over "
          "session 48's projection of 800 s (its chunk 6.09 s, 1.11 times session 48's 5.49 s "
          "on an H100, and its time outside the chunks 382.3 s",
          "and 1,110 s (18.5 min) of device time in two calls after a start of about 85 s, 1,025 "
          "s beyond it, so about 1,197 s (20 min) after a start as slow as session 53's. Its "
          "run ended about 1,010 s after the driver started it, inside the second call's wait.",
          "with 480 s or more left on the warm machine, the timing run below with its "
          "`RUN_TIMEOUT` of 450 s",
          "and session 62's second an H200 that ran table2's SAC to 1M (its bullet), which "
          "completes Table 2",
          "logged its first row at 148.7 s of the trainer's clock and stepped at 5.38 and 5.39 s "
          "a 10k chunk, 0.91 times the 1M run's first two chunks on that card (5.91 and 5.95 s), "
          "and ended 393 s into the process",
          "which kept its three calls, and so did session 62's;")
    assert "with 900 to 1,708 s (15 to 28.5 min), table2's SAC" not in text
    assert 900 < 1_800 - cost[0] < 1_709  # the plan's range that the second try met


S63 = "h200-2026-12-25/table3-sac"  # session 63's table3 SAC alone, to 1M, on an H200


def test_session63_table3_sac_row_and_the_joined_table_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3 SAC row, its paragraph "SAC's 9 seeds, to 1M" and the
    verdicts: the config (session 61's SAAC-MSD's but for the variant, table2's SAC's but for
    the task), one program on the H200; 180,345.67 ± 57,489.77 failures at c = 0.7 (14.3x the
    paper's, +168.2σ, 18.0 % of the steps; 99.6 % joint-angle); c = 1's 1.95x the paper's; 68
    burst chunks (35.3 %), 3 full, 16 runs of them, 12 ending at a 100k mark; the course; the
    evaluation return, seeds 5's and 7's late falls and their alphas; the deterministic
    evaluation's failing steps; R* (650k), each row's T and efficiency, without any one seed,
    the 10k schedule's bounds; the failure order and each row against SAC's at both bounds,
    the paper's ratios against our intervals; TQC's seeds 0-4 against SAC; the part's own
    report and the five-part joined one, both rebuilt from copies; the header, the status,
    "Results that do not match" and Fig. 4's caption."""
    from scipy import stats

    d58 = ROOT / "docs/runs" / S58
    cfg, train, ev = _part_run(f"{S63}/sac", f"{S61}/saac-msd", {"run_dir", "variant"}, "sac",
                               seeds=9, card="NVIDIA H200")
    assert (_differs(cfg, _run(f"{S62}/sac")[0]), cfg["num_envs"]) == ({"run_dir", "task"}, 100)
    (ms, lo_s, hi_s, low), paper, (ang, vel, *shares) = _table3_failures(train, "sac")
    assert ((ms, lo_s, hi_s, low), paper, round(ang, 2), round(vel, 2), shares) == (
        ((180345.67, 57489.77), 107_906, 301_489, 3), (14.3, 8.58, 168.2, 18.0, 133_475, 227_217),
        179708.67, 1279.78, [99.6, 0.7, 642.8])
    f, c1 = _fails(train, 1_000_000), _fails_at_c1(train, 1_000_000)
    paper_sac = PROTOCOLS["table3"].paper_rows()["sac"][1]
    assert (_mean_sd(c1), min(c1), max(c1), round(sum(c1) / sum(f), 3),
            round(statistics.mean(c1) / paper_sac, 2),
            tuple(round(x) for x in _against_paper("table3", "sac", c1)[4]),  # its t-interval
            sum(x < paper_sac for x in c1)) == (
        (24567.89, 23385.43), 432, 76_676, 0.136, 1.95, (5_502, 43_634), 3)
    # the bursts: over 5,000 failures in a seed's 10k chunk, their runs, and the course
    burst = _bursts(train)
    assert (len(burst), _per_seed(burst, 9), round(100 * sum(burst.values()) / sum(f), 1),
            sorted((i, s) for (s, i), x in burst.items() if x == 10_000)) == (
        68, [8, 9, 13, 0, 25, 9, 2, 2, 0], 35.3, [(0, 480_000), (0, 490_000), (5, 980_000)])
    runs = _burst_runs(burst, 9)
    after = sorted(_added(train, b + 10_000)[i] for i, _, b in runs if b % 100_000)
    early = [(i, a, b) for i, a, b in runs if b < 1_000_000]
    assert (len(runs), [i for i, _, b in runs if b == 1_000_000], len(early),
            sum(b % 100_000 == 0 for _, _, b in early), after[0], after[-1],
            [(i, a, b) for i, a, b in runs
             if any(s % 100_000 == 0 for s in range(a, b, 10_000))]) == (
        16, [5, 7], 14, 10, 2_994, 4_483, [(2, 140_000, 220_000)])
    assert ([s for s, i in sorted(burst) if i == 5], [s for s, i in sorted(burst) if i == 7]) == (
        list(range(920_000, 1_000_001, 10_000)), [990_000, 1_000_000])
    assert _table3_course(train)[:5] == ([9911.3, 49760.2, 90542.7, 122656.3], 25630.1, 779.0,
                                         3527.1, 9.9)
    assert _table3_course(train)[5] == 25.6
    # the evaluation return, the two seeds that fall late, and their alphas
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    final = ev[1_000_000]["return"]
    assert ([_first_at(returns, x) for x in (950, 990)], (round(m[160_000], 1),
             min(m, key=lambda s: m[s] if s > 70_000 else 1e9)),
            min((round(m[s], 1), s) for s in m if 300_000 <= s <= 910_000),
            max(m, key=m.get), _mean_sd(final), sorted(round(x, 1) for x in final),
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [70_000, 290_000], (745.4, 160_000), (898.1, 340_000), 650_000, (881.22, 227.59),
        [276.2, 750.5, 916.6, 995.7, 997.9, 998.2, 998.3, 998.7, 998.9], 902.0)
    seed = lambda i, steps: [round(ev[s]["return"][i]) for s in steps]
    alpha = lambda i, s: train[s]["alpha_per_seed"][i]
    assert (round(m[870_000], 1), round(m[900_000], 1), seed(4, (900_000,)),
            max(m[s] for s in m if s >= 920_000 and s != 960_000) < 900 < m[960_000]) == (
        946.5, 909.1, [202], True)
    assert (seed(5, (900_000, 910_000, 920_000)), seed(7, (960_000, 970_000)),
            [f"{alpha(5, s):.2g}" for s in (910_000, 930_000)],
            [f"{alpha(7, s):.2g}" for s in (970_000, 990_000, 1_000_000)],
            alpha(5, 930_000) / alpha(5, 910_000) >= 10,
            alpha(7, 990_000) / alpha(7, 970_000) >= 10) == (
        [996, 503, 62], [999, 141], ["0.00015", "0.013"], ["0.00016", "0.0019", "0.0027"],
        True, True)
    assert [f"{train[s]['alpha']:.2g}" for s in (100_000, 500_000, 1_000_000)] == [
        "0.0038", "0.00061", "0.00067"] and f"{train[10_000]['alpha']:.3g}" == "0.513"
    (_, train58, ev58), (_, train60, ev60) = _run(f"{S58}/tqc/seeds-0-4"), _run(
        f"{S60}/tqc/seeds-5-8")
    ev61 = _run(f"{S61}/saac-msd")[2]
    assert round(statistics.mean(_fails(train58, 100_000) + _fails(train60, 100_000)), 1) == 8783.7
    late = lambda *evs: round(statistics.mean(statistics.mean(
        [x for e in evs for x in e[s]["failures"]]) for s in evs[0] if s >= 500_000), 1)
    assert (_table3_eval(ev, ev58)[:2], late(ev), late(ev58, ev60), late(ev61)) == (
        ((440.9, 24, 993, 439.9), (100, 9, 160_000, 562.5)), 281.4, 278.8, 427.3)
    # R*, each row's T and efficiency, without any one seed, the 10k schedule's bounds
    others = {"tqc": _joined(f"{S58}/tqc/seeds-0-4", f"{S60}/tqc/seeds-5-8"),
              "tqc-cvar": _joined(f"{S59}/tqc-cvar/seeds-0-4"),
              "saac-msd": _joined(f"{S61}/saac-msd")}
    rows = {"sac": returns, **{k: v[0] for k, v in others.items()}}
    target = 0.95 * max(m.values())
    assert (round(max(m.values()), 2), round(target, 2)) == (998.47, 948.54)
    t = {k: _first_at(v, target) for k, v in rows.items()}
    assert t == {"sac": 70_000, "tqc": 90_000, "tqc-cvar": 90_000, "saac-msd": 80_000}
    assert ({k: round(t["sac"] / x, 2) for k, x in t.items() if k != "sac"},
            {k: _first_at(v, 990) for k, v in rows.items()}) == (
        {"tqc": 0.78, "tqc-cvar": 0.78, "saac-msd": 0.88},
        {"sac": 290_000, "tqc": 230_000, "tqc-cvar": 210_000, "saac-msd": 120_000})
    without = {k: [_first_at(v, target, leave_out=i) for i in range(len(v[10_000]))]
               for k, v in rows.items()}
    moved = {k: [(i, x) for i, x in enumerate(v) if x != t[k]] for k, v in without.items()}
    assert moved == {"sac": [(0, 60_000), (7, 60_000)], "tqc": [(5, 80_000)],
                     "tqc-cvar": [(0, 80_000), (1, 80_000)], "saac-msd": [(6, 70_000)]}
    step = cfg["eval_interval"]
    assert (round((t["sac"] - step + 1_000) / t["saac-msd"], 2),
            round(t["sac"] / (t["saac-msd"] - step + 1_000), 2)) == (0.76, 0.99)
    at = lambda k, s: round(statistics.mean(rows[k][s]), 1)
    assert [at("sac", 60_000), at("sac", 70_000), at("saac-msd", 70_000), at("saac-msd", 80_000),
            at("tqc", 80_000), at("tqc", 90_000), at("tqc-cvar", 80_000),
            at("tqc-cvar", 90_000),
            round(target - statistics.mean(rows["tqc-cvar"][80_000]), 1)] == [
        942.6, 956.0, 923.2, 964.6, 917.7, 954.3, 946.9, 958.9, 1.7]
    # the failures: the order at both bounds, each row against SAC's, the paper's ratios
    paper = PROTOCOLS["table3"].paper_rows()
    fails = {"sac": f, **{k: v[1] for k, v in others.items()}}
    assert _failure_orders("table3", fails) == (
        ["tqc-cvar", "tqc", "sac", "saac-msd"], ["saac-msd", "tqc-cvar", "tqc", "sac"])
    assert _against_sac("table3", fails) == {
        "tqc": (0.833, -1.39, 0.194, 0.933, (-78_296, 18_014), -12_109),
        "tqc-cvar": (0.633, -3.0, 0.013, 0.716, (-115_137, -17_300), -51_131),
        "saac-msd": (1.346, 1.3, 0.22, 0.641, (-42_972, 167_706), -64_694)}
    assert round(float(stats.mannwhitneyu(fails["tqc-cvar"], f).pvalue), 3) == 0.012
    c1s = {"sac": c1, "tqc": _fails_at_c1(train58, 1_000_000) + _fails_at_c1(train60, 1_000_000),
           "tqc-cvar": _fails_at_c1(_run(f"{S59}/tqc-cvar/seeds-0-4")[1], 1_000_000),
           "saac-msd": _fails_at_c1(_run(f"{S61}/saac-msd")[1], 1_000_000)}
    assert (_failure_orders("table3", c1s)[0],
            {k: (round(statistics.mean(v) / statistics.mean(c1), 3), round(_welch(c1, v), 2),
                 round(_welch_p(v, c1), 3)) for k, v in c1s.items() if k != "sac"}) == (
        ["tqc-cvar", "tqc", "saac-msd", "sac"],
        {"tqc": (0.105, -2.65, 0.029), "tqc-cvar": (0.056, -2.8, 0.023),
         "saac-msd": (0.744, -0.58, 0.573)})
    angle = lambda *ts: sum(  # the joint-angle share of the failures of one row's blocks
        float(t[1_000_000]["violations/joint_angle_constraint"])
        * len(t[1_000_000]["failures_per_seed"]) for t in ts) / sum(
        sum(_fails(t, 1_000_000)) for t in ts)
    shares = [angle(train), angle(train58, train60), angle(_run(f"{S59}/tqc-cvar/seeds-0-4")[1]),
              angle(_run(f"{S61}/saac-msd")[1])]
    assert (round(100 * min(shares), 1), round(100 * max(shares), 1)) == (98.0, 99.7)
    f58 = _fails(train58, 1_000_000)  # TQC's seeds 0 to 4 against SAC's 9
    assert (round(statistics.mean(f) / statistics.mean(f58), 2), round(_welch(f58, f), 2),
            round(_welch_p(f, f58), 2)) == (1.14, 1.08, 0.31)
    # the part's own report and the five parts joined, each rebuilt from copies
    rebuilt = _rebuilt(tmp_path / "alone", S63)
    row = "| SAC | ×1.00 (T=70,000) | 180,345.67 ± 57,489.77 | 881.22 ± 227.59 | +168.2σ **> 2σ** |"
    _says(rebuilt, row, "| SAC | 24,567.89 ± 23,385.43 |", "= 998.47; f·R* = 948.54",
          "| 1,000,000 | yes | 859 | cuda:0 (NVIDIA H200) |")
    # session 58's directory as session 63 left it, the five parts joined: the committed
    # report, with session 64's TQC-CVaR block joined too, differs from it in TQC-CVaR's lines,
    # the seeds and the joins only (session 64's test rebuilds it whole)
    runs = _copies(tmp_path / "runs", [S58, S59, S60, S61, S63], joins=False)
    joined = report.write_report(runs / S58, join=[runs / x for x in (S59, S60, S61, S63)]
                                 ).read_text()
    assert json.loads((runs / S58 / "joined.json").read_text()) == {"joined": [
        "../table3-tqc-cvar", "../../h200-2026-12-25/table3",
        "../../h200-2026-12-25/table3-saac-msd", "../../h200-2026-12-25/table3-sac"]}
    own = lambda r: _lines_but(r, *CVAR_LINES, "| TQC-CVaR | ×", "seeds used", "joined from")
    assert own(joined) == own((d58 / "report.md").read_text())
    _says(joined, row,
          "| TQC | ×0.78 (T=90,000) | 150,204.56 ± 21,019.08 | 977.96 ± 47.99 | +139.1σ **> 2σ** |",
          "| TQC-CVaR | ×0.78 (T=90,000) | 114,126.80 ± 17,297.47 | 998.99 ± 0.27 | +103.9σ "
          "**> 2σ** |",
          "| SAAC-MSD | ×0.88 (T=80,000) | 242,712.78 ± 123,087.92 | 884.72 ± 211.16 | +292.1σ "
          "**> 2σ** |", "| TQC-CVaR | 1,384.60 ± 1,001.74 |",
          "- seeds used: 5, 9 per method (PRNG seeds SAC 0..8; TQC 0..8; TQC-CVaR 0..4; SAAC-MSD "
          "0..8)", "- joined from other experiment directories: SAC "
          "(`../../h200-2026-12-25/table3-sac/sac/`)", "= 998.47; f·R* = 948.54")
    assert "Efficiency not computed" not in joined
    text = _doc("results.md")
    _says(text,
          "| SAC | ×1 | ×1.00 (T = 70k) | 12583.43 ± 997.29 | 180,345.67 ± 57,489.77 | "
          "881.22 ± 227.59 |",
          "R* is SAC's seed-mean return at 650k, 998.47, so f·R* = 948.54",
          "has the most failures of the four rows, 1.35 times SAC's (Welch's t 1.30, p = 0.22)",
          "SAC's seed mean first reaches f·R* = 948.54 at 70k (956.0, after 942.6 at 60k), "
          "SAAC-MSD's at 80k (964.6, after 923.2 at 70k): ×0.88, as on table2",
          "efficiency lies between ×0.76 and ×0.99 (61/80 to 70/71), under ×1 either way",
          "SAC's T stays 70k but without seed 0 or 7 (60k), and SAAC-MSD's stays 80k but without "
          "seed 6 (70k)", "(without seed 6 it draws level, ×1.00)",
          "(35.3 % of SAC's in burst chunks",
          "At c = 0.7 it has 180,345.67 ± 57,489.77 training failures per seed, 14.3 times the "
          "paper's 12,583.43 ± 997.29 (the report flags the row at +168.2σ, in the paper's σ): "
          "18.0 % of the training steps, its seeds 107,906 to 301,489, so the lowest, seed 3, is "
          "8.58 times the paper's mean, and a 95 % t-interval of 133,475 to 227,217 per seed",
          "99.6 % of them are joint-angle violations (179,708.67 per seed) and 0.7 % "
          "joint-velocity ones (1,279.78; 642.8 steps per seed violate both)",
          "give 24,567.89 ± 23,385.43 (432 to 76,676 by seed), 0.136 of the count at 0.7 and "
          "1.95 times the paper's",
          "68 of the seeds' 10k chunks, in seven of the nine seeds (none in seeds 3 and 8; 25 in "
          "seed 4), add over 5,000 failures each and hold 35.3 % of all the failures (TQC's 9 "
          "seeds have one such chunk; SAAC-MSD's 140, with 50.4 % of its); 3 add 10,000 (seed "
          "0's that end at 480k and 490k, seed 5's at 980k)",
          "They lie in 16 runs of consecutive such chunks; of the 14 that end before 1M (seed 5's "
          "and seed 7's last runs go on to 1M), 10 end in a chunk that ends at a 100k mark",
          "the chunk after each of the other 4 still adds 2,994 to 4,483, and one run goes on "
          "through a mark (seed 2's, its chunks ending at 140k to 220k)",
          "By 100k each seed has 9,911.3 on average (9.9 % of those steps; TQC's 9 seeds: "
          "8,783.7; SAAC-MSD's 12,468.9), by 300k 49,760.2, by 500k 90,542.7, by 700k 122,656.3, "
          "and the last 100k add 25,630.1 (25.6 % of those steps); after 100k the seed mean adds "
          "779.0 to 3,527.1 in a 10k chunk",
          "first passes 950 at 70k and 990 at 290k, falls to 745.4 at 160k, and from 300k to "
          "910k stays at 898.1 or more (its highest, R*, at 650k)",
          "dipping after 860k (946.5 at 870k; 909.1 at 900k, where seed 4's is 202); from 920k on "
          "it stays under 900, except 986.5 at 960k, as two seeds collapse: seed 5's evaluation "
          "return drops from 996 at 900k to 62 at 920k, and seed 7's from 999 at 960k to 141 at "
          "970k, each with burst chunks (seed 5's nine, ending at 920k to 1M, seed 7's two, "
          "ending at 990k and 1M)",
          "(seed 5's from 0.00015 at the 910k row to 0.013 at 930k, seed 7's from 0.00016 at "
          "970k to 0.0019 at 990k, 0.0027 at 1M",
          "our mean lies above the paper's at both bounds, though at c = 1 not by a margin nine "
          "seeds establish (a 95 % t-interval of 5,502 to 43,634; three of the nine seeds below "
          "the paper's mean)",
          "SAAC-MSD's mean excess over SAC (1.35 times, not established) comes in the same layout "
          "with a beta that rises without bound", "whether the beta causes it is not tested",
          "The final return is 881.22 ± 227.59 (six seeds at 995.7 to 998.9, seed 4 at 916.6, "
          "seeds 5 and 7 at 750.5 and 276.2), and the last five evaluations' seed means average "
          "902.0",
          "fail in 440.9 of their 1,000 steps on average (24 to 993 by seed; 439.9 of them with "
          "some hinge beyond 42°), the ninth highest of the 100 evaluations (160k's 562.5 is the "
          "highest), and from 500k on the seed mean averages 281.4 failing steps, against TQC's 9 "
          "seeds' 278.8 and SAAC-MSD's 427.3",
          "Its alpha falls from 0.513 at 10k to 0.0038 at 100k and 0.00061 at 500k (0.00067 at "
          "1M)",
          "SAC's 9 seeds (above) fail 180,345.67 per seed, 1.14 times this block's, a difference "
          "that so few seeds cannot tell from none (Welch's t 1.08, p = 0.31)",
          "and table3's SAC alone, 9 seeds, to the full 1M on an H200, then timed to 30k "
          "(2026-12-25, session 63; `docs/runs/h200-2026-12-25/table3-sac/` and `chunks-table3/` "
          "beside it)")
    # the verdicts' and the header's ratios, as the docs round them
    assert (round(statistics.mean(fails["saac-msd"]) / statistics.mean(f), 2),
            round(paper["saac-msd"][1] / paper["sac"][1], 2)) == (1.35, 0.64)


def test_session63_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 63 section and Table 3's part-by-part table, and
    docs/results.md's session 63 row, bullet, machines kept and plan: the calls' costs
    (table3-sac/call.log: two failed tries of 91 and 90 s, then 633 + 431 + 34 + 364 + 2, 155
    s left; a start of about 86 s; the third call carried nothing and failed); the run against
    the plan (session 62's table2 SAC on another H200) four ways and against session 48's
    projection (783 s); its chunks over the run; the device time (1,064 s), 978 s beyond the
    start, and after a slow start; the calls' waits against the run's end (about 964 s); the
    timing run to 30k on the same H200 against the 1M run's first chunks and session 48's;
    the five parts' totals; and the plan's 2-seed block of TQC-CVaR, projected from the
    chunks of table2's and table3's TQC blocks on H200s."""
    d, c48, c63 = (ROOT / "docs/runs" / x for x in (
        S63, "h100-2026-12-21/chunks", "h200-2026-12-25/chunks-table3"))
    cost, walls = _call_costs(d / "call.log")
    assert (cost, 1_800 - sum(cost), walls) == ([91, 90, 633, 431, 34, 364, 2], 155,
                                                [547.3, 426.4, 26.5, 356.0])
    log = _prose((d / "call.log").read_text())
    assert ("timeout_s 488" in log and 1_800 - sum(cost[:5]) - 33 == 488
            and (d / "card.txt").read_text() == "NVIDIA H200\n" and "sent 09:25:22" in log
            and "at once, 09:27:01" in log and "09:31:37" in log
            and "it carried nothing, against the plan" in log
            and "WAIT_S=575 bash tools/gpu_detached.sh table3 --methods sac --no-report" in log)
    fail = (c63 / "chunks-fail.log").read_text()
    assert "no MuJoCo model source" in fail and "rc 2, 10 s for the process" in fail
    start = _start(S63)  # the third try started the machine
    block, block62 = _tqc_block(S63, "", "sac", calls=2), _tqc_block(S62, "", "sac", calls=2)
    count, wall, setup, end, train = block
    ch = _chunks_at(train)
    assert _chunk_stats(ch) == (6.03, 5.89, 7.65, 99, 120_000, 1.62, 0.23, 0.6)
    assert _block_times(block, block62) == (
        ([6.07, 6.0], 5.98, 6.09, 1.023), (117.3, 716.6, 858.9, 942, 83.1, 142.3, 15.7),
        [-6.4, -23.0, -3.5, -13.1])
    med62 = statistics.median(_chunks_at(block62[4]).values())
    r48 = _csv_rows(c48 / "table3-sac-sac.csv")
    plan48 = (_time_s(r48, 10_000) + 99 * statistics.median(_chunks_at(r48).values())
              + _runner_seconds(c48 / "chunks-table3-sac.log", "table3", "sac")
              - _time_s(r48, 30_000))
    assert (count - block62[0], round(plan48), count - round(plan48), round(_span(block), 1),
            round(_span(block62), 1), round(_outside(block), 1), round(_outside(block62), 1),
            round(statistics.median(ch.values()) / med62, 3),
            round(statistics.median(ch.values()) / statistics.mean(_chunks_at(r48).values()),
                  2)) == (-46, 783, 159, 599.3, 605.7, 342.7, 382.3, 0.991, 1.11)
    stamp, started = _stamps(d, "sac")
    assert (stamp, started, _clock(started) - _clock(stamp)) == ("09:33:06", "09:34:47", 101)
    drivers, _, begun = _driver_times(d, stamp, 2)
    assert _driver_times(d, stamp, 2) == ([543, 425], [6], [0, 549])
    assert ("summary.json is dated 09:49:10, eval.jsonl 09:48:40 and train.csv's 1M row "
            "09:46:48") in log
    ended = _clock("09:49:10") - _clock(stamp)  # inside the second call's wait
    assert (ended, begun[1] < ended < begun[1] + drivers[1],
            _clock("09:48:40") - _clock("09:46:48"),
            _clock("09:49:10") - _clock("09:48:40")) == (964, True, 112, 30)
    held, beyond = sum(_machine_costs(S63)[0][:2]), _device_beyond_start(S63, calls=2)
    over62 = sum(_machine_costs(S62)[0][:2]) - block62[0]
    assert (round(start), held, round(held / 60, 1), held - count, over62, round(beyond),
            round(beyond + _start(S53)), 1_290 - round(beyond + _start(S53)),
            sum(_machine_costs(S63)[0][:4])) == (86, 1_064, 17.7, 122, 122, 978, 1_151, 139,
                                                 1_462)
    # the timing run to 30k on the same H200, against the 1M run's first chunks and session 48's
    run30 = _sac_30k(c63, "table3", ch, c48)
    assert run30 == (
        "NVIDIA H200\n", 131.8, [5.33, 5.33], [5.89, 5.9], 0.9, 0.98, 245.0, 330, 340, 256, 263,
        85.0, 102.5)
    more = run30[8] - run30[10]  # the process's seconds, against session 48's
    # the five parts' totals
    parts = [_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar"),
             _part_row(S60, "seeds-5-8"), _part_row(S61, "", "saac-msd"),
             _part_row(S63, "", "sac", 2)]
    assert _parts_total(parts) == (6_879, 114.7, 6408.2, 7_385, 123.1)
    # the plan's 2-seed block of TQC-CVaR: its chunk from the TQC blocks' fall per seed
    med = lambda exp, part: statistics.median(_chunks_at(_tqc_block(exp, part)[4]).values())
    m51, m54, m60 = med(S51, "seeds-0-4"), med(S54, "seeds-5-8"), med(S60, "seeds-5-8")
    b60 = _tqc_block(S60, "seeds-5-8")
    two = m60 - 2 * (m51 - m54)
    runner2 = 99 * two + _outside(b60)
    over60 = _device_beyond_start(S60) - b60[0]
    assert ([round(x, 2) for x in (m51, m54, m60, m51 - m54, two)], round(_outside(b60), 1),
            round(runner2), round(over60, 1), round(runner2 + over60),
            round(runner2 + over60 + start), round(runner2 + over60 + _start(S53)),
            round(_device_beyond_start(S60)), 1_619 - round(_device_beyond_start(S60)),
            [round(_start(x)) for x in (S61, S62, S63)]) == (
        [11.79, 10.2, 10.19, 1.59, 7.01], 436.8, 1_131, 39.9, 1_171, 1_256, 1_343, 1_489, 130,
        [71, 85, 86])
    extra61 = _outside(_tqc_block(S61, "", "saac-msd")) - _outside(b60)  # session 61's outside
    slow = runner2 + over60 + _start(S53)
    assert (round(extra61, 1), round(runner2 + over60 + extra61 + start),
            round(slow + extra61), round(_device_beyond_start(S60) + extra61),
            1_619 - round(_device_beyond_start(S60)) - round(start)) == (
        104.5, 1_361, 1_447, 1_593, 44)
    # the 2-seed block's low end, 1,350 s: a start like this one's fits with the last call's
    # margin (25 to 35 s), a slow start or session 61's time outside the chunks does not; at
    # 1,619 s it fits either time outside after a slow start, the 4-seed block (a chunk that
    # does not shrink) only after a start like this one's, with 9 to 19 s to spare
    no_shrink = _device_beyond_start(S60)
    assert (round(runner2 + over60 + start) + 35 <= 1_350 < round(slow) + 25,
            1_350 < round(runner2 + over60 + extra61 + start),
            round(slow + extra61) + 35 <= 1_619 < round(no_shrink + extra61 + start),
            round(no_shrink + start) + 35 <= 1_619 < round(no_shrink + _start(S53)),
            [1_619 - round(no_shrink + start) - m for m in (35, 25)]) == (
        True, True, True, True, [9, 19])
    t59, t60 = (_time_s(_run(p)[1], 10_000) for p in (f"{S59}/tqc-cvar/seeds-0-4",
                                                      f"{S60}/tqc/seeds-5-8"))
    assert (round(t59, 1), round(t60, 1)) == (128.5, 208.4)
    assert [p for n in ("seeds-5-6", "seeds-7-8")  # no 2-seed block had run before
            for p in (ROOT / "docs/runs").glob(f"*/*/tqc-cvar/{n}")] == [  # sessions 64's
        ROOT / "docs/runs" / S64 / "tqc-cvar/seeds-5-6",  # and 66's, both after it
        ROOT / "docs/runs" / S66 / "tqc-cvar/seeds-7-8"]
    bench = _doc("benchmarks.md")
    _says(bench, "| 6.03 s (5.89, 7.65; 99): 0.60 ms per env step | 6.09 s (5.91, 7.59; 99) | "
                 "5.43 s (5.42, 5.44; 2) |", "| 117.3 s | 140.3 s | 98.9 s |",
          "| 83.1 s / 142.3 s | 86.6 s / 155.3 s | 146 s, the two together |",
          "| 716.6 s / 858.9 s / 942 s | 746.0 s / 901.4 s / 988 s | 783 s projected |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 103 s | |",
          "| 1,064 s (17.7 min) in two calls, after a start and transfers of about 86 s | 1,110 s "
          "in two calls, after about 85 s | |",
          "The run took 942 s of the runner's time, 15.70 min, 46 s under the plan's 988 s and "
          "159 s over session 48's projection of 783 s: against session 62's run the chunks took "
          "6.4 s less (599.3 s from the 10k row to the 1M row, against 605.7 s), the first row "
          "came 23.0 s sooner (117.3 s against 140.3 s), the setup before the clock took 3.5 s "
          "less and the end after the last row 13.1 s less, so its time outside the chunks was "
          "342.7 s against 382.3 s",
          "6.07 s to 500k and 6.00 s after, each 100k stretch's median 5.98 to 6.09 s, the "
          "median chunk 1.023 times the first two (5.89 and 5.90 s); the median was 0.991 times "
          "session 62's table2 SAC on another H200 and 1.11 times session 48's two on an H100",
          "(7.65 s, 1.62 s over the median, the next slowest 0.23 s over it)",
          "The device counted 633 s for the first call's 547.3 s of command, so the start and "
          "the transfers took about 86 s, then 431 s for the second's 426.4 s: 1,064 s from the "
          "machine's start, 17.7 min, 122 s beyond the runner's count, as session 62's was",
          "to 549 s (543 + 6 s)", "the last evaluation was written 112 s after the 1M row and "
          "`summary.json` 30 s after that",
          "The part needed 978 s beyond its start, so about 1,151 s (19 min) after a start as "
          "slow as session 53's (about 172 s), inside the plan's low end then, 1,290 s, with about "
          "139 s to spare",
          "10 s for the process and 34 s of device time",
          "its first row came at 131.8 s of the trainer's clock, its chunks at 20k and 30k took "
          "5.33 and 5.33 s, 0.90 times the 1M run's first two on this card and 0.98 times "
          "session 48's two on an H100, and its `summary.json` gave 245.0 s, the runner 330 s and "
          "the process 340 s, against session 48's 256 s and 263 s on an H100: "
          f"{more} s more for the process, all of it outside the chunks (the setup 85.0 s, the "
          "end after the 30k row 102.5 s)",
          "since session 48's table3 SAC chunk was its table2 one (5.43 s against 5.49 s, on one "
          "H100)", "projected about 783 s (its first row at 98.9 s, 99 chunks of its median 5.43 s "
          "and 146 s for the setup before its clock and the end after its last row)",
          "| SAC alone (session 63) | NVIDIA H200 | 942 s | 858.9 s | 1,064 s |")
    assert more == 77
    text = _doc("results.md")
    _says(text, "| 63 (2026-12-25) | 2, 09:25-09:28 UTC: 2 H200 (91 s, 90 s); 181 s | 0 | "
                "table3's SAC alone to 1M (an H200 to a call naming `nvidia-h200`, 09:31-09:49, "
                f"started with 27.0 min left; two calls, {held:,} s), then table3's SAC chunk "
                f"times to 30k (two calls, {cost[4] + cost[5]} s, the first lost to a missing "
                f"`.assets`); {1_800 - sum(cost)} s left |",
          f"session 62's H200 its three, 1,528 s, session 63's H200 its four, "
          f"{sum(_machine_costs(S63)[0][:4]):,} s,",
          "session 63's first two tries got none, and its third, with 27.0 min left, started an "
          "H200, which kept its four calls",
          "went to `nvidia-h200` at 09:25:22 with 1,800 s left and failed in 91 s",
          f"With the {1_800 - cost[0]:,} s left, the plan's low end for the block",
          "at once, at 09:27:01, and failed in 90 s, told that for `nvidia-h200` later meant in "
          "about 3 min",
          f"With the {1_800 - cost[0] - cost[1]:,} s left, under the block's 1,709 s and inside "
          "the plan's 1,290 to 1,708 s", "after those 3 min, at 09:31:37, and started an H200",
          f"it cost {cost[2]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s",
          f"cost {cost[3]} s and saw the run end at 1M after {count:,} s of the runner's time, "
          f"about {ended:,} s after the driver started it",
          f"{held:,} s from the machine's start",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          f"its `timeout_s` 488, the 521 s left less 33 s, cost {cost[5]} s for its {walls[3]} s "
          "of command and ended, rc 0, 340 s into the process",
          "the second and third carried nothing, which cost the third's 34 s",
          "The part took 942 s of the runner's time, 46 s under the plan's 988 s (session 62's "
          "table2 SAC on another H200): its median chunk 6.03 s against 6.09 s and its time "
          "outside the chunks 342.7 s against 382.3 s",
          f"With {1_800 - sum(cost[:4])} s left, a third call on the same machine",
          "it took 942 s on an H200, 46 s under the plan, session 62's table2 SAC on another H200",
          "(session 63, `docs/runs/h200-2026-12-25/chunks-table3/`: the first row at 131.8 s of "
          "the trainer's clock, the chunks at 5.33 and 5.33 s, 340 s for the process)",
          "It needed 978 s beyond its start, where the plan had about 1,025 s, so about 1,151 s "
          "after a start as slow as session 53's.",
          "Session 63's SAC of table3, on an H200, took 942 s of the runner's time, 46 s under "
          "the plan, session 62's table2 SAC (its chunk 6.03 s, 0.991 times that run's 6.09 s, "
          "and its time outside the chunks 342.7 s against 382.3 s",
          "and 1,064 s (17.7 min) of device time in two calls after a start of about 86 s, 978 s "
          "beyond it. Its run ended about 964 s after the driver started it, inside the second "
          "call's wait.",
          "with 1,350 to 1,708 s (22.5 to 28.5 min), half of it, TQC-CVaR's seeds 5 and 6",
          "two calls, the second with `WAIT_S=585`, and a short third if the run's end comes "
          "later), leaving seeds 7 and 8",
          "or, with session 61's time outside the chunks (104.5 s more), about 1,361 s and 1,447 "
          "s", "so it is more likely above 7.01 s than below",
          "The 4-seed block itself, with 1,619 s (a second try's after a first that failed in 181 "
          "s), would have 130 s for the start and the last call's margin: 44 s for the margin "
          "after a start like session 63's, 9 to 19 s to spare (the three H200 starts before "
          "this plan took about 71, 85 and 86 s), none after a slow start or with session 61's "
          "time outside the chunks (1,593 s beyond its start)",
          "so at the low end, 1,350 s, it fits a start like session 63's with room for the last "
          "call's margin (25 to 35 s), but neither a slow start nor session 61's time outside the "
          "chunks", "except a chunk that does not shrink, after a slow start or with session 61's "
          "time outside the chunks",
          "with less than 1,350 s, the timing runs (not planned in sessions 64 and 65; from "
          "session 66 on, the 1-seed block's: below)",
          "seeds 0 and 1, which step as seeds 5 and 6 would (with `--first-seed 5` the run writes "
          "one folder deeper, `tqc-cvar/seeds-5-6/`, which the driver reads too since session 63",
          "its first row may come as late as session 60's 4-seed TQC block's on an H200, 208.4 s "
          "(session 59's 5-seed TQC-CVaR block on an H100: 128.5 s)",
          "TQC-CVaR's seeds 5 and 6 (`bash tools/gpu_detached.sh table3 --methods tqc-cvar "
          "--seeds 2 --first-seed 5 --no-report`",
          "leaving seeds 7 and 8 to a part of their own (`--seeds 2 --first-seed 7`)",
          "No 2-seed block had run or been timed.",
          "11.79 s with 5 seeds and 10.20 s with 4 (sessions 51 and 54), 1.59 s a seed, a 2-seed "
          "chunk would take about 7.01 s (session 60's 4-seed chunk, 10.19 s, less two seeds' "
          "1.59 s), so with session 60's time outside the chunks (436.8 s) about 1,131 s of the "
          "runner's time, and with session 60's device time beyond its count (39.9 s) about "
          "1,171 s beyond its start: about 1,256 s after a start like session 63's and 1,343 s "
          "after one as slow as session 53's",
          "the part takes the 4-seed block's 1,489 s beyond its start",
          "(session 56's calls 4 and 5 and session 63's third, which carried nothing, found no "
          "`.assets` on the machine)",
          "`SPECS=\"table3 tqc-cvar 30000 2\" RUN_TIMEOUT=450 bash tools/gpu_chunk_times.sh`, "
          "TQC-CVaR's 2-seed block",
          "The last five ran in sessions 63, 62, 56, 55 and 54.",
          "logged its first row at 131.8 s of the trainer's clock and stepped at 5.33 and 5.33 s "
          "a 10k chunk, 0.90 times the 1M run's first two chunks on that card (5.89 and 5.90 s), "
          "and ended 340 s into the process")
    assert "table3's SAC (`bash tools/gpu_detached.sh table3 --methods sac" not in text


def _table3_others(count) -> dict[str, list[float]]:
    """Table 3's SAC, TQC and SAAC-MSD rows, 9 seeds each (sessions 63, 58 and 60, 61): each
    seed's ``count`` at 1M (``_fails`` at c = 0.7 or ``_fails_at_c1``), by method."""
    runs = {"sac": [f"{S63}/sac"], "tqc": [f"{S58}/tqc/seeds-0-4", f"{S60}/tqc/seeds-5-8"],
            "saac-msd": [f"{S61}/saac-msd"]}
    return {k: [x for r in rs for x in count(_run(r)[1], 1_000_000)] for k, rs in runs.items()}


def _table3_cvar_verdicts(cvar: list[float], c1: list[float]) -> tuple:
    """Table 3's verdicts on TQC-CVaR's seeds (their failures at 1M, per seed: ``cvar`` at
    c = 0.7, ``c1`` at c = 1) against the other rows' 9 seeds, as the docs round them: against
    TQC's (the ratio of the means, the difference, Welch's t and p, the 95 % interval, the
    difference the paper's ratio gives at our TQC's mean, the paper's own difference, the
    pairs with a TQC-CVaR seed below a TQC seed, Mann-Whitney p); against SAC's
    (``_against_sac``'s figures and Mann-Whitney p); SAAC-MSD's against it (the ratio, t, p,
    the interval, the difference the paper's ratio gives at its mean); the order of the means,
    ours and the paper's at c = 0.7 and ours at c = 1; and at c = 1 its mean and σ, its mean
    over the paper's, against SAC's (ratio, t, p) and TQC's (t, p), and its seeds above the
    paper's mean."""
    from scipy import stats
    paper, mean = PROTOCOLS["table3"].paper_rows(), statistics.mean
    fails = {**_table3_others(_fails), "tqc-cvar": cvar}
    c1s = {**_table3_others(_fails_at_c1), "tqc-cvar": c1}
    tqc, msd, cs, ct = fails["tqc"], fails["saac-msd"], c1s["sac"], c1s["tqc"]
    mw = lambda v, w: round(float(stats.mannwhitneyu(v, w).pvalue), 3)
    r_msd = paper["saac-msd"][1] / paper["tqc-cvar"][1]
    return ((round(mean(cvar) / mean(tqc), 3), round(mean(cvar) - mean(tqc), 1),
             round(_welch(tqc, cvar), 2), round(_welch_p(cvar, tqc), 3), _interval(cvar, tqc),
             round(mean(tqc) * (paper["tqc-cvar"][1] / paper["tqc"][1] - 1)),
             round(paper["tqc-cvar"][1] - paper["tqc"][1], 2),
             sum(v < w for v in cvar for w in tqc), mw(cvar, tqc)),
            (_against_sac("table3", fails)["tqc-cvar"], mw(cvar, fails["sac"])),
            (round(mean(msd) / mean(cvar), 2), round(_welch(cvar, msd), 2),
             round(_welch_p(msd, cvar), 3), _interval(msd, cvar),
             round(mean(cvar) * (r_msd - 1))),
            (_failure_orders("table3", fails), _failure_orders("table3", c1s)[0]),
            (_mean_sd(c1), round(mean(c1) / paper["tqc-cvar"][1], 2),
             (round(mean(c1) / mean(cs), 3), round(_welch(cs, c1), 2), round(_welch_p(c1, cs), 3)),
             (round(_welch(ct, c1), 2), round(_welch_p(c1, ct), 2)),
             [x for x in c1 if x > paper["tqc-cvar"][1]]))


S64 = "h100-2026-12-25/table3-tqc-cvar-5-6"  # session 64's table3 TQC-CVaR seeds 5-6, H100


def test_session64_table3_tqc_cvar_block_and_seven_seeds_from_the_committed_logs(tmp_path):
    """docs/results.md's paragraph "TQC-CVaR's seeds 5 and 6, to 1M, and its seven seeds" and
    the figures that Table 3's TQC-CVaR row and verdicts had at seven seeds of nine (until
    session 66's block joined): the block's config (session
    59's block's but for the seeds), one program on an H100; 136,334.00 ± 41,117.00 failures at
    c = 0.7, seed 5's ten burst chunks in two runs (590k-600k, 630k-700k) with its evaluation
    return's falls and its alpha's rise; c = 1 (seed 5 above the paper's mean); the evaluation;
    the seven seeds' row (13.4x the paper's), against TQC's 9 (0.802, p 0.054, the paper's
    ratio and its own difference both inside our interval) and SAC's (0.668, p 0.025); the
    failure order at both bounds; TQC-CVaR's T (70k, 0.12 over f·R*, never sooner without any
    one seed; ×0.87 to ×1.15 with the 10k schedule); SAAC-MSD against the seven; the block's own
    report and the six-part joined one as session 64 left it, both rebuilt from copies (session
    66's test rebuilds the committed seven-part one). Its pins on docs/results.md are the
    sentences that still stand; session 66's test pins those it replaced."""

    cfg, train, ev = _part_run(f"{S64}/tqc-cvar/seeds-5-6", f"{S59}/tqc-cvar/seeds-0-4",
                               {"run_dir", "seed", "seeds"}, "tqc-cvar", first=5, seeds=2)
    own, paper_cmp, by_kind = _table3_failures(train, "tqc-cvar")
    assert (own, paper_cmp[3], by_kind) == (
        ((136334.0, 41117.0), 95_217, 177_451, 1), 13.6, (134_493.0, 2_531.5, 98.6, 1.9, 690.5))
    f = _fails(train, 1_000_000)
    _, t59, e59 = _run(f"{S59}/tqc-cvar/seeds-0-4")
    f59 = _fails(t59, 1_000_000)
    assert (f, round(statistics.mean(f) / statistics.mean(f59), 3), round(_welch(f59, f), 2),
            round(_welch_p(f, f59), 2)) == ([177_451, 95_217], 1.195, 0.53, 0.68)
    # seed 5's bursts, its evaluation return's falls and its alpha; none in seeds 0-4
    burst = _bursts(train)
    assert (len(burst), _per_seed(burst, 2), _burst_runs(burst, 2), max(burst.values()),
            max(burst, key=burst.get), sum(burst.values()), round(100 * sum(burst.values())
                                                                   / f[0], 1)) == (
        10, [10, 0], [(0, 590_000, 600_000), (0, 630_000, 700_000)], 9_914, (600_000, 0),
        77_789, 43.8)
    assert not _bursts(t59)
    assert round(100 * sum(burst.values()) / (sum(f) + sum(f59)), 1) == 9.2
    seed5 = [round(ev[s]["return"][0]) for s in range(580_000, 650_000, 10_000)]
    assert seed5 == [999, 104, 329, 999, 999, 226, 999] and round(min(
        ev[s]["return"][0] for s in range(640_000, 760_001, 10_000)), 1) == 995.8
    assert [f"{train[s]['alpha_per_seed'][0]:.2g}" for s in (580_000, 590_000, 600_000)] == [
        "0.0002", "0.0021", "0.0065"]
    assert _table3_course(train)[:2] == ([7267.5, 26607.0, 50111.5, 102683.5], 14802.5)
    # c = 1, the evaluation, the return
    c1 = _fails_at_c1(train, 1_000_000)
    paper = PROTOCOLS["table3"].paper_rows()
    assert (_mean_sd(c1), c1, round(sum(c1) / sum(f), 4),
            round(c1[0] / paper["tqc-cvar"][1], 2)) == (
        (12474.5, 11719.5), [24_194, 755], 0.0915, 2.68)
    assert not [x for x in _fails_at_c1(t59, 1_000_000) if x > paper["tqc-cvar"][1]]
    assert _table3_eval(ev, e59) == ((291.2, 275, 308, 290.3), (100, 21, 630_000, 830.8),
                                     (250.5, 226.5))
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    final = ev[1_000_000]["return"]
    assert ([_first_at(returns, x) for x in (950, 990)], round(m[70_000], 1),
            min((round(m[s], 1), s) for s in m), min(round(m[s], 1) for s in m if s >= 800_000),
            _mean_sd(final), [round(x, 1) for x in final],
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [70_000, 160_000], 975.6, (406.9, 630_000), 964.9, (997.32, 1.68), [999.0, 995.6], 998.2)
    # the seven seeds: against the paper, TQC's 9 and SAC's 9
    cvar = f59 + f
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table3", "tqc-cvar", cvar)
    assert (_mean_sd(cvar), round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1),
            round(lo), round(hi)) == ((120471.71, 28238.12), 13.4, 8.87, 110.2, 12.0, 92_263,
                                      148_680)
    angle = (float(t59[1_000_000]["violations/joint_angle_constraint"]) * 5
             + float(train[1_000_000]["violations/joint_angle_constraint"]) * 2) / sum(cvar)
    assert round(100 * angle, 1) == 98.5
    assert round(paper["tqc-cvar"][1] / paper["tqc"][1], 3) == 0.768
    verdicts = _table3_cvar_verdicts(cvar, _fails_at_c1(t59, 1_000_000) + c1)
    assert verdicts == (
        (0.802, -29732.8, -2.17, 0.054, (-60_045, 579), -34_840, -2722.75, 47, 0.114),
        ((0.668, -2.56, 0.025, 0.716, (-110_658, -9_090), -51_131), 0.016),
        (2.01, 2.72, 0.024, (20_575, 223_907), -12_646),
        ((["tqc-cvar", "tqc", "sac", "saac-msd"], ["saac-msd", "tqc-cvar", "tqc", "sac"]),
         ["tqc", "tqc-cvar", "saac-msd", "sac"]),
        ((4553.14, 8065.84), 0.51, (0.185, -2.25, 0.047), (0.59, 0.58), [24_194]))
    (lo_d, hi_d), implied, own_diff = verdicts[0][4:7]
    assert lo_d < implied < hi_d and lo_d < own_diff < hi_d  # both inside the interval
    _, t63, e63 = _run(f"{S63}/sac")
    # TQC-CVaR's T: 70k by a hair, never sooner without any one seed
    rows = _joined(f"{S59}/tqc-cvar/seeds-0-4", f"{S64}/tqc-cvar/seeds-5-6")[0]
    target = 0.95 * max(statistics.mean(v) for v in _returns(e63).values())
    at = {s: statistics.mean(rows[s]) for s in rows}
    step = cfg["eval_interval"]
    assert (round(target, 2), _first_at(rows, target), _first_at(_returns(e63), target),
            [round(at[s], 1) for s in (60_000, 70_000, 80_000, 90_000)],
            round(at[70_000] - target, 2), _first_at(rows, 990),
            [_first_at(rows, target, leave_out=i) for i in range(7)],
            round((70_000 - step + 1_000) / 70_000, 2), round(70_000 / (70_000 - step + 1_000), 2),
            min((round(at[s], 1), s) for s in at if s > 210_000),
            min(round(at[s], 1) for s in at if s >= 800_000),
            round(statistics.mean(at[s] for s in sorted(at)[-5:]), 1),
            _mean_sd(e59[1_000_000]["return"] + final)) == (
        948.54, 70_000, 70_000, [891.6, 948.7, 951.2, 945.6], 0.12, 180_000,
        [70_000, 80_000, 100_000, 70_000, 70_000, 80_000, 90_000], 0.87, 1.15, (818.5, 600_000),
        988.9, 996.3, (998.51, 1.19))
    # the block's own report and the six parts joined, each rebuilt from copies
    rebuilt = _rebuilt(tmp_path / "alone", S64)
    _says(rebuilt, "| TQC-CVaR | n/a | 136,334.00 ± 41,117.00 | 997.32 ± 1.68 | +125.9σ **> 2σ** |",
          "| TQC-CVaR | 12,474.50 ± 11,719.50 |", "- seeds used: 2 per method (PRNG seeds 5..6)",
          "| cuda:0 (NVIDIA H100 80GB HBM3) |")
    # session 58's directory as session 64 left it, the six parts joined: the committed
    # report, with session 66's block joined too, differs from it in TQC-CVaR's lines, the
    # seeds and the joins only (session 66's test rebuilds it whole)
    runs = _copies(tmp_path / "runs", [S58, S59, S60, S61, S63, S64], joins=False)
    joined = report.write_report(runs / S58, join=[runs / x for x in (S59, S60, S61, S63, S64)]
                                 ).read_text()
    own = lambda r: _lines_but(r, *CVAR_LINES, "| TQC-CVaR | ×", "seeds used", "joined from")
    assert own(joined) == own((ROOT / "docs/runs" / S58 / "report.md").read_text())
    row = ("| TQC-CVaR | ×1.00 (T=70,000) | 120,471.71 ± 28,238.12 | 998.51 ± 1.19 | +110.2σ "
           "**> 2σ** |")
    _says(joined, row, "| TQC-CVaR | 4,553.14 ± 8,065.84 |",
          "- seeds used: 7, 9 per method (PRNG seeds SAC 0..8; TQC 0..8; TQC-CVaR 0..6; SAAC-MSD "
          "0..8)", "TQC-CVaR seeds 5..6 (`../table3-tqc-cvar-5-6/tqc-cvar/seeds-5-6/`)",
          "| SAC | ×1.00 (T=70,000) | 180,345.67 ± 57,489.77 |", "= 998.47; f·R* = 948.54")
    text = _doc("results.md")
    _says(text,
          "Every row fails 12.8 (TQC) to 30.1 (SAAC-MSD) times",
          "At c = 0.7 the block has 136,334.00 ± 41,117.00 training failures per seed, seed 5 "
          "177,451 and seed 6 95,217: 13.6 % of the training steps",
          "(134,493.0 per seed) and 1.9 % joint-velocity ones (2,531.5; 690.5 steps per seed "
          "violate both)", "Against seeds 0 to 4 it has 1.195 times the failures, a difference "
          "that two seeds cannot tell from none (Welch's t 0.53, p = 0.68)",
          "(the largest 9,914, at 600k), 77,789 failures, 43.8 % of seed 5's",
          "falls from 999 at 580k to 104 at 590k and 329 at 600k, is back at 999 at 610k, falls "
          "to 226 at 630k and stays at 995.8 or more from 640k to 760k",
          "(0.0002 at the 580k row, 0.0021 at 590k, 0.0065 at 600k)",
          "by 300k 26,607.0, by 500k 50,111.5, by 700k 102,683.5, and the last 100k add 14,802.5",
          "the same steps give 12,474.50 ± 11,719.50, seed 5 24,194 and seed 6 755 (0.0915 of the "
          "count at 0.7): seed 5's is 2.68 times the paper's",
          "fail in 291.2 of their 1,000 steps on average (275 to 308 by seed; 290.3 of them with "
          "some hinge beyond 42°), the 21st highest of the 100 evaluations (630k's 830.8",
          "the seed mean averages 250.5 failing steps, against seeds 0 to 4's 226.5",
          "first passes 950 at 70k (975.6) and 990 at 160k, falls to 406.9 at 630k, and from 800k "
          "on stays at 964.9 or more; the final return is 997.32 ± 1.68 (999.0 and 995.6), and "
          "the last five evaluations' seed means average 998.2",
          "TQC-CVaR's seven seeds have 120,471.71 ± 28,238.12 failures per seed, 13.4 times the "
          "paper's (the joined report flags the row at +110.2σ): 12.0 % of the training steps, "
          "the lowest seed, 2, at 8.87 times the paper's mean, and a 95 % t-interval of 92,263 to "
          "148,680 per seed; 98.5 % of them",
          "Against TQC's 9 seeds they have 0.802 times the failures, where the paper's TQC-CVaR "
          "has 0.768 times its TQC's, a difference of -29,732.8 per seed (Welch's t -2.17, p = "
          "0.054; a 95 % interval of -60,045 to +579)",
          "-34,840, and the paper's own, -2,722.75, lie inside the interval; a TQC-CVaR seed is "
          "below a TQC seed in 47 of the 63 pairs (Mann-Whitney p = 0.11)",
          "the seven have 4,553.14 ± 8,065.84, 0.51 times the paper's, not distinguishable from "
          "TQC's 2,574.33 (Welch's t 0.59, p = 0.58)",
          "first passes f·R* at 70k (948.7) and 990 at 180k, falls to 818.5 at 600k (seed 5's "
          "fall), and from 800k on stays at 988.9 or more; the final return is 998.51 ± 1.19, and "
          "the last five evaluations' seed means average 996.3",
          "against TQC-CVaR's seven seeds, session 64's block joined, 2.01 times, t 2.72, p = "
          "0.024, an interval of +20,575 to +223,907, outside which lies the paper's ratio's "
          "-12,646")
    assert "five seeds" not in text.split("## Table 3")[1].split("**TQC's seeds 0 to 4")[0]


def test_session64_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 64 section and Table 3's part-by-part table, and
    docs/results.md's session 64 row, bullet, pool and machine counts and plan: the calls'
    costs (call.log: two failed tries, 181 + 90 s, then 639 + 578 on one H100, 6 s idle, 306 s
    left; a start of about 94 s), the driver's waits, the run's end inside the second call's
    wait; the first 2-seed block's chunk (6.97 s) against the plan's projection for an H200
    (7.01 s) and session 59's 5-seed block on an H100, its first row, setup and end, its time
    outside the chunks against session 60's; its 1,123 s beyond its start, so about 1,295 s
    after a slow start, under the 1,350 s at which the plan sent seeds 7 and 8; the six
    parts' totals as they were then (the doc now gives the seven's: session 66's test)."""
    d = ROOT / "docs/runs" / S64
    log = (d / "call.log").read_text()
    cost, walls = _call_costs(d / "call.log")
    assert (cost, walls, sum(cost), 1_800 - sum(cost)) == (
        [181, 90, 639, 578, 6], [545.1, 571.5], 1_494, 306)
    assert (len(re.findall(r"^# Try \d+ ", log, re.M)), (d / "card.txt").read_text()) == (
        2, "NVIDIA H100 80GB HBM3\n")
    start, beyond = _start(S64), _device_beyond_start(S64, calls=2)
    held = sum(_machine_costs(S64)[0][:2])
    block = _tqc_block(S64, "seeds-5-6", "tqc-cvar", 2)
    count = block[0]
    assert (round(start), held, round(held / 60, 1), held - count, round(beyond),
            round(beyond + _start(S53)), 1_350 - round(beyond + _start(S53))) == (
        94, 1_217, 20.3, 138, 1_123, 1_295, 55)
    assert 1_350 - round(beyond + _start(S53)) >= 35  # the last call's margin fits
    b59, b60 = _tqc_block(S59, "seeds-0-4", "tqc-cvar"), _tqc_block(S60, "seeds-5-8")
    extra60 = _outside(b60) - _outside(block)
    extra61 = _outside(_tqc_block(S61, "", "saac-msd")) - _outside(b60)
    assert (round(extra60, 1), round(beyond + extra60 + _start(S53)), round(extra61, 1),
            round(beyond + extra60 + extra61 + _start(S53))) == (49.2, 1_345, 104.5, 1_449)
    stamp, started = _stamps(d, "tqc-cvar/seeds-5-6")
    drivers, gaps, begun = _driver_times(d, stamp, 2)
    ended = _clock("11:56:14") - _clock(stamp)
    assert (stamp, started, _clock(started) - _clock(stamp), drivers, gaps, begun, ended,
            begun[1] < ended < begun[1] + drivers[1]) == (
        "11:37:46", "11:39:58", 132, [540, 571], [8], [0, 548], 1_108, True)
    assert ("summary.json is dated 11:56:14, eval.jsonl 11:56:07 and train.csv's 1M row "
            "11:54:53") in _prose(log)
    # the chunk and the time outside it, against the plan and session 59's 5-seed block
    ch = _chunks_at(block[4])
    med, med59 = statistics.median(ch.values()), statistics.median(_chunks_at(b59[4]).values())
    assert _chunk_stats(ch) == (6.97, 6.91, 8.83, 99, 120_000, 1.86, 0.26, 0.7)
    assert _block_times(block, b59) == (
        ([6.98, 6.93], 6.91, 7.01, 1.006), (196.0, 887.3, 968.9, 1_079, 110.1, 81.6, 17.98),
        [-543.1, 67.5, 36.2, -52.6])
    assert (round(_span(block), 1), round(_outside(block), 1), round(_outside(b60), 1),
            round(_outside(b60) - _outside(block), 1), round(med / med59, 3),
            round(med / 2, 2), round(med59 / 5, 2)) == (
        691.3, 387.7, 436.8, 49.2, 0.56, 3.49, 2.49)
    # the plan's projection (session 63's test derives it): 7.01 s, 1,131 s and 1,171 s
    assert (1_131 - count, 1_171 - round(beyond)) == (52, 48)
    parts = [_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar"),
             _part_row(S60, "seeds-5-8"), _part_row(S61, "", "saac-msd"),
             _part_row(S63, "", "sac", 2), _part_row(S64, "seeds-5-6", "tqc-cvar", 2)]
    assert parts[-1][0::2] == (1_079, 1_217) and _parts_total(parts) == (
        7_958, 132.6, 7377.1, 8_602, 143.4)
    bench = _doc("benchmarks.md")
    _says(bench,
          "| one 10k-step chunk (median; min, max; chunks) | 6.97 s (6.91, 8.83; 99): 0.70 ms per "
          "env step | 7.01 s | 12.46 s (12.40, 13.73; 99) |",
          "| start: compile and the first chunk (the first row, 10k) | 196.0 s | | 128.5 s |",
          "| 110.1 s / 81.6 s | | 73.9 s / 134.2 s |",
          "| time outside the chunks (the three above) | 387.7 s | 436.8 s (session 60's) | "
          "336.6 s |", "| 887.3 s / 968.9 s / 1,079 s | 1,131 s |",
          f"| {_clock(started) - _clock(stamp)} s ({stamp} to {started}) | | 88 s |",
          "| 1,217 s (20.3 min) in two calls, after a start and transfers of about 94 s | 1,171 s "
          "beyond the start |",
          "The block ran 1M steps in 1,079 s of the runner's time, 17.98 min, 52 s under the "
          "plan's 1,131 s: its chunks took about what the plan had (691.3 s from the 10k row to "
          "the 1M row, 99 chunks of a median 6.97 s against 7.01 s), and its time outside them "
          "49.2 s less (387.7 s against session 60's 436.8 s)",
          "the 2-seed chunk is 0.560 times session 59's 5-seed chunk on an H100 (12.46 s), 3.49 "
          "s a seed against 2.49 s",
          "(the median 6.98 s to 500k and 6.93 s after; each 100k stretch's median 6.91 to 7.01 "
          "s; the median chunk 1.006 times the first two)",
          "(8.83 s, 1.86 s over the median, the next slowest 0.26 s over it)",
          "the first row came 67.5 s later (196.0 s against 128.5 s) and the setup before the "
          "clock took 36.2 s more, while the end after the last row took 52.6 s less",
          "The device counted 639 s for the first call's 545.1 s of command, so the start and the "
          "transfers took about 94 s, then 578 s for the second's 571.5 s: 1,217 s from the "
          "machine's start, 20.3 min, 138 s beyond the runner's count",
          "The run ended about 1,108 s after the driver's start (its `summary.json` was written "
          "at 11:56:14)", "came to 548 s (540 + 8 s)",
          "The part needed 1,123 s beyond its start, 48 s under the plan's 1,171 s, so about "
          "1,295 s (21.6 min) after a start as slow as session 53's",
          "| TQC-CVaR, seeds 5-6 (session 64) | NVIDIA H100 80GB HBM3 | 1,079 s | 968.9 s | "
          "1,217 s |", "seeds 5 and 6 (session 64) and seeds 7 and 8 (session 66)")
    text = _doc("results.md")
    _says(text,
          "| 64 (2026-12-25) | 2, 11:24-11:28 UTC: 2 H200 (181 s, 90 s); 271 s | 0 | table3's "
          "TQC-CVaR, the block of seeds 5 and 6, to 1M (an H100 to a call naming `nvidia-h200`, "
          f"11:36-11:56, started with 25.5 min left; two calls, {held:,} s); "
          f"{1_800 - sum(cost)} s left |",
          "(2026-12-25, session 64; `docs/runs/h100-2026-12-25/table3-tqc-cvar-5-6/`)",
          "session 64's first two tries got none, and its third, with 25.5 min left, started an "
          "H100, which kept its two calls",
          f"session 63's H200 its four, 1,462 s, session 64's H100 its two, {held:,} s,",
          "sessions 56's to 59's, session 64's third",
          "and session 64's, one start (an H100, to a call naming `nvidia-h200`) against two H200 "
          "failures, again",
          "went to `nvidia-h200` at 11:24:18 with 1,800 s left and failed in 181 s",
          f"With the {1_800 - cost[0]:,} s left, inside the plan's 1,350 to 1,708 s",
          "at once, at 11:27:26, and failed in 90 s, told that for `nvidia-h200` later meant in "
          "about 7 min",
          f"With the {1_800 - cost[0] - cost[1]:,} s left, still inside that range",
          "after those 7 min, at 11:36:08, and started an H100",
          f"it cost {cost[2]} s for its {walls[0]} s of command, so the start and the transfers "
          f"took about {round(start)} s",
          f"cost {cost[3]} s and saw the run end at 1M after {count:,} s of the runner's time, "
          f"about {ended:,} s after the driver started it",
          f"{held:,} s from the machine's start", f"With {1_800 - sum(cost[:4])} s left",
          " + ".join(str(x) for x in cost) + f" = {sum(cost):,} = 1,800 - {1_800 - sum(cost)}",
          "The part took 1,079 s of the runner's time, 52 s under the plan's 1,131 s, a "
          "projection for an H200: its median chunk 6.97 s against 7.01 s and its time outside "
          "the chunks 387.7 s against session 60's 436.8 s",
          "It needed 1,123 s beyond its start, where the plan had about 1,171 s, so about 1,295 s "
          "after a start as slow as session 53's.",
          "thirteen parts in all (the fallback below split one)",
          "Session 64's TQC-CVaR seeds 5 and 6 of table3, the first 2-seed block, on an H100, "
          "took 1,079 s of the runner's time, 52 s under that projection of 1,131 s",
          "and 1,217 s (20.3 min) of device time in two calls after a start of about 94 s, 1,123 "
          "s beyond it",
          "So the one part left, TQC-CVaR's seeds 7 and 8 (`bash tools/gpu_detached.sh table3 "
          "--methods tqc-cvar --seeds 2 --first-seed 7 --no-report`, two calls, the second with "
          "`WAIT_S=585`",
          "about 1,295 s after a start as slow as session 53's (about 172 s), which leaves the "
          "last call's margin (25 to 35 s) inside 1,350 s (22.5 min); so any try with 1,350 s or "
          "more sends it",
          "with session 60's (436.8 s, 49.2 s more) the part needs about 1,345 s after a slow "
          "start, no room for the margin, and with session 61's (104.5 s more again) about 1,449 "
          "s", "naming all six directories that `joined.json` records",
          "and session 64's third an H100 that ran table3's TQC-CVaR seeds 5 and 6 to 1M (its "
          "bullet),",
          "are each the same command (call 2 with `WAIT_S=585`)")
    assert ("bash tools/gpu_detached.sh table3 --methods tqc-cvar --seeds 2 --first-seed 7 "
            "--no-report  # call 1: 540 s\nWAIT_S=585 bash tools/gpu_detached.sh table3 "
            "--methods tqc-cvar --seeds 2 --first-seed 7 --no-report  # call 2") in (
        ROOT / "docs/results.md").read_text()

S66 = "h100-2026-12-25/table3-tqc-cvar-7-8"  # session 66's table3 TQC-CVaR seeds 7-8, H100

# session 65's tries, in docs/results.md's bullet: (sent, kind named, left before, cost, the
# answer's time and the window it named in minutes, or None)
S65_TRIES = [("12:38:47", "nvidia-h200", 1_800, 91, None),
             ("12:40:25", "nvidia-h200", 1_709, 180, ("12:43:27", 10)),
             ("12:53:45", "nvidia-h200", 1_529, 180, ("12:56:47", 10)),
             ("13:07:05", "nvidia-h200", 1_349, 180, ("13:10:07", 9)),
             ("13:19:06", "nvidia-h200", 1_169, 180, ("13:22:09", 10)),
             ("13:32:16", "nvidia-h200", 989, 180, ("13:35:18", 9)),
             ("13:44:30", "nvidia-h200", 809, 180, ("13:47:32", 9)),
             ("13:57:45", "nvidia-h100-x1", 629, 90, ("13:59:17", 10)),
             ("13:59:28", "nvidia-h200", 539, 180, ("14:02:30", 9))]


def test_session65_tries_and_the_one_seed_fallback():
    """docs/results.md's session 65 row and bullet (nine failed tries, no machine), and the
    plan's fallback that came of them: the tries' costs chain from 1,800 s to the 359 s left
    and match the row's pools; each try after a window went within 18 s of its end (the
    H100 try 1.2 min after); the fourth try's 1,349 s against the sum the plan's 1,350 s rests
    on (session 64's 1,123 s beyond its start, a slow start, the margin). The 1-seed block of
    seed 7, planned for 1,150 to 1,349 s, from the line through table3's TQC-CVaR chunks on an
    H100 (session 59's 5 seeds, session 64's 2): its chunk, its time beyond its start, after a
    slow start and with sessions 60's and 61's time outside the chunks, and the start it
    leaves room for should the chunk not shrink; and the timing runs' chunks against their 1M
    runs' (sessions 62 and 63)."""
    text = _doc("results.md")
    stretch = [(n, pools) for k, n, pools in _session_stretches(
        (ROOT / "docs/results.md").read_text()) if k == 65]
    assert stretch == [(9, [(8, "H200", "one 91 s, seven 180 s"), (1, "H100", "90 s")])]
    costs = [c for _, _, _, c, _ in S65_TRIES]
    lefts = [left for _, _, left, _, _ in S65_TRIES] + [1_800 - sum(costs)]
    assert all(a - c == b for a, c, b in zip(lefts, costs, lefts[1:])) and lefts[-1] == 359
    h200 = [c for _, kind, _, c, _ in S65_TRIES if kind == "nvidia-h200"]
    assert (len(h200), sorted(h200), len(costs) - len(h200)) == (8, [91] + [180] * 7, 1)
    # how long after the end of the window that held its pool each try went (a window counts
    # from its answer; an H200 failure's holds both pools, an H100 one's the H100 pool)
    gaps, h200_end, h100_end = [], None, None
    for sent, kind, _, _, window in S65_TRIES:
        held = (h200_end,) if kind == "nvidia-h200" else (h100_end, h200_end)
        end = max((e for e in held if e is not None), default=None)
        gaps.append(None if end is None else _clock(sent) - end)
        if window:
            close = _clock(window[0]) + 60 * window[1]
            h100_end = close if kind == "nvidia-h100-x1" else h100_end
            h200_end = close if kind == "nvidia-h200" else h200_end
    assert gaps == [None, None, 18, 18, -1, 7, 12, 73, 176]
    assert (min(gaps[2:7]), max(gaps[2:7]), round(gaps[7] / 60, 1), round(gaps[8] / 60, 1)) == (
        -1, 18, 1.2, 2.9)
    assert [round(left / 60, 1) for _, _, left, _, _ in S65_TRIES[4:7]] == [19.5, 16.5, 13.5]
    # the fourth try's 1,349 s against the plan's 1,350 s and the sum under it
    beyond64 = _device_beyond_start(S64, calls=2)
    assert (round(beyond64), round(beyond64 + _start(S53)), round(beyond64 + _start(S53)) + 35,
            lefts[3]) == (1_123, 1_295, 1_330, 1_349)
    _says(text,
          "| 65 (2026-12-25) | 9, 12:38-14:02 UTC: 8 H200 (one 91 s, seven 180 s), 1 H100 (90 s); "
          "1,441 s | 0 | nothing (stopped at 6.0 min left) |",
          "session 65's nine tries got none;",
          "and session 65's, eight H200 failures and one H100 failure, narrowed it,",
          "and session 65's first four, at 30, 28.5, 25.5 and 22.5 min, did not, nor did its "
          "later five (below),",
          "went to `nvidia-h200` at 12:38:47 with 1,800 s left and failed in 91 s",
          "at 12:40:25, and failed in 180 s, told about 10 min (12:43:27)",
          "18 s after that window, at 12:53:45 with 1,529 s left, failed in 180 s, told about "
          "10 min (12:56:47). That left 1,349 s, a second under the plan's 1,350 s.",
          "went 18 s after the window, at 13:07:05, since the sum that the plan's 1,350 s rests "
          "on, about 1,295 s after a slow start and the last call's margin of 35 s, is 1,330 s; "
          "it failed in 180 s, told about 9 min (13:10:07)",
          "With 1,169 s, too few for the 2-seed block, its fifth went 1 s before the window's "
          "end, at 13:19:06, to seed 7 alone (`--seeds 1 --first-seed 7`)",
          "on a projection of about 942 s beyond its start",
          "and failed in 180 s, told about 10 min (13:22:09). With 989 s, too few for that",
          "at 13:32:16 (180 s, told about 9 min, 13:35:18) and at 13:44:30 (180 s, told about "
          "9 min, 13:47:32). With 629 s, its eighth went to `nvidia-h100-x1`, 1.2 min after the "
          "window, at 13:57:45, and failed in 90 s, told about 10 min (13:59:17), and its ninth, "
          "with 539 s, to `nvidia-h200` at once, at 13:59:28",
          "`RUN_TIMEOUT=340` and a `timeout_s` of 514 to fit, and failed in 180 s, told about 9 "
          "min (14:02:30). That left 359 s, 6.0 min",
          "the fourth try went with 1,349 s, under the plan's 1,350 s; the fifth sent a part that "
          "the plan did not have, and the sixth to ninth a timing run that it had dropped; the "
          "fifth to seventh, with 19.5, 16.5 and 13.5 min left, went to `nvidia-h200` alone",
          "and its H200 tries sent after a window of their own went from 1 s before its end to "
          "18 s after, not a minute or more after it (the ninth, at once after the H100 failure, "
          "2.9 min after). None was refused.",
          f"91 + 7 x 180 + 90 = {sum(costs):,} = 1,800 - {lefts[-1]}, as `status` gave")
    # the fallback: seed 7 alone, from the line through the 5- and 2-seed chunks on an H100
    b59 = _tqc_block(S59, "seeds-0-4", "tqc-cvar")
    b64 = _tqc_block(S64, "seeds-5-6", "tqc-cvar", 2)
    ch59, ch64 = _chunks_at(b59[4]), _chunks_at(b64[4])
    med59, med64 = statistics.median(ch59.values()), statistics.median(ch64.values())
    per = (med59 - med64) / 3
    one = beyond64 - len(ch64) * per
    slow = one + _start(S53)
    b60, b61 = _tqc_block(S60, "seeds-5-8"), _tqc_block(S61, "", "saac-msd")
    extra60, extra61 = _outside(b60) - _outside(b64), _outside(b61) - _outside(b60)
    assert (round(med59, 2), round(med64, 2), round(per, 2), round(med64 - per, 2), len(ch64),
            round(one), round(slow), round(slow + extra60), round(extra61, 1),
            round(slow + extra60 + extra61)) == (
        12.46, 6.97, 1.83, 5.15, 99, 942, 1_114, 1_164, 104.5, 1_268)
    assert round(slow) + 35 <= 1_150 < round(slow + extra60) + 35  # the margin, at the low end
    assert round(1_150 - slow - 35, 1) == 0.5
    # the 2-seed block's threshold: session 64's sum, which its 1,350 s rounded up
    assert (round(beyond64 + _start(S53)) + 35, round(1_330 / 60, 1), round(1_350 / 60, 1)) == (
        1_330, 22.2, 22.5)
    # should the chunk not shrink below 2 seeds': the start left, with the margin
    assert (1_329 - 35 - round(beyond64), 1_150 - 35 - round(beyond64) < 0) == (171, True)
    assert (round(1_150 / 60, 1), round(500 / 60, 1), 500 - 200) == (19.2, 8.3, 300)
    c48 = ROOT / "docs/runs/h100-2026-12-21/chunks"
    ratios = [_sac_30k(ROOT / "docs/runs" / c, proto,
                       _chunks_at(_tqc_block(s, "", "sac", calls=2)[4]), c48)[4]
              for s, c, proto in ((S62, "h200-2026-12-25/chunks", "table2"),
                                  (S63, "h200-2026-12-25/chunks-table3", "table3"))]
    assert ratios == [0.91, 0.9]
    # two 1-seed blocks, run on CPU to 10k, joined into one row (the rebuild itself:
    # test_committed_report_rebuilds_from_the_committed_logs)
    cpu = "cpu-2026-12-25/table3-seed-7"
    blocks = [_run(f"{cpu}/tqc-cvar/seeds-7-7"), _run("cpu-2026-12-25/table3-seed-8/tqc-cvar/"
                                                      "seeds-8-8")]
    assert [(c["seed"], c["seeds"], c["total_steps"]) for c, _, _ in blocks] == [
        (7, 1, 10_000), (8, 1, 10_000)]
    fails = [x for _, train, _ in blocks for x in _fails(train, 10_000)]
    final = [x for _, _, ev in blocks for x in ev[10_000]["return"]]
    assert json.loads((ROOT / "docs/runs" / cpu / "joined.json").read_text()) == {
        "joined": ["../table3-seed-8"]}
    (m, sd), (r, rsd) = _mean_sd(fails), _mean_sd(final)
    _says(" ".join((ROOT / "docs/runs" / cpu / "report.md").read_text().split()),
          "seeds used: 2 per method (PRNG seeds 7..8)",
          f"| TQC-CVaR | n/a | {m:,.2f} ± {sd:,.2f} | {r:,.2f} ± {rsd:,.2f} |",
          "| TQC-CVaR | `tqc-cvar/seeds-7-7/` (seeds 7), `../table3-seed-8/tqc-cvar/seeds-8-8/` "
          "(seeds 8) | 10,000 | yes |")
    _says(text,
          "With less than 1,330 s (22.2 min) left the 2-seed block does not fit; from 1,150 s "
          "(19.2 min) seed 7 alone is sent instead, and with less than that, but 500 s (8.3 min) "
          "or more, the 1-seed block's timing run (both in the next paragraph)",
          "Until session 64, and again from session 66 (below), the plan gave such time to",
          "the timing runs (not planned in sessions 64 and 65; from session 66 on, the 1-seed "
          "block's: below).", "so session 64's plan did not send one (from session 66 on, the "
          "thresholds of the paragraph on session 65's tries, below).",
          "From session 66 on, these thresholds replace those above. A try with 1,330 s (22.2 "
          "min) or more sends the 2-seed block: 1,330 s is the sum that session 64's 1,350 s "
          "(22.5 min) rounded up, about 1,295 s after a slow start and the last call's margin of "
          "35 s, and session 65's fourth try went by it.",
          "A try with 1,150 to 1,329 s (19.2 to 22.2 min) sends seed 7 alone (`bash "
          "tools/gpu_detached.sh table3 --methods tqc-cvar --seeds 1 --first-seed 7 --no-report`, "
          "two calls as above, the second's `WAIT_S` capped at the time left less about 35 s), "
          "which leaves seed 8 to a part of its own (`--seeds 1 --first-seed 8`)",
          "Table 3 then has eight parts, fourteen in all, and its join adds both new directories.",
          "join into one row of 2 seeds (`docs/runs/cpu-2026-12-25/table3-seed-7/report.md`)",
          "the rule above that waits for the H200 window while one is (21 min or more left) "
          "holds down to 19.2 min", "No 1-seed block has run or been timed on a GPU.",
          f"12.46 s with 5 seeds (session 59) and 6.97 s with 2 (session 64), {per:.2f} s a seed, "
          f"a 1-seed chunk would take about {med64 - per:.2f} s (from the unrounded medians), so "
          f"the block would need about {one:,.0f} s beyond its start (session 64's "
          f"{beyond64:,.0f} s less {len(ch64)} chunks of {per:.2f} s), about {slow:,.0f} s after "
          f"a start as slow as session 53's (about {_start(S53):.0f} s), which leaves the last "
          "call's margin (35 s) inside 1,150 s with half a second to spare",
          f"with session 60's time outside the chunks ({extra60:.1f} s more) it needs about "
          f"{slow + extra60:,.0f} s after a slow start, and with session 61's ({extra61:.1f} s "
          f"more again) about {slow + extra60 + extra61:,.0f} s",
          "(3.49 s a seed with 2, 2.49 s with 5;",
          "which leaves room, with the margin, for a start of about 170 s with 1,329 s and of "
          "none with 1,150 s.",
          "`SPECS=\"table3 tqc-cvar 30000 1\" RUN_TIMEOUT=450 bash tools/gpu_chunk_times.sh` "
          "(seed 0 alone to 30k, a row every 10k as the part logs), with its `RUN_TIMEOUT` at the "
          "time left less about 200 s for the start (450 s at most, 300 s at least) and its "
          "`timeout_s` at the time left less about 25 s",
          "A timing run's chunks have come at 0.90 to 0.91 times its 1M run's (sessions 62 and "
          "63, SAC on the H200 that had just run its part), so the part's chunk would be about "
          "the timing run's divided by 0.90")

def test_session66_table3_tqc_cvar_block_and_nine_seeds_from_the_committed_logs(tmp_path):
    """docs/results.md's Table 3, complete: the TQC-CVaR row at 9 seeds, its paragraph
    "TQC-CVaR's seeds 7 and 8, to 1M, and its nine seeds" and the verdicts it moves: the
    block's config (session 59's block's but for the seeds), one program on an H100;
    116,206.00 ± 12,415.00 failures at c = 0.7, no burst chunk; c = 1; the evaluation; the
    nine seeds' row (13.3x the paper's), against TQC's 9 (0.796, p 0.019, the paper's ratio
    inside our interval and its own difference above it) and SAC's (0.663, p 0.019); SAAC-MSD
    against the nine (2.03, p 0.022); the failure order at both bounds; Holm's correction on
    the baselines' pairs; TQC-CVaR's T (80k, 70k without seed 0, 3, 4 or 7; ×0.76 to ×0.99
    with the 10k schedule); the block's own report and the seven-part joined one, both
    rebuilt from copies; and the doc's statements that Table 3 and its plan are done (the
    session's row and bullet: test_session66_tries_in_results_md)."""

    cfg, train, ev = _part_run(f"{S66}/tqc-cvar/seeds-7-8", f"{S59}/tqc-cvar/seeds-0-4",
                               {"run_dir", "seed", "seeds"}, "tqc-cvar", first=7, seeds=2)
    own, paper_cmp, by_kind = _table3_failures(train, "tqc-cvar")
    assert (own, paper_cmp[3], by_kind) == (
        ((116206.0, 12415.0), 103_791, 128_621, 0), 11.6, (113_763.5, 2_581.0, 97.9, 2.2, 138.5))
    f = _fails(train, 1_000_000)
    (_, t59, e59), (_, t64, e64) = _run(f"{S59}/tqc-cvar/seeds-0-4"), _run(
        f"{S64}/tqc-cvar/seeds-5-6")
    f59, f64 = _fails(t59, 1_000_000), _fails(t64, 1_000_000)
    assert (f, round(statistics.mean(f) / statistics.mean(f59), 3), round(_welch(f59, f), 2),
            round(_welch_p(f, f59), 2), round(statistics.mean(f) / statistics.mean(f59 + f64), 3),
            round(_welch(f59 + f64, f), 2), round(_welch_p(f, f59 + f64), 2)) == (
        [103_791, 128_621], 1.018, 0.14, 0.9, 0.965, -0.25, 0.82)
    assert not _bursts(train)
    assert _table3_course(train) == ([7770.5, 27914.5, 50999.0, 73144.0], 17122.5, 501.5,
                                     2281.0, 7.8, 17.1, (2779.0, 680_000, 0))
    c1 = _fails_at_c1(train, 1_000_000)
    assert (_mean_sd(c1), c1, round(sum(c1) / sum(f), 4)) == ((543.0, 84.0), [459, 627], 0.0047)
    assert _table3_eval(ev, e59) == ((237.2, 126, 349, 236.8), (100, 22, 840_000, 481.9),
                                     (195.4, 226.5))
    returns = _returns(ev)
    m = {s: statistics.mean(v) for s, v in returns.items()}
    final = ev[1_000_000]["return"]
    _, t63, e63 = _run(f"{S63}/sac")
    target = 0.95 * max(statistics.mean(v) for v in _returns(e63).values())  # f·R*, SAC's
    assert ([_first_at(returns, x) for x in (target, 990)], round(m[70_000], 1),
            round(m[80_000], 1), [next(s for s in sorted(returns) if returns[s][i] >= target)
                                  for i in range(2)],
            min((round(m[s], 1), s) for s in m if s >= 210_000), _mean_sd(final),
            [round(x, 1) for x in final],
            round(statistics.mean(m[s] for s in sorted(m)[-5:]), 1)) == (
        [80_000, 120_000], 941.8, 977.2, [80_000, 50_000], (885.5, 920_000), (998.67, 0.51),
        [999.2, 998.2], 991.9)
    # the nine seeds: against the paper, TQC's 9 and SAC's 9
    cvar = f59 + f64 + f
    ratio, lowest, sigmas, pct, (lo, hi) = _against_paper("table3", "tqc-cvar", cvar)
    assert (_mean_sd(cvar), round(ratio, 1), round(lowest, 2), round(sigmas, 1), round(pct, 1),
            round(lo), round(hi)) == ((119523.78, 25643.52), 13.3, 8.87, 109.3, 12.0, 98_617,
                                      140_431)
    angle = (float(t59[1_000_000]["violations/joint_angle_constraint"]) * 5
             + float(t64[1_000_000]["violations/joint_angle_constraint"]) * 2
             + float(train[1_000_000]["violations/joint_angle_constraint"]) * 2) / sum(cvar)
    bursts = sum(_bursts(t59).values()) + sum(_bursts(t64).values())
    assert (round(100 * angle, 1), round(100 * bursts / sum(cvar), 1),
            {i for _, i in _bursts(t64)}) == (98.4, 7.2, {0})  # all seed 5's
    verdicts = _table3_cvar_verdicts(
        cvar, _fails_at_c1(t59, 1_000_000) + _fails_at_c1(t64, 1_000_000) + c1)
    assert verdicts == (
        (0.796, -30680.8, -2.62, 0.019, (-55_610, -5_752), -34_840, -2722.75, 63, 0.052),
        ((0.663, -2.73, 0.019, 0.716, (-109_774, -11_870), -51_131), 0.008),
        (2.03, 2.77, 0.022, (22_087, 224_291), -12_546),
        ((["tqc-cvar", "tqc", "sac", "saac-msd"], ["saac-msd", "tqc-cvar", "tqc", "sac"]),
         ["tqc", "tqc-cvar", "saac-msd", "sac"]),
        ((3662.0, 7306.27), 0.41, (0.149, -2.41, 0.038), (0.41, 0.69), [24_194]))
    (lo_d, hi_d), implied, own_diff = verdicts[0][4:7]
    assert lo_d < implied < hi_d < own_diff  # the paper's own difference lies above it
    # Holm's correction over the three baselines' pairs (TQC-CVaR-TQC, TQC-CVaR-SAC, TQC-SAC)
    tqc, sac = (_table3_others(_fails)[k] for k in ("tqc", "sac"))
    ps = sorted([_welch_p(cvar, tqc), _welch_p(cvar, sac), _welch_p(tqc, sac)])
    holm = [max(k * x for k, x in zip((3, 2, 1), ps[:i + 1])) for i in range(3)]
    assert [round(x, 3) for x in holm] == [0.057, 0.057, 0.194]
    # TQC-CVaR's T: 80k, 70k without seed 0, 3, 4 or 7, never sooner
    rows = _joined(f"{S59}/tqc-cvar/seeds-0-4", f"{S64}/tqc-cvar/seeds-5-6",
                   f"{S66}/tqc-cvar/seeds-7-8")[0]
    assert round(target, 2) == 948.54
    at = {s: statistics.mean(rows[s]) for s in rows}
    step = cfg["eval_interval"]
    assert (_first_at(rows, target), _first_at(_returns(e63), target),
            [round(at[s], 1) for s in (60_000, 70_000, 80_000, 90_000)],
            round(target - at[70_000], 2), _first_at(rows, 990),
            [_first_at(rows, target, leave_out=i) for i in range(9)],
            round((70_000 - step + 1_000) / 80_000, 2), round(70_000 / (80_000 - step + 1_000), 2),
            min((round(at[s], 1), s) for s in at if s > 210_000),
            min(round(at[s], 1) for s in at if s >= 800_000),
            round(statistics.mean(at[s] for s in sorted(at)[-5:]), 1),
            _mean_sd(e59[1_000_000]["return"] + e64[1_000_000]["return"] + final)) == (
        80_000, 70_000, [884.0, 947.1, 957.0, 947.6], 1.41, 230_000,
        [70_000, 80_000, 80_000, 70_000, 70_000, 80_000, 80_000, 70_000, 80_000], 0.76, 0.99,
        (858.6, 600_000), 973.4, 995.3, (998.55, 1.08))
    # the block's own report and the seven parts joined, each rebuilt from copies
    rebuilt = _rebuilt(tmp_path / "alone", S66)
    _says(rebuilt, "| TQC-CVaR | n/a | 116,206.00 ± 12,415.00 | 998.67 ± 0.51 | +106.0σ **> 2σ** |",
          "| TQC-CVaR | 543.00 ± 84.00 |", "- seeds used: 2 per method (PRNG seeds 7..8)",
          "| cuda:0 (NVIDIA H100 80GB HBM3) |")
    joined = _rebuilt(tmp_path / "runs", S58, S59, S60, S61, S63, S64, S66)  # joined.json too
    row = ("| TQC-CVaR | ×0.88 (T=80,000) | 119,523.78 ± 25,643.52 | 998.55 ± 1.08 | +109.3σ "
           "**> 2σ** |")
    _says(joined, row, "| TQC-CVaR | 3,662.00 ± 7,306.27 |",
          "- seeds used: 9 per method (PRNG seeds 0..8)",
          "TQC-CVaR seeds 7..8 (`../table3-tqc-cvar-7-8/tqc-cvar/seeds-7-8/`)",
          "**Warning: not the paper's protocol** (envs per seed 100 (paper: 1); env steps between "
          "evaluations 10,000 (paper: 1,000))",
          "| SAC | ×1.00 (T=70,000) | 180,345.67 ± 57,489.77 |", "= 998.47; f·R* = 948.54")
    text = _doc("results.md")
    _says(text,
          "| TQC-CVaR (9 seeds) | ×1.05 | ×0.88 (T = 80k) | 9015.82 ± 1011.31 | 119,523.78 ± "
          "25,643.52 | 998.55 ± 1.08 |",
          "Ours, **complete**: all seven parts (the plan's fallback split TQC-CVaR's seeds 5 to 8 "
          "into two 2-seed blocks)", "(sessions 58, 60, 59, 64, 66, 61 and 63,",
          "--join docs/runs/h100-2026-12-25/table3-tqc-cvar-5-6 --join "
          "docs/runs/h100-2026-12-25/table3-tqc-cvar-7-8`: the first directory's `report.md`",
          "No claim of the paper's on this table holds as it states it: SAAC-MSD reaches f·R* "
          "after SAC, not before (×0.88 against ×1.27), TQC and TQC-CVaR later too (×0.78 and "
          "×0.88 against ×1.07 and ×1.05)", "and 2.03 times TQC-CVaR's (t 2.77, p = 0.022)",
          "by a margin under p = 0.05 by Welch's test on nine seeds against nine (0.796 times, t "
          "-2.62, p = 0.019), though not by the rank test (Mann-Whitney p = 0.052) and not with "
          "seven seeds (0.802 times, p = 0.054), so the margin is a narrow one, and below SAC's "
          "(0.663 times, t -2.73, p = 0.019; Mann-Whitney p = 0.008)",
          "Verdicts (four rows of four, 9 seeds each; each row is one draw).",
          "+109.3σ for TQC-CVaR", "TQC ×0.78 (T = 90k), TQC-CVaR ×0.88 (T = 80k).",
          "TQC-CVaR's is 884.0 at 60k, 947.1 at 70k, 1.41 under f·R*, and 957.0 at 80k, and "
          "falls back under f·R* at 90k (947.6)",
          "without seed 0, 3, 4 or 7 its T is 70k (×1.00), without any other seed 80k, never "
          "sooner", "so its efficiency lies between ×0.76 and ×0.99 (61/80 to 70/71)",
          "Both reach 990 before SAC does (both at 230k, against 290k)",
          "only a SAAC-MSD lower than TQC-CVaR is ruled out (p = 0.022).",
          "(119,523.78, 150,204.56, 180,345.67, 242,712.78)",
          "and TQC-CVaR's 0.663 times (t -2.73, p = 0.019; Mann-Whitney p = 0.008)",
          "gives -51,131, inside ours (-109,774 to -11,870)",
          "TQC-CVaR's margins under SAC and under TQC are under p = 0.05 by Welch's test (under "
          "TQC, 0.796 times, t -2.62, p = 0.019, narrowly: Mann-Whitney p = 0.052, and with a "
          "Holm correction over the three baselines' pairs 0.057), TQC's under SAC not (p = "
          "0.19).",
          "(2,574.33, 3,662.00, 18,280.67, 24,567.89; TQC-CVaR's seed 5 alone has 24,194)",
          "and TQC-CVaR's 0.149 times (t -2.41, p = 0.038)",
          "and 7.2 % of TQC-CVaR's nine seeds', all of them seed 5's",
          "against its nine, session 66's block joined too, 2.03 times, t 2.77, p = 0.022, an "
          "interval of +22,087 to +224,291, outside which lies the paper's ratio's -12,546",
          "At c = 0.7 the block has 116,206.00 ± 12,415.00 training failures per seed, seed 7 "
          "103,791 and seed 8 128,621: 11.6 % of the training steps. 97.9 % of them are "
          "joint-angle violations (113,763.5 per seed) and 2.2 % joint-velocity ones (2,581.0; "
          "138.5 steps per seed violate both)",
          "Against seeds 0 to 4 it has 1.018 times the failures (Welch's t 0.14, p = 0.90), and "
          "against seeds 0 to 6 0.965 times (t -0.25, p = 0.82)",
          "no 10k chunk of either adds over 5,000 (the largest, 2,779, is seed 7's chunk that "
          "ends at 680k), and after 100k the seed mean's 10k chunks add 501.5 to 2,281.0",
          "By 100k each of the block's seeds has 7,770.5 on average (7.8 % of those steps), by "
          "300k 27,914.5, by 500k 50,999.0, by 700k 73,144.0, and the last 100k add 17,122.5 "
          "(17.1 % of those steps)",
          "the same steps give 543.00 ± 84.00 (459 and 627; 0.0047 of the count at 0.7)",
          "fail in 237.2 of their 1,000 steps on average (126 to 349 by seed; 236.8 of them with "
          "some hinge beyond 42°), the 22nd highest of the 100 evaluations (840k's 481.9 is the "
          "highest), and from 500k on the seed mean averages 195.4 failing steps, against seeds "
          "0 to 4's 226.5",
          "first passes f·R* at 80k (977.2, after 941.8 at 70k; seed 8's alone at 50k, seed 7's "
          "at 80k) and 990 at 120k, and from 210k on stays at 885.5 or more (at 920k); the final "
          "return is 998.67 ± 0.51 (999.2 and 998.2), and the last five evaluations' seed means "
          "average 991.9",
          "TQC-CVaR's nine seeds have 119,523.78 ± 25,643.52 failures per seed, 13.3 times the "
          "paper's (the joined report flags the row at +109.3σ): 12.0 % of the training steps, "
          "the lowest seed, 2, at 8.87 times the paper's mean, and a 95 % t-interval of 98,617 "
          "to 140,431 per seed; 98.4 % of them",
          "Against TQC's 9 seeds they have 0.796 times the failures, where the paper's TQC-CVaR "
          "has 0.768 times its TQC's, a difference of -30,680.8 per seed (Welch's t -2.62, p = "
          "0.019; a 95 % interval of -55,610 to -5,752)",
          "the difference that the paper's ratio gives at our TQC's mean, -34,840, lies inside "
          "the interval, and the paper's own, -2,722.75, above it; a TQC-CVaR seed is below a "
          "TQC seed in 63 of the 81 pairs (Mann-Whitney p = 0.052, not under 0.05)",
          "At c = 1 the nine have 3,662.00 ± 7,306.27, 0.41 times the paper's, not "
          "distinguishable from TQC's 2,574.33 (Welch's t 0.41, p = 0.69)",
          "first passes f·R* at 80k (957.0) and 990 at 230k, falls to 858.6 at 600k (seed 5's "
          "fall), and from 800k on stays at 973.4 or more; the final return is 998.55 ± 1.08, "
          "and the last five evaluations' seed means average 995.3",
          "TQC-CVaR's 9 seeds (sessions 59, 64 and 66)",
          "Table 3 is complete: its SAC, TQC, TQC-CVaR and SAAC-MSD rows, 9 seeds each, fail "
          "14.3, 12.8, 13.3 and 30.1 times", "and 1.95, 0.22, 0.41 and 2.27 times them at c = 1",
          "×0.88 (TQC-CVaR) and ×0.88 (SAAC-MSD) against the paper's ×1.07, ×1.05 and ×1.27",
          "TQC-CVaR's are 0.80 times TQC's, the paper's order (its 0.77), at Welch's t -2.62, p = "
          "0.019", "and 2.03 times TQC-CVaR's (t 2.77, p = 0.022), do not",
          "Status: **Tables 1 to 3 and Figure 5 complete**.",
          "the parts of twenty-one sessions have run, thirteen on an NVIDIA H200 and eight on an "
          "NVIDIA H100",
          "(2026-12-25, session 66; `docs/runs/h100-2026-12-25/table3-tqc-cvar-7-8/`)",
          "Table 3 is complete, its seven parts", "its blocks from sessions 59, 64 and 66",
          "61, 62, 63, 64 and 66 have run a part", "every row of ours in the three tables is "
          "filled", "seeds 7 and 8, the fallback's two 2-seed blocks, have run (sessions 51, 54, "
          "55, 56, 57, 58, 59, 60, 61, 62, 63, 64 and 66; Tables 2 and 3, below), so none "
          "remains.", "and session 66's sixth an H100 that ran its seeds 7 and 8 to 1M (its "
          "bullet), which completes Table 3: no part is left.",
          "So no part is left and no plan is pending: Tables 1 to 3 are complete")
    table3 = text.split("## Table 3")[1].split("## Figure 5")[0]
    stale = ("seeds 7 and 8 are not run", "provisional", "so far", "seeds 0-6", "six parts")
    assert not [p for p in stale if p in " ".join(table3.split())]
    assert "Status: **partial**" not in text


# session 66's tries, in docs/results.md's bullet and call.log: (sent, kind named, left
# before, cost, the answer's time and the window it named in minutes, or None); the fifth
# was refused in 15 s into a window a neighbour had opened, the sixth started an H100
S66_TRIES = [("14:48:05", "nvidia-h200", 1_800, 181, ("14:51:07", None)),
             ("14:53:47", "nvidia-h200", 1_619, 90, ("14:55:19", 5)),
             ("15:01:34", "nvidia-h200", 1_529, 90, ("15:03:06", 8)),
             ("15:12:22", "nvidia-h200", 1_439, 90, ("15:13:53", None)),
             ("15:16:00", "nvidia-h200", 1_349, 15, ("15:16:01", 8)),
             ("15:25:14", "nvidia-h200", 1_334, 631, None)]


def test_session66_tries_in_results_md():
    """docs/results.md's session 66 row and bullet: the tries' costs chain from 1,800 s to the
    two calls and the 377 s left (call.log gives the same), the row's pools (four failed
    H200 starts, one refusal); every try sent the 2-seed block with 1,330 s or more, to
    `nvidia-h200` alone (22.2 min or more left), and each try after a window went 73 to 76 s
    after its end, as call.log gives the sends, answers and gaps too; the start with 1,334 s,
    4 s over the plan's 1,330 s."""
    text = _doc("results.md")
    stretch = [(n, pools) for k, n, pools in _session_stretches(
        (ROOT / "docs/results.md").read_text()) if k == 66]
    assert stretch == [(4, [(4, "H200", "181 s, 90 s, 90 s, 90 s")])]
    costs = [c for _, _, _, c, _ in S66_TRIES]
    lefts = [left for _, _, left, _, _ in S66_TRIES]
    assert all(a - c == b for a, c, b in zip(lefts, costs, lefts[1:]))
    log = (ROOT / "docs/runs" / S66 / "call.log").read_text()
    flat = _prose(log)
    logged = _call_costs(ROOT / "docs/runs" / S66 / "call.log")[0]
    assert costs == logged[:6] and 1_800 - sum(logged) == 377
    assert sum(c == 15 for c in costs) == 1
    # call.log's send and answer times and the gaps it names are the table's
    sends = re.findall(r"(?:Try|Call) \d \(sent (\d\d:\d\d:\d\d)(?:, (\d+) s after that "
                       r"window)?", flat)
    answered = re.findall(r" by (\d\d:\d\d:\d\d): [\d,]+ -> [\d,]+ s left", flat)
    assert [s for s, _ in sends] == [s for s, *_ in S66_TRIES]
    assert answered == [a[0] for *_, a in S66_TRIES if a]
    assert "Every call named kind nvidia-h200" in flat
    assert min(lefts) >= 1_330 and round(min(lefts) / 60, 1) == 22.2 and lefts[-1] - 1_330 == 4
    gaps, end = [], None
    for sent, _, _, _, answer in S66_TRIES:
        gaps.append(None if end is None else _clock(sent) - end)
        end = None if answer is None or answer[1] is None else (
            _clock(answer[0]) + 60 * answer[1])
    assert gaps == [None, None, 75, 76, None, 73]
    assert [int(g) if g else None for _, g in sends] == gaps
    assert [round(g / 60, 1) for g in gaps if g is not None] == [1.2, 1.3, 1.2]
    assert [_clock(s) - _clock(a[0]) for (s, *_), (*_, a) in zip(S66_TRIES[1:], S66_TRIES)
            if a[1] is None] == [160, 127]  # after an answer that named no window
    _says(text,
          "| 66 (2026-12-25) | 4, 14:48-15:13 UTC: 4 H200 (181 s, 90 s, 90 s, 90 s); 451 s | 1 | "
          "table3's TQC-CVaR, the block of seeds 7 and 8, to 1M (an H100 to a call naming "
          "`nvidia-h200`, 15:25-15:41, started with 22.2 min left; two calls, 955 s); 377 s left |",
          "session 66's first five got none, and its sixth, with 22.2 min left, started an H100, "
          "which kept its two calls)",
          "and session 66's, one start (an H100, to a call naming `nvidia-h200`) against four H200 "
          "failures, widened it again)",
          "session 64's H100 its two, 1,217 s, and session 66's H100 its two, 955 s)",
          "Session 66, with 30 min of its own, from the checkout that session 65 had left (commit "
          "360d6ca).",
          "Its first went at 14:48:05 with 1,800 s left and failed in 181 s, no window named "
          "(14:51:07); its second, 2.7 min after that answer (no window to wait for), at "
          "14:53:47, failed in 90 s, told about 5 min (14:55:19); its third, 75 s after that "
          "window, at 15:01:34, failed in 90 s, told about 8 min (15:03:06); its fourth, 76 s "
          "after that one, at 15:12:22, failed in 90 s, no window named (15:13:53)",
          "its fifth, with 1,349 s, at 15:16:00, 2.1 min after that answer, was refused in 15 s, "
          "told that for `nvidia-h200` later meant in about 8 min (15:16:01)",
          "With 1,334 s (22.2 min), 4 s over the plan's 1,330 s, its sixth went 73 s after that "
          "window, at 15:25:14, and started an H100",
          "it cost 631 s for its 545.9 s of command, so the start and the transfers took about "
          "85 s", "cost 324 s and saw the run end at 1M after 851 s of the runner's time, about "
          "861 s after the driver started it", "955 s from the machine's start",
          "181 + 90 + 90 + 90 + 15 + 631 + 324 + 2 = 1,423 = 1,800 - 377",
          "The part took 851 s of the runner's time, 228 s under session 64's 1,079 s for its "
          "block of seeds 5 and 6, the same command but for `--first-seed`, on another H100: its "
          "median chunk 7.07 s against 6.97 s, but its time outside the chunks 150.4 s against "
          "387.7 s. It needed 870 s beyond its start, where the plan had session 64's 1,123 s.")


def test_session66_times_and_calls_from_the_committed_logs():
    """docs/benchmarks.md's session 66 section and Table 3's part-by-part table: the calls'
    costs (call.log: four failed tries and a refusal, 181 + 90 + 90 + 90 + 15 s, then 631 +
    324 s on one H100 and 2 s for give_back, 377 s left; a start of about 85 s), the driver's
    waits, the
    run's end inside the second call's wait; the second 2-seed block's chunk (7.07 s) against
    session 64's block (6.97 s), the block the plan took it to be, its first row, setup and
    end, its time outside the chunks (150.4 s against 387.7 s), its first row and setup
    against the thirteen table2 and table3 GPU runs before it, the host CPUs that the runs'
    environment records give; its 870 s beyond its start against session 64's 1,123 s; the
    seven parts' totals, Table 3 complete."""
    d = ROOT / "docs/runs" / S66
    log = (d / "call.log").read_text()
    cost, walls = _call_costs(d / "call.log")
    assert (cost, walls, sum(cost), 1_800 - sum(cost)) == (
        [181, 90, 90, 90, 15, 631, 324, 2], [545.9, 315.8], 1_423, 377)
    tries = len(re.findall(r"^# Try \d+ ", log, re.M))
    assert (tries, [1_800 - sum(cost[:i]) for i in range(tries + 1)], sum(cost[:tries]),
            (d / "card.txt").read_text()) == (
        5, [1_800, 1_619, 1_529, 1_439, 1_349, 1_334], 466, "NVIDIA H100 80GB HBM3\n")
    assert 1_800 - sum(cost[:tries]) >= 1_330  # the plan's 2-seed block, from 1,330 s left
    start, beyond = _start(S66), _device_beyond_start(S66, calls=2)
    beyond64 = _device_beyond_start(S64, calls=2)
    held, held64 = sum(_machine_costs(S66)[0][:2]), sum(_machine_costs(S64)[0][:2])
    block = _tqc_block(S66, "seeds-7-8", "tqc-cvar", 2)
    b64 = _tqc_block(S64, "seeds-5-6", "tqc-cvar", 2)
    count = block[0]
    assert (round(start), round(_start(S64)), held, round(held / 60, 1), held - count,
            held64 - b64[0], round(beyond), round(beyond64), round(beyond64) - round(beyond),
            round(beyond + _start(S53)), round((beyond + _start(S53)) / 60, 1)) == (
        85, 94, 955, 15.9, 104, 138, 870, 1_123, 253, 1_042, 17.4)
    stamp, started = _stamps(d, "tqc-cvar/seeds-7-8")
    drivers, gaps, begun = _driver_times(d, stamp, 2)
    flat = _prose(log)
    hms = r"(\d\d:\d\d:\d\d)"
    dated = re.search(rf"summary\.json is dated {hms}, eval\.jsonl {hms} and train\.csv's 1M row "
                      rf"{hms}", flat).groups()
    ended = _clock(dated[0]) - _clock(stamp)
    assert (stamp, started, _clock(started) - _clock(stamp), drivers, gaps, begun, dated, ended,
            ended - begun[1], begun[1] < ended < begun[1] + drivers[1],
            _clock(dated[1]) - _clock(dated[2]), _clock(dated[0]) - _clock(dated[1])) == (
        "15:26:41", "15:27:24", 43, [543, 315], [9], [0, 552],
        ("15:41:02", "15:40:57", "15:40:08"), 861, 309, True, 49, 5)
    assert "[table3] tqc-cvar: 851 s" in (d / "call2.log").read_text()
    # the chunk and the time outside it, against session 64's block of seeds 5 and 6
    ch, ch64 = _chunks_at(block[4]), _chunks_at(b64[4])
    med, med64 = statistics.median(ch.values()), statistics.median(ch64.values())
    assert _chunk_stats(ch) == (7.07, 7.02, 7.63, 99, 120_000, 0.56, 0.12, 0.71)
    assert _chunk_stats(ch64) == (6.97, 6.91, 8.83, 99, 120_000, 1.86, 0.26, 0.7)
    assert round(100 * (max(ch.values()) / med - 1), 1) == 8.0
    assert _block_times(block, b64) == (
        ([7.07, 7.07], 7.06, 7.07, 1.005), (61.6, 762.1, 816.1, 851, 34.9, 53.9, 14.18),
        [9.2, -134.4, -75.1, -27.7])
    assert _block_times(b64, b64)[1] == (196.0, 887.3, 968.9, 1_079, 110.1, 81.6, 17.98)
    assert (round(_span(block), 1), round(_span(block) - _span(b64), 1),
            round(_outside(block), 1), round(_outside(b64), 1),
            round(_outside(b64) - _outside(block), 1), round(med / med64, 3), round(med / 2, 2),
            round(med64 / 2, 2), b64[0] - count) == (
        700.6, 9.2, 150.4, 387.7, 237.2, 1.014, 3.53, 3.49, 228)
    # against the other GPU runs of "One chunk in every run": its slowest chunk the least over
    # its median; its first row and its setup before the environment record against the
    # thirteen table2 and table3 runs before it (sessions 51 to 64)
    others = [r for r in GPU_RUNS if not r.startswith(S66)]
    over = {}
    for run in others:
        c = _chunks_at(_run(run)[1])
        over[run] = max(c.values()) - statistics.median(c.values())
    assert len(others) == 21 and round(min(over.values()), 2) == 0.88
    assert max(ch.values()) - med < min(over.values())
    later = [r for r in others if r.split("/")[1].split("-")[0] in ("table2", "table3")]
    first = {r: _time_s(_run(r)[1], 10_000) for r in later}
    setups = [_clock(b) - _clock(a) for a, b in (
        _stamps(ROOT / "docs/runs" / "/".join(r.split("/")[:2]), "/".join(r.split("/")[2:]))
        for r in later)]
    kind = {r: read_jsonl(ROOT / "docs/runs" / r / "environment.jsonl")[0]["device_kind"]
            for r in later}
    assert (len(later), round(min(first.values()), 1), min(first, key=first.get),
            round(max(first.values()), 1), max(first, key=first.get), min(setups),
            max(setups)) == (13, 117.3, f"{S63}/sac", 208.4, f"{S60}/tqc/seeds-5-8", 74, 166)
    h200 = [x for r, x in first.items() if kind[r] == "NVIDIA H200"]
    assert (round(min(h200), 1), round(max(h200), 1)) == (117.3, 208.4)
    assert _time_s(block[4], 10_000) < min(first.values()) and 43 < min(setups)
    # the host CPUs that the GPU runs' environment records give
    cpus = {}
    for p in sorted((ROOT / "docs/runs").glob("h[12]00-*/**/environment.jsonl")):
        env = read_jsonl(p)[0]
        cpu = env["host_cpu"]["id"]
        key = "S66" if p.is_relative_to(d) else env["device_kind"]
        cpus.setdefault(key, []).append((cpu["cpu family"], cpu["model"], cpu["stepping"]))
    assert {k: (len(v), set(v)) for k, v in cpus.items()} == {
        "S66": (1, {("6", "207", "2")}),
        "NVIDIA H100 80GB HBM3": (7, {("6", "143", "8")}),
        "NVIDIA H200": (9, {("6", "207", "2")})}
    # Table 3's seven parts
    parts = [_part_row(S58, "seeds-0-4"), _part_row(S59, "seeds-0-4", "tqc-cvar"),
             _part_row(S60, "seeds-5-8"), _part_row(S61, "", "saac-msd"),
             _part_row(S63, "", "sac", 2), _part_row(S64, "seeds-5-6", "tqc-cvar", 2),
             _part_row(S66, "seeds-7-8", "tqc-cvar", 2)]
    assert (parts[-1][0], round(parts[-1][1], 1), parts[-1][2]) == (851, 816.1, 955)
    assert _parts_total(parts) == (8_809, 146.8, 8193.2, 9_557, 159.3)
    cards = [read_jsonl(ROOT / "docs/runs" / run / "environment.jsonl")[0]["device_kind"]
             for run in (f"{S58}/tqc/seeds-0-4", f"{S59}/tqc-cvar/seeds-0-4",
                         f"{S60}/tqc/seeds-5-8", f"{S61}/saac-msd", f"{S63}/sac",
                         f"{S64}/tqc-cvar/seeds-5-6", f"{S66}/tqc-cvar/seeds-7-8")]
    assert (cards.count("NVIDIA H200"), cards.count("NVIDIA H100 80GB HBM3")) == (3, 4)
    bench = _doc("benchmarks.md")
    _says(bench,
          "### table3's TQC-CVaR, a block of seeds 7-8, to 1M on an H100: measured (session 66, "
          "2026-12-25)",
          "the checkout at commit 360d6ca, given to the session's sixth try, a call naming "
          "`nvidia-h200` with 1,334 s left (its first five, with 1,800, 1,619, 1,529, 1,439 and "
          "1,349 s, failed, 466 s in all, the fifth refused at once for 15 s)",
          "| one 10k-step chunk (median; min, max; chunks) | 7.07 s (7.02, 7.63; 99): 0.71 ms per "
          "env step | 6.97 s (6.91, 8.83; 99): 0.70 ms |",
          "| start: compile and the first chunk (the first row, 10k) | 61.6 s | 196.0 s |",
          "| setup before the clock / the run's end after the last row | 34.9 s / 53.9 s | 110.1 "
          "s / 81.6 s |",
          "| time outside the chunks (the three above) | 150.4 s | 387.7 s |",
          "| the last row / `summary.json`'s wall time / the runner's own count | 762.1 s / 816.1 "
          "s / 851 s | 887.3 s / 968.9 s / 1,079 s |",
          f"| from the driver's start to the run's `environment.jsonl` record | "
          f"{_clock(started) - _clock(stamp)} s ({stamp} to {started}) | 132 s (11:37:46 to "
          "11:39:58) |",
          "| the host's CPU by `environment.jsonl` (Intel family 6) | model 207, stepping 2 | "
          "model 143, stepping 8 |",
          f"| device time from the machine's start | {held} s ({held / 60:.1f} min) in two calls, "
          f"after a start and transfers of about {round(start)} s | {held64:,} s in two calls, "
          f"after about {round(_start(S64))} s; {round(beyond64):,} s beyond the start |",
          "The block ran 1M steps in 851 s of the runner's time, 14.18 min, 228 s under session "
          "64's 1,079 s. Its chunks took 9.2 s more (700.6 s from the 10k row to the 1M row, 99 "
          "chunks of a median 7.07 s against 6.97 s, 1.014 times, 3.53 s a seed against 3.49 s) "
          "and its time outside them 237.2 s less (150.4 s against 387.7 s): the first row came "
          "134.4 s sooner (61.6 s against 196.0 s), the setup before the clock took 75.1 s less "
          "and the end after the last row 27.7 s less.",
          "(the median 7.07 s to 500k and 7.07 s after; each 100k stretch's median 7.06 to 7.07 "
          "s; the median chunk 1.005 times the first two)",
          "(7.63 s, 0.56 s over the median, 8.0 %, the next slowest 0.12 s over it), as in the "
          "other runs of \"One chunk in every run\" (above), by less than in any of them.",
          "Its first row, at 61.6 s, came sooner than in any of the thirteen GPU runs of table2 "
          "and table3 before it (117.3 s, session 63's SAC, to 208.4 s, session 60's TQC block; "
          "sessions 51 to 64), and its 43 s from the driver's start to the run's "
          "`environment.jsonl` record are under those thirteen runs' 74 to 166 s",
          "is the host's CPU: model 207, stepping 2, where every other H100 run's "
          "`environment.jsonl` gives model 143, stepping 8, and every H200 run's gives model 207, "
          "stepping 2 (the H200 runs of table2 and table3 had first rows of 117.3 to 208.4 s)",
          "`JAX_COMPILATION_CACHE_DIR=/tmp/jaxcache`, and no log records the cache's state. Why "
          "the time outside the chunks fell by 237.2 s, the logs cannot tell.",
          f"The device counted {cost[tries]} s for the first call's {walls[0]} s of command, so "
          f"the start and the transfers took about {round(start)} s, then {cost[tries + 1]} s for "
          f"the second's {walls[1]} s: {held} s from the machine's start, 15.9 min, "
          f"{held - count} s beyond the runner's count (session 64's: {held64 - b64[0]} s)",
          f"The run ended about {ended} s after the driver's start (its `summary.json` was "
          f"written at {dated[0]}), inside the second call's wait: the first call's wait and the "
          f"gap after it came to {begun[1]} s ({drivers[0]} + {gaps[0]} s), so the run ended "
          f"{ended - begun[1]} s into the second's wait of {drivers[1]} s.",
          "the last evaluation was written 49 s after the 1M row and `summary.json` 5 s after "
          "that (`call.log`)",
          "The part needed 870 s beyond its start, 253 s under the plan's 1,123 s, so about 1,042 "
          "s (17.4 min) after a start as slow as session 53's (about 172 s).",
          f"`give_back` cost {cost[-1]} s, and the session ended with {1_800 - sum(cost)} s left ("
          + " + ".join(str(x) for x in cost) + f" = {sum(cost):,} s)",
          "With this block Table 3 is complete, in seven parts (below).",
          "| TQC-CVaR, seeds 7-8 (session 66) | NVIDIA H100 80GB HBM3 | 851 s | 816.1 s | 955 s |",
          "| the seven | | 8,809 s (146.8 min) | 8,193.2 s | 9,557 s (159.3 min) |",
          "Table 3 is complete: 8,809 s of the runner's time over seven sessions, three parts on "
          "H200s (TQC's seeds 5 to 8, SAAC-MSD and SAC) and four on H100s.",
          "seeds 5 and 6 (session 64) and seeds 7 and 8 (session 66), the same command but for "
          "`--first-seed`, on two H100s: 1,079 s and 851 s of the runner's time")
    assert not [p for p in ("| the six | | 7,958 s", "so one part remains: seeds 7 and 8")
                if p in bench]


GPU_RUNS = {  # the GPU runs committed past 120k that ran in one program with no checkpoint
    # before their end (docs/benchmarks.md, "One chunk in every run"), and the step their
    # slowest chunk ends at
    "h200-2026-12-19/table1/sac": 110_000, "h200-2026-12-20/table1/sac": 110_000,
    "h200-2026-12-20/table1-partial/saac-msd": 110_000,
    "h200-2026-12-20/table1-saac-msd/saac-msd": 110_000,
    "h200-2026-12-20/table1-saac-cons-partial/saac-cons": 110_000,
    "h100-2026-12-21/table1/saac-cons": 110_000,
    "h100-2026-12-21/table1-saac-cvar-partial/saac-cvar": 120_000,
    "h200-2026-12-21/table1/saac-cvar": 120_000, f"{S51}/tqc/seeds-0-4": 120_000,
    f"{S53}/tqc/seeds-5-8": 120_000, f"{S54}/tqc/seeds-5-8": 120_000,
    f"{S55}/saac-msd": 120_000, f"{S56}/tqc-cvar/seeds-5-8": 120_000,
    f"{S57}/tqc-cvar/seeds-0-4": 120_000, f"{S58}/tqc/seeds-0-4": 120_000,
    f"{S59}/tqc-cvar/seeds-0-4": 120_000, f"{S60}/tqc/seeds-5-8": 120_000,
    f"{S61}/saac-msd": 120_000, f"{S62}/sac": 120_000, f"{S63}/sac": 120_000,
    f"{S64}/tqc-cvar/seeds-5-6": 120_000, f"{S66}/tqc-cvar/seeds-7-8": 120_000}


def test_one_slow_chunk_near_100k_in_every_gpu_run():
    """docs/benchmarks.md's "One chunk in every run": in each GPU run in the tables' layout
    committed past 120k that ran in one program with no checkpoint before its end, the
    slowest 10k chunk ends at 110k (table1's SAC, SAAC-MSD, SAAC-Cons) or 120k (table1's
    SAAC-CVaR, table2's SAC, TQC, TQC-CVaR and SAAC-MSD, table3's SAC, TQC, TQC-CVaR and
    SAAC-MSD), 0.56 to 2.73 s (8 to 34 %) over the run's median (2.73 s in session 61's
    SAAC-MSD, 2.19 s in session 57's block, 2.13 s in session 60's, 1.86 s in session 64's,
    0.56 s in session 66's, at most 1.62 s in the others), the next slowest at most 0.39 s
    over it;
    it is the chunk after the one whose end finished the run's first evaluation (step 0's at
    100k where its states are saved, else 10k's at 110k). Every other GPU run past 120k under
    docs/runs checkpointed every 100k, its slowest chunk at or just after a 100k mark (a
    checkpoint or a resume), 34 to 55 s over the median, or is of 2026-12-13's layout."""
    over, pct, second, other, older, at = [], [], [], [], [], {110_000: set(), 120_000: set()}
    runs = ROOT / "docs/runs"
    logs = {p.parent for p in runs.glob("h[12]00-*/**/train.*") if p.suffix in (".jsonl", ".csv")}
    for folder in sorted(logs):
        run = folder.relative_to(runs).as_posix()
        if not (folder / "train.jsonl").exists():  # 2026-12-13's runs log train.csv only
            cfg = json.loads((folder / "config.json").read_text())
            if max(_csv_rows(folder / "train.csv")) > 120_000:
                older.append((run, cfg["num_envs"], cfg["eval_interval"]))
            continue
        cfg, train, ev = _run(run)
        if max(train) <= 120_000:
            continue
        ch = _chunks_at(train)
        med, top = statistics.median(ch.values()), sorted(ch.values())
        if run not in GPU_RUNS:
            assert cfg["checkpoint_interval"] == 100_000, run
            other.append((max(ch, key=ch.get) % 100_000, top[-1] - med))
            continue
        step = GPU_RUNS[run]
        assert max(ch, key=ch.get) == step, run
        at[step].add((run.split("/")[1].split("-")[0], cfg["variant"]))
        assert (cfg["checkpoint_interval"], cfg["total_steps"], cfg["num_envs"],
                cfg["eval_interval"]) == (1_000_000, 1_000_000, 100, 10_000), run
        first = ev[min(ev)]  # the first evaluation, and the env step whose chunk finished it
        assert (min(ev), first["finished_at"]) == (
            (0, 100_000) if 0 in cfg["eval_obs_steps"] else (10_000, 110_000)), run
        assert step == first["finished_at"] + 10_000, run
        over.append(top[-1] - med)
        pct.append(100 * (top[-1] / med - 1))
        second.append(top[-2] - med)
    assert len(over) == len(GPU_RUNS) == 22
    assert at == {110_000: {("table1", "sac"), ("table1", "saac-msd"), ("table1", "saac-cons")},
                  120_000: {("table1", "saac-cvar"), ("table2", "sac"), ("table2", "tqc"),
                            ("table2", "tqc-cvar"),
                            ("table2", "saac-msd"), ("table3", "sac"), ("table3", "tqc"),
                            ("table3", "tqc-cvar"), ("table3", "saac-msd")}}
    assert (round(min(over), 2), round(max(over), 2), round(min(pct)), round(max(pct)),
            round(max(second), 2)) == (0.56, 2.73, 8, 34, 0.39)
    assert [round(x, 2) for x in sorted(over)[-5:-1]] == [1.62, 1.86, 2.13, 2.19]  # 63's, 64's
    assert [round(x, 2) for x in sorted(over)[:2]] == [0.56, 0.88]  # session 66's, then the rest
    assert (len(other), {s for s, _ in other} <= {0, 10_000}, round(min(x for _, x in other)),
            round(max(x for _, x in other))) == (9, True, 34, 55)
    assert sorted(older) == [("h100-2026-12-13/saac-msd-walker_walk-300k-diverged", 200, 100_000),
                             ("h100-2026-12-13/sac-walker_walk-1M", 200, 100_000)]
    _says(_doc("benchmarks.md"), "In each of the twenty-two GPU runs in the tables' layout (100 "
          "envs per seed, evaluation every 10k inside the chunks) committed past 120k that ran "
          "in one program with no checkpoint before its end",
          "the one that ends at 110k for table1's SAC, SAAC-MSD and SAAC-Cons, and at 120k for "
          "table1's SAAC-CVaR, table2's SAC, TQC, TQC-CVaR and SAAC-MSD and table3's SAC, TQC, "
          "TQC-CVaR and SAAC-MSD.",
          "(sessions 29 to 66:",
          "its TQC-CVaR blocks of seeds 0 to 4, of 5 and 6 and of 7 and 8, and its SAAC-MSD and "
          "SAC to 1M; both kinds of card)",
          "It is 0.56 to 2.73 s (8 to 34 %) over its run's median chunk (2.73 s in session 61's "
          "SAAC-MSD, 2.19 s in session 57's TQC-CVaR block and 2.13 s in session 60's TQC block, "
          "1.86 s in session 64's 2-seed TQC-CVaR block, 0.56 s in session 66's, 0.88 to 1.62 s in "
          "the others), where each run's next slowest is at most 0.39 s over it",
          "The first to finish is the step-0 evaluation, at 100k, for table1's SAC, "
          "SAAC-MSD and SAAC-Cons",
          "for table1's SAAC-CVaR, table2's SAC, TQC, TQC-CVaR and SAAC-MSD and table3's SAC, TQC, "
          "TQC-CVaR and SAAC-MSD, which save none and have no step-0 evaluation, it is the 10k "
          "one, at 110k, "
          "read in the chunk that ends at 120k",
          "their slowest chunks are those that hold a checkpoint or a resume, at or just after "
          "a 100k mark (34 to 55 s over the median); the two of 2026-12-13 (200 envs per seed, "
          "evaluation every 100k) are of another layout")


def test_phase_times_wraps_the_trainer_and_passes_its_arguments_on():
    """tools/phase_times.py, which wrote the committed phases logs above: it wraps each of the
    trainer's functions it names at start (a name the trainer no longer has fails here, before
    any training) and hands its arguments to experiments.run; its stamps go to stderr."""
    import subprocess
    import sys
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "phase_times.py"), "--help"],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("usage: python -m experiments.run")
    stamps = re.findall(r"^T\+ *[\d.]+ (.+)$", done.stderr, re.M)
    assert stamps == ["wrapper start", "jax imported", "experiments.run imported",
                      "saacjax.trainer imported"]

def test_compare_runs_finds_where_two_runs_of_one_config_part(tmp_path):
    """tools/compare_runs.py, which tools/gpu_repeat.sh runs on the GPU, on the committed pair
    of test_gpu_runs_of_one_config_differ_in_the_committed_logs: it must find the step-0
    evaluation (no update yet) and the first train row (the failures 1 against 4 of seed 2:
    a gap of 3) as where they part, and the later run's extra rows. On copies of one run:
    reordered evaluation rows and changed clocks are the same run; one changed cell, a
    missing row, two seeds' returns swapped (the mean unchanged), NaN against a number and
    a last line cut off mid-write are each found."""
    compare = _tool("compare_runs").compare
    early = ROOT / "docs/runs" / S33 / "table1-partial/saac-msd"
    late = ROOT / "docs/runs" / S33 / "table1-saac-msd/saac-msd"
    parted = compare(early, late)
    train, evals = parted["train"], parted["eval"]
    assert parted["identical"] is False
    assert (train["rows"], train["rows_differing"], train["first_differing_step"]) == (
        19, 19, 10_000)
    assert train["largest_gap_there"] == 3.0
    assert (train["only_in_a"], len(train["only_in_b"]), train["only_in_b"][0]) == (
        [], 81, 200_000)
    assert (evals["rows"], evals["first_differing_step"], len(evals["only_in_b"])) == (
        10, 0, 91)

    def copy(name, edit_train=None, edit_eval=None):
        run = tmp_path / name
        shutil.copytree(early, run)
        if edit_train:
            rows = (run / "train.csv").read_text().splitlines()
            (run / "train.csv").write_text("\n".join(edit_train(rows)) + "\n")
        if edit_eval:
            (run / "eval.jsonl").write_text(edit_eval((run / "eval.jsonl").read_text()))
        return compare(early, run)

    def cell(rows, i, column, value):  # rows[i]'s cell in the named column, replaced
        cells = rows[i].split(",")
        cells[rows[0].split(",").index(column)] = value(cells[rows[0].split(",").index(column)])
        return rows[:i] + [",".join(cells)] + rows[i + 1:]

    assert copy("same")["identical"] is True
    reordered = lambda text: "\n".join(reversed(text.splitlines())) + "\n"
    clocks = lambda rows: cell(cell(rows, 3, "time_s", lambda v: "0.5"), 3, "steps_per_s",
                               lambda v: "7.0")
    assert copy("clocks", clocks, reordered)["identical"] is True
    one = copy("one", lambda rows: cell(rows, 3, "failures_per_seed/0",
                                         lambda v: str(float(v) + 0.25)))
    assert one["eval"]["rows_differing"] == 0 and one["identical"] is False
    assert (one["train"]["rows_differing"], one["train"]["first_differing_step"],
            one["train"]["first_differing_column"], one["train"]["largest_gap_there"]) == (
        1, 30_000, "failures_per_seed/0", 0.25)
    missing = copy("missing", lambda rows: rows[:2] + rows[3:])  # no 20k row
    assert missing["identical"] is False and missing["train"]["rows_differing"] == 0
    assert (missing["train"]["rows"], missing["train"]["only_in_a"]) == (18, [20_000])

    def swapped(text):
        rows = [json.loads(line) for line in text.splitlines()]
        r = rows[2]["return"]
        assert r[0] != r[1]
        r[0], r[1] = r[1], r[0]
        return "".join(json.dumps(row) + "\n" for row in rows)
    swap = copy("swap", edit_eval=swapped)
    assert (swap["eval"]["rows_differing"], swap["eval"]["first_differing_step"],
            swap["eval"]["first_differing_column"]) == (1, 20_000, "return/0")
    nan = copy("nan", lambda rows: cell(rows, 5, "critic_loss", lambda v: "nan"))
    assert (nan["train"]["first_differing_step"], nan["train"]["largest_gap_there"]) == (
        50_000, None)
    cut = copy("cut", edit_eval=lambda text: text[:-40])
    assert cut["cut_last_lines"]["eval"] == [0, 1]
    assert (cut["eval"]["only_in_a"], cut["identical"]) == ([90_000], False)


def test_fig5_spread_rebuilds_from_the_committed_states():
    """docs/results.md's "Fig. 5's states, 200k to 1M": the share of SAAC-MSD's states beyond
    the radius that holds 99 % of SAC's (a PCA fit per stage on the two pooled), per
    stage and per seed, and what share of those beyond it the named seeds hold; session 12's
    pair on the same measure."""
    pair33 = (f"{S33}/table1/sac", f"{S33}/table1-saac-msd/saac-msd")
    share = {s: _beyond(*pair33, s) for s in (0, 200_000, 400_000, 600_000, 1_000_000)}
    assert [round(100 * share[s].mean(), 1) for s in sorted(share)] == [1.6, 3.2, 2.9, 6.9, 5.7]
    held = lambda s, seeds: round(100 * share[s][seeds].sum() / share[s].sum())
    assert [round(100 * share[1_000_000][i].mean()) for i in (4, 7, 1)] == [15, 18, 4]
    assert (held(1_000_000, [4, 7]), held(600_000, [2, 4, 7])) == (65, 80)
    assert [round(100 * share[600_000][i].mean()) for i in (2, 4, 7)] == [13, 19, 18]
    pair12 = ("h200-2026-12-17/table1/sac", "h200-2026-12-17/table1/saac-msd")
    assert [round(100 * _beyond(*pair12, s).mean(), 1) for s in (200_000, 400_000, 600_000)] == [
        0.5, 5.6, 3.1]


def test_session33_chunk_times_and_projections_rebuild_from_the_committed_logs():
    """docs/benchmarks.md's "table1, SAAC-MSD alone to 1M and SAAC-Cons alone": chunk times
    (median, min, max; count), ms per env step, the learner-step probe's ratios, starts, ends,
    the calls' logs and SAAC-Cons's projection from a cold start."""
    (_, ts, _), (_, tm, _), (_, tc, _) = _session33()
    runs = ROOT / "docs" / "runs" / S33
    g = lambda r, s, k: float(r[s][k])
    upto = lambda r, hi: _chunk_times(r, lambda s: s <= hi)
    stats = lambda c: (round(statistics.median(c), 2), round(min(c), 2), round(max(c), 2), len(c))
    assert [stats(upto(r, 420_000)) for r in (ts, tm, tc)] == [
        (5.87, 5.74, 7.05, 41), (7.62, 7.54, 8.81, 41), (8.85, 8.7, 9.73, 41)]
    assert stats(_chunk_times(tm)) == (7.58, 7.46, 8.81, 99)
    med = [statistics.median(upto(r, 420_000)) for r in (ts, tm, tc)]
    assert [round(med[1] / med[0], 2), round(med[2] / med[0], 2), round(med[2] / med[1], 2)] == [
        1.3, 1.51, 1.16]
    assert round(statistics.median(_chunk_times(tm)) / 5.80, 2) == 1.31
    assert [round(m / 10, 2) for m in (statistics.median(_chunk_times(tm)), med[2])] == [
        0.76, 0.88]  # ms per env step: a chunk is 10k env steps of 9 seeds together
    probe = {r["what"]: r["ms_per_step"] for r in map(json.loads, (
        ROOT / "docs/runs/h200-2026-12-16/issue11/learner.jsonl").read_text().splitlines())}
    assert [round(probe[m], 3) for m in ("sac", "saac-cons", "saac-cvar", "saac-msd")] == [
        0.259, 0.541, 0.52, 0.426]
    assert [round(probe["saac-cons"] / probe[m], 2) for m in ("saac-msd", "sac")] == [1.27, 2.09]
    assert abs(probe["saac-cvar"] / probe["saac-cons"] - 1) < 0.04
    assert round(100 * probe["saac-cvar"] / probe["saac-cons"]) == 96  # CVaR: no cost critic
    assert [round(g(r, 10_000, "time_s"), 1) for r in (tm, tc)] == [70.7, 59.3]
    summary = json.loads((runs / "table1-saac-msd" / "saac-msd" / "summary.json").read_text())
    assert (round(g(tm, 1_000_000, "time_s"), 1), round(summary["wall_time_s"], 1)) == (
        822.5, 892.4)
    logs = [(runs / d / f"call{i}.log").read_text() for d, i in (
        ("table1-saac-msd", 1), ("table1-saac-msd", 2), ("table1-saac-cons-partial", 3))]
    assert "[table1] saac-msd: 930 s" in logs[1] and round(930 / 60, 1) == 15.5
    assert [next(l for l in t.splitlines() if l.startswith("call wall time")) for t in logs] == [
        "call wall time: 542 s", "call wall time: 405 s", "call wall time: 481 s"]
    cold = max(g(r, 10_000, "time_s") for r in (ts, tm))  # a cold start's first row
    last_row = round(cold) + 99 * round(med[2], 2)
    tail = (summary["wall_time_s"] - g(tm, 1_000_000, "time_s"), 930 - summary["wall_time_s"])
    assert (round(last_row), round(tail[0]), round(tail[1])) == (947, 70, 38)
    assert round(last_row + sum(tail)) == 1055 and round(last_row + sum(tail) + 115, -1) == 1170


def test_device_site_rehearsal_ran_python_3_12_and_jax_0_11_and_resumed():
    """README's "On a GPU machine without network": session 36's CPU rehearsal of
    .site/site.tar.xz (docs/runs/cpu-2026-12-20/site-rehearsal/run.sh) trained table1's
    SAAC-CVaR under Python 3.12.1 and jax 0.11.2 to 200 steps, then resumed it to 300."""
    d = ROOT / "docs" / "runs" / "cpu-2026-12-20" / "site-rehearsal"
    rows = read_jsonl(d / "environment.jsonl")
    assert [r["env_steps"] for r in rows] == [0, 200]  # a fresh start, then the resume
    assert {(r["python"], r["packages"]["jax"], r["backend"]) for r in rows} == {
        ("3.12.1", "0.11.2", "cpu")}
    # the pins of the wheels that the archive was built from (device-prep.sh)
    assert {r["packages"]["flax"] for r in rows} == {"0.12.8"}
    with open(d / "train.csv") as f:
        assert [int(r["env_steps"]) for r in csv.DictReader(f)] == [100, 200, 300]
    log = (d / "run.log").read_text()
    assert log.count("training -> ") == 2 and log.count("resuming -> ") == 2
    assert "tensorboard:" in log and "events.out.tfevents" in log
    assert log.startswith("Python 3.12.1\n")
    assert "brax.training.agents.sac.train: imported" in log  # tools/gpu_probe.sh learner


def _session_stretches(text: str) -> list[tuple[int, int, list[tuple[int, str, str]]]]:
    """docs/results.md's table of sessions' device time, from session 13 on: each stretch
    "N, hh:mm-hh:mm UTC:" (or "hh:mm-hh:mm and hh:mm"; a row of two sessions has two, joined
    by "; then") as (first session of the row, N, [(count, pool, costs)]). A stretch names
    its failed starts up to its first ";" as a list of pools and nothing else, "6 H100 (one
    91 s, five 90 s), 5 H200 (180 s each)"; what follows (session 30's "1 H200 call" taken
    back, 15's and 21's "then ...") is left out. A row whose cell is "none" (sessions 48 and 50)
    had no failed start: (session, 0, [])."""
    cost = r"(?:[a-z]+ )?\d+ s"
    pool = rf"(\d+) (H100|H200|naming no kind)(?: \((\d+ s each|{cost}(?:(?:, | and ){cost})*)\))?"
    out = []
    for line in text.splitlines():
        if not re.match(r"\| \d+ (and \d+ |to \d+ )?\(2026-", line):
            continue
        cells = line.split("|")
        k, cell = int(cells[1].split()[0]), cells[2]
        if k < 13:
            continue
        if cell.strip() == "none":
            out.append((k, 0, []))
            continue
        for part in re.split(r"; then (?=\d+, )", cell):
            m = re.match(r" ?(\d+), [\d:-]+(?: and [\d:]+)? UTC: ([^;]*?) ?(?:;|$)", part)
            assert m, (k, part)
            assert re.fullmatch(rf"{pool}(?:(?:, | and ){pool})*", m[2]), (k, m[2])
            out.append((k, int(m[1]), [(int(n), name, costs)
                                       for n, name, costs in re.findall(pool, m[2])]))
    return out


def test_device_pool_counts_in_results_md_match_its_session_table():
    """docs/results.md's "Which pool starts" paragraph, from its own table of sessions'
    device time. The failed starts per pool are the table's "N H100" and "N H200" counts, by
    the kind each call named (a 180-s `nvidia-h200` failure also tried a card of either kind
    first; the paragraph says so); session 30's row also names "1 H200 call", its machine
    taken back mid-call: a start.
    The starts are listed here by hand from the table's "what ran" column and the bullets:
    session 15's and 47's calls named nvidia-h100-x1; 29, 30, 32, 33, 34 and 48 named nvidia-h200
    (48's gave an H100), and so did both of 49's (an H100, then an H200), 50's and 51's (an
    H200 each); session 52's thirteen calls started nothing, of session 53's eight its first
    started an H200 (taken back in its second call, on the warm machine: not a try), and
    session 54's first started an H200 that kept its four calls; session 55's first two
    failed and its third started an H200 that kept its three calls; session 56's first (naming
    nvidia-h200) started an H100 that kept its six calls, session 57's one that kept its
    four, session 58's one that kept its three and session 59's one that kept its three;
    session 60's first started an H200 that kept its three; session 61's first failed and its
    second started an H200 that kept its three, and so did session 62's; session 63's first
    two failed and its third started an H200 that kept its four calls; session 64's first two
    failed and its third (naming nvidia-h200) started an H100 that kept its two calls;
    session 65's nine calls (eight naming nvidia-h200, one nvidia-h100-x1) started nothing;
    session 66's first four failed, its fifth was refused at 15 s (not a try: the table's
    "refused calls" column) and its sixth (naming nvidia-h200) started an H100 that kept its
    two calls.
    The p-values are two-sided Fisher exact tests on the 2 x 2 table of started and failed."""
    from scipy import stats
    text = (ROOT / "docs" / "results.md").read_text()
    stretches = _session_stretches(text)
    assert set(range(13, 67)) - {k for k, _, _ in stretches} == {24}  # 23 and 24 share a row
    none = (48, 50, 51, 54, 56, 57, 58, 59, 60)  # sessions with no failed start
    assert [(n, pools) for k, n, pools in stretches if k in none] == [(0, [])] * len(none)
    assert [(n, pools) for k, n, pools in stretches if k == 52] == [
        (12, [(9, "H200", "one 181 s, five 90 s, three 180 s"), (3, "H100", "90 s each")])]
    assert [(n, pools) for k, n, pools in stretches if k == 49] == [(1, [(1, "H100", "90 s")])]
    assert [(n, pools) for k, n, pools in stretches if k == 53] == [
        (6, [(3, "H100", "90 s each"), (3, "H200", "180 s each")])]
    assert [(n, pools) for k, n, pools in stretches if k in (55, 63)] == [
        (2, [(2, "H200", "91 s, 90 s")])] * 2
    assert [(n, pools) for k, n, pools in stretches if k in (61, 62)] == [
        (1, [(1, "H200", "181 s")])] * 2
    assert [(n, pools) for k, n, pools in stretches if k == 64] == [
        (2, [(2, "H200", "181 s, 90 s")])]
    assert [(n, pools) for k, n, pools in stretches if k == 65] == [
        (9, [(8, "H200", "one 91 s, seven 180 s"), (1, "H100", "90 s")])]
    assert [(n, pools) for k, n, pools in stretches if k == 66] == [
        (4, [(4, "H200", "181 s, 90 s, 90 s, 90 s")])]
    assert ("| 66 (2026-12-25) | 4, 14:48-15:13 UTC: 4 H200 (181 s, 90 s, 90 s, 90 s); 451 s | 1 "
            "|") in text
    starts = {"H100": [15, 47],  # a try each
              "H200": [29, 30, 32, 33, 34, 48, 49, 49, 50, 51, 53, 54, 55, 56, 57, 58, 59, 60,
                       61, 62, 63, 64, 66]}

    def tries(pool, first):
        failed = sum(n for k, _, pools in stretches if k >= first
                     for n, name, _ in pools if name == pool)
        started = sum(1 for k in starts[pool] if k >= first)
        return started, failed + started

    def fisher(a, n1, b, n2):  # started a of n1 against b of n2
        return stats.fisher_exact([[a, n1 - a], [b, n2 - b]]).pvalue

    para = " ".join(text.split("\nWhich pool starts.")[1].split("\n\n")[0].split())
    ps = []
    for first, want in ((13, "From session 13 on, {} of {} tries naming `nvidia-h100-x1`"
                                   " started (sessions 15 and 47's) and {} of {} naming"),
                        (28, "from session 28 on, {} of {} against {} of {}.")):
        counts = (*tries("H100", first), *tries("H200", first))
        assert want.format(*counts) in para
        ps.append(fisher(*counts))
    assert f"p = {ps[0]:.3f} from session 13 on, {ps[1]:.3f} from 28 on" in para
    assert f"a gap at p = {ps[1]:.3f} from session 28 on and {ps[0]:.3f} from 13 on" in para
    assert max(ps) < 0.05 and "both starting points under 0.05 since session 58" in para
    assert tries("H100", 13) == (2, 147) and tries("H200", 28) == (23, 190)
    taken = [15, 30, 49, 53]  # machines taken back in a call ("A machine that starts can
    # still be lost", and the bullets); session 49's was its first start, an H100
    started = starts["H100"] + starts["H200"]
    assert set(taken) <= set(started) and (len(taken), len(started)) == (4, 25)
    assert ("So four of the twenty-five machines that started from session 13 on were taken back "
            "in a call (sessions 15, 30, 49 and 53;") in _doc("results.md")
    rate = lambda pool: 100 * tries(pool, 28)[0] / tries(pool, 28)[1]
    assert (f"from session 28 on an H200 try started {rate('H200'):.1f} % of the time against "
            f"an H100 try's {rate('H100'):.1f} %") in para
    assert ("the first tries of sessions 48 to 51, at 30 min, started (two H100s, then two "
            "H200s), and session 52's five, the first of them at 30 min, did not, and session "
            "53's first, at 30 min, started an H200, and so did session 54's, and session "
            "55's first two, at 30 and 28.5 min, did not, and its third, at 27.0 min, did, and "
            "session 56's first, at 30 min, did, and so did session 57's, and session 58's, and "
            "session 59's, and session 60's, an H200, and session 61's first, at 30 min, did not, "
            "and its second, at 27.0 min, did, an H200, and so did session 62's, and session "
            "63's first two, at 30 and 28.5 min, did not, and its third, at 27.0 min, did, an "
            "H200, and session 64's first two, at 30 and 27.0 min, did not, and its third, at "
            "25.5 min, did, an H100, and session 65's first four, at 30, 28.5, 25.5 and 22.5 "
            "min, did not, nor did its later five (below), and session 66's first five, at 30, "
            "27.0, 25.5, 24.0 and 22.5 min, did not (the fifth refused at 15 s), and its sixth, "
            "at 22.2 min, did, an H100.") in para


def test_each_session_rows_failed_starts_add_up():
    """In each stretch of the sessions' table (`_session_stretches`), N failed starts must be
    the sum of the pools' counts, and a pool whose costs are listed one by one ("81 s, 60 s
    and six 90 s") must have as many as its count. Which sessions have rows is the
    pool-count test's check, above; the rows' seconds are not summed (13's and 15's listed
    costs are 1 s short of their totals, from the records)."""
    words = "one two three four five six seven eight nine ten eleven twelve thirteen".split()
    stretches = _session_stretches((ROOT / "docs" / "results.md").read_text())
    for k, n, pools in stretches:
        assert n == sum(count for count, _, _ in pools), (k, n, pools)
        for count, name, costs in pools:
            if costs and not costs.endswith(" each"):
                listed = [c.split() for c in re.split(r", | and ", costs)]
                assert count == sum(words.index(c[0]) + 1 if len(c) == 3 else 1
                                    for c in listed), (k, name, costs)
    assert len(stretches) == len({k for k, _, _ in stretches}) + 1  # 23 and 24's row has two

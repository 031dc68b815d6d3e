"""tools/gpu_chunk_times.sh, the GPU driver that times short runs of protocol parts, run here
with a stand-in for Python: what it prints and copies when a run logs its chunks (and its
summary.json, once the run has ended), and when RUN_TIMEOUT cuts a run off before its first
chunk (session 47's table2 SAC on an H100, docs/results.md)."""
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tools" / "gpu_chunk_times.sh"
ROWS = "env_steps,time_s,steps_per_s\n10000,90.5,1802.7\n20000,96.4,1694.9\n"

# The stand-in passes the preflight's `python -c "import ..."`; as `-m experiments.run` it
# writes ROWS to <results>/<protocol>/sac/train.csv, or, given `--first-seed F` with
# `--seeds N`, to the seed block's <results>/<protocol>/sac/seeds-F-(F+N-1)/train.csv, as
# experiments.run does; or it sleeps past the timeout first.
FAKE = """#!/usr/bin/env bash
[ "$1" = -m ] || exit 0
while [ $# -gt 0 ]; do
  case "$1" in --results) results=$2;; --seeds) seeds=$2;; --first-seed) first=$2;; esac; shift
done
[ -n "${FAKE_SLEEP:-}" ] && sleep "$FAKE_SLEEP"
run="$results/table2/sac"
[ -n "${first:-}" ] && run="$run/seeds-$first-$(( first + seeds - 1 ))"
mkdir -p "$run" && printf '%s' "$FAKE_ROWS" > "$run/train.csv"
[ -n "${FAKE_SUMMARY:-}" ] && printf '%s' "$FAKE_SUMMARY" > "$run/summary.json"
exit 0
"""


def _run(tmp_path, *args, **env):
    fake = tmp_path / "python"
    fake.write_text(FAKE)
    fake.chmod(0o755)
    out = tmp_path / "out"
    out.mkdir()
    env = dict(os.environ, PYTHON=str(fake), OUT=str(out), CHUNKS=str(tmp_path / "chunks"),
               SPECS=env.pop("SPECS", "table2 sac 30000 9"), FAKE_ROWS=ROWS, **env)
    done = subprocess.run(["bash", str(SCRIPT), *args], env=env, capture_output=True,
                          text=True, timeout=60)
    return done, out


def test_a_run_that_logs_chunks_is_printed_and_copied(tmp_path):
    done, out = _run(tmp_path, RUN_TIMEOUT="20")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("== table2 sac 30000 9: rc 0, ")
    assert lines[1:] == ["-- sac"] + ROWS.splitlines()
    assert (out / "table2-sac-sac.csv").read_text() == ROWS
    assert "cut off" not in done.stdout and done.stderr == ""
    assert sorted(p.name for p in out.iterdir()) == ["table2-sac-sac.csv"]  # no summary.json


def test_a_run_that_ended_has_its_summary_copied(tmp_path):
    summary = '{"wall_time_s": 140.2}'
    done, out = _run(tmp_path, RUN_TIMEOUT="20", FAKE_SUMMARY=summary)
    assert done.returncode == 0, done.stderr
    assert (out / "table2-sac-sac.summary.json").read_text() == summary
    assert (out / "table2-sac-sac.csv").read_text() == ROWS


def test_a_run_cut_off_before_its_first_chunk_says_so(tmp_path):
    done, out = _run(tmp_path, RUN_TIMEOUT="1", FAKE_SLEEP="10")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == "== table2 sac 30000 9: cut off by RUN_TIMEOUT (1 s)"
    assert lines[1].startswith("== table2 sac 30000 9: rc 124, ")
    assert lines[2] == (f"-- no train.csv under {tmp_path / 'chunks'}/table2-sac/table2:"
                        " no chunk was logged")
    assert list(out.iterdir()) == [] and done.stderr == ""


def test_a_seed_blocks_run_is_found_one_folder_deeper(tmp_path):
    """--first-seed writes <method>/seeds-A-B/ (experiments.run's seed blocks): its rows and
    summary are printed and copied under the block's name, not missed as "no chunk"."""
    summary = '{"wall_time_s": 88.0}'
    done, out = _run(tmp_path, "--first-seed", "5", RUN_TIMEOUT="20", FAKE_SUMMARY=summary,
                     SPECS="table2 sac 30000 2")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("== table2 sac 30000 2: rc 0, ")
    assert lines[1:] == ["-- sac-seeds-5-6"] + ROWS.splitlines()
    assert sorted(p.name for p in out.iterdir()) == [
        "table2-sac-sac-seeds-5-6.csv", "table2-sac-sac-seeds-5-6.summary.json"]
    assert (out / "table2-sac-sac-seeds-5-6.csv").read_text() == ROWS
    assert (out / "table2-sac-sac-seeds-5-6.summary.json").read_text() == summary

"""Do two runs of one config agree? Compares the logs of two method directories
(``<results>/<protocol>/<method>/``) row by row, aligned on env_steps: every numeric column of
train.csv except the clocks (time_s, steps_per_s), and every field of eval.jsonl, per-seed
lists included. Prints one JSON object; for each file: the rows compared, the env_steps found
in one run only, the rows that differ, the first env_steps at which one does, the first
column that differs there and the largest absolute difference in that row (null where a value
is missing on one side or is NaN against a number). ``identical`` is true only when both runs
have the same rows and nothing in them differs. A last line cut off mid-write (a process
killed while logging) is left out and counted. tools/gpu_repeat.sh uses it to ask whether GPU
runs repeat (docs/results.md).

usage: python tools/compare_runs.py RUN_A RUN_B [--tag TEXT]
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import pathlib

CLOCKS = {"time_s", "steps_per_s"}


def _number(value):
    if isinstance(value, bool) or value is None or value == "":
        return None
    try:
        return float(value)
    except (TypeError, ValueError):
        return None


def _train_rows(run: pathlib.Path) -> tuple[list[dict], int]:
    text = (run / "train.csv").read_text()
    cut = int(bool(text) and not text.endswith("\n"))  # a row being appended
    if cut:
        text = text[: text.rfind("\n") + 1]
    return list(csv.DictReader(text.splitlines())), cut


def _eval_rows(run: pathlib.Path) -> tuple[list[dict], int]:
    rows, cut = [], 0
    lines = [line for line in (run / "eval.jsonl").read_text().splitlines() if line.strip()]
    for i, line in enumerate(lines):
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError:
            if i != len(lines) - 1:
                raise SystemExit(f"compare_runs: {run / 'eval.jsonl'} line {i + 1} is not "
                                 "JSON, and it is not the last line: the log is corrupt")
            cut = 1
    return rows, cut


def _flat(row: dict, prefix: str = "") -> dict:
    out = {}
    for key, value in row.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}/"))
        elif isinstance(value, list):
            out.update(_flat(dict(enumerate(value)), f"{prefix}{key}/"))
        else:
            out[f"{prefix}{key}"] = value
    return out


def _gap(x, y) -> float | None:
    """0.0 for equal values (NaN equals NaN), |x - y| for two numbers, None otherwise."""
    a, b = _number(x), _number(y)
    if a is None or b is None:
        return 0.0 if (a is None and b is None and x == y) else None
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    if math.isnan(a) or math.isnan(b):
        return None
    return abs(a - b)


def _by_step(rows: list[dict]) -> tuple[dict[int, dict], list[int]]:
    out, duplicates = {}, []
    for row in rows:
        step = int(float(row["env_steps"]))
        if step in out:
            duplicates.append(step)
        out[step] = row
    return out, duplicates


def _diff(rows_a: list[dict], rows_b: list[dict]) -> dict:
    """Row-by-row comparison of two logs, aligned on env_steps."""
    (a_rows, dup_a), (b_rows, dup_b) = _by_step(rows_a), _by_step(rows_b)
    shared = sorted(set(a_rows) & set(b_rows))
    differ, first, column, worst = 0, None, None, 0.0
    for step in shared:
        a, b = _flat(a_rows[step]), _flat(b_rows[step])
        gaps = {key: _gap(a.get(key), b.get(key)) for key in sorted(set(a) | set(b))
                if key not in CLOCKS and key != "env_steps"}
        gaps = {key: g for key, g in gaps.items() if g != 0.0}
        if gaps:
            differ += 1
            if first is None:
                first, column = step, next(iter(gaps))
                worst = None if None in gaps.values() else max(gaps.values())
    return {"rows": len(shared),
            "only_in_a": sorted(set(a_rows) - set(b_rows)),
            "only_in_b": sorted(set(b_rows) - set(a_rows)),
            "duplicate_steps": {"a": dup_a, "b": dup_b},
            "rows_differing": differ, "first_differing_step": first,
            "first_differing_column": column, "largest_gap_there": worst}


def _same(d: dict) -> bool:
    return not (d["rows_differing"] or d["only_in_a"] or d["only_in_b"]
                or d["duplicate_steps"]["a"] or d["duplicate_steps"]["b"])


def compare(run_a: pathlib.Path, run_b: pathlib.Path) -> dict:
    for run in (run_a, run_b):
        for name in ("train.csv", "eval.jsonl"):
            if not (run / name).is_file():
                raise SystemExit(f"compare_runs: {run / name} is missing: give two method "
                                 "directories that have trained (<results>/<protocol>/<method>)")
    (train_a, cut_ta), (train_b, cut_tb) = _train_rows(run_a), _train_rows(run_b)
    (eval_a, cut_ea), (eval_b, cut_eb) = _eval_rows(run_a), _eval_rows(run_b)
    train, evals = _diff(train_a, train_b), _diff(eval_a, eval_b)
    if not train["rows"] and not evals["rows"]:
        raise SystemExit(f"compare_runs: {run_a} and {run_b} share no env_steps rows")
    cut = {"train": [cut_ta, cut_tb], "eval": [cut_ea, cut_eb]}
    return {"a": str(run_a), "b": str(run_b), "train": train, "eval": evals,
            "cut_last_lines": cut, "identical": _same(train) and _same(evals)}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_a", type=pathlib.Path)
    parser.add_argument("run_b", type=pathlib.Path)
    parser.add_argument("--tag", default="", help="a label copied into the output")
    args = parser.parse_args(argv)
    result = compare(args.run_a, args.run_b)
    if args.tag:
        result = {"tag": args.tag, **result}
    print(json.dumps(result, allow_nan=False))


if __name__ == "__main__":
    main()

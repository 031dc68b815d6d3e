"""Do two runs of one config agree? Compares the logs of two method directories
(``<results>/<protocol>/<method>/``) row by row: every numeric column of train.csv except the
clocks (time_s, steps_per_s), and every evaluation row of eval.jsonl. Prints one JSON object:
for each file, the rows compared, the rows that differ, the first env_steps at which one
does, and the largest absolute difference there; ``identical`` is true only when nothing
differs. tools/gpu_repeat.sh uses it to ask whether GPU runs repeat (docs/results.md).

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


def _train_rows(run: pathlib.Path) -> list[dict]:
    with open(run / "train.csv", newline="") as f:
        return list(csv.DictReader(f))


def _eval_rows(run: pathlib.Path) -> list[dict]:
    text = (run / "eval.jsonl").read_text()
    return sorted((json.loads(line) for line in text.splitlines() if line.strip()),
                  key=lambda r: r["env_steps"])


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


def _diff(rows_a: list[dict], rows_b: list[dict]) -> dict:
    """Row-by-row comparison of two logs, aligned on env_steps."""
    by_step_b = {int(float(r["env_steps"])): r for r in rows_b}
    compared = differ = 0
    first = None
    worst = 0.0
    for row_a in rows_a:
        step = int(float(row_a["env_steps"]))
        if step not in by_step_b:
            continue
        compared += 1
        a, b = _flat(row_a), _flat(by_step_b[step])
        gaps = []
        for key in sorted(set(a) | set(b)):
            if key in CLOCKS or key == "env_steps":
                continue
            x, y = _number(a.get(key)), _number(b.get(key))
            if x is None and y is None:
                if a.get(key) != b.get(key):
                    gaps.append(math.inf)
                continue
            if x is None or y is None:
                gaps.append(math.inf)
            elif not (x == y or (math.isnan(x) and math.isnan(y))):
                gaps.append(abs(x - y))
        if gaps:
            differ += 1
            if first is None:
                first = step
                worst = max(gaps)
    return {"rows": compared, "rows_differing": differ, "first_differing_step": first,
            "largest_gap_there": worst}


def compare(run_a: pathlib.Path, run_b: pathlib.Path) -> dict:
    for run in (run_a, run_b):
        for name in ("train.csv", "eval.jsonl"):
            if not (run / name).is_file():
                raise SystemExit(f"compare_runs: {run / name} is missing: give two method "
                                 "directories that have trained (<results>/<protocol>/<method>)")
    train = _diff(_train_rows(run_a), _train_rows(run_b))
    evals = _diff(_eval_rows(run_a), _eval_rows(run_b))
    if not train["rows"] or not evals["rows"]:
        raise SystemExit(f"compare_runs: {run_a} and {run_b} share no env_steps rows")
    return {"a": str(run_a), "b": str(run_b), "train": train, "eval": evals,
            "identical": train["rows_differing"] == 0 and evals["rows_differing"] == 0}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_a", type=pathlib.Path)
    parser.add_argument("run_b", type=pathlib.Path)
    parser.add_argument("--tag", default="", help="a label copied into the output")
    args = parser.parse_args(argv)
    result = compare(args.run_a, args.run_b)
    if args.tag:
        result = {"tag": args.tag, **result}
    print(json.dumps(result))


if __name__ == "__main__":
    main()

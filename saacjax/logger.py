"""Run logs: JSONL and CSV per stream, TensorBoard event files, and a live progress line.

Streams (files in the run directory):
  train.jsonl / train.csv   one row per ``log_interval`` env steps
  eval.jsonl  / eval.csv    one row per evaluation
A row is a flat dict of numbers; lists (per-seed values) are kept whole in JSONL and spread
over columns ``name/0``, ``name/1``, ... in CSV. A CSV's columns are fixed by its first row
(resumed runs append with the same columns).
"""
from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import sys
import time
from typing import Mapping


def _flat(row: Mapping) -> dict:
    out = {}
    for k, v in row.items():
        if isinstance(v, (list, tuple)):
            for i, x in enumerate(v):
                out[f"{k}/{i}"] = x
        else:
            out[k] = v
    return out


def _clean(v):
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    if hasattr(v, "item"):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def tb_tag(stream: str, key: str) -> str:
    """The TensorBoard tag of ``key`` in ``stream``: ``train/critic_loss``, and
    ``train/episode_return`` (not ``train/train/...``) for keys that carry the prefix."""
    return key if key.startswith(f"{stream}/") else f"{stream}/{key}"


class Logger:
    def __init__(self, run_dir, backends=("jsonl", "csv", "tensorboard"),
                 purge_step: int | None = None):
        """purge_step: a resumed run's first new step; TensorBoard then hides the points
        at or after it that earlier event files hold (the rows the resume set aside), so
        the curves carry no duplicates. The old event files stay on disk untouched."""
        self.dir = pathlib.Path(run_dir)
        self.backends = tuple(backends)
        self._csv_fields: dict[str, list[str]] = {}
        self._tb = None
        if "tensorboard" in self.backends:
            from tensorboardX import SummaryWriter
            # A unique suffix: event file names carry whole seconds only, and a second
            # writer within the same second would otherwise truncate the first's file.
            self._tb = SummaryWriter(str(self.dir / "tensorboard"), purge_step=purge_step,
                                     filename_suffix=f".{os.getpid()}.{time.time_ns()}")

    def write(self, stream: str, row: Mapping, step: int) -> None:
        row = {k: _clean(v) for k, v in row.items()}
        if "jsonl" in self.backends:
            with open(self.dir / f"{stream}.jsonl", "a") as f:
                f.write(json.dumps(row) + "\n")
        if "csv" in self.backends:
            self._write_csv(stream, _flat(row))
        if self._tb is not None:
            for k, v in _flat(row).items():
                if isinstance(v, (int, float)) and not isinstance(v, bool) and k != "env_steps":
                    self._tb.add_scalar(tb_tag(stream, k), v, step)
            self._tb.flush()

    def _write_csv(self, stream: str, row: dict) -> None:
        path = self.dir / f"{stream}.csv"
        fields = self._csv_fields.get(stream)
        if fields is None:
            if path.exists() and path.stat().st_size:
                with open(path) as f:
                    fields = next(csv.reader(f))
            else:
                fields = list(row)
                with open(path, "w", newline="") as f:
                    csv.writer(f).writerow(fields)
            self._csv_fields[stream] = fields
        with open(path, "a", newline="") as f:
            csv.DictWriter(f, fieldnames=fields, extrasaction="ignore").writerow(row)

    def close(self) -> None:
        if self._tb is not None:
            self._tb.close()


def read_jsonl(path) -> list[dict]:
    """The rows of a JSON-lines log, blank lines skipped. A line that is not a JSON object
    (a record cut short, say) is a ValueError naming the file and the line."""
    rows = []
    with open(path) as f:
        for i, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
            except ValueError as e:
                row = e
            if not isinstance(row, dict):
                raise ValueError(f"{path}, line {i}: not a JSON object ({row}); a record cut "
                                 f"short? Remove or mend that line")
            rows.append(row)
    return rows


class Progress:
    """One status line: env steps, steps/s, ETA, latest return, cumulative failures."""

    def __init__(self, total: int, start: int = 0, enabled: bool = True, stream=None):
        self.total, self.start, self.enabled = total, start, enabled
        self.stream = stream or sys.stderr
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.t0 = time.perf_counter()

    def update(self, step: int, ret=None, failures=None, note: str = "") -> None:
        if not self.enabled:
            return
        dt = max(time.perf_counter() - self.t0, 1e-9)
        rate = (step - self.start) / dt
        eta = (self.total - step) / rate if rate > 0 else float("inf")
        frac = step / self.total
        bar = "#" * int(20 * frac) + "-" * (20 - int(20 * frac))
        ret_s = "-" if ret is None or not math.isfinite(ret) else f"{ret:.1f}"
        fail_s = "-" if failures is None else f"{failures:.0f}"
        eta_s = "?" if not math.isfinite(eta) else time.strftime("%H:%M:%S", time.gmtime(eta))
        line = (f"[{bar}] {step:>9d}/{self.total} steps  {rate:8.0f} steps/s  ETA {eta_s}  "
                f"return {ret_s}  failures {fail_s} {note}")
        if self.tty:
            self.stream.write("\r" + line)
            if step >= self.total:
                self.stream.write("\n")
        else:
            self.stream.write(line + "\n")
        self.stream.flush()

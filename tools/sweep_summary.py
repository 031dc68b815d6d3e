"""Markdown summary of a protocol's runs, per method: the seed-mean evaluation return at
chosen steps, cumulative training failures, and late-training means of the repulsion
metrics (beta, KL and its mean-difference share, saturation, entropy, alpha).

    python tools/sweep_summary.py RESULTS/PROTOCOL [--at 100000,200000,300000] [--late 0.5]

"late": the last fraction of the train rows (by env step) averaged for the metrics.
"""
from __future__ import annotations

import argparse
import json
import pathlib

import numpy as np

METRICS = ("beta", "kl", "kl_mean_term", "saturation", "entropy", "alpha", "beta_kl",
           "alpha_entropy", "critic_loss")


def rows(path: pathlib.Path) -> list[dict]:
    if not path.exists():
        return []
    out = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return sorted(out, key=lambda r: r["env_steps"])


def summarise(run_dir: pathlib.Path, at: list[int], late: float) -> dict:
    ev, tr = rows(run_dir / "eval.jsonl"), rows(run_dir / "train.jsonl")
    by_step = {r["env_steps"]: r for r in ev}
    out = {"method": run_dir.name, "steps": tr[-1]["env_steps"] if tr else 0}
    for s in at:
        r = by_step.get(s)
        out[f"return@{s}"] = (r["return_mean"], r["return_std"]) if r else None
    if ev:
        out["final"] = (ev[-1]["return_mean"], ev[-1]["return_std"], ev[-1]["env_steps"])
    if tr:
        out["failures"] = (float(np.mean(tr[-1]["failures_per_seed"])),
                           float(np.std(tr[-1]["failures_per_seed"])))
        tail = tr[int(len(tr) * (1 - late)):]
        for m in METRICS:
            vals = [r[m] for r in tail if m in r]
            if vals:
                out[m] = float(np.mean(vals))
        if "beta" in tr[-1]:
            out["beta_end"] = tr[-1]["beta"]
    return out


def fmt(x, digits=3) -> str:
    if x is None:
        return "–"
    if isinstance(x, tuple):
        return f"{x[0]:.1f} ± {x[1]:.1f}"
    if abs(x) and (abs(x) < 1e-2 or abs(x) >= 1e4):
        return f"{x:.2e}"
    return f"{x:.{digits}g}"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("protocol_dir")
    p.add_argument("--at", default="100000,200000,300000")
    p.add_argument("--late", type=float, default=0.5)
    a = p.parse_args(argv)
    at = [int(x) for x in a.at.split(",") if x]
    root = pathlib.Path(a.protocol_dir)
    meta = json.loads((root / "protocol.json").read_text())
    table = [summarise(root / m, at, a.late) for m in meta["methods"] if (root / m).is_dir()]
    head = (["method"] + [f"return at {s // 1000}k" for s in at] +
            ["failures (cum.)", "beta (end)", "KL", "KL mean-diff term", "saturation",
             "entropy", "alpha", "beta x KL", "alpha x entropy"])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in table:
        cells = [r["method"]] + [fmt(r.get(f"return@{s}")) for s in at] + [
            fmt(r.get("failures")), fmt(r.get("beta_end")), fmt(r.get("kl")),
            fmt(r.get("kl_mean_term")), fmt(r.get("saturation")), fmt(r.get("entropy")),
            fmt(r.get("alpha")), fmt(r.get("beta_kl")), fmt(r.get("alpha_entropy"))]
        print("| " + " | ".join(cells) + " |")
    print(f"\nMetrics: means over the last {a.late:.0%} of the train rows; ± is the std "
          f"across seeds.")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

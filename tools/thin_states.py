"""Thin the saved evaluation states of an experiment for committing: ``python
tools/thin_states.py SRC DST [--points N]``.

A full run saves at each Fig. 5 stage the visited evaluation states of every seed and
episode, ``eval_obs/<env_steps>.npy`` of shape [seeds, episodes, T, obs] (9 x 10 x 1000 x 26
float32 on walker_walk: 9.4 MB per method and stage), too large for the repository. This
keeps every seed and episode and every k-th step of each episode, with k the smallest
stride that leaves at most ``--points`` states per file (by default
``experiments.report.MAX_POINTS``, as many as the report plots per method and stage), and
writes the result to the same relative path under DST. The PCA panels of
``experiments.report`` then read the thinned files as they read the full ones (the PCA is
fit on the thinned states).
"""
from __future__ import annotations

import argparse
import math
import pathlib
import sys

import numpy as np

from experiments.report import MAX_POINTS


def thin(obs: np.ndarray, points: int) -> tuple[np.ndarray, int]:
    """(every k-th step of each episode, k) with at most ``points`` states kept."""
    if obs.ndim != 4:
        raise ValueError(f"expected states [seeds, episodes, T, obs], got shape {obs.shape}")
    s, e, t, _ = obs.shape
    per_episode = max(1, points // (s * e))  # at least the first state of each episode
    k = math.ceil(t / per_episode)  # then ceil(t / k) <= per_episode states are kept
    return np.ascontiguousarray(obs[:, :, ::k]), k


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("src", type=pathlib.Path, help="experiment directory, e.g. results/table1")
    p.add_argument("dst", type=pathlib.Path, help="where the thinned files go (same layout)")
    p.add_argument("--points", type=int, default=MAX_POINTS,
                   help=f"states kept per file at most (default {MAX_POINTS}, as the report "
                        f"plots)")
    args = p.parse_args(argv)
    if args.points < 1:
        print("error: --points must be at least 1", file=sys.stderr)
        return 2
    files = sorted(args.src.glob("**/eval_obs/*.npy"))
    for f in files:
        out = args.dst / f.relative_to(args.src)
        if out.resolve() == f.resolve():
            print(f"error: {out} would overwrite its source; choose another DST",
                  file=sys.stderr)
            return 2
        obs, k = thin(np.load(f), args.points)
        out.parent.mkdir(parents=True, exist_ok=True)
        np.save(out, obs)
        print(f"{f.relative_to(args.src)}: stride {k} steps, {obs.shape} "
              f"({out.stat().st_size / 1e3:.0f} kB)")
    if not files:
        print(f"no eval_obs/*.npy under {args.src}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

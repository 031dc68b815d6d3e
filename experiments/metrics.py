"""The paper's table numbers and the figures' curves, as small pure functions on logged rows.

Conventions:
  * a curve is (env_steps [N], values [N, S]): one row per evaluation (or per train log),
    one column per seed; the seed-mean curve is values.mean(axis=1);
  * sigma is the standard deviation across seeds with ``ddof=0``, as saacjax's eval rows
    (return_std) use; pass ddof=1 for the sample standard deviation;
  * Efficiency (xSAC), docs/design.md: R* = SAC's maximum seed-mean evaluation return,
    T_X = the first env step at which method X's seed-mean evaluation return reaches
    f * R*, efficiency = T_SAC / T_X. Only evaluations after training started (env step
    > 0) count: the evaluation at step 0 is the untrained policy, and T_X = 0 would make
    the ratio undefined. A method that never reaches f * R* has no efficiency (None).
"""
from __future__ import annotations

import dataclasses
from typing import Mapping, Sequence

import numpy as np


# ---------------------------------------------------------------------- curves from rows
def eval_curve(eval_rows: Sequence[Mapping], key: str = "return") -> tuple[np.ndarray,
                                                                          np.ndarray]:
    """Eval rows -> (env_steps [N], per-seed values [N, S]) of ``key`` (return, cost,
    failures, violations/<name>), sorted by env step."""
    rows = sorted(eval_rows, key=lambda r: r["env_steps"])
    steps = np.array([r["env_steps"] for r in rows], dtype=np.int64)
    values = np.array([np.atleast_1d(np.asarray(r[key], dtype=np.float64)) for r in rows])
    return steps, values.reshape(len(rows), -1)


def train_curve(train_rows: Sequence[Mapping], key: str = "failures_per_seed"):
    """Train rows -> (env_steps [N], per-seed values [N, S]); by default the cumulative
    training failures of each seed."""
    return eval_curve(train_rows, key)


def mean_std(values: np.ndarray, ddof: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """[N, S] -> seed mean [N] and seed std [N] (0 where there is a single seed)."""
    values = np.asarray(values, dtype=np.float64)
    mean = values.mean(axis=-1)
    s = values.shape[-1]
    std = values.std(axis=-1, ddof=ddof) if s > ddof else np.zeros_like(mean)
    return mean, std


# ---------------------------------------------------------------------- efficiency
@dataclasses.dataclass(frozen=True)
class Efficiency:
    method: str
    target: float  # f * R*
    step: int | None  # T_X: first env step with seed-mean return >= target; None: never
    ratio: float | None  # T_SAC / T_X; None when never reached

    @property
    def reached(self) -> bool:
        return self.step is not None


def first_reach(steps, mean_values, target: float) -> int | None:
    """The first env step > 0 at which ``mean_values`` >= ``target``, or None."""
    steps = np.asarray(steps)
    mean_values = np.asarray(mean_values, dtype=np.float64)
    order = np.argsort(steps, kind="stable")
    for s, v in zip(steps[order], mean_values[order]):
        if s > 0 and v >= target:
            return int(s)
    return None


def efficiency(curves_by_method: Mapping[str, tuple], f: float = 0.95,
               baseline: str = "sac") -> dict[str, Efficiency]:
    """Efficiency (xSAC) of every method; see the module docstring.

    curves_by_method: method -> (env_steps [N], seed-mean returns [N] or per-seed [N, S]).
    Raises ValueError if the baseline is missing, f is outside (0, 1], or R* <= 0 (a
    fraction of a non-positive return is no threshold to reach).
    """
    if not 0 < f <= 1:
        raise ValueError(f"f={f!r}: the threshold fraction must lie in (0, 1], e.g. 0.95")
    if baseline not in curves_by_method:
        raise ValueError(f"efficiency is relative to {baseline!r}, which is not among the "
                         f"methods {sorted(curves_by_method)}")
    means = {}
    for m, (steps, values) in curves_by_method.items():
        values = np.asarray(values, dtype=np.float64)
        means[m] = (np.asarray(steps), values.mean(axis=1) if values.ndim == 2 else values)
    b_steps, b_mean = means[baseline]
    trained = b_steps > 0
    if not trained.any():
        raise ValueError(f"{baseline} has no evaluation after env step 0")
    r_star = float(b_mean[trained].max())
    if not r_star > 0:
        raise ValueError(f"{baseline}'s maximum seed-mean evaluation return R*={r_star:g} is "
                         f"not positive: f * R* is no threshold to reach")
    target = f * r_star
    t_base = first_reach(b_steps, b_mean, target)  # exists: the maximum reaches it
    out = {}
    for m, (steps, mean) in means.items():
        t = first_reach(steps, mean, target)
        out[m] = Efficiency(m, target, t, None if t is None else t_base / t)
    return out


def r_star(steps, mean_values) -> float:
    """Maximum seed-mean evaluation return over evaluations after env step 0."""
    steps, mean_values = np.asarray(steps), np.asarray(mean_values, dtype=np.float64)
    return float(mean_values[steps > 0].max())


# ---------------------------------------------------------------------- failures, returns
@dataclasses.dataclass(frozen=True)
class SeedSummary:
    mean: float
    std: float
    per_seed: tuple[float, ...]
    env_steps: int  # the row the numbers were read from


def _last_row_summary(rows: Sequence[Mapping], key: str, ddof: int, empty: str) -> SeedSummary:
    """Mean and std across seeds of the per-seed list ``key`` in the latest row."""
    if not rows:
        raise ValueError(empty)
    last = max(rows, key=lambda r: r["env_steps"])
    per = np.asarray(last[key], dtype=np.float64)
    mean, std = mean_std(per[None], ddof)
    return SeedSummary(float(mean[0]), float(std[0]), tuple(per.tolist()),
                       int(last["env_steps"]))


def failures_summary(train_rows: Sequence[Mapping], ddof: int = 0,
                     key: str = "failures_per_seed") -> SeedSummary:
    """# Failures: cumulative training failures at the end of training (the last train row's
    failures_per_seed), mean and std across seeds. ``key``: another per-seed count, e.g.
    ``failures_per_seed_at/c=1`` (the failures at another constraint bound)."""
    return _last_row_summary(train_rows, key, ddof, "no train rows: the run has not logged yet")


def final_return(eval_rows: Sequence[Mapping], ddof: int = 0) -> SeedSummary:
    """The last evaluation's per-seed mean returns, mean and std across seeds."""
    return _last_row_summary(eval_rows, "return", ddof,
                             "no eval rows: the run has not evaluated yet")


# ---------------------------------------------------------------------- PCA
@dataclasses.dataclass(frozen=True)
class PCA:
    mean: np.ndarray  # [D]
    components: np.ndarray  # [k, D], unit rows, decreasing variance
    explained_variance: np.ndarray  # [k], variance along each component
    explained_ratio: np.ndarray  # [k], fraction of the total variance

    def project(self, x) -> np.ndarray:
        """x [..., D] -> [..., k]."""
        return (np.asarray(x, dtype=np.float64) - self.mean) @ self.components.T


def pca_fit(x, k: int = 2) -> PCA:
    """PCA of the rows of x [N, D] by SVD of the centred data. The sign of each component
    is fixed so that its largest-magnitude coefficient is positive (SVD signs are arbitrary,
    and plots of two runs should not mirror each other for no reason)."""
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2 or x.shape[0] < 2:
        raise ValueError(f"PCA needs a [N >= 2, D] array, got shape {x.shape}")
    k = min(k, x.shape[1])
    mean = x.mean(axis=0)
    _, s, vt = np.linalg.svd(x - mean, full_matrices=False)
    comps = vt[:k]
    signs = np.sign(comps[np.arange(k), np.abs(comps).argmax(axis=1)])
    comps = comps * np.where(signs == 0, 1.0, signs)[:, None]
    var = s ** 2 / (x.shape[0] - 1)
    total = var.sum()
    return PCA(mean, comps, var[:k], var[:k] / total if total > 0 else np.zeros(k))


def pooled_pca(states_by_method: Mapping[str, np.ndarray], k: int = 2) -> tuple[PCA, dict]:
    """One PCA fit on all methods' states pooled (so that their projections share axes);
    states [..., D] per method -> (pca, method -> projections [n, k])."""
    flat = {m: np.asarray(s).reshape(-1, np.asarray(s).shape[-1])
            for m, s in states_by_method.items()}
    pca = pca_fit(np.concatenate(list(flat.values())), k)
    return pca, {m: pca.project(s) for m, s in flat.items()}

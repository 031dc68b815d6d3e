"""dm_control's `rewards.tolerance`, in jax.numpy (same arguments, same numbers).

`bounds`, `margin`, `sigmoid` and `value_at_margin` are Python constants fixed when an env
is built; only `x` is traced. Reference: dm_control/utils/rewards.py.
"""
from __future__ import annotations

import math

import jax.numpy as jnp

SIGMOIDS = ("gaussian", "hyperbolic", "long_tail", "reciprocal", "cosine", "linear",
            "quadratic", "tanh_squared")


def _sigmoid(x, value_at_1: float, sigmoid: str):
    """Equals 1 at x == 0 and `value_at_1` at |x| == 1; x is the distance in margins."""
    if sigmoid in ("cosine", "linear", "quadratic"):
        if not 0 <= value_at_1 < 1:
            raise ValueError(f"value_at_margin must be in [0, 1) for {sigmoid!r}, got {value_at_1}")
    elif not 0 < value_at_1 < 1:
        raise ValueError(f"value_at_margin must be in (0, 1) for {sigmoid!r}, got {value_at_1}")
    if sigmoid == "gaussian":
        scale = math.sqrt(-2 * math.log(value_at_1))
        return jnp.exp(-0.5 * (x * scale) ** 2)
    if sigmoid == "hyperbolic":
        return 1 / jnp.cosh(x * math.acosh(1 / value_at_1))
    if sigmoid == "long_tail":
        return 1 / ((x * math.sqrt(1 / value_at_1 - 1)) ** 2 + 1)
    if sigmoid == "reciprocal":
        return 1 / (jnp.abs(x) * (1 / value_at_1 - 1) + 1)
    if sigmoid == "cosine":
        sx = x * (math.acos(2 * value_at_1 - 1) / math.pi)
        return jnp.where(jnp.abs(sx) < 1, (1 + jnp.cos(jnp.pi * sx)) / 2, 0.0)
    if sigmoid == "linear":
        sx = x * (1 - value_at_1)
        return jnp.where(jnp.abs(sx) < 1, 1 - sx, 0.0)
    if sigmoid == "quadratic":
        sx = x * math.sqrt(1 - value_at_1)
        return jnp.where(jnp.abs(sx) < 1, 1 - sx ** 2, 0.0)
    if sigmoid == "tanh_squared":
        return 1 - jnp.tanh(x * math.atanh(math.sqrt(1 - value_at_1))) ** 2
    raise ValueError(f"unknown sigmoid {sigmoid!r}; valid: {', '.join(SIGMOIDS)}")


def tolerance(x, bounds=(0.0, 0.0), margin: float = 0.0, sigmoid: str = "gaussian",
              value_at_margin: float = 0.1):
    """1 inside the closed interval `bounds`, decaying by `sigmoid` with distance outside.

    Args:
      x: array of any shape.
      bounds: (lower, upper), either may be infinite.
      margin: distance at which the value is `value_at_margin`; 0 gives a hard 0/1 step.
    Returns:
      array shaped like `x`, values in [0, 1], dtype of `x` (float).
    """
    lower, upper = bounds
    if lower > upper:
        raise ValueError("Lower bound must be <= upper bound.")
    if margin < 0:
        raise ValueError("`margin` must be non-negative.")
    x = jnp.asarray(x)
    in_bounds = (lower <= x) & (x <= upper)
    if margin == 0:
        return jnp.where(in_bounds, 1.0, 0.0).astype(
            x.dtype if x.dtype.kind == "f" else jnp.float32
        )
    # The branch not taken may hold -inf (x - inf); jnp.where discards it without NaNs.
    d = jnp.where(x < lower, lower - x, x - upper) / margin
    return jnp.where(in_bounds, 1.0, _sigmoid(d, value_at_margin, sigmoid))

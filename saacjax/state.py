"""Train-state helpers shared by the learner's steps (design.md, "Target layout").

``opt_step`` is the one optimiser step: every network and temperature of ``learner.py`` is
updated through it, so the Adam update and its application are written once.
"""
from __future__ import annotations

from typing import Any

import optax


def opt_step(tx: optax.GradientTransformation, grads: Any, opt_state: Any,
             params: Any) -> tuple[Any, Any]:
    """One step of ``tx``: returns (new params, new optimiser state)."""
    updates, opt_state = tx.update(grads, opt_state, params)
    return optax.apply_updates(params, updates), opt_state

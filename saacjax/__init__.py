"""saacjax: SAAC (Safe Adversarially guided Actor-Critics) and its baselines on MJX.

    import saacjax
    result = saacjax.train(saacjax.Config(task="walker_walk", variant="saac-msd", seeds=3))
"""
from saacjax.config import Config
from saacjax.variants import VARIANTS, ALIASES

__all__ = ["Config", "train", "train_many", "Result", "VARIANTS", "ALIASES"]
__version__ = "0.1.0"


def __getattr__(name):
    # The trainer imports jax, flax, optax and the envs: load it on first use only, so that
    # `saacjax.Config` (and config errors) come without that import cost.
    if name in ("train", "train_many", "Result", "Trainer", "TrainState"):
        from saacjax import trainer as _train_mod
        return getattr(_train_mod, name)
    raise AttributeError(f"module 'saacjax' has no attribute {name!r}")

"""Shared pytest setup: CPU only, a persistent XLA compilation cache inside the repo.

MJX step functions take 10-90 s to compile on a 2-core CPU; the cache lets every test (and
every later run of the suite on the same clone) reuse them.
"""
import os
import pathlib

os.environ.setdefault("JAX_PLATFORMS", "cpu")
# Tests run a few steps of programs that take 10-90 s to compile: skip LLVM's expensive
# optimisations (tiny.FAST_XLA_FLAGS). Subprocesses inherit them.
from tiny import FAST_XLA_FLAGS  # noqa: E402

os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "") + " " + FAST_XLA_FLAGS).strip()
_CACHE = pathlib.Path(__file__).resolve().parent.parent / ".jax_cache"
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(_CACHE))

import jax  # noqa: E402

jax.config.update("jax_compilation_cache_dir", os.environ["JAX_COMPILATION_CACHE_DIR"])
jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.5)
jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)

# `make test` runs the files on 2 xdist workers, a file per worker at a time (--dist
# loadfile: a file's module fixtures are built once). The workers take files in collection
# order, so the longest go first (seconds on the 2-core CI machine, from `pytest
# --durations=0`); the rest keep pytest's order.
LONGEST_FIRST = ("test_experiments.py", "test_envs.py", "test_program.py", "test_losses.py",
                 "test_variants.py", "test_multihost.py", "test_sharding.py",
                 "test_trainer.py", "test_bench.py")


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable within a file

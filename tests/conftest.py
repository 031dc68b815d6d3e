"""Shared pytest setup: CPU only, a persistent XLA compilation cache inside the repo.

MJX step functions take 10-90 s to compile on a 2-core CPU; the cache lets every test (and
every later run of the suite on the same clone) reuse them.
"""
import os
import pathlib

os.environ.setdefault("JAX_PLATFORMS", "cpu")
# Tests run a few steps of programs that take 10-90 s to compile: skip LLVM's expensive
# optimisations (compiles ~20 % faster here; the dm_control comparisons pass the same bounds).
_FAST = "--xla_backend_optimization_level=0 --xla_llvm_disable_expensive_passes=true"
os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "") + " " + _FAST).strip()
_CACHE = pathlib.Path(__file__).resolve().parent.parent / ".jax_cache"
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(_CACHE))

import jax  # noqa: E402

jax.config.update("jax_compilation_cache_dir", os.environ["JAX_COMPILATION_CACHE_DIR"])
jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.5)
jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)

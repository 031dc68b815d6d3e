"""Several processes (hosts): `initialize()` and the host-side helpers the trainer needs.

A multi-process run is one program started once per host (process); together the processes
see all their devices as ``jax.devices()``, and the trainer's mesh spans them. What makes a
run multi-process is read from the environment, as JAX itself reads it:

  JAX_COORDINATOR_ADDRESS=host0:port JAX_NUM_PROCESSES=N JAX_PROCESS_ID=i   (any launcher)
  Slurm (srun with more than one task) or Open MPI (mpirun -n N > 1)          (JAX detects)
  SAACJAX_DISTRIBUTED=0 turns the detection off; =1 calls jax.distributed.initialize()
  with no arguments (JAX's own auto-detection, e.g. TPU pods, mpi4py, Kubernetes).

Without any of these, everything here is a no-op and one process behaves exactly as before.
Process 0 writes the run directory; the others wait for it (``on_main``) and re-raise its
errors, so that no process runs ahead or hangs.
"""
from __future__ import annotations

import itertools
import json
import os
from typing import Any, Callable, Mapping

import numpy as np

# Variables JAX's own cluster detection needs (jax/_src/clusters/{slurm,ompi}_cluster.py).
SLURM_VARS = ("SLURM_JOB_ID", "SLURM_STEP_NODELIST", "SLURM_NTASKS", "SLURM_PROCID",
              "SLURM_LOCALID")
OMPI_URI = "OMPI_MCA_orte_hnp_uri"
# How long the other processes wait for process 0's file work (checkpoints can be large).
WAIT_MS = 6 * 3600 * 1000
# Bytes gathered per collective when fetching sharded arrays (bounds the replicated copy).
GATHER_BYTES = 256 << 20

_keys = itertools.count()


def _int(environ: Mapping[str, str], name: str) -> int:
    try:
        return int(environ[name])
    except ValueError:
        raise ValueError(f"{name}={environ[name]!r} is not an integer") from None


def detect(environ: Mapping[str, str] | None = None) -> dict | None:
    """Keyword arguments for ``jax.distributed.initialize`` when the environment describes a
    run of more than one process, else None. Arguments JAX detects itself are left out."""
    env = os.environ if environ is None else environ
    switch = env.get("SAACJAX_DISTRIBUTED", "").strip().lower()
    if switch in ("0", "false", "no", "off"):
        return None
    if switch in ("1", "true", "yes", "on"):
        return {}
    address = env.get("JAX_COORDINATOR_ADDRESS")
    if "JAX_NUM_PROCESSES" in env or "JAX_PROCESS_ID" in env:
        if "JAX_NUM_PROCESSES" not in env or "JAX_PROCESS_ID" not in env:
            raise ValueError("set both JAX_NUM_PROCESSES and JAX_PROCESS_ID (and "
                             "JAX_COORDINATOR_ADDRESS=host:port of process 0), or neither")
        n, i = _int(env, "JAX_NUM_PROCESSES"), _int(env, "JAX_PROCESS_ID")
        if n < 1 or not 0 <= i < n:
            raise ValueError(f"JAX_PROCESS_ID={i} must be in [0, JAX_NUM_PROCESSES={n})")
        if n == 1:
            return None
        if not address:
            raise ValueError(f"JAX_NUM_PROCESSES={n} but JAX_COORDINATOR_ADDRESS is not set: "
                             f"give host:port of process 0, the same on every process")
        return {"coordinator_address": address, "num_processes": n, "process_id": i}
    if all(v in env for v in SLURM_VARS):
        return {} if _int(env, "SLURM_NTASKS") > 1 else None
    if OMPI_URI in env:
        return {} if int(env.get("OMPI_COMM_WORLD_SIZE", "1")) > 1 else None
    if address:
        raise ValueError("JAX_COORDINATOR_ADDRESS is set but JAX_NUM_PROCESSES and "
                         "JAX_PROCESS_ID are not (and no Slurm / Open MPI job was found)")
    return None


def initialize(environ: Mapping[str, str] | None = None) -> bool:
    """Call ``jax.distributed.initialize`` if the environment describes a multi-process run
    (see the module docstring); a no-op otherwise and on every later call. Must come before
    any JAX computation. Returns whether JAX runs distributed."""
    if _is_initialized():
        return True
    kwargs = detect(environ)
    if kwargs is None:
        return False
    from jax._src import xla_bridge
    started = getattr(xla_bridge, "backends_are_initialized", lambda: False)  # private API
    if started():
        raise RuntimeError(
            "this is a multi-process run (see saacjax.distributed) but JAX already started "
            "on one process: call saacjax.distributed.initialize() before anything that uses "
            "JAX (envs.make, jax.devices, ...), or let saacjax.train make the env")
    import jax
    if jax.config.jax_cpu_collectives_implementation is None:  # cross-process CPU arrays
        jax.config.update("jax_cpu_collectives_implementation", "gloo")
    jax.distributed.initialize(**kwargs)
    return True


def _is_initialized() -> bool:
    """Whether ``jax.distributed.initialize`` has run (by us or by the caller)."""
    import jax
    public = getattr(jax.distributed, "is_initialized", None)  # where this JAX has it
    if public is not None:
        return bool(public())
    from jax._src import distributed as jax_dist
    return jax_dist.global_state.client is not None


# ---------------------------------------------------------------------- process roles
def process_count() -> int:
    import jax
    return jax.process_count()


def is_main() -> bool:
    import jax
    return jax.process_index() == 0


def _client():
    from jax._src import distributed as jax_dist
    client = jax_dist.global_state.client
    if client is None:
        raise RuntimeError("several JAX processes but no jax.distributed client")
    return client


def barrier(name: str) -> None:
    """Wait until every process got here (a no-op on one process)."""
    if process_count() > 1:
        _client().wait_at_barrier(f"saacjax/{name}/{next(_keys)}", WAIT_MS)


def on_main(name: str, fn: Callable[[], Any], errors: tuple = ()) -> Any:
    """Run ``fn`` on process 0 only; every process returns its (JSON-able) result. The other
    processes wait for it, and raise its exception again (of the same type when that is a
    builtin or one of ``errors``, else RuntimeError). All processes must make the same
    ``on_main`` calls in the same order. On one process: just ``fn()``."""
    if process_count() == 1:
        return fn()
    key = f"saacjax/{name}/{next(_keys)}"
    client = _client()
    if is_main():
        try:
            value = fn()
        except BaseException as e:
            client.key_value_set(key, json.dumps({"error": type(e).__name__,
                                                  "message": str(e)}))
            raise
        client.key_value_set(key, json.dumps({"value": value}))
        return value
    got = json.loads(client.blocking_key_value_get(key, WAIT_MS))
    if "error" not in got:
        return got["value"]
    import builtins
    types = {t.__name__: t for t in errors}
    cls = types.get(got["error"]) or getattr(builtins, got["error"], None)
    if not (isinstance(cls, type) and issubclass(cls, Exception)):
        cls = RuntimeError
    raise cls(f"{got['message']} (raised on process 0)")


def broadcast(name: str, value):
    """Process 0's JSON-able ``value`` on every process."""
    return on_main(name, lambda: value)


def compiled_together(jitted, name: str):
    """``jitted`` (a ``jax.jit`` function) whose first call for each input signature
    compiles ahead of time and then waits for every process before running. Cross-process
    CPU collectives (gloo) give up after 30 s when a peer is late, and a peer that compiles
    while another found the program in the persistent cache (which only process 0 writes)
    easily is. On one process: ``jitted`` itself."""
    if process_count() == 1:
        return jitted
    import jax
    compiled = {}

    def call(*args):
        leaves, treedef = jax.tree.flatten(args)
        key = (treedef, tuple((np.shape(x), np.result_type(x), getattr(x, "sharding", None))
                              for x in leaves))
        fn = compiled.get(key)
        if fn is None:
            fn = compiled[key] = jitted.lower(*args).compile()
            barrier(f"compiled-{name}")
        return fn(*args)

    return call


# ---------------------------------------------------------------------- arrays
def _spans_processes(x) -> bool:
    import jax
    return (isinstance(x, jax.Array) and not x.is_fully_addressable
            and not x.is_fully_replicated)


def _identity(tree):
    return tree


_gathers: dict = {}  # (shapes, dtypes, shardings) of a group -> its compiled gather


def fetch(tree, everywhere: bool = True):
    """``jax.device_get`` that also takes arrays sharded over several processes: those are
    gathered (by collectives every process must join, in groups of about GATHER_BYTES) and
    every process gets the whole numpy value; with ``everywhere`` False only process 0
    copies it to host memory, the others return None. On one process: ``jax.device_get``."""
    import jax
    if jax.process_count() == 1:
        return jax.device_get(tree)
    keep = everywhere or jax.process_index() == 0
    leaves, treedef = jax.tree.flatten(tree)
    idx = [i for i, x in enumerate(leaves) if _spans_processes(x)]
    out = list(leaves)
    groups, group, size = [], [], 0
    for i in idx:
        nbytes = leaves[i].size * leaves[i].dtype.itemsize
        if group and size + nbytes > GATHER_BYTES:
            groups.append(group)
            group, size = [], 0
        group.append(i)
        size += nbytes
    if group:
        groups.append(group)
    for group in groups:
        xs = [leaves[i] for i in group]
        reps = [x.sharding.update(spec=jax.sharding.PartitionSpec())
                if isinstance(x.sharding, jax.sharding.NamedSharding) else
                jax.sharding.NamedSharding(jax.sharding.Mesh(
                    np.asarray(x.sharding._device_assignment), ("all",)),
                    jax.sharding.PartitionSpec()) for x in xs]
        key = tuple((x.shape, x.dtype, x.sharding) for x in xs)
        if key not in _gathers:
            _gathers[key] = compiled_together(jax.jit(_identity, out_shardings=reps), "fetch")
        full = _gathers[key](xs)
        if keep:
            for i, x in zip(group, full):
                out[i] = np.asarray(x.addressable_data(0))
        del full
    if not keep:
        return None
    gathered = set(idx)
    rest = [i for i in range(len(leaves)) if i not in gathered]
    got = jax.device_get([leaves[i] for i in rest])
    for i, x in zip(rest, got):
        out[i] = x
    return jax.tree.unflatten(treedef, out)


def put(tree, shardings):
    """Host (numpy) values, the same on every process, as global arrays with ``shardings``
    (a matching tree of shardings): each process fills only its own devices' shards."""
    import jax

    def one(x, sharding):
        x = np.asarray(x)
        return jax.make_array_from_callback(x.shape, sharding, lambda index: x[index])

    return jax.tree.map(one, tree, shardings)

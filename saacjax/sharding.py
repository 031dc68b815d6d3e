"""Devices: the mesh a run is sharded over, the shardings of its train state, and whether
its replay buffers fit the device.

One device is the default. With ``Config.devices = n`` the seed axis is split over a
``jax.sharding.Mesh`` of n devices when the seeds divide evenly, else the env axis; with
several JAX processes (``saacjax.distributed``) the mesh spans every process's devices.
"""
from __future__ import annotations

import math
from typing import Sequence

import jax
import numpy as np

from saacjax import replay
from saacjax.config import Config


def check_replay_memory(cfgs: Config | Sequence[Config], env, device=None) -> int:
    """Bytes the replay buffers of ``cfgs`` (one run, or every run of one program) need on a
    device; ValueError if they do not fit it."""
    cfgs = [cfgs] if isinstance(cfgs, Config) else list(cfgs)
    per = replay.bytes_per_transition(env.observation_size, env.action_size,
                                      len(env.constraint_names))
    need = 0
    for cfg in cfgs:
        one = per * cfg.replay_capacity * cfg.seeds
        n = cfg.devices or 1
        if n > 1 and cfg.seeds % n == 0:  # seed-sharded: each device holds its seeds' buffers
            one //= n
        need += one
    device = device or jax.local_devices()[0]
    limit = None
    try:
        stats = device.memory_stats() or {}
        limit = stats.get("bytes_limit")
    except Exception:  # noqa: BLE001 - CPU backends may not report
        limit = None
    if limit is None:
        try:
            import psutil
            limit = psutil.virtual_memory().available
        except Exception:  # noqa: BLE001
            limit = None
    if limit is not None and need > 0.6 * limit:
        what = (f"{cfgs[0].seeds} seeds x {cfgs[0].replay_capacity} transitions x {per} bytes "
                f"over {cfgs[0].devices or 1} device(s)" if len(cfgs) == 1 else
                f"{len(cfgs)} runs, {sum(c.seeds for c in cfgs)} seeds in all, in one program, "
                f"{per} bytes a transition")
        raise ValueError(
            f"the replay buffers need {need / 2**30:.2f} GiB per device ({what}) but "
            f"{device.platform} device memory is {limit / 2**30:.2f} GiB (60 % may be used): "
            f"lower replay_capacity or seeds" + ("" if len(cfgs) == 1 else
                                                 ", or train fewer methods at once"))
    return need


def device_mesh(cfg: Config):
    """(jax.sharding.Mesh over cfg.devices devices with axis 'd', sharded axis name), or
    (None, None) on one device. The seed axis is sharded when the seeds divide evenly over
    the devices, else the env axis when num_envs does; otherwise a ValueError (no padding:
    a padded seed would cost a device's share of compute for nothing).

    With several JAX processes (saacjax.distributed) the devices are global ones: each
    process gives cfg.devices / process_count of its own, in process order."""
    n = cfg.devices or 1
    nproc = jax.process_count()
    if nproc > 1 and n % nproc:
        raise ValueError(f"this run has {nproc} JAX processes, which share the work only over "
                         f"a mesh spanning them: set Config.devices (CLI --devices) to a "
                         f"multiple of {nproc}, e.g. all {jax.device_count()} global devices "
                         f"(got devices={cfg.devices})")
    if n == 1:
        return None, None
    devices = jax.devices()
    if n > len(devices):
        raise ValueError(f"Config.devices={n} but JAX sees {len(devices)} "
                         f"{devices[0].platform} device(s): lower devices, or on CPU set "
                         f"XLA_FLAGS=--xla_force_host_platform_device_count={n}")
    if nproc > 1:
        per_process = {}
        for d in devices:
            per_process.setdefault(d.process_index, []).append(d)
        k = n // nproc
        short = {p: len(ds) for p, ds in per_process.items() if len(ds) < k}
        if short:
            raise ValueError(f"Config.devices={n} over {nproc} processes needs {k} devices "
                             f"on each, but processes {sorted(short)} have {short}")
        devices = [d for p in sorted(per_process) for d in per_process[p][:k]]
    if cfg.seeds % n == 0:
        axis = "seed"
    elif cfg.num_envs % n == 0:
        axis = "env"
    else:
        raise ValueError(f"seeds={cfg.seeds} and num_envs={cfg.num_envs} cannot be split over "
                         f"devices={n}: make seeds (or, with fewer seeds than devices, "
                         f"num_envs) a multiple of {n}")
    from jax.sharding import Mesh
    return Mesh(np.asarray(devices[:n]), ("d",)), axis


def state_sharding(mesh, axis: str, tree):
    """NamedShardings for a TrainState-shaped tree: the seed axis (or, when seeds are fewer
    than devices, the env axis of env states and running episode sums) is split over the
    mesh; everything else is replicated."""
    from jax.sharding import NamedSharding, PartitionSpec as P

    # Empty leaves (mjx.Data has some) are replicated: XLA returns them so, and a state
    # whose shardings changed after the first chunk would compile the chunk twice.
    def split(spec):
        return lambda x: NamedSharding(mesh, spec if math.prod(x.shape) else P())

    if axis == "seed":
        return jax.tree.map(lambda x: split(P("d") if len(x.shape) else P())(x), tree)
    rep = jax.tree.map(lambda x: NamedSharding(mesh, P()), tree)
    per_env = jax.tree.map(split(P(None, "d")), tree.env_state)
    stats = rep.stats.replace(
        ep_return=NamedSharding(mesh, P(None, "d")), ep_cost=NamedSharding(mesh, P(None, "d")))
    return rep.replace(env_state=per_env, stats=stats)

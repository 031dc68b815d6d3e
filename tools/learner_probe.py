"""GPU probe: what one merged update step of a protocol's learners costs, and why.

    python tools/learner_probe.py [--variants sac,saac-msd,tqc,tqc-cvar] [--seeds 9 18]
                                  [--updates 100] [--tag NAME]

For each variant and seed count: ms per vmapped gradient step (``saacjax.bench.bench_updates``'s
scan, batch 256, walker sizes), and the kernels XLA compiled into the scan body (fusions,
library calls, sorts and copies of the optimised HLO: a launch-latency estimate). Then the
merged step of all the variants in one scan body, as ``loop.Program`` runs a protocol's update
group. XLA flags and ``JAX_DEFAULT_MATMUL_PRECISION`` come from the environment and are
recorded; each row is printed and appended to ``$OUT/learner.jsonl`` (or ./learner.jsonl).
Not part of CI.
"""
import argparse
import json
import os
import pathlib
import re
import time

import jax
import jax.numpy as jnp

from saacjax import replay
from saacjax.config import Config
from saacjax.learner import Learner

def kernel_counts(compiled_text: str) -> dict:
    """Opcodes of the optimised HLO outside fusion bodies (each is about one kernel launch):
    the totals, and those of the largest computation (the scan body)."""
    per: dict[str, dict[str, int]] = {}
    name = None
    for line in compiled_text.splitlines():
        if line and not line[0].isspace() and line.rstrip().endswith("{"):
            head = line.replace("ENTRY", "").strip().split()[0].lstrip("%")
            name = None if "fused" in head or "wrapped" in head else head
            continue
        if name is None or "=" not in line:
            continue
        m = re.search(r"([a-z][a-z0-9\-]*)\(", line.split("=", 1)[1])
        if m and m.group(1) not in ("parameter", "constant", "get-tuple-element", "tuple",
                                    "bitcast"):
            c = per.setdefault(name, {})
            c[m.group(1)] = c.get(m.group(1), 0) + 1
    total: dict[str, int] = {}
    for c in per.values():
        for k, v in c.items():
            total[k] = total.get(k, 0) + v
    body = max(per, key=lambda n: sum(per[n].values())) if per else None
    return {"total": total, "largest": body, "largest_ops": per.get(body, {})}


def setup(variant, seeds, batch_size=256, obs_size=24, action_size=6):
    cfg = Config(variant=variant, batch_size=batch_size)
    learner = Learner(cfg, obs_size, action_size)
    states = jax.vmap(learner.init)(jax.random.split(jax.random.PRNGKey(0), seeds))
    cap = 4096
    k1, k2, k3 = jax.random.split(jax.random.PRNGKey(1), 3)
    data = replay.Transition(
        obs=jax.random.normal(k1, (seeds, cap, obs_size)),
        action=jnp.tanh(jax.random.normal(k2, (seeds, cap, action_size))),
        reward=jax.random.uniform(k3, (seeds, cap)), cost=jnp.zeros((seeds, cap)),
        constraints=jnp.ones((seeds, cap, 2), bool),
        next_obs=jax.random.normal(k3, (seeds, cap, obs_size)),
        terminal=jnp.zeros((seeds, cap), bool), truncated=jnp.zeros((seeds, cap), bool))
    buf = replay.Buffer(data=data, ptr=jnp.zeros(seeds, jnp.int32),
                        size=jnp.full(seeds, cap, jnp.int32))
    return learner, states, buf


def one_update(learner, batch_size):
    def one(ls, buf, k):
        kb, ku = jax.random.split(k)
        return learner.update(ls, replay.sample(buf, kb, batch_size), ku)
    return jax.vmap(one)


def scan_fn(parts, n_updates, batch_size=256):
    """parts: [(learner, seeds)] -> jitted f(states, bufs, key) scanning the merged step."""
    ups = [one_update(lr, batch_size) for lr, _ in parts]

    def f(states, bufs, key):
        def body(sts, k):
            ks = jax.random.split(k, len(ups))
            out = [u(s, b, jax.random.split(kk, n)) for u, s, b, kk, (_, n)
                   in zip(ups, sts, bufs, ks, parts)]
            return tuple(o[0] for o in out), tuple(o[1] for o in out)
        sts, ms = jax.lax.scan(body, tuple(states), jax.random.split(key, n_updates))
        return sts, jax.tree.map(lambda m: m.mean(axis=0), ms)
    return jax.jit(f)


def measure(name, parts_spec, n_updates, repeats, tag):
    built = [setup(v, s) for v, s in parts_spec]
    parts = [(lr, s) for (lr, _, _), (_, s) in zip(built, parts_spec)]
    states = tuple(b[1] for b in built)
    bufs = tuple(b[2] for b in built)
    fn = scan_fn(parts, n_updates)
    key = jax.random.PRNGKey(3)
    t0 = time.perf_counter()
    compiled = fn.lower(states, bufs, key).compile()
    compile_s = time.perf_counter() - t0
    try:
        counts = kernel_counts(compiled.as_text())
    except Exception as e:  # the text format is XLA's, not an API
        counts = {"error": str(e)}
    out = jax.block_until_ready(compiled(states, bufs, key))
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = jax.block_until_ready(compiled(states, bufs, key))
        best = min(best, time.perf_counter() - t0)
    finite = all(bool(jnp.all(jnp.isfinite(x))) for x in jax.tree.leaves(out[1]))
    d = jax.devices()[0]
    row = {"what": name, "parts": [list(p) for p in parts_spec], "updates": n_updates,
           "ms_per_step": 1e3 * best / n_updates, "compile_s": compile_s,
           "seed_updates_per_s": sum(s for _, s in parts_spec) * n_updates / best,
           "kernels": counts, "finite": finite, "tag": tag,
           "xla_flags": os.environ.get("XLA_FLAGS", ""),
           "precision": os.environ.get("JAX_DEFAULT_MATMUL_PRECISION", ""),
           "device": getattr(d, "device_kind", d.platform), "jax": jax.__version__}
    print(json.dumps(row), flush=True)
    path = pathlib.Path(os.environ.get("OUT", ".")) / "learner.jsonl"
    with open(path, "a") as f:
        f.write(json.dumps(row) + "\n")
    return row


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--variants", default="sac,saac-msd,tqc,tqc-cvar")
    p.add_argument("--seeds", type=int, nargs="+", default=(9,))
    p.add_argument("--updates", type=int, default=100)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--no-merged", action="store_true")
    p.add_argument("--merged-only", action="store_true")
    p.add_argument("--tag", default="")
    a = p.parse_args()
    variants = a.variants.split(",")
    if not a.merged_only:
        for v in variants:
            for s in a.seeds:
                measure(v, [(v, s)], a.updates, a.repeats, a.tag)
    if not a.no_merged:
        measure("merged", [(v, a.seeds[0]) for v in variants], a.updates, a.repeats, a.tag)


if __name__ == "__main__":
    main()

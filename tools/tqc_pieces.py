"""GPU probe: where a TQC update's time goes (issue 11). Each piece of the update at table1's
sizes (9 seeds vmapped, batch 256, 5 critics of 3 x 512, 25 atoms, walker sizes) runs 100
times in one ``lax.scan`` whose carry changes each step (nothing is hoisted); ms per step.

    python tools/tqc_pieces.py        (rows printed and appended to $OUT/tqc_pieces.jsonl)

Pieces: the critic ensemble's forward + backward (default, float32-exact and bfloat16
matmuls), the sort of the pooled target atoms, the quantile Huber loss with its gradient, and
the rank-mask truncation that needs no sort. Not part of CI.
"""
import json
import os
import pathlib
import time

import jax
import jax.numpy as jnp

from saacjax import losses, networks

S, B, C, N, O, A = 9, 256, 5, 25, 24, 6
KEEP = C * (N - 2)
STEPS = 100


def timed(name, f, carry, **extra):
    fn = jax.jit(lambda c: jax.lax.scan(lambda c, _: (f(c), None), c, None, length=STEPS)[0])
    t0 = time.perf_counter()
    out = jax.block_until_ready(fn(carry))
    compile_s = time.perf_counter() - t0
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        out = jax.block_until_ready(fn(carry))
        best = min(best, time.perf_counter() - t0)
    d = jax.devices()[0]
    row = {"piece": name, "ms_per_step": 1e3 * best / STEPS, "compile_s": compile_s,
           "finite": bool(all(jnp.all(jnp.isfinite(x)) for x in jax.tree.leaves(out))),
           "device": getattr(d, "device_kind", d.platform), **extra}
    print(json.dumps(row), flush=True)
    with open(pathlib.Path(os.environ.get("OUT", ".")) / "tqc_pieces.jsonl", "a") as fh:
        fh.write(json.dumps(row) + "\n")


def main():
    k = jax.random.split(jax.random.PRNGKey(0), 4)
    net = networks.Critic((512, 512, 512), C, N)
    obs = jax.random.normal(k[0], (S, B, O))
    act = jnp.tanh(jax.random.normal(k[1], (S, B, A)))
    params = jax.vmap(lambda kk: net.init(kk, obs[0, :1], act[0, :1]))(jax.random.split(k[2], S))

    def fwd_bwd(dtype):
        def f(p):
            def loss(pp, o, a):
                pp = jax.tree.map(lambda x: x.astype(dtype), pp)
                return net.apply(pp, o.astype(dtype), a.astype(dtype)).astype(jnp.float32).sum()
            g = jax.vmap(jax.grad(loss))(p, obs, act)
            return jax.tree.map(lambda x, y: x - 1e-9 * y, p, g)
        return f

    timed("critic fwd+bwd (default precision)", fwd_bwd(jnp.float32), params)
    with jax.default_matmul_precision("float32"):
        timed("critic fwd+bwd (float32 exact)", fwd_bwd(jnp.float32), params)
    timed("critic fwd+bwd (bfloat16)", fwd_bwd(jnp.bfloat16), params)

    def fwd(p):
        out = jax.vmap(lambda pp, o, a: net.apply(pp, o, a))(p, obs, act)
        return jax.tree.map(lambda x: x + 1e-9 * out.mean(), p)
    timed("critic forward only", fwd, params)

    atoms = jax.random.normal(k[3], (S, B, C, N))

    def sort_trunc(x):
        kept = jax.vmap(jax.vmap(losses.truncated_atoms, in_axes=(0, None)),
                        in_axes=(0, None))(x, 2)
        return x + 1e-9 * kept.mean()
    timed("sort + truncate target atoms", sort_trunc, atoms)

    def rank_mask(x):
        flat = x.reshape(S, B, C * N)
        idx = jnp.arange(C * N)
        less = (flat[..., None, :] < flat[..., :, None]) | (
            (flat[..., None, :] == flat[..., :, None]) & (idx[None, :] < idx[:, None]))
        rank = less.sum(-1)
        keep = rank < KEEP
        return x + 1e-9 * jnp.where(keep, flat, 0.0).sum(-1).mean()
    timed("rank-mask truncation (no sort)", rank_mask, atoms)

    target = jax.random.normal(k[0], (S, B, KEEP))

    def qloss(pred):
        def loss(p):
            per = jax.vmap(jax.vmap(jax.vmap(losses.quantile_huber_loss, in_axes=(0, None))))(
                p, target)
            return per.mean()
        return pred - 1e-9 * jax.grad(loss)(pred)
    timed("quantile Huber loss + grad", qloss, atoms)


if __name__ == "__main__":
    main()

"""Return of a uniform random policy: ``python tools/random_return.py [TASK] [EPISODES]``.

Runs EPISODES (default 4) whole episodes of TASK (default walker_walk) in parallel, actions
uniform in [-1, 1], PRNG seed 0; prints each episode's return and their mean. The reference
"random policy" line of docs/benchmarks.md's CPU learning check.
"""
import sys

import jax
import jax.numpy as jnp

import envs

task = sys.argv[1] if len(sys.argv) > 1 else "walker_walk"
n = int(sys.argv[2]) if len(sys.argv) > 2 else 4
env = envs.make(task)
EPISODE = 1000  # the tasks' time limit in control steps


@jax.jit
def run(key):
    state = jax.vmap(env.reset)(jax.random.split(key, n))

    def body(carry, k):
        state, ret = carry
        a = jax.random.uniform(k, (n, env.action_size), minval=-1.0, maxval=1.0)
        state = jax.vmap(env.step)(state, a)
        return (state, ret + state.reward), None

    (_, ret), _ = jax.lax.scan(body, (state, jnp.zeros(n)),
                               jax.random.split(key, EPISODE))
    return ret


returns = run(jax.random.PRNGKey(0))
print(task, "random-policy returns:", [round(float(r), 1) for r in returns],
      "mean", round(float(returns.mean()), 1))

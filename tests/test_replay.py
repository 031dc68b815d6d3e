"""Ring buffer: O(E) insert at the pointer, wraparound, uniform sampling, stored fields."""
import jax
import jax.numpy as jnp
import numpy as np

from saacjax import replay


def _batch(start, e, obs=2, act=1, k=2):
    ids = jnp.arange(start, start + e, dtype=jnp.float32)
    return replay.Transition(
        obs=jnp.stack([ids] * obs, -1), action=jnp.stack([ids] * act, -1) / 100.0,
        reward=ids, cost=ids / 10.0, constraints=jnp.stack([ids % 2 == 0] * k, -1),
        next_obs=jnp.stack([ids + 0.5] * obs, -1), terminal=ids % 3 == 0,
        truncated=ids % 5 == 0)


def test_insert_wraps_around_and_keeps_newest():
    buf = replay.init(5, 2, 1, 2)
    insert = jax.jit(replay.insert)
    buf = insert(buf, _batch(0, 3))  # slots 0,1,2
    assert int(buf.ptr) == 3 and int(buf.size) == 3
    buf = insert(buf, _batch(3, 3))  # 3,4 then wraps to slot 0
    assert int(buf.ptr) == 1 and int(buf.size) == 5
    np.testing.assert_array_equal(buf.data.reward, [5, 1, 2, 3, 4])
    np.testing.assert_array_equal(buf.data.next_obs[:, 0], [5.5, 1.5, 2.5, 3.5, 4.5])
    np.testing.assert_array_equal(buf.data.terminal, [False, False, False, True, False])
    np.testing.assert_array_equal(buf.data.truncated, [True, False, False, False, False])
    np.testing.assert_array_equal(buf.data.constraints[:, 0], [False, False, True, False, True])
    buf = insert(buf, _batch(6, 5))  # a full lap
    np.testing.assert_array_equal(buf.data.reward, [10, 6, 7, 8, 9])
    assert int(buf.ptr) == 1 and int(buf.size) == 5


def test_sample_is_uniform_over_filled_slots_only():
    buf = replay.insert(replay.init(100, 2, 1, 2), _batch(0, 10))
    s = jax.jit(replay.sample, static_argnums=2)(buf, jax.random.PRNGKey(0), 20_000)
    r = np.asarray(s.reward)
    assert r.min() == 0 and r.max() == 9  # never an empty slot
    counts = np.bincount(r.astype(int), minlength=10)
    # 2000 expected per slot; 5 sigma of a binomial(20000, 0.1) is ~212
    assert np.all(np.abs(counts - 2000) < 212)
    # rows stay aligned across fields
    np.testing.assert_array_equal(s.next_obs[:, 0], s.reward + 0.5)


def test_insert_is_order_e_not_a_shift():
    buf = replay.init(1000, 2, 1, 2)
    jaxpr = str(jax.make_jaxpr(replay.insert)(buf, _batch(0, 4)))
    # scatter of the 4 rows; no concatenate/roll of the whole array
    assert "scatter" in jaxpr and "concatenate" not in jaxpr


def test_bytes_per_transition():
    # obs 2 x2 floats, action 1, reward, cost (4 bytes each) + 2 bools + terminal, truncated
    assert replay.bytes_per_transition(2, 1, 2) == 4 * (2 + 2 + 1 + 1 + 1) + 2 + 1 + 1

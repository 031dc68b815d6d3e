"""Where a protocol run's time goes, phase by phase: ``experiments.run``'s main under
timestamps.

usage: python tools/phase_times.py <experiments.run arguments...> 2>&1 | tee phases.log

Prints ``T+<seconds since the wrapper started> <event>`` lines to stderr: the setup before
the trainer's clock starts (env, run directory, the jitted init, the logs), each call of the
training program's chunk and flush, the evaluation and train rows, the final checkpoint
(orbax's save and wait, the digests, ``verify``) and the summary. Each wrapped function's
line gives the XLA backend compile and trace time spent inside it, the chunk's and flush's
the backend compile (``jax.monitoring``'s duration events; a persistent compilation cache's
hits send none, so under ``JAX_COMPILATION_CACHE_DIR`` they read as no compile). It wraps
the trainer's functions from outside, nothing in ``saacjax`` is changed on disk, but it
waits for the init's, each chunk's and the flush's results, so the init's execution counts
in the setup rather than in the first row. A wrapped name that the trainer no longer has
fails at start, before any training: update the list below with the trainer.
"""
import sys
import time

T0 = time.perf_counter()


def stamp(msg):
    print(f"T+{time.perf_counter() - T0:8.2f} {msg}", file=sys.stderr, flush=True)


stamp("wrapper start")
import jax  # noqa: E402
import jax.monitoring  # noqa: E402

stamp("jax imported")

_compile = {"backend": 0.0, "trace": 0.0, "lower": 0.0}
# jax.monitoring's duration events: (the event's name contains, the total it adds to, the
# label its line prints, the shortest duration that prints one)
_EVENTS = (("backend_compile", "backend", "backend_compile", 0.0),
           ("jaxpr_trace", "trace", "trace", 0.5), ("to_mlir", "lower", "lower", 0.5))


def _listener(event, duration, **kw):
    for part, total, label, least in _EVENTS:
        if part in event:
            _compile[total] += duration
            if duration > least:
                stamp(f"  [compile] {label} {duration:.2f} s")
            return


jax.monitoring.register_event_duration_secs_listener(_listener)

from experiments import run as run_mod  # noqa: E402

stamp("experiments.run imported")
from saacjax import checkpoint as ckpt_lib  # noqa: E402
from saacjax import loop, trainer  # noqa: E402

stamp("saacjax.trainer imported")


def _measure(fn, *a, block=False, **k):
    """fn(*a, **k), waited for when ``block``: (its result, seconds, backend compile and
    trace seconds spent inside it)."""
    t, c0 = time.perf_counter(), dict(_compile)
    out = fn(*a, **k)
    if block:
        jax.block_until_ready(out)
    return (out, time.perf_counter() - t, _compile["backend"] - c0["backend"],
            _compile["trace"] - c0["trace"])


def wrap(obj, name, label=None):
    fn = getattr(obj, name)
    label = label or f"{getattr(obj, '__name__', obj)}.{name}"

    def inner(*a, **k):
        stamp(f"> {label}")
        # the init program runs asynchronously: wait for it
        out, secs, backend, trace = _measure(fn, *a, block=name == "_restore", **k)
        stamp(f"< {label}: {secs:.2f} s (backend compile {backend:.2f} s, trace {trace:.2f} s)")
        return out

    setattr(obj, name, inner)


wrap(trainer, "make_env")
wrap(loop.Trainer, "__init__", "Trainer.__init__")
wrap(trainer, "check_run_dir")
wrap(trainer, "check_replay_memory")
wrap(trainer, "prepare_run_dir")
wrap(trainer, "_restore")
wrap(trainer, "record_environment")
wrap(trainer, "Logger")
wrap(trainer._Run, "open_logs", "_Run.open_logs")
wrap(trainer._Run, "evaluate_on_host", "_Run.evaluate_on_host")
wrap(trainer._Run, "read_finished", "_Run.read_finished")
wrap(trainer._Run, "checkpoint", "_Run.checkpoint")
wrap(trainer._Run, "result", "_Run.result")
wrap(ckpt_lib, "verify")
wrap(ckpt_lib.ocp.StandardCheckpointer, "save", "orbax.save")
wrap(ckpt_lib.ocp.StandardCheckpointer, "wait_until_finished", "orbax.wait")
wrap(jax, "device_get")

_dig = ckpt_lib._digest
_dig_t = [0.0, 0]


def _digest(p):
    out, secs, _, _ = _measure(_dig, p)
    _dig_t[0] += secs
    _dig_t[1] += 1
    return out


ckpt_lib._digest = _digest

_emit = trainer._Run.emit


def emit(self, stream, row):
    if stream == "train":
        stamp(f"  train row {row['env_steps']} time_s={row['time_s']:.2f}")
    else:
        stamp(f"  eval row {row['env_steps']}")
    return _emit(self, stream, row)


trainer._Run.emit = emit

_pinit = loop.Program.__init__


def pinit(self, trainers):
    _pinit(self, trainers)
    for nm in ("chunk", "flush"):
        f = getattr(self, nm)
        n = [0]

        def g(states, f=f, nm=nm, n=n):
            out, secs, backend, _ = _measure(f, states, block=True)
            n[0] += 1
            stamp(f"  Program.{nm} call {n[0]}: {secs:.2f} s (backend compile {backend:.2f} s)")
            return out

        setattr(self, nm, g)


loop.Program.__init__ = pinit


def main():
    argv = sys.argv[1:]
    t = time.perf_counter()
    rc = run_mod.main(argv)
    stamp(f"main() returned rc={rc} after {time.perf_counter() - t:.2f} s; digests "
          f"{_dig_t[0]:.2f} s over {_dig_t[1]} files; compile totals {_compile}")
    return rc


if __name__ == "__main__":
    rc = main()
    stamp("exit")
    sys.exit(rc)

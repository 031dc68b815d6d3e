"""The smallest real training run, shared by the test files.

The persistent compilation cache is keyed by the program, so tests that train the same
variant with these exact settings compile its jitted chunk once per suite, not once per
file. Change them here, for every file at once.

Tiny nets, a 500-transition buffer, 2 evaluations of 1 episode (steps 0 and 200 when
asked), chunks and checkpoints every 100 steps (so a kill after 100 can be faked).
"""
TINY = dict(hidden=(16, 16), batch_size=16, log_interval=100, eval_interval=200,
            checkpoint_interval=100, eval_episodes=1, warmup_steps=50, replay_capacity=500,
            num_envs=2, log_backends=("jsonl",))
SEEDS, STEPS = 2, 200
# The same settings as command-line arguments (python -m saacjax train / experiments.run).
TINY_ARGS = ["--seeds", str(SEEDS), "--steps", str(STEPS)] + [
    a for k, v in TINY.items() for a in ("--set", f"{k}={v!r}")]
# XLA options for every test process, subprocesses too (tests/conftest.py sets them): skip
# LLVM's expensive optimisations. Programs compile about 20 % faster here, and the dm_control
# comparisons pass the same bounds.
FAST_XLA_FLAGS = "--xla_backend_optimization_level=0 --xla_llvm_disable_expensive_passes=true"

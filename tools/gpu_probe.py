"""One-off GPU probe: update and end-to-end throughput to size the GPU runs (not part of CI)."""
import json, os, sys, time
import jax
from saacjax import bench
out = os.environ.get("OUT", "/tmp")
rows = {"device": bench._device()}
rows["updates"] = [bench.bench_updates(v, s, n_updates=500) for v, s in
                   [("sac", 1), ("sac", 3), ("saac-msd", 3)]]
print(rows["updates"], flush=True)
rows["train"] = []
for kw in [dict(num_envs=1, updates_per_step=1.0, log_interval=1000),
           dict(num_envs=16, updates_per_step=1.0, log_interval=16 * 200)]:
    r = bench.bench_train("sac", "walker_walk", seeds=3, batch_size=256, **kw)
    print(r, flush=True)
    rows["train"].append(r)
from saacjax.trainer import Trainer
from saacjax import Config
tr = Trainer(Config(task="walker_walk", variant="sac", seeds=3, eval_episodes=10))
ts = tr.init()
t0 = time.perf_counter(); tr.evaluate(ts, 0); t1 = time.perf_counter(); tr.evaluate(ts, 1); t2 = time.perf_counter()
rows["eval"] = {"first_s": t1 - t0, "second_s": t2 - t1}
print(rows["eval"], flush=True)
json.dump(rows, open(os.path.join(out, "probe.json"), "w"), indent=1)

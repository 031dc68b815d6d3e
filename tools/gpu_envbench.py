"""GPU driver for the env benchmark rows of docs/benchmarks.md; writes rows as they come."""
import json, os, sys
from envs import bench
out = os.path.join(os.environ.get("OUT", "/tmp"), "envbench.json")
rows = []
def log(row_text, _rows=rows):
    print(row_text, flush=True)
def run(task, batch, opts, steps):
    res = bench.bench_envs((task,), (batch,), steps=steps, speed_options=opts, repeats=1, log=log)
    rows.extend(res)
    json.dump(rows, open(out, "w"), indent=1)
steps = int(sys.argv[1]) if len(sys.argv) > 1 else 20
run("walker_walk", 1024, True, steps)
run("quadruped_joint_walk", 1024, True, steps)
run("walker_walk", 4096, False, steps)
run("quadruped_joint_walk", 4096, False, steps)

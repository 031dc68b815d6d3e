# Sourced by tools/gpu_protocol.sh and tools/gpu_detached.sh (which set $py). `pack PROTOCOL
# LOG` puts the small logs of /tmp/res/PROTOCOL into $OUT/PROTOCOL.tgz: no checkpoints, no
# TensorBoard, the saved evaluation states thinned for committing (tools/thin_states.py), and
# no log line still being written (a run may be training while it packs). Then it prints
# each run's last train row and its evaluation returns.
pack() {
  local proto=$1 log=$2 d
  rm -rf /tmp/pack && mkdir -p /tmp/pack
  tar cf - --exclude=checkpoints --exclude=tensorboard --exclude='*.npy' --exclude='*.tmp' \
    -C /tmp/res "$proto" | tar xf - -C /tmp/pack
  $py - /tmp/pack <<'PY'
import pathlib, sys
for p in pathlib.Path(sys.argv[1]).rglob("*"):
    if p.suffix in (".jsonl", ".csv") and p.is_file():
        text = p.read_text()
        if text and not text.endswith("\n"):  # a row being appended: up to its line
            p.write_text(text[: text.rfind("\n") + 1])
PY
  $py tools/thin_states.py "/tmp/res/$proto" "/tmp/pack/$proto" | tee -a "$log"
  tar czf "$OUT/$proto.tgz" -C /tmp/pack "$proto"
  ls -la "$OUT"
  for d in /tmp/pack/"$proto"/*/; do  # the packed copy: whole rows only
    echo "== $d"; tail -n 1 "$d/train.csv" 2>/dev/null | cut -c1-300
    $py - "$d" <<'PY'
import json, sys, pathlib
p = pathlib.Path(sys.argv[1]) / "eval.jsonl"
if p.exists():
    rows = sorted((json.loads(l) for l in p.read_text().splitlines() if l.strip()),
                  key=lambda r: r["env_steps"])
    print(" ".join(f"{r['env_steps']//1000}k:{r['return_mean']:.0f}" for r in rows))
PY
  done
}

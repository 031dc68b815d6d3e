# GPU check: does a run of one config repeat, and does an XLA flag make it? Trains one short
# protocol part four times, each in a program of its own under its own results root: twice
# as it is (a, a2), then twice with FLAGS added to XLA_FLAGS (b, b2; default
# --xla_gpu_deterministic_ops=true). tools/compare_runs.py then compares a with a2 and b with
# b2 (every train row but the clocks, every evaluation row), and a with b, into
# $OUT/repeat.jsonl. Each run's train.csv goes to $OUT/repeat-<run>.csv, so that the chunk
# times of both settings, from one machine, sit side by side.
# usage: [FLAGS=...] [RUN_TIMEOUT=240] bash tools/gpu_repeat.sh PROTOCOL METHOD STEPS SEEDS [--set ...]
set -u
. "$(dirname "$0")/gpu_quiet.sh"
py=${PYTHON:-python3}
preflight
proto=$1 method=$2 steps=$3 seeds=$4; shift 4
flags=${FLAGS:---xla_gpu_deterministic_ops=true}
train() {  # train NAME [XLA_FLAGS]
  local name=$1 xla=$2 t0
  shift 2
  t0=$(date +%s)
  XLA_FLAGS="$xla" timeout "${RUN_TIMEOUT:-240}" $py -m experiments.run "$proto" \
    --methods "$method" --steps "$steps" --seeds "$seeds" --results "/tmp/repeat/$name" \
    --no-report "$@" 2>&1 | quiet | tail -n 2
  echo "== $name (XLA_FLAGS='$xla'): $(( $(date +%s) - t0 )) s for the process"
  cp "/tmp/repeat/$name/$proto/$method/train.csv" "$OUT/repeat-$name.csv" 2>/dev/null
}
base=${XLA_FLAGS:-}
train a "$base" "$@"; train a2 "$base" "$@"
train b "$base $flags" "$@"; train b2 "$base $flags" "$@"
for pair in "a a2" "b b2" "a b"; do
  read -r x y <<< "$pair"
  $py tools/compare_runs.py "/tmp/repeat/$x/$proto/$method" "/tmp/repeat/$y/$proto/$method" \
    --tag "$x-$y" | tee -a "$OUT/repeat.jsonl"
done

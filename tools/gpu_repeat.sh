# GPU check: does a run of one config repeat, and does an XLA flag make it? Trains one short
# protocol part in pairs of programs (each a fresh process: it compiles, or reads the
# persistent compilation cache), under results roots of their own that each start empty:
# pair a trains it twice as it is (a, a2), pair b twice with FLAGS added to XLA_FLAGS (b, b2;
# default --xla_gpu_deterministic_ops=true). As soon as a pair has trained,
# tools/compare_runs.py compares its two runs (every train row but the clocks, every
# evaluation row) into $OUT/repeat.jsonl; after pair b, a is compared with b too. Each run's
# train.csv goes to $OUT/repeat-<run>.csv, so the chunk times of both settings, from one
# machine, sit side by side. PAIRS picks the pairs ("a b" by default). One call may hold only
# one pair (a cold run of 9 seeds to 10k takes about 2 to 3 min), so run PAIRS=a, then PAIRS=b
# on the warm machine: a pair trained in an earlier call is not trained again, and a with b
# is compared once both pairs are done.
# usage: [PAIRS="a b"] [FLAGS=...] [RUN_TIMEOUT=240] \
#          bash tools/gpu_repeat.sh PROTOCOL METHOD STEPS SEEDS [--set ...]
set -u
: "${OUT:?set OUT to the folder for the results}"
. "$(dirname "$0")/gpu_quiet.sh"
py=${PYTHON:-python3}
preflight
proto=$1 method=$2 steps=$3 seeds=$4; shift 4
flags=${FLAGS:---xla_gpu_deterministic_ops=true}
base=${XLA_FLAGS:-}
case " $base " in *" $flags "*)
  echo "gpu_repeat: XLA_FLAGS already holds $flags, so pair a would test it too: unset it" >&2
  exit 2;;
esac
run_dir() { echo "/tmp/repeat/$1/$proto/$method"; }
train() {  # train NAME XLA_FLAGS [--set ...]: a fresh root; says if RUN_TIMEOUT cut it off
  local name=$1 xla=$2 t0 rc
  shift 2
  rm -rf "/tmp/repeat/$name" && t0=$(date +%s)
  XLA_FLAGS="$xla" timeout "${RUN_TIMEOUT:-240}" $py -m experiments.run "$proto" \
    --methods "$method" --steps "$steps" --seeds "$seeds" --results "/tmp/repeat/$name" \
    --no-report "$@" > "/tmp/repeat-$name.out" 2>&1
  rc=$?
  quiet < "/tmp/repeat-$name.out" | tail -n 2
  cut_off "$name" "$rc" "${RUN_TIMEOUT:-240}"
  echo "== $name (XLA_FLAGS='$xla'): rc $rc, $(( $(date +%s) - t0 )) s for the process"
  cp "$(run_dir "$name")/train.csv" "$OUT/repeat-$name.csv" 2>/dev/null
  return "$rc"
}
compare() {  # compare X Y: one line of repeat.jsonl
  $py tools/compare_runs.py "$(run_dir "$1")" "$(run_dir "$2")" --tag "$1-$2" | tee -a "$OUT/repeat.jsonl"
}
for pair in ${PAIRS:-a b}; do
  case $pair in
    a) xla=$base;;
    b) xla="$base $flags";;
    *) echo "gpu_repeat: unknown pair $pair (PAIRS takes a and b)" >&2; exit 2;;
  esac
  if [ -f "/tmp/repeat/$pair.done" ]; then echo "== pair $pair: trained in an earlier call"
  else
    train "$pair" "$xla" "$@" && train "${pair}2" "$xla" "$@" && compare "$pair" "${pair}2" \
      && touch "/tmp/repeat/$pair.done"
  fi
done
[ -f /tmp/repeat/a.done ] && [ -f /tmp/repeat/b.done ] && compare a b
exit 0

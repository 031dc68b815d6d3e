# GPU driver for a protocol part that outlives its calls. The first call starts `python -m
# experiments.run PROTOCOL` (results under /tmp/res) in a process session of its own
# (setsid): the device machine keeps such a process running between calls for as long as it
# holds the machine. Every call, the first included, then waits up to WAIT_S seconds
# (default 540) for the run, prints its output so far, and packs what it has logged into
# $OUT/<protocol>.tgz (tools/gpu_pack.sh). So a call's end costs no checkpoint, and the next
# call no restore and no compile (docs/benchmarks.md, "table1, SAC + SAAC-MSD: measured").
# Make the calls back to back: the machine goes back after 30 s idle, and the run with it.
# WAIT_S counts from this script's start: keep the command's install step (pip, or the
# unpack of .site/) out of later calls (`test -d /tmp/site/flax || ...`), which would also
# replace files under the running process. A run that failed (exit status not 0) is started
# again by the next call; experiments.run resumes it from its newest checkpoint, if it has one
# (CKPT_INTERVAL, default 1000000: at the end only). A run whose process vanished without
# an exit status was killed with its call: this machine does not keep such processes, so
# the script says so and stops (use tools/gpu_protocol.sh; `rm -r` the job folder to
# start here anyway).
# usage: [WAIT_S=540] bash tools/gpu_detached.sh PROTOCOL [experiments.run options ...]
set -u
here=$(dirname "$0")
. "$here/gpu_quiet.sh"
. "$here/gpu_pack.sh"
proto=$1; shift
py=${PYTHON:-python3}
job=/tmp/detached-$proto-$(printf '%s ' "$@" | md5sum | cut -c1-8)  # one per part
log="$OUT/$proto-$(date -u +%H%M%S).log"
t0=$(date +%s)
running() { [ -f "$job/pid" ] && kill -0 "$(cat "$job/pid")" 2>/dev/null; }
if [ -f "$job/rc" ] && [ "$(cat "$job/rc")" = 0 ]; then
  echo "the run finished in an earlier call" | tee -a "$log"
elif running; then
  echo "the run is still going (pid $(cat "$job/pid")): waiting for it" | tee -a "$log"
elif [ -f "$job/pid" ] && [ ! -f "$job/rc" ]; then
  echo "the run (pid $(cat "$job/pid")) is gone without an exit status: it was killed when" \
    "its call ended, so this machine does not keep detached processes. Go on with" \
    "tools/gpu_protocol.sh (or rm -r $job to start here again)" | tee -a "$log"
  exit 4
else
  [ -f "$job/rc" ] && echo "the last start ended with rc $(cat "$job/rc"): starting again" \
    | tee -a "$log"
  preflight
  mkdir -p "$job" && rm -f "$job/rc" "$job/pid"
  setsid bash -c 'job=$1; shift; echo $$ > "$job/pid"; "$@" >> "$job/out" 2>&1
                  echo $? > "$job/rc"' _ "$job" \
    $py -m experiments.run "$proto" --results /tmp/res \
    --set checkpoint_interval="${CKPT_INTERVAL:-1000000}" "$@" </dev/null >/dev/null 2>&1 &
  for _ in $(seq 50); do [ -f "$job/pid" ] && break; sleep 0.2; done
  echo "started the run (pid $(cat "$job/pid" 2>/dev/null)): $py -m experiments.run $proto $*" \
    | tee -a "$log"
fi
while running && [ "$(date +%s)" -lt $(( t0 + ${WAIT_S:-540} )) ]; do sleep 5; done
quiet < "$job/out" | tail -n 8 | tee -a "$log"
if [ -f "$job/rc" ]; then
  echo "the run ended: rc $(cat "$job/rc")" | tee -a "$log"
else
  echo "the run goes on: make the next call now" | tee -a "$log"
fi
echo "call wall time: $(( $(date +%s) - t0 )) s" | tee -a "$log"
pack "$proto" "$log"
[ ! -f "$job/rc" ] || [ "$(cat "$job/rc")" = 0 ]

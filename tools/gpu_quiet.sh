# Sourced by the tools/gpu_*.sh drivers: `quiet` passes a run's output through without the
# GLFW and mujoco_warp import notices that the device machine's packages print.
quiet() { grep --line-buffered -v -i "glfw\|mujoco_warp\|Failed to import warp"; }
# `cut_off NAME RC LIMIT`: says so when RC is timeout's 124, i.e. RUN_TIMEOUT (LIMIT s) cut
# the run NAME off; status 0 either way.
cut_off() { [ "$2" != 124 ] || echo "== $1: cut off by RUN_TIMEOUT ($3 s)"; }
# `preflight`: the project's imports, in seconds, before a long run: a package missing from
# .whl/ or .site/ (e.g. one of the README's DEVICE_EXTRA_WHEELS) fails here, naming the
# module. `envs` imports the task modules (and Brax's, which need PIL) only when one is
# asked for, so envs.registry is named too.
preflight() {
  local out mods="tensorboardX, envs.registry, saacjax.trainer, experiments.run,"
  mods+=" experiments.report"
  if ! out=$(${py:-python3} -c "import $mods" 2>&1); then
    printf '%s\n' "$out" | quiet | tail -n 3 >&2
    echo "preflight: an import failed (above): build .whl/ with the README's" \
      "DEVICE_EXTRA_WHEELS (bash ../shared/tools/device-prep.sh), then .site/ from it" \
      "(bash tools/device_site.sh) if the call carries that" >&2
    exit 3
  fi
}

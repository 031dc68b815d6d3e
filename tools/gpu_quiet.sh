# Sourced by the tools/gpu_*.sh drivers: `quiet` passes a run's output through without the
# GLFW and mujoco_warp import notices that the device machine's packages print.
quiet() { grep --line-buffered -v -i "glfw\|mujoco_warp\|Failed to import warp"; }
# `preflight`: the project's imports, in seconds, before a long run: a wheel missing from
# .whl/ (e.g. one of the README's DEVICE_EXTRA_WHEELS) fails here, naming the module.
preflight() {
  local out mods="tensorboardX, envs, saacjax.trainer, experiments.run, experiments.report"
  if ! out=$(${py:-python3} -c "import $mods" 2>&1); then
    printf '%s\n' "$out" | quiet | tail -n 3 >&2
    echo "preflight: an import failed (above): build .whl/ with the README's" \
      "DEVICE_EXTRA_WHEELS (bash ../shared/tools/device-prep.sh)" >&2
    exit 3
  fi
}

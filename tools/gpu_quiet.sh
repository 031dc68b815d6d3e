# Sourced by the tools/gpu_*.sh drivers: `quiet` passes a run's output through without the
# GLFW and mujoco_warp import notices that the device machine's packages print.
quiet() { grep --line-buffered -v -i "glfw\|mujoco_warp\|Failed to import warp"; }

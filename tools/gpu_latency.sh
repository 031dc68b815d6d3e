# GPU driver for tools/gpu_latency.py: every case, default XLA flags and command buffers.
set -x
nvidia-smi --query-gpu=name --format=csv
CB="--xla_gpu_enable_command_buffer=FUSION,CUBLAS,CUBLASLT,CUSTOM_CALL,CUDNN,WHILE,CONDITIONAL"
for c in default ls8 iter4 ls4 x64; do timeout 90 python3 tools/gpu_latency.py $c --batch 48 768 2>&1 | grep -v Warn | tail -3; done
for c in default ls8 fixed4; do XLA_FLAGS=$CB timeout 90 python3 tools/gpu_latency.py $c --batch 48 768 2>&1 | grep -v Warn | tail -3; done
for c in default ls8; do timeout 90 python3 tools/gpu_latency.py $c --task quadruped_joint_walk --batch 48 768 2>&1 | grep -v Warn | tail -3; done

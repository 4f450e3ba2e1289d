#!/usr/bin/env bash
# `palpebra dataset` as a Slurm job array: one shard per array task, resumable.
#
#   sbatch --array=0-99 deploy/slurm/dataset.sbatch --out /shared/eyes --count 1000000 \
#          --head default --size 160x96 --camera left-eye --seed 1
#
# Every task runs `palpebra dataset ARGS --shard I/N` with I its array index and
# N the array's size (SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1; set
# DATASET_SHARDS to re-run some tasks of a bigger array, e.g.
# `DATASET_SHARDS=100 sbatch --array=17,42 ...`). A task that was killed,
# preempted or timed out is re-run by submitting its index again (or
# `scontrol requeue`): it skips the samples that are complete and redoes the
# rest. The output folder must be shared by the nodes; the samples of one
# (seed, index) are the same bytes on any node (docs/dataset.md).
# PALPEBRA names the executable (default: palpebra on PATH).
#SBATCH --job-name=palpebra-dataset
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?run this with sbatch --array=0-(N-1)}"
shards=${DATASET_SHARDS:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
# llvmpipe: one rendering thread per allocated CPU.
export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-1}}
exec "${PALPEBRA:-palpebra}" dataset "$@" --shard "${SLURM_ARRAY_TASK_ID}/${shards}"

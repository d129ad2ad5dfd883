#!/usr/bin/env bash
# One shard of a linksyn run per array task. Submit through submit-slurm.sh (which also
# queues the merge), or by hand:
#   sbatch --array=0-7 slurm-shards.sh PROBLEM.toml OUT_DIR
# Needs: linksyn on PATH on every node, OUT_DIR on a directory all nodes share.
#SBATCH --job-name=linksyn-shards
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=12:00:00
#SBATCH --signal=TERM@60
#SBATCH --requeue
set -euo pipefail
problem=${1:?usage: sbatch --array=0-(N-1) slurm-shards.sh PROBLEM.toml OUT_DIR}
out=${2:?usage: sbatch --array=0-(N-1) slurm-shards.sh PROBLEM.toml OUT_DIR}
shards=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=0-(N-1)}
# The shard index comes from SLURM_ARRAY_TASK_ID (--shard auto/N). --resume makes a requeued
# or pre-empted task (Slurm sends SIGTERM first; linksyn then writes a resumable shard)
# continue where it stopped; on a first run there is nothing to resume and it starts fresh.
exec linksyn synth "$problem" --out "$out" --shard "auto/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume

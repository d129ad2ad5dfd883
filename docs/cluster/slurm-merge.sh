#!/usr/bin/env bash
# Merges the shards of OUT_DIR into OUT_DIR/merged (results.json, report.html, drawings).
#   sbatch --dependency=afterok:JOBID slurm-merge.sh OUT_DIR
#SBATCH --job-name=linksyn-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=01:00:00
set -euo pipefail
out=${1:?usage: sbatch slurm-merge.sh OUT_DIR}
exec linksyn merge "$out" --out "$out/merged" --force

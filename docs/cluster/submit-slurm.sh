#!/usr/bin/env bash
# Queues a sharded linksyn run and its merge:
#   docs/cluster/submit-slurm.sh PROBLEM.toml OUT_DIR N
# The merge starts when every shard has ended well (afterok).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
problem=${1:?usage: submit-slurm.sh PROBLEM.toml OUT_DIR N}
out=${2:?usage: submit-slurm.sh PROBLEM.toml OUT_DIR N}
n=${3:?usage: submit-slurm.sh PROBLEM.toml OUT_DIR N}
mkdir -p "$out"
shards=$(sbatch --parsable --array="0-$((n - 1))" --output="$out/slurm-%A_%a.log" \
  "$here/slurm-shards.sh" "$problem" "$out")
merge=$(sbatch --parsable --dependency="afterok:${shards%%;*}" --output="$out/slurm-merge-%j.log" \
  "$here/slurm-merge.sh" "$out")
echo "shards: job ${shards%%;*} (array 0-$((n - 1))); merge: job $merge; results: $out/merged"

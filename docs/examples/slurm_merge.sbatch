#!/bin/bash
# Merges the shards that slurm_suite.sbatch wrote, then writes the report and, when THRESHOLDS
# names a thresholds file, checks the merged results against it (docs/scale-out.md).
#
#   sbatch --dependency=afterok:$jid docs/examples/slurm_merge.sbatch
#
# `merge` refuses shards of different suites, a shard index given twice and overlapping runs,
# and warns when a shard is missing.
#SBATCH --job-name=orchard-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=00:30:00
#SBATCH --output=orchard-merge-%j.out
set -euo pipefail

RESULTS="${RESULTS:?set RESULTS to the folder the shards were written to}"
merged="$RESULTS/merged"
orchard-bench merge "$RESULTS"/shard-* --out "$merged"
orchard-bench report "$merged"
if [ -n "${THRESHOLDS:-}" ]; then
  orchard-bench check "$merged" "$THRESHOLDS"
fi

#!/bin/bash
# One shard of an orchard-bench suite per Slurm array task (docs/scale-out.md).
#
#   export SUITE=default RESULTS=/shared/orchard/default-$(date +%Y%m%d)
#   jid=$(sbatch --parsable --array=0-7 docs/examples/slurm_suite.sbatch)
#   sbatch --dependency=afterok:$jid docs/examples/slurm_merge.sbatch
#
# Task i of an array 0..N-1 runs `suite --shard i/N` into $RESULTS/shard-i. Shards are dealt
# deterministically and the variants of one seed always share a shard, so each shard holds whole
# paired comparisons. A task that is resubmitted (sbatch --array=3 ...) resumes its shard.
# sbatch exports the submitting shell's environment (SUITE, RESULTS) to the tasks by default.
#SBATCH --job-name=orchard-suite
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=orchard-suite-%A_%a.out
set -euo pipefail

SUITE="${SUITE:-default}"
RESULTS="${RESULTS:?set RESULTS to a folder on storage that every node shares}"
: "${SLURM_ARRAY_TASK_ID:?submit as an array job: sbatch --array=0-N-1}"
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ "${SLURM_ARRAY_TASK_STEP:-1}" != 1 ]; then
  echo "slurm_suite: the array must be 0-(N-1) in steps of 1, got min ${SLURM_ARRAY_TASK_MIN:-?}" \
       "step ${SLURM_ARRAY_TASK_STEP:-?}" >&2
  exit 2
fi
SHARDS="${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT unset; set SHARDS to the array size}}"

out="$RESULTS/shard-$SLURM_ARRAY_TASK_ID"
resume=""
if [ -f "$out/suite.json" ]; then resume="--resume"; fi
# orchard-bench on PATH, run from the repository (or a copy of scenarios/) as working directory.
orchard-bench suite "$SUITE" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" $resume

#!/usr/bin/env bash
# A wingrock sweep as a Slurm job array (docs/cluster.md).
#
#   jid=$(sbatch --parsable --array=1-8 scripts/slurm_sweep.sh CASE OUT)
#   sbatch --dependency=afterok:"$jid" scripts/slurm_sweep.sh CASE OUT merge
#
# Each array task computes one share, `wingrock sweep CASE --shard K/N --out OUT/shards`,
# with K its position in the array (1..N) and N the array's size; the dependent job joins the
# shares into OUT/merged: the results.csv, results.json and plots of a single-machine run.
# Slurm sets SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT for every
# task of an array (https://slurm.schedmd.com/job_array.html); the array must be a contiguous
# range with step 1 (--array=1-8 or 0-7; a "%4" throttle is fine).
# WINGROCK names the binary (default: wingrock on PATH).
#
#SBATCH --job-name=wingrock-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=wingrock-sweep-%A_%a.log
set -euo pipefail

case_file=${1:?usage: slurm_sweep.sh CASE OUT [merge]}
out=${2:?usage: slurm_sweep.sh CASE OUT [merge]}
wingrock=${WINGROCK:-wingrock}

if [[ ${3:-} == merge ]]; then
    exec "$wingrock" merge "$out/shards" --out "$out/merged"
fi

id=${SLURM_ARRAY_TASK_ID:?not a job array task: submit with sbatch --array=1-N}
count=${SLURM_ARRAY_TASK_COUNT:?not a job array task: submit with sbatch --array=1-N}
first=${SLURM_ARRAY_TASK_MIN:-1}
k=$((id - first + 1))
# the sweep's points run in parallel on the task's cores
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
exec "$wingrock" sweep "$case_file" --shard "$k/$count" --out "$out/shards"

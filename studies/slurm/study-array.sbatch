#!/bin/bash
# A wearlab study as a Slurm job array, for clusters (or wearlab builds) without MPI
# (docs/scaling.md). Each array task runs one of N disjoint shards of the runs into a folder of
# its own; a last job, started once every task succeeded, merges them.
#
#   jid=$(sbatch --parsable studies/slurm/study-array.sbatch studies/thesis.toml results/thesis)
#   sbatch --dependency=afterok:${jid} --wrap \
#     "wearlab study studies/thesis.toml --out results/thesis --merge results/thesis-shards/*"
#
# Shards are dealt longest run first to the least-loaded shard, so every shard has nearly the
# same trial count. The merged CSVs are byte-identical to one `wearlab study SPEC --jobs 1`;
# the merge refuses shards of another spec, input files or build, and unfinished shards.
#SBATCH --job-name=wearlab-shard
#SBATCH --array=1-30              # N = 30 shards (the number after the dash must be N)
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=8         # threads per shard (--jobs)
#SBATCH --mem=4G
#SBATCH --time=00:30:00
#SBATCH --output=wearlab-shard-%A_%a.log
#SBATCH --signal=TERM@120         # finish the current trial, keep every journal line
set -euo pipefail

spec="${1:?usage: sbatch study-array.sbatch SPEC OUT_DIR}"
out="${2:?usage: sbatch study-array.sbatch SPEC OUT_DIR}"
wearlab="${WEARLAB:-wearlab}"
count="${SLURM_ARRAY_TASK_MAX:?run this with sbatch --array=1-N}"
index="${SLURM_ARRAY_TASK_ID}"
shard_dir="${out}-shards/shard-${index}-of-${count}"

# a task requeued after a failure continues its own shard
resume=()
if [ -d "${shard_dir}/runs" ]; then resume=(--resume); fi

"${wearlab}" study "${spec}" --out "${shard_dir}" --shard "${index}/${count}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plot "${resume[@]}"

# The same without Slurm, one shard per machine or per shell:
#   for i in 1 2 3 4; do wearlab study SPEC --out shards/$i --shard $i/4 --jobs 2 & done; wait
#   wearlab study SPEC --out merged --merge shards/1 shards/2 shards/3 shards/4

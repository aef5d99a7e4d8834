#!/bin/bash
# A wearlab study over MPI ranks on a Slurm cluster (docs/scaling.md).
#
#   sbatch studies/slurm/study-mpi.sbatch studies/thesis.toml results/thesis
#
# One rank per core. Rank 0 hands the runs out longest first, runs some itself, and writes
# every file of the output folder: the other ranks keep a scratch journal in $TMPDIR (node-
# local) and send each new line to rank 0, so the output folder need only be visible from
# rank 0's node. The CSVs are byte-identical to `wearlab study SPEC --jobs 1` on one machine.
#
# The thesis-scale study (8 learners x 30 seeds x 108 trials) has 240 runs: more than 240
# ranks only wait (docs/scaling.md, "Where the model stops holding").
#SBATCH --job-name=wearlab-study
#SBATCH --ntasks=240              # ranks: at most one per run
#SBATCH --cpus-per-task=1         # threads per rank (passed to --jobs below)
#SBATCH --mem-per-cpu=500M        # a rank of one thread peaks near 25 MB here
#SBATCH --time=01:00:00           # the longest run bounds the wall time (about 2 min here)
#SBATCH --output=wearlab-study-%j.log
#SBATCH --signal=TERM@120         # Slurm's TERM before the time limit: every finished trial is kept
set -euo pipefail

spec="${1:?usage: sbatch study-mpi.sbatch SPEC OUT_DIR}"
out="${2:?usage: sbatch study-mpi.sbatch SPEC OUT_DIR}"
wearlab="${WEARLAB:-wearlab}"     # the wearlab binary, built with -DWEARLAB_MPI=ON

# A job killed by the time limit or a node failure continues where it stopped: submit it again
# with the same folder (--resume replays each journal, no trial is walked twice).
resume=()
if [ -d "${out}/runs" ]; then resume=(--resume); fi

# srun starts the ranks (use `mpirun -n "$SLURM_NTASKS"` where srun lacks PMIx support)
srun --cpu-bind=cores "${wearlab}" study "${spec}" --out "${out}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plot "${resume[@]}"

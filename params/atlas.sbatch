#!/bin/sh
# The full atlas (params/atlas-full.par) as a Slurm batch job: make runs
# in the batch step and starts every computation as a job step on one CPU
# of the allocation (LAUNCH).  From the repository's top directory, after
# `make deps` and `make` on a node of the cluster:
#   sbatch params/atlas.sbatch
#   ATLAS=params/my-atlas.par sbatch params/atlas.sbatch   (another grid)
# The interactive equivalent:
#   salloc -N 4 make -j 128 atlas ATLAS=full LAUNCH='srun -N1 -n1 -c1 --exclusive --quiet'
# A rerun after a failure or a cancelled job computes only the missing
# points.
#SBATCH --job-name=atlas
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=atlas-%j.log
cd "${SLURM_SUBMIT_DIR:-.}" || exit 1
exec make -j "${SLURM_NTASKS:-128}" atlas ATLAS="${ATLAS:-full}" \
    LAUNCH='srun -N1 -n1 -c1 --exclusive --quiet'

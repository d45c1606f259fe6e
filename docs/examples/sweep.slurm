#!/bin/bash
# A bhydro parameter sweep on a SLURM cluster (docs/sweeps.md, "MPI across machines").
# Submit with `sbatch sweep.slurm`; resubmitting the same script after a time limit or a node
# loss resumes the sweep: the cases already in results.h5 are kept, the others are run.
#SBATCH --job-name=bhydro-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32      # one rank per core: each rank runs one case at a time
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=bhydro-sweep-%j.log

set -euo pipefail
module load openmpi 2>/dev/null || true   # site-specific: the MPI bhydro was built with

SWEEP=${SWEEP:-$SLURM_SUBMIT_DIR/sweep.json}      # the sweep and its scene: readable on every node
OUT=${OUT:-$SLURM_SUBMIT_DIR/results.h5}          # written by rank 0 only

# srun starts the ranks (PMI/PMIx); `mpirun -n $SLURM_NTASKS` works as well under Open MPI.
srun bhydro sweep "$SWEEP" --out "$OUT" --quiet

# A panel-solver database the same way (its frequencies dealt over the ranks, rank 0 writes):
# srun bhydro bem hull.obj --cg 0,0,-1 --omega 0.2:3:64 --heading 0,45,90 --quiet --out hull.h5

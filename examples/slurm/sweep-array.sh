#!/usr/bin/env bash
# A friction sweep as a SLURM job array: every array task runs its share of the jobs
# (`repose sweep` reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT),
# one thread per run on the task's cores, into one shared folder. A task that is killed
# loses only its unfinished runs: resubmit the array and it runs what is missing. When all
# tasks are done, build the tables and plots once:
#   repose sweep --collect runs/sweep-P-Steel
#
# usage: sbatch examples/slurm/sweep-array.sh            (edit the sweep below first)
#SBATCH --job-name=repose-sweep
#SBATCH --array=1-16
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=repose-sweep-%A_%a.log
set -euo pipefail
repose=${REPOSE:-build/repose}
"$repose" sweep P-Steel --mu-s 0.1:0.6:0.1 --mu-r 0.05:0.55:0.1 --replicates 3 \
  --set output.vtk=false --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --out runs/sweep-P-Steel

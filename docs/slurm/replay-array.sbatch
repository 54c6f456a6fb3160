#!/bin/bash
# One shard of a Tamarin regression suite per task of a Slurm job array.
#
#   sbatch --array=0-(N-1) docs/slurm/replay-array.sbatch SUITE GOLDEN RESULTS [replay flags…]
#   sbatch --dependency=afterany:<array job id> docs/slurm/replay-merge.sbatch RESULTS
#
# Task K runs `tamarin replay --suite SUITE --shard auto`: --shard auto reads SLURM_ARRAY_TASK_ID
# and SLURM_ARRAY_TASK_MIN/_MAX (so --array=1-8 works too) and replays shard K of the array's N,
# a deterministic slice of the suite's (workspace, technique, frame) work. Every task writes its
# frames under RESULTS/images (disjoint files; a shared file system) and its own reports,
# RESULTS/shard-K.json and RESULTS/shard-K.xml (JUnit). A task exits 1 for a mismatch and 2 for
# an error, which Slurm records as FAILED: the merge job depends on the array with afterany, so
# it runs whatever the tasks' exit codes, and a task that never ran is named by the merge.
#
# Extra flags go to replay: --shard-timings RESULTS/all.json (balance by an earlier run's
# seconds), --expectations FILE, --metric flip, --device auto (one GPU per task on a GPU node).
# TAMARIN names the executable (default: tamarin on PATH).
#SBATCH --job-name=tamarin-replay
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 SUITE GOLDEN RESULTS [replay flags…]" >&2
  exit 2
fi
suite=$1 golden=$2 results=$3
shift 3
task=${SLURM_ARRAY_TASK_ID:?this script runs as a task of a job array: sbatch --array=0-(N-1)}
mkdir -p "$results"
exec "${TAMARIN:-tamarin}" replay --suite "$suite" --shard auto --compare "$golden" \
  --out "$results/images" --report "$results/shard-$task.json" --report "$results/shard-$task.xml" "$@"

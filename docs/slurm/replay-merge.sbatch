#!/bin/bash
# The merge job after a replay array (see replay-array.sbatch):
#
#   array=$(sbatch --parsable --array=0-3 docs/slurm/replay-array.sbatch SUITE GOLDEN RESULTS)
#   sbatch --dependency=afterany:$array docs/slurm/replay-merge.sbatch RESULTS
#
# Writes RESULTS/all.json and RESULTS/all.xml (JUnit): the summary, verdicts and exit code one
# process replaying the whole suite gives (0 pass, 1 mismatch, 2 error). A shard whose report
# is missing is named, and the merge exits 2.
#SBATCH --job-name=tamarin-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail
results=${1:?usage: sbatch --dependency=afterany:ARRAY_JOB $0 RESULTS}
shopt -s nullglob
reports=("$results"/shard-*.json)
if [ ${#reports[@]} -eq 0 ]; then
  echo "tamarin-merge: error: no shard reported: $results has no shard-*.json" >&2
  exit 2
fi
exec "${TAMARIN:-tamarin}" report merge "${reports[@]}" --json "$results/all.json" --junit "$results/all.xml"

#!/bin/bash
# A Slurm job array rendering a turntable in shards: array task k renders shard k+1 of N.
#   sbatch tools/slurm/turntable.sbatch                      # scenes/helmet-turntable.json, 8 shards
#   sbatch --array=0-3 --export=ALL,SCENE=my.json,OUT='out/f_####.png' tools/slurm/turntable.sbatch
# --skip-existing makes a resubmitted array finish an interrupted one. See docs/batch.md.
#SBATCH --job-name=pbrender-turntable
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --output=pbrender-turntable_%A_%a.log
set -euo pipefail
pbrender="${PBRENDER:-pbrender}"
"$pbrender" -q render "${SCENE:-scenes/helmet-turntable.json}" --skip-existing \
  --shard "$((SLURM_ARRAY_TASK_ID + 1))/${SLURM_ARRAY_TASK_COUNT}" -o "${OUT:-frames/helmet_####.png}"

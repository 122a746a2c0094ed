#!/bin/bash
# One shard of a magswim survey: array task I of K runs the jobs j ≡ I (mod K).
# Submitted by scripts/survey-submit.sh (which sets the array and the variables below);
# by hand:  sbatch --array=0-$((K-1)) --export=ALL,SHARDS=K,SWIMMERS=N,SEED=S,DIR=D scripts/survey.slurm
#SBATCH --job-name=magswim-survey
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
: "${SHARDS:?set SHARDS (the array size K)}" "${SWIMMERS:?set SWIMMERS}" "${DIR:?set DIR (output directory)}"
MAGSWIM=${MAGSWIM:-magswim}
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
args=(survey --swimmers "$SWIMMERS" --seed "${SEED:-2019}" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS"
      --out "$DIR/shard-$SLURM_ARRAY_TASK_ID-of-$SHARDS.jsonl")
[ -n "${ONLY:-}" ] && args+=(--only "$ONLY")
[ -n "${QUICK:-}" ] && args+=(--quick)
# a rerun of a failed or pre-empted task resumes its file
exec "$MAGSWIM" "${args[@]}"

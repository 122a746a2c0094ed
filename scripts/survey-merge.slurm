#!/bin/bash
# Merges the shards of a magswim survey and writes its report; submitted by
# scripts/survey-submit.sh with --dependency=afterok on the shard array.
#SBATCH --job-name=magswim-survey-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
set -euo pipefail
: "${SHARDS:?set SHARDS}" "${DIR:?set DIR}"
MAGSWIM=${MAGSWIM:-magswim}
files=()
for ((i = 0; i < SHARDS; i++)); do files+=("$DIR/shard-$i-of-$SHARDS.jsonl"); done
"$MAGSWIM" survey merge "${files[@]}" --out "$DIR/survey.jsonl"
"$MAGSWIM" survey report "$DIR/survey.jsonl" --figures "$DIR/figures" > "$DIR/report.txt"
echo "report: $DIR/report.txt"

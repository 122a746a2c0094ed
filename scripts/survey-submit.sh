#!/bin/sh
# Submits a magswim survey to Slurm: an array of K shard tasks and one merge
# job that starts when every task has succeeded (--dependency=afterok).
#   scripts/survey-submit.sh K N DIR [SEED] [extra sbatch options…]
# Environment: ONLY=PREFIX, QUICK=1, MAGSWIM=/path/to/magswim (default: magswim on PATH).
# Prints the two job ids.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 SHARDS SWIMMERS DIR [SEED] [sbatch options…]" >&2; exit 2; }
K=$1; N=$2; DIR=$3; SEED=${4:-2019}
[ $# -ge 4 ] && shift 4 || shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$DIR"
DIR=$(cd "$DIR" && pwd)
export SHARDS="$K" SWIMMERS="$N" DIR SEED ONLY="${ONLY:-}" QUICK="${QUICK:-}" MAGSWIM="${MAGSWIM:-magswim}"
array=$(sbatch --parsable --chdir="$DIR" --array="0-$((K - 1))" --export=ALL "$@" "$here/survey.slurm")
merge=$(sbatch --parsable --chdir="$DIR" --dependency="afterok:$array" --export=ALL "$@" "$here/survey-merge.slurm")
echo "shards: job $array (array 0-$((K - 1))), merge: job $merge (after all succeed)"

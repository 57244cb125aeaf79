#!/bin/bash
#SBATCH --job-name=granular-sweep
#SBATCH --array=0-15            # 16 shards
#SBATCH --cpus-per-task=4       # runs of a shard go side by side on these cores
#SBATCH --time=04:00:00
#SBATCH --output=logs/%x_%a.out
#SBATCH --signal=B:TERM@120     # SIGTERM to the batch shell (granular, after exec) 2 minutes before the limit

set -euo pipefail
cd "$SLURM_SUBMIT_DIR"
# Build once beforehand on the login node: cargo build --release
# The sweep and its output folder; `sbatch --export=ALL,SWEEP=...,OUT=...` sets them per submission.
SWEEP=${SWEEP:-sweeps/my_sweep.toml}
OUT=${OUT:-$SCRATCH/my_sweep}
# exec: granular replaces the shell, so the signal above reaches it.
exec ./target/release/granular sweep "$SWEEP" --out "$OUT" --threads "$SLURM_CPUS_PER_TASK"

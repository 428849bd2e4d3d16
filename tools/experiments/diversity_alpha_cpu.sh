#!/usr/bin/env bash
# Issue 10's diversity study, first pass: what alpha does to the two actor terms, the policies' distances and their
# saturation. EUCLID (Disagreement) pre-training on walker, cpu profile, 8k frames (4 phases of 2k), seed 0, one thread
# a run, from a fixed checkout CODE. alpha 0.1 (the paper's) is results/diversity/pretrain_walker_8k_s0.
#   bash tools/experiments/diversity_alpha_cpu.sh CODE_DIR ALPHA...
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd); CODE=${1:?usage: diversity_alpha_cpu.sh CODE_DIR ALPHA...}; shift
PY=${PY:-$ROOT/.venv/bin/python}; mkdir -p "$ROOT/results/diversity" "$ROOT/logs/diversity"
for a in "$@"; do
  n=pretrain_walker_8k_alpha${a}_s0
  (cd "$CODE" && OMP_NUM_THREADS=1 MUJOCO_GL=egl "$PY" -c "from euclid_nb.cli import main; main()" pretrain --agent euclid \
     --explore disagreement --domain walker --profile cpu --seed 0 --frames 8000 --set pretrain.snapshot_frames=8000 \
     --set pretrain.alpha="$a" --set train.threads=1 --no-progress --out "$ROOT/results/diversity/$n") > "$ROOT/logs/diversity/$n.log" 2>&1 &&
  (flock 9; cd "$ROOT" && git add "results/diversity/$n" "logs/diversity/$n.log" && git commit -qm "Finished runs: diversity/$n" -- "results/diversity/$n" "logs/diversity/$n.log") 9>"$ROOT/.git/parity.lock"
done

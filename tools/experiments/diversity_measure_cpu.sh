#!/usr/bin/env bash
# Issue 10: the bounded diversity measure against the KL. EUCLID (Disagreement) pre-training on walker, cpu profile,
# 8k frames, seed 0, pretrain.diversity_measure=hellinger at each ALPHA, from a fixed checkout CODE; each run committed.
#   bash tools/experiments/diversity_measure_cpu.sh CODE_DIR ALPHA...
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd); CODE=${1:?usage: diversity_measure_cpu.sh CODE_DIR ALPHA...}; shift
PY=${PY:-$ROOT/.venv/bin/python}; mkdir -p "$ROOT/results/diversity" "$ROOT/logs/diversity"
for a in "$@"; do
  n=pretrain_walker_8k_hellinger_alpha${a}_s0
  (cd "$CODE" && OMP_NUM_THREADS=1 MUJOCO_GL=egl "$PY" -c "from euclid_nb.cli import main; main()" pretrain --agent euclid \
     --explore disagreement --domain walker --profile cpu --seed 0 --frames 8000 --set pretrain.snapshot_frames=8000 \
     --set pretrain.diversity_measure=hellinger --set pretrain.alpha="$a" --set train.threads=1 --no-progress \
     --out "$ROOT/results/diversity/$n") > "$ROOT/logs/diversity/$n.log" 2>&1 &&
  (flock 9; cd "$ROOT" && git add "results/diversity/$n" "logs/diversity/$n.log" && git commit -qm "Finished runs: diversity/$n" -- "results/diversity/$n" "logs/diversity/$n.log") 9>"$ROOT/.git/parity.lock"
done

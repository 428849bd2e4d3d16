#!/usr/bin/env bash
# Issue 10's diversity study: EUCLID (Disagreement) pre-training on walker, cpu profile, 8k frames (4 phases of 2k),
# one thread a run, from a fixed checkout CODE, each run committed as it finishes.
#   [SEED=N] bash tools/experiments/diversity_cpu.sh CODE_DIR MEASURE ALPHA...    (MEASURE: kl | hellinger; SEED: default 0)
# Made so far: kl at alpha 0, 0.01, 1 (pretrain_walker_8k_alpha<A>_s0; alpha 0.1 is pretrain_walker_8k_s0) and
# hellinger at alpha 0.1, 1 (pretrain_walker_8k_hellinger_alpha<A>_s0).
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd); CODE=${1:?usage: diversity_cpu.sh CODE_DIR MEASURE ALPHA...}; MEASURE=${2:?}; shift 2
PY=${PY:-$ROOT/.venv/bin/python}; SEED=${SEED:-0}; mkdir -p "$ROOT/results/diversity" "$ROOT/logs/diversity"
for a in "$@"; do
  n=pretrain_walker_8k_$([ "$MEASURE" = kl ] || echo "${MEASURE}_")alpha${a}_s$SEED
  (cd "$CODE" && OMP_NUM_THREADS=1 MUJOCO_GL=egl "$PY" -c "from euclid_nb.cli import main; main()" pretrain --agent euclid \
     --explore disagreement --domain walker --profile cpu --seed "$SEED" --frames 8000 --set pretrain.snapshot_frames=8000 \
     --set pretrain.diversity_measure="$MEASURE" --set pretrain.alpha="$a" --set train.threads=1 \
     --out "$ROOT/results/diversity/$n") > "$ROOT/logs/diversity/$n.log" 2>&1 &&
  (flock 9; cd "$ROOT" && git add "results/diversity/$n" "logs/diversity/$n.log" && git commit -qm "Finished runs: diversity/$n" -- "results/diversity/$n" "logs/diversity/$n.log") 9>"$ROOT/.git/parity.lock"
done

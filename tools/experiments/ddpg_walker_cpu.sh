#!/usr/bin/env bash
# Issue 5's evidence: URLB's DDPG baselines on walker at the budgets of experiment 21 (cpu profile, 2 seeds):
# 20k reward-free pre-training frames per explorer, 10k fine-tuning frames on walker_stand and walker_walk,
# and DDPG from scratch for 10k frames. Each command resumes a stopped run and returns at once on a finished one,
# so the script can be rerun. Two seeds run side by side, one thread each.
set -euo pipefail
cd "$(dirname "$0")/../.."
. .venv/bin/activate
EXPLORERS=${EXPLORERS:-"disagreement cic apt diayn"}
TASKS=${TASKS:-"walker_stand walker_walk"}
mkdir -p logs results/ddpg
seed_chain() {
  local s=$1
  for e in $EXPLORERS; do
    euclid pretrain --agent ddpg --explore $e --domain walker --profile cpu --seed $s --frames 20000 --set train.threads=1 \
      --out results/ddpg/pretrain_walker_${e}_20k_s$s >> logs/ddpg_pt_${e}_s$s.log 2>&1
    for t in $TASKS; do
      local tag=${t#walker_}; local suffix=""; [ "$t" = walker_stand ] || suffix="_$tag"
      euclid finetune --snapshot results/ddpg/pretrain_walker_${e}_20k_s$s/snapshot_20000.pt --task $t --profile cpu \
        --seed $s --frames 10000 --set train.threads=1 --out results/ddpg/finetune_${e}_${t}_10k_s$s \
        >> logs/ddpg_ft_${e}${suffix}_s$s.log 2>&1
    done
  done
  for t in $TASKS; do
    local tag=${t#walker_}; local suffix=""; [ "$t" = walker_stand ] || suffix="_$tag"
    euclid train --agent ddpg --task $t --profile cpu --seed $s --frames 10000 --set train.threads=1 \
      --out results/ddpg/scratch_${t}_10k_s$s >> logs/ddpg_scratch${suffix}_s$s.log 2>&1
  done
}
for s in 0 1; do seed_chain $s & done
wait
echo "ddpg_walker_cpu done $(date)"

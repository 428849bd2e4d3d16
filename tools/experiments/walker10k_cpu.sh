#!/usr/bin/env bash
# Issue 10, section 6: EUCLID (Disagreement, 20k reward-free pre-training frames) against both TD-MPC baselines on
# walker_stand and walker_walk, 10k fine-tuning frames, seeds 0-2, cpu profile, fp32 (the cpu default).
#   EUCLID pre-training and its walker_stand fine-tuning: results/parity/{pretrain,finetune}_walker{,_stand}_fp32_sN
#     (the same runs serve issue 11's precision parity; seeds 0 and 1 are made by parity_cpu.sh);
#   EUCLID walker_walk fine-tuning from those snapshots:   results/walker10k/euclid_finetune_walker_walk_sN;
#   TD-MPC as published (method default):                 results/walker10k/tdmpc_walker_{stand,walk}_sN;
#   TD-MPC, no schedules (--variant no-schedules):          results/tdmpc/walker_{stand,walk}_cpu*_s{0,1} (older runs)
#                                                           and results/parity/tdmpc_walker_stand_fp32_s2, plus
#                                                           results/walker10k/tdmpc_noschedules_walker_walk_s2 here, with the
#                                                           older runs' terminal value (the mean action: terminal_noise=false).
# Two runs at a time, one thread each, from a fixed checkout CODE (a git worktree); each finished run is committed.
#   bash tools/experiments/walker10k_cpu.sh CODE_DIR [JOB ...]     (default: all jobs; rerunning resumes or skips)
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd); CODE=${1:?usage: walker10k_cpu.sh CODE_DIR [JOB ...]}; shift
PY=${PY:-$ROOT/.venv/bin/python}; P=$ROOT/results/parity; R=$ROOT/results/walker10k; L=$ROOT/logs/walker10k
mkdir -p "$P" "$R" "$L" "$ROOT/logs/parity"
euclid() { (cd "$CODE" && OMP_NUM_THREADS=1 MUJOCO_GL=egl "$PY" -c "from euclid_nb.cli import main; main()" "$@" --set train.threads=1); }  # a log file gets one plain line per episode
commit() { (flock 9; cd "$ROOT" && git add "$1" "$2" && git commit -qm "Finished runs: ${1#$ROOT/results/}" -- "$1" "$2") 9>"$ROOT/.git/parity.lock"; }
run() { local dir=$1 log=$2; shift 2; euclid "$@" --out "$dir" > "$log" 2>&1 && commit "$dir" "$log"; }
tdmpc() { local task=$1 s=$2; run "$R/tdmpc_${task}_s$s" "$L/tdmpc_${task}_s$s.log" \
  train --agent tdmpc --task "$task" --profile cpu --seed "$s" --frames 10000; }
tdmpc_noschedules() { local task=$1 s=$2; run "$R/tdmpc_noschedules_${task}_s$s" "$L/tdmpc_noschedules_${task}_s$s.log" \
  train --agent tdmpc --variant no-schedules --task "$task" --profile cpu --seed "$s" --frames 10000 --set planner.terminal_noise=false; }
ftwalk() { local s=$1; run "$R/euclid_finetune_walker_walk_s$s" "$L/euclid_finetune_walker_walk_s$s.log" \
  finetune --snapshot "$P/pretrain_walker_fp32_s$s/snapshot_20000.pt" --task walker_walk --profile cpu --seed "$s" --frames 10000; }
chain() { local s=$1 pt=pretrain_walker_fp32_s$1 ft=finetune_walker_stand_fp32_s$1
  run "$P/$pt" "$ROOT/logs/parity/$pt.log" pretrain --agent euclid --explore disagreement --domain walker --profile cpu \
    --seed "$s" --frames 20000 --set pretrain.snapshot_frames=20000 --set train.precision=fp32 &&
  run "$P/$ft" "$ROOT/logs/parity/$ft.log" finetune --snapshot "$P/$pt/snapshot_20000.pt" --task walker_stand --profile cpu \
    --seed "$s" --frames 10000 --set train.precision=fp32 && ftwalk "$s"; }
export -f euclid commit run tdmpc tdmpc_noschedules ftwalk chain; export ROOT CODE PY P R L
JOBS=("$@"); [ ${#JOBS[@]} -gt 0 ] || JOBS=("chain 2" "tdmpc walker_stand 0" "tdmpc walker_walk 0" "tdmpc walker_stand 1"
  "tdmpc walker_walk 1" "tdmpc walker_stand 2" "tdmpc walker_walk 2" "ftwalk 0" "ftwalk 1" "tdmpc_noschedules walker_walk 2")
printf '%s\n' "${JOBS[@]}" | xargs -P 2 -I{} bash -c '{}'

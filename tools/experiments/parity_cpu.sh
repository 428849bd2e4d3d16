#!/usr/bin/env bash
# Learning parity of the precision setting (issue 11): fp32 against bf16 updates (train.precision), cpu profile, walker.
#   TD-MPC from scratch on walker_stand, 20k frames, seeds 0-2 (fp32 seeds 0 and 1 are results/tdmpc/walker_stand_cpu_s{0,1},
#   made by the same fp32 code path: smoke runs of the old and the new code give identical eval.csv);
#   EUCLID: 20k reward-free pre-training frames, then 10k fine-tuning frames on walker_stand, seeds 0-1, per precision.
# Two runs at a time, one thread each, from a fixed checkout CODE (a git worktree), so that editing the working tree
# never changes a run that starts later. Each finished run is committed. Rerunning resumes or skips what is done.
#   bash tools/experiments/parity_cpu.sh CODE_DIR [JOB ...]   (a JOB is e.g. "euclid_chain bf16 1"; none: all of them)
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd); CODE=${1:?usage: parity_cpu.sh CODE_DIR (a checkout of this project)}
PY=${PY:-$ROOT/.venv/bin/python}; R=$ROOT/results/parity; L=$ROOT/logs/parity; mkdir -p "$R" "$L"
euclid() { (cd "$CODE" && OMP_NUM_THREADS=1 MUJOCO_GL=egl "$PY" -c "from euclid_nb.cli import main; main()" "$@" --no-progress --set train.threads=1); }
commit() { (flock 9; cd "$ROOT" && git add "results/parity/$1" "logs/parity/$1.log" && git commit -qm "Finished runs: parity/$1" -- "results/parity/$1" "logs/parity/$1.log") 9>"$ROOT/.git/parity.lock"; }
tdmpc() { local p=$1 s=$2 n=tdmpc_walker_stand_${1}_s$2
  euclid train --agent tdmpc --task walker_stand --profile cpu --seed "$s" --frames 20000 --set train.precision="$p" --out "$R/$n" > "$L/$n.log" 2>&1 && commit "$n"; }
euclid_chain() { local p=$1 s=$2 pt=pretrain_walker_${1}_s$2 ft=finetune_walker_stand_${1}_s$2
  euclid pretrain --agent euclid --explore disagreement --domain walker --profile cpu --seed "$s" --frames 20000 \
    --set pretrain.snapshot_frames=20000 --set train.precision="$p" --out "$R/$pt" > "$L/$pt.log" 2>&1 && commit "$pt" &&
  euclid finetune --snapshot "$R/$pt/snapshot_20000.pt" --task walker_stand --profile cpu --seed "$s" --frames 10000 \
    --set train.precision="$p" --out "$R/$ft" > "$L/$ft.log" 2>&1 && commit "$ft"; }
export -f euclid commit tdmpc euclid_chain; export ROOT CODE PY R L
shift
JOBS=("$@"); [ ${#JOBS[@]} -gt 0 ] || JOBS=("tdmpc fp32 2" "tdmpc bf16 0" "tdmpc bf16 1" "tdmpc bf16 2"
                                           "euclid_chain fp32 0" "euclid_chain bf16 0" "euclid_chain fp32 1" "euclid_chain bf16 1")
printf '%s\n' "${JOBS[@]}" | xargs -P 2 -I{} bash -c '{}'

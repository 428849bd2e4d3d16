#!/usr/bin/env bash
# Remove what a stopped sweep leaves that no later sweep can use, under results/EXPERIMENT:
# - an untracked run folder with nothing to resume or keep (no checkpoint.pt, done.json or zero_shot.json), and its .log:
#   a run stopped in its start-up, before its first checkpoint;
# - an untracked .log whose run folder does not exist (a start that never made one), once it is 2 minutes old.
# Never a tracked file, nor a folder whose run is going (another process holds its .lock).
#   bash tools/tidy_runs.sh walker_cpubench            # --dry-run: only say what it would remove
set -euo pipefail
cd "${RESULTS_REPO:-$(dirname "$0")/..}"  # RESULTS_REPO: the checkout whose results/ it works on, when this copy is a frozen worktree (tools/sweep_session.sh)
exp=${1:?usage: tidy_runs.sh EXPERIMENT [--dry-run]}
dry=${2:-}
[ -z "$dry" ] || [ "$dry" = --dry-run ] || { echo "tidy_runs: $dry: the only option is --dry-run" >&2; exit 2; }
[ -d "results/$exp" ] || { echo "tidy_runs: no results/$exp" >&2; exit 2; }
tracked() { [ -n "$(git ls-files -- "$1")" ]; }
remove() { if [ -n "$dry" ]; then echo "tidy_runs: would remove $1 ($2)"; else rm -rf -- "$1"; echo "tidy_runs: removed $1 ($2)"; fi; }

for d in results/"$exp"/*/; do
  d=${d%/}
  tracked "$d" && continue
  [ -e "$d/checkpoint.pt" ] || [ -e "$d/done.json" ] || [ -e "$d/zero_shot.json" ] && continue
  [ -e "$d/.lock" ] && ! flock -n "$d/.lock" true && continue  # its run is going
  remove "$d" "nothing to resume"
  [ -f "$d.log" ] && ! tracked "$d.log" && remove "$d.log" "the log of a run with nothing to resume"
done
for f in results/"$exp"/*.log; do
  [ -f "$f" ] && [ ! -d "${f%.log}" ] || continue
  tracked "$f" && continue
  [ -n "$(find "$f" -mmin +2)" ] || continue  # a run starting now writes its log before its folder
  remove "$f" "no run folder"
done
exit 0

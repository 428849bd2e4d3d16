#!/usr/bin/env bash
# Commit the finished runs of an experiment under results/ (each run's folder and its .log), in batches: one commit per
# pass for every run finished since the last (issue 42: not one commit a run).
#   bash tools/commit_runs.sh walker_cpubench          # a pass every COMMIT_EVERY seconds (default 1800) until stopped (Ctrl-C)
#   bash tools/commit_runs.sh walker_cpubench --once   # one pass (tools/sweep_session.sh runs one when its sweep ends)
# A run is finished when euclid_nb.run.rundir.done_summary says so: a done.json, or a zero_shot.json with every task its
# config.json names (the sweep's own rule).
# Checkpoints and other ignored files stay out (.gitignore). Commits take the lock .git/runs.lock, which anything
# else committing in the same checkout should take too (flock .git/runs.lock git commit ...).
set -euo pipefail
cd "${RESULTS_REPO:-$(dirname "$0")/..}"  # RESULTS_REPO: the checkout whose results/ it works on, when this copy is a frozen worktree (tools/sweep_session.sh)
exp=${1:?usage: commit_runs.sh EXPERIMENT [--once]}
once=${2:-}
[ -d "results/$exp" ] || { echo "commit_runs: no results/$exp" >&2; exit 2; }
py=${PYTHON:-python3}; [ -z "${PYTHON:-}" ] && [ -x .venv/bin/python ] && py=.venv/bin/python  # PYTHON=...: another interpreter
"$py" -c 'import euclid_nb.run.rundir' 2>/dev/null || { echo "commit_runs: $py cannot import euclid_nb (run bash tools/setup.sh, or set PYTHON)" >&2; exit 2; }
lock=$(git rev-parse --git-dir)/runs.lock

finished() {  # prints euclid_nb.run.rundir.done_summary of a run folder ("N frames, S s", "N tasks zero-shot, S s"), or nothing
  [ -f "$1/done.json" ] || [ -f "$1/zero_shot.json" ] || return 0  # a run still going: no Python started for it
  "$py" -c 'import sys; from euclid_nb.run.rundir import done_summary; print(done_summary(sys.argv[1]) or "")' "$1"
}

while true; do
  names=(); paths=(); infos=()
  for d in results/"$exp"/*/; do
    d=${d%/}
    [ -n "$(git status --porcelain -- "$d" "$d.log")" ] || continue
    info=$(finished "$d"); [ -n "$info" ] || continue
    names+=("$(basename "$d")"); infos+=("$(basename "$d") ($info)"); paths+=("$d"); [ -f "$d.log" ] && paths+=("$d.log")
  done
  if [ ${#names[@]} -gt 0 ]; then
    (
      flock 9
      git add -- "${paths[@]}"
      if [ ${#names[@]} -eq 1 ]; then msg="$exp: ${infos[0]} finished"
      else msg="$exp: ${#names[@]} runs finished"$'\n\n'"$(printf '%s\n' "${infos[@]}")"; fi
      git commit -q -m "$msg" -- "${paths[@]}"
      echo "$(date +%T) committed ${#names[@]} run(s): ${names[*]}"
    ) 9>"$lock"
  fi
  [ "$once" = --once ] && break
  sleep "${COMMIT_EVERY:-1800}"
done

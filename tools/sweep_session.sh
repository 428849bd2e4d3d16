#!/usr/bin/env bash
# A session's share of a long study: a sweep with a deadline, from a frozen copy of the code, and its runs committed.
#   bash tools/sweep_session.sh experiments/walker_cpubench.toml 18:20 [WORKERS]
# - The code the runs import, and the manifest, are a git worktree of HEAD in /tmp/sweep_code (edits and exports made
#   in this checkout during the session do not reach runs started later); results still go to this checkout's results/.
# - The sweep (`euclid sweep --root results --deadline WHEN --fill-idle`) starts only runs expected to end before WHEN and
#   stops the rest at WHEN; give WHEN about 10 minutes before the session stops, so the last commits land. A slot that
#   no run can use before WHEN runs a head start of a held run (--fill-idle), which a later session resumes if it has
#   these files (a fresh clone drops it).
# - tools/commit_runs.sh commits each finished run with its log as it finishes.
# Both go on in the background with nohup; their logs are in /tmp/sweep_session/. Stop: kill the PIDs it prints.
set -euo pipefail
cd "$(dirname "$0")/.."
manifest=${1:?usage: sweep_session.sh MANIFEST DEADLINE [WORKERS]}
deadline=${2:?usage: sweep_session.sh MANIFEST DEADLINE [WORKERS]}
workers=${3:-2}
[ -f "$manifest" ] || { echo "sweep_session: no manifest $manifest" >&2; exit 2; }
[ -x .venv/bin/python ] || { echo "sweep_session: no .venv; run bash tools/setup.sh first" >&2; exit 2; }
exp=$(.venv/bin/python -c "import sys, tomllib; print(tomllib.load(open(sys.argv[1], 'rb'))['id'])" "$manifest")
here=$(pwd); code=/tmp/sweep_code; logs=/tmp/sweep_session
mkdir -p "$logs" "results/$exp"
# check the arguments the way the sweep will before anything starts (bad input: one line, exit 2)
.venv/bin/python -m euclid_nb.cli sweep "$manifest" --root results --deadline "$deadline" --fill-idle --dry-run > /dev/null
git worktree remove --force "$code" 2>/dev/null || rm -rf "$code"
git worktree prune
git worktree add -q --detach "$code" HEAD
echo "sweep_session: code at $(git -C "$code" log --oneline -1)"
cd "$code"
PYTHONPATH="$code" MUJOCO_GL=${MUJOCO_GL:-egl} nohup "$here/.venv/bin/python" -m euclid_nb.cli sweep "$code/$manifest" \
  --root "$here/results" --workers "$workers" --deadline "$deadline" --fill-idle >> "$logs/sweep.log" 2>&1 < /dev/null &
echo "sweep_session: sweep pid $! (log $logs/sweep.log)"
cd "$here"
nohup bash tools/commit_runs.sh "$exp" >> "$logs/commit.log" 2>&1 < /dev/null &
echo "sweep_session: commits pid $! (log $logs/commit.log)"

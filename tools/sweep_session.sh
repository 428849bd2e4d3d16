#!/usr/bin/env bash
# A session's share of a long study: a sweep with a deadline, from a frozen copy of the code, and its runs committed.
#   bash tools/sweep_session.sh experiments/walker_cpubench.toml 18:20 [WORKERS [SWEEP OPTIONS...]]
#   bash tools/sweep_session.sh experiments/walker_cpubench.toml 18:20 2 --stage 1   # only stage 1's runs (--only GLOBS too)
#   bash tools/sweep_session.sh experiments/walker_cpubench.toml 18:20 2 --grace 10m # a run ending by 18:30 finishes (nothing starts after 18:20)
# - The code the runs import, and the manifest, are a git worktree of HEAD in /tmp/sweep_code/EXPERIMENT-HHMMSS-PID (edits and
#   exports made in this checkout during the session do not reach runs started later); results still go to this
#   checkout's results/. Two sessions can run at once (of two experiments, or of one with --only picking other runs),
#   each pinned to its own core:
#     taskset -c 0 bash tools/sweep_session.sh experiments/a.toml 18:20 1 & taskset -c 1 bash tools/sweep_session.sh experiments/b.toml 18:20 1
#   (a sweep counts the cores it may use, so each gets one thread a run).
# - The sweep (`euclid sweep --root results --deadline WHEN --fill-idle`) starts only runs expected to end before WHEN and
#   stops the rest at WHEN; give WHEN about 10 minutes before the session stops, so the last commits land (with --grace D,
#   WHEN + D: a run that its own rate says ends within D after WHEN goes on to its end). A slot that
#   no run can use before WHEN runs a head start of a held run (--fill-idle), which a later session resumes if it has
#   these files (a fresh clone drops it).
# - tools/commit_runs.sh commits the finished runs with their logs, all those finished since its last pass in one commit, every
#   COMMIT_EVERY seconds (default 1800); when the sweep ends, the loop stops, a last
#   pass commits what finished, and tools/tidy_runs.sh removes the folders and logs of starts that kept nothing.
# Both go on in the background with nohup; their logs are in /tmp/sweep_session/EXPERIMENT-HHMMSS-PID/. Stop: kill the PIDs it prints.
set -euo pipefail
cd "$(dirname "$0")/.."
manifest=${1:?usage: sweep_session.sh MANIFEST DEADLINE [WORKERS]}
deadline=${2:?usage: sweep_session.sh MANIFEST DEADLINE [WORKERS]}
workers=${3:-2}
shift $(( $# < 3 ? $# : 3 ))  # what is left goes to euclid sweep as it is (--stage, --only)
[ -f "$manifest" ] || { echo "sweep_session: no manifest $manifest" >&2; exit 2; }
[ -x .venv/bin/python ] || { echo "sweep_session: no .venv; run bash tools/setup.sh first" >&2; exit 2; }
exp=$(.venv/bin/python -c "import sys, tomllib; print(tomllib.load(open(sys.argv[1], 'rb'))['id'])" "$manifest")
here=$(pwd); stamp=$(date +%H%M%S)-$$; code=/tmp/sweep_code/$exp-$stamp; logs=/tmp/sweep_session/$exp-$stamp
mkdir -p "$logs" "results/$exp" "$(dirname "$code")"
# check the arguments the way the sweep will before anything starts (bad input: one line, exit 2)
.venv/bin/python -m euclid_nb.cli sweep "$manifest" --root results --deadline "$deadline" --fill-idle "$@" --dry-run > /dev/null
git worktree prune
git worktree add -q --detach "$code" HEAD
echo "sweep_session: code at $(git -C "$code" log --oneline -1)"
cd "$code"
PYTHONPATH="$code" MUJOCO_GL=${MUJOCO_GL:-egl} nohup "$here/.venv/bin/python" -m euclid_nb.cli sweep "$code/$manifest" \
   --root "$here/results" --workers "$workers" --deadline "$deadline" --fill-idle "$@" >> "$logs/sweep.log" 2>&1 < /dev/null &
sweep_pid=$!
echo "sweep_session: sweep pid $sweep_pid (log $logs/sweep.log)"
cd "$here"
# the commit loop and the tidy-up run from the frozen copy too (its scripts and its euclid_nb; PYTHONSAFEPATH: not the
# checkout that is their working folder), so that edits and
# exports in this checkout during the session (a module moved, a script rewritten) cannot break them
frozen() { RESULTS_REPO="$here" PYTHONPATH="$code" PYTHONSAFEPATH=1 PYTHON="$here/.venv/bin/python" bash "$code/tools/$1" "${@:2}"; }
export -f frozen; export here code
nohup bash -c 'frozen commit_runs.sh "$1"' _ "$exp" >> "$logs/commit.log" 2>&1 < /dev/null &
commit_pid=$!
echo "sweep_session: commits pid $commit_pid (log $logs/commit.log)"
# when the sweep ends: stop the commit loop, commit what finished last, remove the start-ups that kept nothing
nohup bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 10; done; kill "$2" 2>/dev/null || true
  frozen commit_runs.sh "$3" --once; frozen tidy_runs.sh "$3"; echo "$(date +%T) sweep ended; committed and tidied"' \
  _ "$sweep_pid" "$commit_pid" "$exp" >> "$logs/commit.log" 2>&1 < /dev/null &
echo "sweep_session: after the sweep, pid $! commits its last runs and runs tools/tidy_runs.sh $exp"

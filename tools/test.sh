#!/usr/bin/env bash
# The project's test command: execute every notebook (cells flagged `#| notest` are skipped), then pytest tests/.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x .venv/bin/python ] && . .venv/bin/activate
export MUJOCO_GL=${MUJOCO_GL:-egl}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}  # one torch thread per notebook or test worker: two workers on two cores, not four threads fighting over them
nbdev-test --n-workers 2 --timing
python -m pytest -q -n 2 --dist loadfile --durations=12 tests  # two test files at a time (pytest-xdist); a file's tests share one process, so its fixtures run once; the 12 slowest printed, to keep CI under 20 minutes

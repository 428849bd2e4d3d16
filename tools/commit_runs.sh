#!/usr/bin/env bash
# Commit each finished run of an experiment under results/ (its folder and its .log) as it finishes, one commit a run.
#   bash tools/commit_runs.sh walker_cpubench          # every 60 s until stopped (Ctrl-C); --once: one pass
# A run is finished when its folder has done.json, or a zero_shot.json with every task its config.json names.
# Checkpoints and other ignored files stay out (.gitignore). Commits take the lock .git/runs.lock, which anything
# else committing in the same checkout should take too (flock .git/runs.lock git commit ...).
set -euo pipefail
cd "$(dirname "$0")/.."
exp=${1:?usage: commit_runs.sh EXPERIMENT [--once]}
once=${2:-}
[ -d "results/$exp" ] || { echo "commit_runs: no results/$exp" >&2; exit 2; }
py=python3; [ -x .venv/bin/python ] && py=.venv/bin/python
lock=$(git rev-parse --git-dir)/runs.lock

finished() {  # prints "N frames, S s" of a finished run folder (a zero-shot run: "N tasks zero-shot, S s"), or nothing
  "$py" - "$1" <<'EOF'
import json, sys
from pathlib import Path
d = Path(sys.argv[1])
try:
    if (d / "done.json").exists():
        j = json.loads((d / "done.json").read_text()); print(f'{j.get("frames", "?")} frames, {round(j.get("wall_s") or 0)} s')
    elif (d / "zero_shot.json").exists():
        cfg, res = (json.loads((d / f).read_text()) for f in ("config.json", "zero_shot.json"))
        if set(cfg["tasks"]) <= set(res["tasks"]): print(f'{len(res["tasks"])} tasks zero-shot, {round(res.get("wall_s") or 0)} s')
except (OSError, ValueError, KeyError): pass
EOF
}

while true; do
  for d in results/"$exp"/*/; do
    d=${d%/}
    [ -n "$(git status --porcelain -- "$d" "$d.log")" ] || continue
    info=$(finished "$d"); [ -n "$info" ] || continue
    name=$(basename "$d")
    (
      flock 9
      git add -- "$d" $( [ -f "$d.log" ] && echo "$d.log" )
      git commit -q -m "$exp: $name finished ($info)" -- "$d" $( [ -f "$d.log" ] && echo "$d.log" )
      echo "$(date +%T) committed $name ($info)"
    ) 9>"$lock"
  done
  [ "$once" = --once ] && break
  sleep 60
done

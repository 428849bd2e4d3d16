#!/usr/bin/env bash
# A queue worker: pops the first line of QUEUE (a file of shell commands, one per line) under a lock and runs it,
# until the queue is empty. Start several workers on one queue to run its commands side by side.
# Usage: tools/experiments/worker.sh QUEUE [LOG]
set -uo pipefail
cd "$(dirname "$0")/../.."
. .venv/bin/activate
queue=$1; log=${2:-/dev/stdout}
while true; do
  cmd=$(flock "$queue.lock" bash -c 'head -n1 "$0"; sed -i 1d "$0"' "$queue")
  [ -z "$cmd" ] && break
  echo "[$(date +%T)] start: $cmd" >> "$log"
  bash -c "$cmd"; rc=$?
  echo "[$(date +%T)] rc=$rc: $cmd" >> "$log"
done

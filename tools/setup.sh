#!/usr/bin/env bash
# Creates .venv and installs euclid_nb with its dev and ray extras on the CPU torch wheel (ray: `euclid sweep --backend
# ray`, which the tests run; about 2.1 GB installed, 2-5 minutes on this project's machine).
# On a GPU machine, install the CUDA torch build you want first (e.g. `pip install torch`), then `pip install -e ".[dev,ray]"`.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
[ -x .venv/bin/python ] || "$PY" -m venv .venv
. .venv/bin/activate
pip install -q --upgrade pip
python -c "import torch" 2>/dev/null || pip install -q torch==2.13.0
pip install -q -e ".[dev,ray]"
echo "euclid_nb installed in $(pwd)/.venv (torch $(python -c 'import torch; print(torch.__version__)'))"

"""Execute experiment notebooks as a reader would and store their outputs: figures are rendered into figures/.

    python tools/run_notebook.py nbs/21_euclid_walker_small.ipynb [more notebooks...] [--timeout 1800]

Unlike `nbdev-test` (which sets IN_TEST, so notebooks never write tracked files), this runs with IN_TEST unset, in
the notebook's folder, and writes every executed cell's outputs back into the notebook. Cells flagged `#| notest`
(the heavy ones: long trainings, timing runs) are not executed and keep the outputs they stored. Then run
`nbdev-clean` on the notebook before committing.
"""
import argparse, copy, json, os, sys, time
from pathlib import Path
import nbformat
from nbclient import NotebookClient

def _skipped(cell) -> bool:
    flags = [l.strip().replace(" ", "") for l in cell.source.splitlines() if l.strip().startswith("#|")]
    return any(f in ("#|notest", "#|eval:false") for f in flags)

def run(path: Path, timeout: int) -> float:
    nb = nbformat.read(path, as_version=4)
    run_nb = copy.deepcopy(nb)
    run_nb.cells = [c for c in run_nb.cells if not (c.cell_type == "code" and _skipped(c))]
    env = {k: v for k, v in os.environ.items() if k != "IN_TEST"}
    os.environ.pop("IN_TEST", None)
    t0 = time.time()
    NotebookClient(run_nb, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}}).execute()
    done = {c.id: c for c in run_nb.cells if c.cell_type == "code"}
    for c in nb.cells:
        if c.cell_type == "code" and c.id in done:
            c.outputs, c.execution_count = done[c.id].outputs, done[c.id].execution_count
    nbformat.write(nb, path)
    os.environ.update(env)
    return time.time() - t0

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="+")
    ap.add_argument("--timeout", type=int, default=1800, help="seconds per cell (default 1800)")
    a = ap.parse_args()
    for p in map(Path, a.notebooks):
        if not p.is_file() or p.suffix != ".ipynb": sys.exit(f"run_notebook: {p} is not a notebook")
        print(f"{p}: executed in {run(p, a.timeout):.0f} s", flush=True)

"""Run the `euclid` command with a fault injected at an exact point, then die as `kill -9` does (SIGKILL to itself).

    python tests/fault_run.py POINT -- <euclid arguments>

POINT is `kind:target:n`, the n-th (1-based) occurrence of:
  save_half:NAME:n      a torch.save into NAME (e.g. checkpoint.pt): half its bytes reach the disk, then the kill
  before_rename:NAME:n  an atomic rename onto NAME: the temporary file is complete, the rename never happens
  after_rename:NAME:n   right after a file NAME was renamed into place (e.g. a snapshot, before the checkpoint)
  eval::n               the n-th evaluation has run, its row is not written yet
  csv_rewrite:NAME:n    a CSV log NAME is rewritten with a wider header: the temporary file is written, not renamed
  episode::n            right after the n-th train.csv row was appended
  pause_episode::n      after the n-th train.csv row: sleep (holding the run folder) until killed from outside
Used by tests/test_faults.py (in a forked process: `install(POINT)`, then `euclid`; tests/forked.py); not part of the library.
"""
import io, os, signal, sys, time
from pathlib import Path

def die(): os.kill(os.getpid(), signal.SIGKILL)

def install(point: str):
    "Patch this process so that it dies at POINT (see above)."
    kind, target, n = point.split(":"); n = int(n)
    count = {"n": 0}
    def hit() -> bool:
        count["n"] += 1; return count["n"] == n

    import torch, euclid_nb.run.train as train
    try: import euclid_nb.run.rundir as rundir
    except ImportError: rundir = train  # the code before euclid_nb.run.rundir (to measure what the faults did there)
    real_save, real_replace = torch.save, os.replace
    name_of = lambda f: Path(getattr(f, "name", f)).name
    if kind == "save_half":
        def save(obj, f, *a, **k):
            if name_of(f).startswith(target) and hit():
                buf = io.BytesIO(); real_save(obj, buf, *a, **k); data = buf.getvalue()
                if hasattr(f, "write"): f.write(data[:len(data) // 2]); f.flush()
                else: Path(f).write_bytes(data[:len(data) // 2])
                die()
            return real_save(obj, f, *a, **k)
        torch.save = save
    elif kind in ("before_rename", "after_rename"):
        def replace(src, dst, *a, **k):
            mine = Path(dst).name == target and hit()
            if mine and kind == "before_rename": die()
            real_replace(src, dst, *a, **k)
            if mine: die()
        os.replace = replace
    elif kind == "eval":
        real_eval = train.evaluate
        def evaluate(*a, **k):
            r = real_eval(*a, **k)
            if hit(): die()
            return r
        train.evaluate = evaluate
    elif kind == "csv_rewrite":
        real_write = rundir.atomic_write
        def atomic_write(path, data):
            if Path(path).name == target and hit():
                rundir.tmp_path(path).write_bytes(data.encode() if isinstance(data, str) else data); die()
            return real_write(path, data)
        rundir.atomic_write = atomic_write
    elif kind in ("episode", "pause_episode"):
        real_append = rundir.CSVLog.append
        def append(self, row):
            real_append(self, row)
            if self.path.name == "train.csv" and hit():
                if kind == "episode": die()
                print("paused", flush=True); time.sleep(600)
        rundir.CSVLog.append = append
    else: sys.exit(f"unknown fault kind {kind!r}")

def main():
    point, rest = sys.argv[1], sys.argv[sys.argv.index("--") + 1:]
    install(point)
    from euclid_nb.cli import main as euclid
    euclid(rest)

if __name__ == "__main__": main()

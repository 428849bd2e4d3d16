"""`euclid` in processes forked from one that has imported torch, dm_control and the library already (a forkserver).

Each run is still a process of its own: its own exit status (a SIGKILL reads -9), stdout, stderr, working folder and
environment, so the fault tests kill real processes. What it saves is the imports, about two thirds of a smoke run's
cost: the server imports them once per test process, each run forks from it.
"""
import io, multiprocessing, os, subprocess, sys, tempfile
from pathlib import Path

PRELOAD = ["torch", "torch._dynamo", "euclid_nb.cli", "euclid_nb.run.train", "fault_run"]  # torch.optim's first step imports _dynamo
_ctx = None

def _context():
    global _ctx
    if _ctx is None:
        for k, v in (("MUJOCO_GL", "egl"), ("OMP_NUM_THREADS", "1")): os.environ.setdefault(k, v)  # read by the server's imports
        _ctx = multiprocessing.get_context("forkserver"); _ctx.set_forkserver_preload(PRELOAD)
    return _ctx

def _child(argv, fault, cwd, env, out_path, err_path):
    "In the forked process: its folder, environment and output files, the fault if any, then `euclid` itself."
    os.chdir(cwd); os.environ.update(env)
    for fd, path in ((1, out_path), (2, err_path)):
        f = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC); os.dup2(f, fd); os.close(f)
    sys.stdout = io.TextIOWrapper(io.FileIO(1, "w", closefd=False), line_buffering=True)
    sys.stderr = io.TextIOWrapper(io.FileIO(2, "w", closefd=False), line_buffering=True)
    if fault:
        import fault_run; fault_run.install(fault)
    from euclid_nb.cli import main
    main(list(argv))

def run_euclid(argv, fault=None, cwd=None, env=None, timeout=600) -> subprocess.CompletedProcess:
    "Run `euclid ARGV` (with the fault point `fault` of tests/fault_run.py) in a forked process; its status and output."
    with tempfile.TemporaryDirectory() as d:
        out, err = Path(d) / "out", Path(d) / "err"
        out.touch(); err.touch()  # a child that dies before it writes leaves them empty
        p = _context().Process(target=_child, args=(list(argv), fault, str(cwd or os.getcwd()), dict(env or {}), out, err))
        p.start(); p.join(timeout)
        if p.exitcode is None:  # killed here it would read -9, as a fault's kill does: a hung run must fail the test instead
            p.kill(); p.join(); raise TimeoutError(f"euclid {' '.join(map(str, argv))} ran past {timeout} s:\n{err.read_text()[-2000:]}")
        return subprocess.CompletedProcess(["euclid", *argv], p.exitcode, out.read_text(), err.read_text())

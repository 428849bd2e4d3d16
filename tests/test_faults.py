"""Fault injection: runs killed at exact points resume (or restart) to exactly the uninterrupted run; one process per
run folder; every bad input is a clear message and a non-zero exit, never a traceback. Smoke profile throughout."""
import csv, io, json, os, re, shutil, signal, subprocess, sys, time
from pathlib import Path
import pytest, torch
from forked import run_euclid
from euclid_nb.run.rundir import held_by

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "OMP_NUM_THREADS": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
EUCLID = [sys.executable, "-c", "from euclid_nb.cli import main; main()"]

SCRATCH = ["train", "--agent", "tdmpc", "--task", "walker_stand", "--profile", "smoke", "--seed", "1"]
PRETRAIN = ["pretrain", "--agent", "euclid", "--domain", "walker", "--profile", "smoke", "--seed", "1"]
VOLATILE = {"wall_s", "fps"}  # wall-clock columns

def euclid(args, out, check=True, fault=None, fresh=False):
    """A run in a process of its own, forked from one with the imports done (tests/forked.py), killed at `fault` if given;
    `fresh`: a new Python process, as the `euclid` command starts."""
    args = [*args, "--out", str(out), "--no-progress"]
    r = subprocess.run([*EUCLID, *args], capture_output=True, text=True, env=ENV, cwd=ROOT) if fresh else \
        run_euclid(args, fault=fault, cwd=ROOT, env=ENV)
    if check: assert r.returncode == 0, r.stdout + r.stderr
    return r

def table(path):
    "A log's rows without its wall-clock columns."
    if not Path(path).exists(): return None
    return [{k: v for k, v in r.items() if k not in VOLATILE} for r in csv.DictReader(open(path))]

def same_run(a: Path, b: Path):
    "`b` holds exactly what the uninterrupted run `a` holds (logs up to wall-clock columns, snapshots byte for byte)."
    for log in ("eval.csv", "train.csv"): assert table(a / log) == table(b / log), log
    snaps = sorted(p.name for p in a.glob("snapshot_*.pt"))
    assert snaps == sorted(p.name for p in b.glob("snapshot_*.pt"))
    for s in snaps: assert (a / s).read_bytes() == (b / s).read_bytes(), s
    if (a / "head_selection.json").exists():
        assert json.loads((a / "head_selection.json").read_text())["zero_shot_returns"] == \
               json.loads((b / "head_selection.json").read_text())["zero_shot_returns"]
    assert not list(b.glob("*.tmp")), "stale temporary files"
    assert (b / "done.json").exists()

@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    """Uninterrupted runs, each a fresh `euclid` process (so the forked reruns are compared with what users run): TD-MPC
    from scratch, EUCLID pre-training, and fine-tuning from its snapshot."""
    d = tmp_path_factory.mktemp("baseline")
    euclid(SCRATCH, d / "scratch", fresh=True); euclid(PRETRAIN, d / "pretrain", fresh=True)
    euclid(finetune_args(d / "pretrain"), d / "finetune", fresh=True)
    return d

def finetune_args(pretrain_dir):
    return ["finetune", "--snapshot", str(pretrain_dir / "snapshot_400.pt"), "--task", "walker_walk", "--profile", "smoke", "--seed", "1"]

# kind of run, fault point (see tests/fault_run.py)
CASES = [
    ("scratch", "save_half:checkpoint.pt:1"),       # half-way through the first torch.save: no checkpoint yet
    ("scratch", "save_half:checkpoint.pt:2"),       # half-way through the second: the first is intact
    ("scratch", "before_rename:checkpoint.pt:2"),   # just before the atomic rename
    ("scratch", "eval::2"),                         # during an evaluation
    ("scratch", "csv_rewrite:train.csv:1"),         # during a CSV header rewrite
    ("scratch", "episode::1"),                      # before the first checkpoint
    ("pretrain", "after_rename:snapshot_200.pt:1"), # right after a snapshot, before its checkpoint
    ("pretrain", "after_rename:snapshot_400.pt:1"), # after the last snapshot: earlier snapshots must not be rewritten
    ("finetune", "episode::1"),                     # during head selection
    ("finetune", "save_half:checkpoint.pt:2"),
]

@pytest.mark.parametrize("kind,fault", CASES)
def test_kill_then_rerun_equals_uninterrupted(baseline, tmp_path, kind, fault):
    args = {"scratch": SCRATCH, "pretrain": PRETRAIN, "finetune": finetune_args(baseline / "pretrain")}[kind]
    out = tmp_path / "run"
    r = euclid(args, out, check=False, fault=fault)
    assert r.returncode == -signal.SIGKILL, r.stdout + r.stderr
    r = euclid(args, out)
    same_run(baseline / kind, out)

@pytest.mark.parametrize("sig,code,word", [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")])
def test_ctrl_c_and_sigterm_say_how_to_resume(baseline, tmp_path, sig, code, word):
    out = tmp_path / "run"
    p = subprocess.Popen([*EUCLID, *SCRATCH, "--out", str(out), "--no-progress", "--frames", "4000"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    while not (out / "checkpoint.pt").exists() and p.poll() is None: time.sleep(0.05)
    masks = _signal_masks(p.pid)  # said on failure: a signal blocked in the child would let it run to its end (exit 0)
    p.send_signal(sig); _, err = p.communicate(timeout=60)
    assert p.returncode == code and f"{word} at frame" in err and "rerun the same command to resume" in err, (p.returncode, masks, err)
    assert "Traceback" not in err and "the last checkpoint (frame" in err, err
    frame = err.split("the last checkpoint (frame ")[1].split(")")[0]
    r = euclid([*SCRATCH, "--frames", "4000"], out, fault="episode::1", check=False)  # the rerun says where it goes on (issue 43)
    assert f"resuming from its checkpoint at frame {frame}" in r.stderr, r.stderr

def _signal_masks(pid) -> str:
    "The signal lines of /proc/PID/status (blocked, ignored, caught), or why not."
    try: return " ".join(l for l in Path(f"/proc/{pid}/status").read_text().splitlines() if l.startswith(("SigBlk", "SigIgn", "SigCgt")))
    except OSError as e: return f"no /proc/{pid}/status ({e.strerror})"

SWALLOWS_SIGNAL = """
import os, signal, sys, time
from euclid_nb.run.train import TrainLoop
end_episode = TrainLoop.end_episode
def swallowing(self, ep):  # at frame 300, the signal lands in code that catches everything (a library's `except BaseException`)
    if self.st.frame == 300:
        try: os.kill(os.getpid(), signal.{sig}); time.sleep(0.01)  # the handler raises in here
        except BaseException: print("swallowed", file=sys.stderr)
    return end_episode(self, ep)
TrainLoop.end_episode = swallowing
from euclid_nb.cli import main; main()
"""

@pytest.mark.parametrize("sig,code,word", [("SIGINT", 130, "interrupted"), ("SIGTERM", 143, "terminated")])
def test_a_stop_signal_whose_exception_is_swallowed_still_stops_the_run(tmp_path, sig, code, word):
    out = tmp_path / "run"
    r = subprocess.run([sys.executable, "-c", SWALLOWS_SIGNAL.format(sig=sig), *SCRATCH, "--out", str(out), "--no-progress", "--frames", "4000"],
                       capture_output=True, text=True, env=ENV, cwd=ROOT, timeout=300)
    assert r.returncode == code and "swallowed" in r.stderr and f"{word} at frame 300" in r.stderr, (r.returncode, r.stderr)
    assert "Traceback" not in r.stderr and not (out / "done.json").exists(), r.stderr

def test_one_process_per_run_folder(baseline, tmp_path):
    out = tmp_path / "run"
    a = subprocess.Popen([sys.executable, str(ROOT / "tests" / "fault_run.py"), "pause_episode::1", "--", *SCRATCH,
                          "--out", str(out), "--no-progress"], stdout=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    assert a.stdout.readline().strip() == "paused"  # A holds the folder
    r = euclid(SCRATCH, out, check=False)
    assert r.returncode == 2 and f"is in use by process {a.pid}" in r.stderr and "Traceback" not in r.stderr, r.stderr
    a.kill(); a.wait()  # a lock left by a dead process is taken over
    euclid(SCRATCH, out)
    same_run(baseline / "scratch", out)

def test_damaged_checkpoint_is_a_message_and_deleting_it_restarts(baseline, tmp_path):
    out = tmp_path / "run"
    euclid([*SCRATCH], out, check=False, fault="before_rename:checkpoint.pt:2")
    ck = out / "checkpoint.pt"; ck.write_bytes(ck.read_bytes()[:1000])
    r = euclid(SCRATCH, out, check=False)
    assert r.returncode == 2 and "is damaged" in r.stderr and "delete it and rerun" in r.stderr and "Traceback" not in r.stderr, r.stderr
    ck.unlink(); euclid(SCRATCH, out)  # following the advice works
    same_run(baseline / "scratch", out)

def test_a_log_that_is_not_utf8_does_not_block_the_resume(baseline, tmp_path):
    "Issue 43: a damaged (non-UTF-8) train.csv named no file and blocked a resume that the checkpoint could do."
    out = tmp_path / "run"
    euclid(SCRATCH, out, check=False, fault="before_rename:checkpoint.pt:2")  # the first checkpoint is intact
    (out / "train.csv").write_bytes(b"frame,episode\n\xff\xfe garbage\n")
    euclid(SCRATCH, out)  # resumes: the checkpoint's copy of the log replaces the damaged one
    same_run(baseline / "scratch", out)
    bad = tmp_path / "bad.toml"; bad.write_bytes(b'id = "x\xff"\n')
    r = subprocess.run([*EUCLID, "sweep", str(bad)], capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert r.returncode == 2 and f"{bad}: not UTF-8 text" in r.stderr and "Traceback" not in r.stderr, r.stderr

def test_a_finished_runs_damaged_logs_are_restored_or_reported(baseline, tmp_path):
    "Issue 43: done.json no longer outranks the logs: cut short, they come back from the final checkpoint; without one, the run says its final numbers are missing."
    out = tmp_path / "run"; shutil.copytree(baseline / "scratch", out)
    ev, tr = (out / "eval.csv").read_bytes(), (out / "train.csv").read_bytes()
    first_two = b"".join(ev.splitlines(keepends=True)[:2])  # the header and frame 0: a log cut short by a crash
    (out / "eval.csv").write_bytes(first_two); (out / "train.csv").write_bytes(tr[: len(tr) // 2])
    r = euclid(SCRATCH, out)
    assert "eval.csv: was cut short; restored from checkpoint.pt" in r.stderr and "train.csv: was cut short" in r.stderr, r.stderr
    assert (out / "eval.csv").read_bytes() == ev and (out / "train.csv").read_bytes() == tr
    (out / "checkpoint.pt").unlink(); (out / "eval.csv").write_bytes(first_two)
    r = euclid(SCRATCH, out)
    assert "ends at frame 0 but the run finished at frame 400" in r.stderr and "final numbers are missing" in r.stderr, r.stderr
    for bad in ('"x"', "7", '{"a": 1}'):  # a done.json of the wrong shape: one line, exit 2
        (out / "done.json").write_text(bad)
        r = euclid(SCRATCH, out, check=False)
        assert r.returncode == 2 and "done.json is damaged" in r.stderr and "Traceback" not in r.stderr, r.stderr

def _fresh_clone(tmp_path):
    clone = tmp_path / "clone"
    r = subprocess.run(["git", "clone", "-q", "--depth", "1", f"file://{ROOT}", str(clone)], capture_output=True, text=True)
    if r.returncode: pytest.skip(f"not a git checkout: {r.stderr.strip()}")
    return clone

def _start_then_stop(argv, cwd, ready, opening, timeout=240):
    "Start `euclid argv`, wait until `ready(pid)`, stop it by SIGINT then (a second start) by SIGTERM; each says how to resume."
    for sig, code in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):  # the second start finds the first's leftovers
        p = subprocess.Popen([*EUCLID, *argv], cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
        t0 = time.time()
        while p.poll() is None and not ready(p.pid) and time.time() - t0 < timeout: time.sleep(0.1)
        assert p.poll() is None, p.communicate()[1]
        p.send_signal(sig); said, err = p.communicate(timeout=120)
        assert p.returncode == code and "rerun the same command to resume" in err and "Traceback" not in err, err
        assert said.startswith(opening(sig)), said  # what runs, where and how long, before the first silent minutes (issue 43)

def test_demo_from_scratch_on_a_fresh_clone_gets_past_its_first_episode(tmp_path):
    clone = _fresh_clone(tmp_path)
    train_csv = clone / "runs" / "demo" / "pretrain_walker_s0" / "train.csv"
    lock = train_csv.parent / ".lock"
    def owns(pid):  # this process holds the folder and has written its first episode's row
        return (lock.exists() and lock.read_text().strip() == str(pid) and train_csv.exists()
                and train_csv.stat().st_mtime >= lock.stat().st_mtime and len(table(train_csv)) >= 1)
    _start_then_stop(["demo", "--from-scratch", "--no-progress", "--set", "env.episode_frames=40"], clone, owns,
                     lambda sig: f"euclid demo: {'resuming, ' if sig == signal.SIGTERM else ''}into {(clone / 'runs' / 'demo').resolve()}: ")

def test_the_tour_on_a_fresh_clone_starts_from_the_committed_snapshot_and_stops_its_runs(tmp_path):
    "Issue 43: `euclid demo` is a tour from a committed snapshot; a Ctrl-C stops its two runs too, and the same command resumes."
    clone = _fresh_clone(tmp_path)
    tour = clone / "runs" / "tour"
    logs = [tour / "finetune_walker_walk_s0.log", tour / "tdmpc_no-schedules_walker_walk_s0.log"]
    since = {}  # each start's own lines: the second start finds the first's in the logs
    def both_past_an_episode(pid):
        if pid not in since: since[pid] = {f: f.stat().st_size if f.exists() else 0 for f in logs}
        return all(f.exists() and re.search(r"frame \d+ episode", f.read_bytes()[since[pid][f]:].decode()) for f in logs)
    _start_then_stop(["demo", "--set", "env.episode_frames=40"], clone, both_past_an_episode,
                     lambda sig: f"euclid demo: {'resuming, ' if sig == signal.SIGTERM else ''}into {tour.resolve()}: a tour of EUCLID ")
    for f in logs:  # each run was stopped with the tour, at its last checkpoint, and no process holds its folder
        assert "terminated at frame" in f.read_text(), f.read_text()[-500:]
        assert not (f.with_suffix("") / ".lock").exists() or held_by(f.with_suffix("")) is None
    assert (tour / "inspect.json").exists()

# -- bad input: exit status and message, in-process (a traceback would fail the test as an exception)
from euclid_nb.cli import main

def cli(capsys, *argv):
    with pytest.raises(SystemExit) as e: main([*argv])
    return e.value.code, capsys.readouterr().err

@pytest.fixture
def snap_file(baseline, tmp_path):
    "A copy of the baseline's snapshot, edited by `edit(dict)`."
    def make(edit):
        s = torch.load(baseline / "pretrain" / "snapshot_400.pt", weights_only=True); edit(s)
        p = tmp_path / "edited.pt"; torch.save(s, p); return str(p)
    return make

BAD = [  # argv (without --out), expected code, a phrase of the message
    (["train", "--task", "walker_stand", "--frames", "0"], 2, "--frames: must be an int > 0"),
    (["pretrain", "--domain", "walker", "--frames", "-4"], 2, "--frames: must be an int > 0"),
    (["train", "--task", "walker_stand", "--profile", "cpu", "--set", "model.horizon=500"], 2, "model.horizon=500"),
    (["train", "--task", "walker_stand", "--set", "train.device=cuda"], 2, "no CUDA GPU"),
    (["pretrain", "--domain", "walker", "--set", "domain=bogus"], 2, "domain is set with --domain"),
    (["train", "--task", "walker_stand", "--set", "seed=3"], 2, "seed is set with --seed"),
    (["train", "--task", "walker_stand", "--set", "task=walker_run"], 2, "task is set with --task"),
    (["train", "--task", "walker_stand", "--set", "method=ddpg"], 2, "method is set with --agent"),
    (["train", "--task", "walker_stand", "--set", "profile=paper"], 2, "profile is set with --profile"),
    (["train", "--task", "walker_stand", "--set", "planner.temperature=inf"], 2, "planner.temperature: must be a finite number"),
    (["train", "--task", "walker_stand", "--set", "model.rho=nan"], 2, "model.rho"),
]

@pytest.mark.parametrize("argv,code,phrase", BAD)
def test_bad_input(capsys, tmp_path, argv, code, phrase):
    out = tmp_path / "run"
    got, err = cli(capsys, *argv, "--profile", "smoke", "--out", str(out), "--no-progress") if "--profile" not in argv \
        else cli(capsys, *argv, "--out", str(out), "--no-progress")
    assert got == code and phrase in err, err
    assert not out.exists(), "a refused run leaves no files"

def test_bad_out_folders(capsys, tmp_path, monkeypatch, baseline):
    f = tmp_path / "file"; f.write_text("x")
    shutil.copytree(baseline / "scratch", tmp_path / "finished")
    for out, phrase in ((f, "is a file"), (f / "run", "which is a file"), ("", "--out is empty"),
                        (tmp_path / ("x" * 300) / "run", "at most 255")):  # a name over the limit was a traceback
        code, err = cli(capsys, *SCRATCH, "--out", str(out), "--no-progress")
        assert code == 2 and phrase in err, err
    def denied(self, *a, **k): raise PermissionError(13, "Permission denied", str(self))
    monkeypatch.setattr(Path, "mkdir", denied)  # a read-only place (root ignores chmod, so the OS error is simulated)
    code, err = cli(capsys, *SCRATCH, "--out", str(tmp_path / "ro" / "run"), "--no-progress")
    assert code == 2 and "cannot write the run folder" in err and "Permission denied" in err, err
    code, err = cli(capsys, *SCRATCH, "--out", str(tmp_path / "finished"), "--no-progress")  # a finished run, read-only: nothing to do
    assert code == 0 and "already finished (400 frames); nothing to do" in err and "Permission denied" in err, err

def test_a_failed_start_leaves_nothing_and_the_retry_runs(capsys, tmp_path):
    out = tmp_path / "run"
    code, err = cli(capsys, *SCRATCH, "--set", "train.device=cuda", "--out", str(out), "--no-progress")
    assert code == 2 and not out.exists(), err
    main([*SCRATCH, "--out", str(out), "--no-progress"]); assert (out / "done.json").exists()

@pytest.mark.parametrize("edit,phrase", [
    (lambda s: s.update(obs_dim=-1), "obs_dim must be a positive int, got -1"),
    (lambda s: s.update(obs_dim="24"), "obs_dim must be a positive int, got '24'"),
    (lambda s: s.update(domain="bogus"), "domain must be one of"),
    (lambda s: s.update(format="other/1"), "not a euclid_nb snapshot"),
])
def test_bad_snapshots(capsys, tmp_path, snap_file, edit, phrase):
    code, err = cli(capsys, "finetune", "--snapshot", snap_file(edit), "--task", "walker_walk", "--profile", "smoke",
                    "--out", str(tmp_path / "ft"), "--no-progress")
    assert code == 2 and phrase in err, err

class Evil:
    def __reduce__(self): return (os.system, ("echo pwned",))

def test_hostile_pickle_names_the_global(capsys, tmp_path):
    p = tmp_path / "evil.pt"; torch.save({"format": "euclid_nb.snapshot/1", "model": Evil()}, p)
    code, err = cli(capsys, "finetune", "--snapshot", str(p), "--task", "walker_walk", "--profile", "smoke",
                    "--out", str(tmp_path / "ft"), "--no-progress")
    assert code == 2 and "unsupported global" in err and "system" in err and "weights_only" not in err, err

def test_foreign_checkpoint_and_damaged_config(capsys, tmp_path, baseline):
    out = tmp_path / "run"; out.mkdir(); torch.save({"foreign": 1}, out / "checkpoint.pt")
    code, err = cli(capsys, *SCRATCH, "--out", str(out), "--no-progress")
    assert code == 2 and "holds checkpoint.pt but no config.json" in err, err
    (out / "config.json").write_text("{not json")
    code, err = cli(capsys, *SCRATCH, "--out", str(out), "--no-progress")
    assert code == 2 and f"{out / 'config.json'} is damaged" in err, err
    shutil.copy(baseline / "scratch" / "config.json", out / "config.json")  # the right config, a foreign checkpoint
    code, err = cli(capsys, *SCRATCH, "--out", str(out), "--no-progress")
    assert code == 2 and "not a euclid_nb checkpoint" in err, err

@pytest.mark.parametrize("argv,phrase", [
    (["demo", "--seeds", "0"], "--seeds: must be an int > 0"),
    (["demo", "--seeds", "2"], "--seeds: only with --from-scratch"),
    (["demo", "--from-scratch", "--snapshot", "x.pt"], "--snapshot: only for the tour"),
    (["demo", "--snapshot", "missing.pt", "--out", "/tmp/never_made_tour"], "the tour starts from the snapshot missing.pt, which is not there"),
    (["bench", "--seconds", "-1"], "--seconds: must be a finite number > 0"),
    (["zero-shot", "--snapshot", "x.pt", "--episodes", "0", "--out", "z"], "--episodes: must be an int > 0"),
    (["bench", "envs", "--against", "/tmp"], "bench envs times the simulator only"),  # was silently ignored
])
def test_bad_numbers_of_other_commands(capsys, argv, phrase):
    code, err = cli(capsys, *argv)
    assert code == 2 and phrase in err, err

def test_full_disk_names_the_file_and_the_intact_checkpoint(capsys, tmp_path, monkeypatch):
    real, calls = torch.save, {"n": 0}
    def save(obj, f, *a, **k):
        calls["n"] += 1
        if calls["n"] == 2: raise OSError(28, "No space left on device", getattr(f, "name", str(f)))
        return real(obj, f, *a, **k)
    monkeypatch.setattr(torch, "save", save)  # the one save_checkpoint calls
    out = tmp_path / "run"
    code, err = cli(capsys, *SCRATCH, "--out", str(out), "--no-progress")
    assert code == 1 and "No space left on device" in err and "checkpoint.pt.tmp" in err, err
    assert "the last checkpoint (frame 200) is intact" in err and "Traceback" not in err, err

def test_a_forked_run_that_hangs_fails_instead_of_reading_as_killed(tmp_path):
    "tests/forked.py: past its timeout a run raises, so a hung run cannot pass as a fault's SIGKILL (-9)."
    with pytest.raises(TimeoutError, match="ran past 20 s"):
        run_euclid([*SCRATCH, "--out", str(tmp_path / "run"), "--no-progress"], fault="pause_episode::1", cwd=ROOT, env=ENV, timeout=20)

"`euclid sweep` end to end at the smoke profile: a manifest's runs, skipped when finished, resumed when killed, retried."
import json, os, signal, subprocess, sys, time
from pathlib import Path
import pytest
from euclid_nb.testing import wait_for_checkpoint, process_alive  # shared with notebook 08c_testing
from inprocess import euclid_main

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "OMP_NUM_THREADS": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
SMOKE = ROOT / "experiments" / "smoke.toml"
RUNS = ["tdmpc_walker_stand_s0", "pretrain_walker_disagreement_s0", "finetune_walker_stand_s0"]

def sweep(*args, wait=True):
    cmd = [sys.executable, "-m", "euclid_nb.cli", "sweep", *map(str, args)]
    if not wait: return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    return subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=ROOT)

def test_smoke_manifest_runs_then_skips(tmp_path):
    r = sweep(SMOKE, "--root", tmp_path, "--workers", "2")
    assert r.returncode == 0, r.stdout + r.stderr
    exp = tmp_path / "smoke"
    for name in RUNS:
        cfg = json.loads((exp / name / "config.json").read_text())
        assert cfg["experiment"] == "smoke" and cfg["train"]["threads"] == 1 and (exp / name / "done.json").exists()
        assert (exp / f"{name}.log").read_text().startswith("== sweep smoke, attempt 1")
        assert f"start  {name}" in r.stdout and f"done   {name}" in r.stdout
    assert r.stdout.index("done   pretrain_walker") < r.stdout.index("start  finetune_walker")  # the chain's order
    ft = json.loads((exp / RUNS[2] / "config.json").read_text())
    assert ft["mode"] == "finetune" and ft["snapshot"] == "../pretrain_walker_disagreement_s0/snapshot_400.pt"
    before = {n: (exp / n / "train.csv").read_text() for n in RUNS}
    # the sweeps that start nothing run in this process (a process's start costs more than they do)
    code, again, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--workers", "1"])  # other workers: finished runs are skipped all the same
    assert code == 0, again + err
    assert all(f"skip   {n}" in again for n in RUNS) and "start" not in again
    assert "0 done, 3 finished before, 0 failed" in again
    assert before == {n: (exp / n / "train.csv").read_text() for n in RUNS}
    code, part, _ = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--only", "finetune_*"])  # the fine-tuning, and its pre-training as its parent
    assert code == 0 and "2 runs (1 of them only as the pre-trainings the selected ones start from): 0 done, 2 finished before" in part, part
    code, dry, _ = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--dry-run"])
    assert code == 0 and dry.count("# finished: OMP_NUM_THREADS=1 euclid ") == 3, dry
    # the manifest changed after the runs finished (a group's settings and budget): the sweep says which runs differ
    # and how, reuses none of them as if it were the run now declared, deletes nothing, and exits 2 (issue 43)
    changed = tmp_path / "smoke.toml"
    changed.write_text(SMOKE.read_text().replace('task = "walker_stand"\n\n[[runs]]\ncommand = "pretrain"',
                                                 'task = "walker_stand"\nframes = 800\nset = ["planner.iterations=1"]\n\n[[runs]]\ncommand = "pretrain"', 1))
    assert changed.read_text() != SMOKE.read_text()
    code, out, err = _main(["sweep", str(changed), "--root", str(tmp_path)])
    assert code == 2 and "differs tdmpc_walker_stand_s0" in out, out + err
    assert "planner.iterations: folder 2, manifest 1" in out and "train.train_frames: folder 400, manifest 800" in out, out
    assert "skip   pretrain_walker_disagreement_s0" in out and "start" not in out, out
    assert "neither reuses nor deletes" in err and "Traceback" not in err, err
    assert before == {n: (exp / n / "train.csv").read_text() for n in RUNS}


def test_a_run_busy_in_another_process_is_left_to_it(tmp_path):
    "Issue 43: a run whose folder another process holds is not started, failed or blocked: the sweep says so and leaves it and what starts from it."
    from euclid_nb.run.rundir import RunLock
    held = tmp_path / "smoke" / "pretrain_walker_disagreement_s0"; held.mkdir(parents=True)
    with RunLock(held):  # as another sweep's run would hold it
        code, out, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--only", "pretrain_*,finetune_*"])
    assert code == 0, out + err
    assert f"busy   pretrain_walker_disagreement_s0: running in another process (pid {os.getpid()}); left to it" in out, out
    assert "start  " not in out and "failed " not in out and "1 running in another process" in out, out
    assert not (tmp_path / "smoke" / "finetune_walker_stand_s0").exists()  # its fine-tuning waits for it


def test_killed_run_is_resumed_by_the_next_sweep_and_retried(tmp_path):
    m = tmp_path / "kill.toml"
    m.write_text('id = "kill"\nprofile = "smoke"\n[[runs]]\ncommand = "train"\ntask = "walker_stand"\nframes = 2400\n')  # 2400: a loaded machine must not finish the run between a checkpoint and the kill
    runs = tmp_path / "runs"; run_dir, log = runs / "kill" / "tdmpc_walker_stand_s0", runs / "kill" / "tdmpc_walker_stand_s0.log"
    # 1. the run is killed (kill -9) and not retried: reported, exit 1, its checkpoint kept
    p = sweep(m, "--root", runs, "--retries", "0", wait=False)
    pid = wait_for_checkpoint(run_dir, 0); os.kill(int(pid), signal.SIGKILL)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 1, out + err
    assert "failed tdmpc_walker_stand_s0: killed by SIGKILL after 1 attempt(s)" in out and "1 failed" in out, out
    assert err.strip().endswith("rerun the same sweep to resume them") and err.count("\n") == 1, err
    assert (run_dir / "checkpoint.pt").exists() and not (run_dir / "done.json").exists()
    # 2. the next sweep resumes it; Ctrl-C (SIGINT to the sweep) stops the run and the sweep, exit 130
    t = time.time(); p = sweep(m, "--root", runs, wait=False)
    pid = wait_for_checkpoint(run_dir, t, old_pid=pid); os.kill(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130 and "stopped tdmpc_walker_stand_s0 (exit 130 (interrupted))" in out, out + err
    assert "interrupted; rerun the same sweep to resume" in err and not process_alive(pid)
    # 3. killed again, and this sweep retries it once: done
    t = time.time(); p = sweep(m, "--root", runs, "--retries", "1", wait=False)
    pid = wait_for_checkpoint(run_dir, t, old_pid=pid); os.kill(int(pid), signal.SIGKILL)
    out, err = p.communicate(timeout=240)
    assert p.returncode == 0, out + err
    assert "killed by SIGKILL; retrying" in out and "done   tdmpc_walker_stand_s0" in out, out
    assert (run_dir / "done.json").exists()
    tries = _attempts(log)
    assert len(tries) == 4 and all("frame 0 eval" not in a for a in tries[1:])  # every later attempt resumed, none restarted
    assert "frame 2400 eval" in tries[3]

def _attempts(log: Path) -> list[str]:
    return log.read_text().split("== sweep ")[1:]

BAD = [('id = "x"\nprofile = "smoke"\n[[runs]]\ncommand = "pretrain"\ndomain = "walker"\n'
        '[[runs]]\ncommand = "finetune"\ntask = "walker_walk"\nfrom = "pretrain_walker_apt_s{seed}"\n', "is not a pre-training run of this manifest"),
       ('id = "x"\nseed = 3\n[[runs]]\ncommand = "train"\ntask = "walker_stand"\n', "unknown key(s) ['seed']"),
       ('id = "x"\n[[runs]]\ncommand = "train"\ntask = "walker_stand"\nexplore = "apt"\n', "unknown key(s) ['explore']"),
       ('[[runs]]\ncommand = "train"\ntask = "walker_stand"\n', "missing id"),
       ('id = "x"\n[[runs]]\ncommand = "finetune"\ntask = "walker_stand"\n', "missing from"),
       ('id = "x"\n[[runs]]\ncommand = "train"\ntask = "walker_sit"\n', "unknown task 'walker_sit'"),
       ('id = "x"\n[[runs]\n', "not valid TOML")]

_main = euclid_main  # `euclid` in this process (tests/inprocess.py)

@pytest.mark.parametrize("text,msg", BAD)
def test_bad_manifest_is_one_line_and_exit_2(tmp_path, text, msg):
    m = tmp_path / "bad.toml"; m.write_text(text)
    code, _, err = _main(["sweep", str(m), "--root", str(tmp_path)])
    assert code == 2 and msg in err and err.count("\n") == 1 and err.startswith("euclid: error: "), err
    assert not (tmp_path / "x").exists()

def test_bad_manifest_from_the_shell_has_no_traceback(tmp_path):
    m = tmp_path / "bad.toml"; m.write_text(BAD[0][0])
    r = sweep(m, "--root", tmp_path)
    assert r.returncode == 2 and BAD[0][1] in r.stderr and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr, r.stderr



def test_only_and_stage_select_part_of_a_manifest(tmp_path):
    code, out, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--dry-run", "--only", "finetune_*"])
    assert code == 0, err
    lines = out.splitlines()
    assert len(lines) == 2 and " pretrain " in lines[0] and " finetune " in lines[1]  # with the pre-training it starts from
    code, _, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--dry-run", "--stage", "9"])
    assert code == 2 and "no run matches --stage 9" in err and err.count("\n") == 1, err


def test_dry_run_into_a_closed_pipe_stops_quietly(tmp_path):
    "`euclid sweep --dry-run | head`: when the reader has gone, exit 141 as `yes | head` does, with no traceback."
    p = sweep(ROOT / "experiments" / "walker_cpubench.toml", "--root", tmp_path, "--dry-run", wait=False)
    p.stdout.close()  # the reader goes before the first line is written (imports take longer than this)
    err = p.stderr.read(); p.wait(timeout=60)
    assert p.returncode == 141 and "Traceback" not in err and "BrokenPipeError" not in err, (p.returncode, err)


def test_bad_deadline_is_one_line_and_exit_2(tmp_path):
    "In this process: a traceback would fail the test as an exception (the shell's side is the bad-manifest test's)."
    for bad, says in (("6pm", "give HH:MM"), ("2020-01-01T00:00", "already past"), ("+0s", "that is now"),
                      ("+9999999999999999999999h", "more than a year ahead")):  # was an OverflowError's traceback
        code, _, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--deadline", bad])
        assert code == 2 and says in err and err.count("\n") == 1, err
    (tmp_path / "a_file").write_text("")
    for root, says in ((tmp_path / "a_file", "Not a directory"), (Path("/proc/euclid_nb_test"), "cannot make")):  # were tracebacks
        code, _, err = _main(["sweep", str(SMOKE), "--root", str(root)])
        assert code == 2 and says in err and err.count("\n") == 1, err
    code, _, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), "--fill-idle"])  # head starts fill the slots a deadline leaves idle: none without one
    assert code == 2 and err.strip() == "euclid: error: --fill-idle: only with --deadline (it fills the slots that the deadline leaves idle)", err
    for args, says in ((["--grace", "10m"], "euclid: error: --grace: only with --deadline (it lets the runs about to end go on past it)"),
                       (["--deadline", "+1h", "--grace", "10 min"], "euclid: error: --grace 10 min: give a duration such as 10m, 90s or 1h")):
        code, _, err = _main(["sweep", str(SMOKE), "--root", str(tmp_path), *args])
        assert code == 2 and err.strip() == says, err
    assert not (tmp_path / "smoke").exists()  # nothing ran

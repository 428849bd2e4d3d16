"The session tools for long studies: tools/commit_runs.sh commits finished runs in batches (one commit a pass), tools/tidy_runs.sh removes starts that kept nothing; all refuse bad input."
import json, os, shutil, subprocess, sys
import pytest
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / "tools"

def git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, check=True).stdout

def test_commit_runs_commits_the_finished_runs_with_their_logs_in_one_commit(tmp_path):
    repo = tmp_path / "repo"; (repo / "tools").mkdir(parents=True)
    shutil.copy(TOOLS / "commit_runs.sh", repo / "tools")
    git(repo, "init", "-q"); git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", "init")
    runs = repo / "results" / "study"
    for name, files in {"pt": {"done.json": {"frames": 100, "wall_s": 12.3}},
                        "running": {"config.json": {}},  # no done.json: not finished, not committed
                        "zs_done": {"config.json": {"tasks": ["a", "b"]}, "zero_shot.json": {"tasks": {"a": {}, "b": {}}, "wall_s": 50}},
                        "zs_half": {"config.json": {"tasks": ["a", "b"]}, "zero_shot.json": {"tasks": {"a": {}}, "wall_s": 20}}}.items():
        (runs / name).mkdir(parents=True)
        for f, v in files.items(): (runs / name / f).write_text(json.dumps(v))
    (runs / "pt.log").write_text("pt: frame 100\n")
    env = {**os.environ, "GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t", "GIT_COMMITTER_NAME": "t", "GIT_COMMITTER_EMAIL": "t@t",
           "PYTHON": sys.executable}  # the interpreter with euclid_nb, whose done_summary decides
    r = subprocess.run(["bash", "tools/commit_runs.sh", "study", "--once"], cwd=repo, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    log = git(repo, "log", "--format=%B").strip().splitlines()
    assert log == ["study: 2 runs finished", "", "pt (100 frames, 12 s)", "zs_done (2 tasks zero-shot, 50 s)", "", "init"], log
    assert git(repo, "show", "--name-only", "--format=", "HEAD").split() == [
        "results/study/pt.log", "results/study/pt/done.json", "results/study/zs_done/config.json", "results/study/zs_done/zero_shot.json"]
    left = git(repo, "status", "--porcelain", "--untracked-files=all").split("\n")
    assert {l.split()[-1] for l in left if l} == {"tools/commit_runs.sh", "results/study/running/config.json", "results/study/zs_half/config.json",
                                                 "results/study/zs_half/zero_shot.json"}
    r = subprocess.run(["bash", "tools/commit_runs.sh", "study", "--once"], cwd=repo, capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stdout == "" and len(git(repo, "log", "--format=%s").splitlines()) == 2  # nothing new
    (runs / "running" / "done.json").write_text(json.dumps({"frames": 7, "wall_s": 1}))  # one more finishes: a commit of its own
    r = subprocess.run(["bash", "tools/commit_runs.sh", "study", "--once"], cwd=repo, capture_output=True, text=True, env=env)
    assert r.returncode == 0 and git(repo, "log", "-1", "--format=%s").strip() == "study: running (7 frames, 1 s) finished", r.stderr

def test_session_tools_refuse_bad_input_in_one_line():
    for argv, msg in ((["commit_runs.sh", "no_such_experiment", "--once"], "commit_runs: no results/no_such_experiment"),
                      (["sweep_session.sh", "no_such.toml", "18:00"], "sweep_session: no manifest no_such.toml"),
                      (["tidy_runs.sh", "no_such_experiment"], "tidy_runs: no results/no_such_experiment"),
                      (["tidy_runs.sh", "study", "--force"], "tidy_runs: --force: the only option is --dry-run")):
        r = subprocess.run(["bash", str(TOOLS / argv[0]), *argv[1:]], capture_output=True, text=True)
        assert r.returncode == 2 and r.stderr.strip() == msg, (r.returncode, r.stderr)

def test_sweep_session_passes_sweep_options_on_and_checks_them_first():
    "Options after WORKERS go to euclid sweep; its dry-run check refuses a bad one (one line, exit 2) before anything starts."
    if not (TOOLS.parent / ".venv" / "bin" / "python").exists(): pytest.skip("sweep_session.sh needs the .venv of tools/setup.sh")
    r = subprocess.run(["bash", str(TOOLS / "sweep_session.sh"), "experiments/smoke.toml", "18:00", "2", "--stage", "9"], capture_output=True, text=True)
    assert r.returncode == 2 and r.stdout == "", (r.returncode, r.stdout, r.stderr)
    assert r.stderr.strip().startswith("euclid: error: experiments/smoke.toml: no run matches --stage 9 (3 runs"), r.stderr

def test_tidy_runs_removes_only_starts_that_kept_nothing(tmp_path):
    repo = tmp_path / "repo"; (repo / "tools").mkdir(parents=True)
    shutil.copy(TOOLS / "tidy_runs.sh", repo / "tools")
    git(repo, "init", "-q")
    runs = repo / "results" / "study"
    files = {"finished/done.json": "{}", "finished.log": "done\n",  # committed below: never touched
             "empty/config.json": "{}", "empty/.lock": "", "empty.log": "started\n",  # stopped in its start-up: removed
             "resumable/checkpoint.pt": "x", "resumable.log": "frame 5000\n",  # a head start with a checkpoint: kept
             "zs_half/zero_shot.json": "{}",  # a zero-shot run with its first tasks: kept
             "going/config.json": "{}", "going/.lock": "", "going.log": "starting\n",  # its run holds the lock: kept
             "orphan.log": "never made a folder\n", "fresh.log": "its folder comes next\n"}
    for f, text in files.items(): (runs / f).parent.mkdir(parents=True, exist_ok=True); (runs / f).write_text(text)
    old = 1e9  # 2001: older than the 2 minutes a starting run's log may wait for its folder
    for f in ("orphan.log", "empty.log"): os.utime(runs / f, (old, old))
    git(repo, "add", "results/study/finished", "results/study/finished.log")
    git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "finished")
    holder = subprocess.Popen([sys.executable, "-c", "import fcntl, sys, time; f = open(sys.argv[1], 'a'); "
                               "fcntl.flock(f, fcntl.LOCK_EX); print('locked', flush=True); time.sleep(60)", str(runs / "going" / ".lock")],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        dry = subprocess.run(["bash", "tools/tidy_runs.sh", "study", "--dry-run"], cwd=repo, capture_output=True, text=True)
        assert dry.returncode == 0 and (runs / "empty").exists() and "would remove results/study/empty (nothing to resume)" in dry.stdout, dry
        r = subprocess.run(["bash", "tools/tidy_runs.sh", "study"], cwd=repo, capture_output=True, text=True)
    finally: holder.kill(); holder.wait()
    assert r.returncode == 0, r.stderr
    left = sorted(str(p.relative_to(runs)) for p in runs.rglob("*") if p.is_file())
    assert left == ["finished.log", "finished/done.json", "fresh.log", "going.log", "going/.lock", "going/config.json",
                    "resumable.log", "resumable/checkpoint.pt", "zs_half/zero_shot.json"], (left, r.stdout)
    assert r.stdout.splitlines() == ["tidy_runs: removed results/study/empty (nothing to resume)",
                                     "tidy_runs: removed results/study/empty.log (the log of a run with nothing to resume)",
                                     "tidy_runs: removed results/study/orphan.log (no run folder)"], r.stdout

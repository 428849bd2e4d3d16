"The session tools for long studies: tools/commit_runs.sh commits finished runs one by one; tools/sweep_session.sh refuses bad input."
import json, os, shutil, subprocess, sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[1] / "tools"

def git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), *args], capture_output=True, text=True, check=True).stdout

def test_commit_runs_commits_each_finished_run_with_its_log(tmp_path):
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
    log = git(repo, "log", "--format=%s").splitlines()
    assert log == ["study: zs_done finished (2 tasks zero-shot, 50 s)", "study: pt finished (100 frames, 12 s)", "init"], log
    assert git(repo, "show", "--name-only", "--format=", "HEAD~1").split() == ["results/study/pt.log", "results/study/pt/done.json"]
    left = git(repo, "status", "--porcelain", "--untracked-files=all").split("\n")
    assert {l.split()[-1] for l in left if l} == {"tools/commit_runs.sh", "results/study/running/config.json", "results/study/zs_half/config.json",
                                                 "results/study/zs_half/zero_shot.json"}
    r = subprocess.run(["bash", "tools/commit_runs.sh", "study", "--once"], cwd=repo, capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stdout == "" and len(git(repo, "log", "--format=%s").splitlines()) == 3  # nothing new

def test_session_tools_refuse_bad_input_in_one_line():
    for argv, msg in ((["commit_runs.sh", "no_such_experiment", "--once"], "commit_runs: no results/no_such_experiment"),
                      (["sweep_session.sh", "no_such.toml", "18:00"], "sweep_session: no manifest no_such.toml")):
        r = subprocess.run(["bash", str(TOOLS / argv[0]), *argv[1:]], capture_output=True, text=True)
        assert r.returncode == 2 and r.stderr.strip() == msg, (r.returncode, r.stderr)

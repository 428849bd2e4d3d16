"The `euclid` command end to end at the smoke profile: outputs, resume, and clear errors."
import csv, json, os
from pathlib import Path
import pytest
from forked import run_euclid

ENV = {**os.environ, "OMP_NUM_THREADS": "1"}

def euclid(*args, check=True, quiet=True):
    "`euclid ARGS` in a process of its own, forked from one with the imports done (tests/forked.py)."
    r = run_euclid([*args, *(["--no-progress"] if quiet else [])], env=ENV)
    if check: assert r.returncode == 0, r.stdout + r.stderr
    return r

def rows(path): return list(csv.DictReader(open(path)))

def test_train_writes_config_eval_and_resumes(tmp_path):
    out = tmp_path / "tdmpc"
    euclid("train", "--agent", "tdmpc", "--task", "walker_stand", "--profile", "smoke", "--seed", "2", "--out", str(out),
           "--set", "planner.iterations=3")
    cfg = json.loads((out / "config.json").read_text())
    assert (cfg["method"], cfg["task"], cfg["profile"], cfg["seed"], cfg["planner"]["iterations"]) == ("tdmpc", "walker_stand", "smoke", 2, 3)
    ev = rows(out / "eval.csv")
    assert [int(r["frame"]) for r in ev] == [0, 200, 400]
    assert (out / "checkpoint.pt").exists() and rows(out / "train.csv")
    before = (out / "eval.csv").read_text()
    euclid("train", "--agent", "tdmpc", "--task", "walker_stand", "--profile", "smoke", "--seed", "2", "--out", str(out),
           "--set", "planner.iterations=3")  # a finished run: resuming changes nothing
    assert (out / "eval.csv").read_text() == before

@pytest.mark.parametrize("agent,explore", [("euclid", "disagreement"), ("euclid", "diayn"), ("ddpg", "cic")])
def test_pretrain_then_finetune(tmp_path, agent, explore):
    pt, ft = tmp_path / "pt", tmp_path / "ft"
    euclid("pretrain", "--agent", agent, "--explore", explore, "--domain", "walker", "--profile", "smoke", "--out", str(pt))
    snap = pt / "snapshot_400.pt"
    assert snap.exists() and (pt / "snapshot_200.pt").exists()
    euclid("finetune", "--snapshot", str(snap), "--task", "walker_walk", "--profile", "smoke", "--out", str(ft))
    cfg = json.loads((ft / "config.json").read_text())
    assert cfg["snapshot"] == "../pt/snapshot_400.pt" and cfg["method"] == agent and cfg["mode"] == "finetune"  # relative: a moved tree resumes
    assert int(rows(ft / "eval.csv")[-1]["frame"]) == 400
    if agent == "euclid":
        hs = json.loads((ft / "head_selection.json").read_text())
        assert len(hs["zero_shot_returns"]) == 2 and hs["chosen_head"] in (0, 1)
        zs = tmp_path / "zs"
        r = euclid("zero-shot", "--snapshot", str(snap), "--tasks", "walker_walk,walker_run", "--episodes", "2",
                   "--profile", "smoke", "--out", str(zs))
        res = json.loads((zs / "zero_shot.json").read_text())
        assert list(res["tasks"]) == ["walker_walk", "walker_run"] and res["pretrain_frames"] == 400
        assert all(len(t["returns"]) == 2 for t in res["tasks"].values()) and "best head" in r.stdout  # --no-progress: a summary
        r = euclid("zero-shot", "--snapshot", str(snap), "--tasks", "walker_walk", "--episodes", "1",
                   "--profile", "smoke", "--out", str(tmp_path / "zs_log"), quiet=False)  # stderr is a file, not a terminal
        assert r.returncode == 0 and (r.stdout + r.stderr).count("returns per head") == 1, r  # a log: one line per task, no second summary

def test_ddpg_from_scratch_uses_action_repeat_1(tmp_path):
    out = tmp_path / "ddpg"
    euclid("train", "--agent", "ddpg", "--task", "walker_stand", "--profile", "smoke", "--out", str(out))
    tr = rows(out / "train.csv")
    assert int(tr[0]["frame"]) == 100  # 100-frame smoke episodes, one frame per step

@pytest.mark.parametrize("args,msg", [
    (["train", "--task", "walker_sit"], "unknown task 'walker_sit'"),
    (["train", "--task", "walker_stand", "--set", "model.mlp_dim=-3"], "model.mlp_dim: must be an int > 0"),
    (["finetune", "--snapshot", "README.md", "--task", "walker_walk"], "not a readable torch snapshot"),
])
def test_bad_input_is_a_clear_error(tmp_path, args, msg):
    r = euclid(*args, "--profile", "smoke", "--out", str(tmp_path / "x"), check=False)
    assert r.returncode == 2 and msg in r.stderr and "Traceback" not in r.stderr, r.stderr

def test_one_head_with_diversity_warns_in_one_plain_line(tmp_path):
    "H = 1 with alpha > 0 under the literal Alg. 1 (phase_policy=start) runs, with one `euclid: warning:` line naming the w/o-MCL setting."
    r = euclid("pretrain", "--domain", "walker", "--profile", "smoke", "--frames", "200", "--out", str(tmp_path / "pt"),
               "--set", "model.num_heads=1", "--set", "pretrain.phase_policy=start")
    warned = [l for l in r.stderr.splitlines() if "warning" in l.lower()]
    assert warned == [l for l in warned if l.startswith("euclid: warning: model.num_heads=1")] and len(warned) == 1, r.stderr
    assert "pretrain.alpha=0" in warned[0] and "UserWarning" not in r.stderr
    r = euclid("pretrain", "--domain", "walker", "--profile", "smoke", "--frames", "200", "--out", str(tmp_path / "nomcl"),
               "--set", "model.num_heads=1", "--set", "pretrain.alpha=0", "--set", "pretrain.phase_policy=start")
    assert "warning" not in r.stderr.lower(), r.stderr
    r = euclid("pretrain", "--domain", "walker", "--profile", "smoke", "--frames", "200", "--out", str(tmp_path / "end"),
               "--set", "model.num_heads=1")  # the default pairing: S is empty in the one phase, alpha does nothing
    assert "warning" not in r.stderr.lower(), r.stderr

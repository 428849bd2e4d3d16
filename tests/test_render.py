"`euclid render`: a run folder's agent beside a uniform-random policy as a GIF, and the folders it refuses (exit 2)."
import json, os, subprocess, sys
from pathlib import Path
import pytest
from PIL import Image
from inprocess import euclid_main

ENV = {**os.environ, "OMP_NUM_THREADS": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}

def euclid(*args):
    cmd = [sys.executable, "-c", "from euclid_nb.cli import main; main()", *args]  # = the `euclid` script
    return subprocess.run(cmd, capture_output=True, text=True, env=ENV)

def euclid_here(*args):
    "`euclid` in this process (tests/inprocess.py): exit status and stderr."
    code, _, err = euclid_main(args)
    return code, err

@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    "A smoke-profile TD-MPC run from scratch, a EUCLID pre-training run and its fine-tuning run."
    from euclid_nb.core.config import make_config
    from euclid_nb.run.train import run
    d = tmp_path_factory.mktemp("render")
    run(make_config("smoke", method="tdmpc", task="walker_stand"), d / "scratch", progress=False)
    run(make_config("smoke", method="euclid", domain="walker"), d / "pt", mode="pretrain", progress=False)
    run(make_config("smoke", method="euclid", task="walker_walk"), d / "ft", mode="finetune", snapshot=d / "pt" / "snapshot_400.pt",
        progress=False)
    return d

def test_cli_renders_a_scratch_run(runs, tmp_path):
    gif = tmp_path / "anim" / "r.gif"
    r = euclid("render", str(runs / "scratch"), "--out", str(gif), "--episode-frames", "40", "--seed", "3")
    assert r.returncode == 0 and f"done: {gif}" in r.stdout, r.stdout + r.stderr
    im = Image.open(gif)
    # 40 frames = 20 walker steps (action repeat 2), every 2nd kept, and the last: 11 pictures of two 160x160 panels + captions
    assert (im.n_frames, im.size, im.info["duration"], im.info.get("loop")) == (11, (322, 190), 100, 0)

def test_finetune_run_renders_with_its_head_and_is_deterministic(runs, tmp_path):
    from euclid_nb.run.render import render_run, load_run_agent
    agent, cfg, mode, frame = load_run_agent(runs / "ft")
    chosen = json.loads((runs / "ft" / "head_selection.json").read_text())["chosen_head"]
    assert (mode, cfg.task, frame, agent.head) == ("finetune", "walker_walk", 400, chosen)
    a = render_run(runs / "ft", out=tmp_path / "a.gif", episode_frames=20)
    b = render_run(runs / "ft", out=tmp_path / "b.gif", episode_frames=20)
    assert a.read_bytes() == b.read_bytes() and Image.open(a).n_frames == 6
    assert render_run(runs / "ft", episode_frames=4) == runs / "ft" / "rollout.gif"  # default: in the run folder

def _refusal(tmp_path, runs, case):
    if case == "missing": return tmp_path / "nowhere"
    if case == "file": f = tmp_path / "f.txt"; f.write_text("x"); return f
    if case == "empty": (tmp_path / "empty").mkdir(); return tmp_path / "empty"
    if case == "pretrain": return runs / "pt"
    d = tmp_path / case; d.mkdir(); (d / "config.json").write_text((runs / "scratch" / "config.json").read_text())
    if case == "damaged": (d / "checkpoint.pt").write_bytes(b"not a checkpoint")
    if case == "zero_shot": (d / "zero_shot.json").write_text("{}")
    return d

@pytest.mark.parametrize("case,msg", [
    ("missing", "is not a folder"), ("file", "is not a folder"), ("empty", "is not a run folder: it has no config.json"),
    ("pretrain", "is a pre-training run"), ("nockpt", "has no checkpoint.pt (no checkpoint written yet)"),
    ("zero_shot", "a zero-shot evaluation"), ("damaged", "checkpoint.pt: refused")])
def test_refusals_are_one_line_and_exit_2(runs, tmp_path, case, msg):
    code, err = euclid_here("render", str(_refusal(tmp_path, runs, case)))
    assert code == 2 and msg in err and err.startswith("euclid: error: ") and len(err.strip().splitlines()) == 1, err
    if case == "pretrain": assert "no return to show" in err and "euclid finetune --snapshot" in err

@pytest.mark.parametrize("args,msg", [(["--out", "x.mp4"], "name it *.gif"), (["--episode-frames", "0"], "must be an int > 0"),
                                      (["--out", "/proc/euclid_nb_test/a.gif"], "cannot make its folder")])  # was PIL's traceback
def test_bad_options_exit_2(runs, args, msg):
    code, err = euclid_here("render", str(runs / "scratch"), *args)
    assert code == 2 and msg in err, err

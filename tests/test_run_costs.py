"`euclid_nb.ops.costs.plan` and tools/run_costs.py --plan: a manifest priced at the wall-clock rates of finished runs, by stage and kind."
import json, subprocess, sys
from pathlib import Path
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
from euclid_nb.ops.costs import plan
sys.path.insert(0, str(ROOT / "tools")); from run_costs import by_stage  # the tool's stage sums
from euclid_nb.testing import fake_finished_run as fake_run  # shared with nbs/ops/17d_rates and 17e_costs

MANIFEST = '''id = "costs"
profile = "cpu"
seeds = [0, 1]
[[runs]]
stage = "1: the pre-training and its fine-tuning"
command = "pretrain"
domain = "walker"
frames = 10000
set = ["model.num_heads=1"]
name = "pt_s{seed}"
[[runs]]
stage = "1: the pre-training and its fine-tuning"
command = "finetune"
from = "pt_s{seed}"
task = "walker_run"
frames = 6000
[[runs]]
stage = "2: from scratch"
command = "train"
task = ["walker_stand", "walker_walk"]
frames = 3000
'''

def test_plan_prices_each_stage_and_kind(tmp_path):
    root = tmp_path / "results"
    # EUCLID w/o MCL pre-training: 10 frames/s; its fine-tuning: 4 frames/s once learning (the seed frames' 1 s excluded)
    fake_run(root / "a", {"method": "euclid", "mode": "pretrain", "model": {"num_heads": 1}}, 1000, 100.0)
    fake_run(root / "b", {"method": "euclid", "mode": "finetune", "model": {"num_heads": 1}}, 5000, 0,
             [[0, 1, 0.0], [1000, 1, 1.0], [5000, 1, 1001.0]])
    fake_run(root / "c", {"method": "tdmpc", "mode": "scratch"}, 2000, 1000.0)  # 2 frames/s
    fake_run(root / "d", {"method": "tdmpc", "mode": "scratch", "train": {"threads": 2}}, 2000, 1.0)  # two threads: not a rate
    m = tmp_path / "costs.toml"; m.write_text(MANIFEST)
    p = plan(m, root, workers=2)
    assert list(p.stage) == ["1: the pre-training and its fine-tuning"] * 2 + ["2: from scratch"]
    assert list(p.kind) == ["euclid pretrain disagreement H=1", "euclid finetune disagreement H=1", "tdmpc scratch -"]  # H from the parent
    assert list(p.runs) == [2, 2, 4] and list(p.frames) == [20000, 12000, 12000]
    assert list(p.wall_fps) == [10.0, 4.0, 2.0]
    hours = [20000 / 10 / 3600, 12000 / 4 / 3600, 12000 / 2 / 3600]
    assert p.core_hours.tolist() == pytest.approx([round(h, 1) for h in hours])
    assert p.machine_hours_so_far.iloc[-1] == pytest.approx(round(sum(hours) / 2, 1))
    assert p.core_hours_left.tolist() == p.core_hours.tolist()  # nothing of this manifest finished yet
    fake_run(tmp_path / "results" / "costs" / "pt_s0", {"method": "euclid", "mode": "pretrain", "model": {"num_heads": 1}}, 10000, 1000.0)
    q = plan(m, root, workers=2)
    assert q.done.tolist() == [1, 0, 0] and q.core_hours_left.iloc[0] == pytest.approx(round(10000 / 10 / 3600, 1))
    st = by_stage(q, workers=2)  # the stages in the manifest's order, the kinds' hours summed
    assert list(st.stage) == ["1: the pre-training and its fine-tuning", "2: from scratch"]
    assert list(st.runs) == [4, 4] and list(st.done) == [1, 0]
    assert st.machine_hours.tolist() == pytest.approx([round((q.core_hours.iloc[0] + q.core_hours.iloc[1]) / 2, 1), round(q.core_hours.iloc[2] / 2, 1)])
    assert st.machine_hours_left.iloc[0] == pytest.approx(round((q.core_hours_left.iloc[0] + q.core_hours_left.iloc[1]) / 2, 1))

def test_plan_says_when_no_run_of_a_kind_exists(tmp_path):
    m = tmp_path / "costs.toml"; m.write_text(MANIFEST)
    (tmp_path / "results").mkdir()
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "run_costs.py"), "--plan", str(m), "--root", str(tmp_path / "results"), "--markdown"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("| stage | kind | runs |") and r.stdout.count("no finished run") == 3
    assert "8 runs (0 finished)" in r.stdout

def test_update_rewrites_only_the_plan_block(tmp_path):
    m = tmp_path / "costs.toml"; m.write_text(MANIFEST)
    (tmp_path / "results").mkdir()
    doc = tmp_path / "README.md"
    doc.write_text(f"# Costs\n\nbefore\n<!-- plan: {m} -->\nan old plan\n<!-- /plan -->\nafter\n")
    cmd = [sys.executable, str(ROOT / "tools" / "run_costs.py"), "--plan", str(m), "--root", str(tmp_path / "results"), "--update", str(doc)]
    for _ in range(2):  # twice: the second run replaces the first one's block, not adds to it
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 0, r.stderr
    text = doc.read_text()
    assert text.startswith("# Costs\n\nbefore\n") and text.endswith("<!-- /plan -->\nafter\n") and "an old plan" not in text
    assert text.count("| stage | kind | runs |") == 1 and text.count("8 runs (0 finished)") == 1 and "Priced on " in text
    assert text.count("| stage | runs | done | machine_hours | machine_hours_left |") == 1
    assert text.count("| precision | method | mode | runs | factor |") == 1 and text.count("This machine (") == 1  # the speed factors' table
    doc.write_text("no markers\n")
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert r.returncode != 0 and "needs one line '<!-- plan:" in r.stderr and "Traceback" not in r.stderr
    assert doc.read_text() == "no markers\n"
    r = subprocess.run(cmd[:2] + ["--update", str(doc)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "--update goes with --plan" in r.stderr

@pytest.mark.parametrize("args, says", [
    (["--root", "{tmp}/nope"], "--root {tmp}/nope: no such folder"),
    (["--root", "{tmp}"], "no finished run with learning episodes under {tmp}"),
    (["--plan", "{tmp}/nope.toml"], "cannot read the manifest {tmp}/nope.toml"),
    (["--plan", "{tmp}/bad.toml", "--root", "{tmp}"], "command must be one of train, pretrain, finetune, zero-shot, got 'bogus'"),
    (["--plan", "{tmp}/bad.toml", "--workers", "0"], "argument --workers: must be an int > 0, got '0'"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, args, says):
    (tmp_path / "bad.toml").write_text('id = "bad"\n[[runs]]\ncommand = "bogus"\n')
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "run_costs.py"), *(a.format(tmp=tmp_path) for a in args)],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and says.format(tmp=tmp_path) in r.stderr and "Traceback" not in r.stderr, r.stderr

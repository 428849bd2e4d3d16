"`euclid bench`: the figures it prints are there and well-formed (speed targets live in the bench notebook, not here)."
import json, subprocess, sys
import pytest
from euclid_nb.ops.bench import bench_models, tdmpc_code_rates

def test_bench_models_reports_every_figure():
    r = bench_models("smoke", seconds=0.05, precision="fp32")
    assert r["precision"] == "fp32" and r["heads"] == 2
    for k in ("updates_per_s", "decisions_per_s", "pretrain_updates_per_s"): assert r[k] > 0, k

def test_bench_json_is_one_object_per_profile():
    out = subprocess.run([sys.executable, "-c", "from euclid_nb.cli import main; main()", "bench", "models",
                          "--profiles", "smoke", "--seconds", "0.05", "--json", "--precision", "bf16"],
                         capture_output=True, text=True, check=True).stdout
    rows = json.loads(out)
    assert [r["profile"] for r in rows] == ["smoke"] and rows[0]["precision"] == "bf16"

def test_against_a_folder_that_is_not_tdmpc(tmp_path):
    with pytest.raises(ValueError, match="not TD-MPC's code"): tdmpc_code_rates(tmp_path, "smoke", seconds=0.05)

def test_bench_envs_json_prints_the_env_rates(monkeypatch, capsys):
    "Issue 43: `bench envs --json` printed nothing; now one object with each domain's frames/s."
    import euclid_nb.core.envs
    monkeypatch.setattr(euclid_nb.core.envs, "bench_envs", lambda: {"walker": 6900.4, "jaco": 1100.0})  # the timing itself is the env notebook's
    from euclid_nb.ops.bench import run_bench
    run_bench("envs", as_json=True)
    assert json.loads(capsys.readouterr().out) == {"env_frames_per_s": {"walker": 6900, "jaco": 1100}}

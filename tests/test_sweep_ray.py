"""`euclid sweep --backend ray` end to end at the smoke profile: the smoke manifest on a local Ray of 2 CPUs, skipped when
finished; a run killed mid-way retried and resumed; Ctrl-C stops the sweep and its runs; without Ray, exit 2."""
import contextlib, io, json, os, signal, subprocess, sys, time
from pathlib import Path
import pytest
from euclid_nb.testing import wait_for_checkpoint, process_alive  # shared with notebook 08c_testing

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "OMP_NUM_THREADS": "1", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
SMOKE = ROOT / "experiments" / "smoke.toml"
try: import ray
except ImportError: ray = None
needs_ray = pytest.mark.skipif(ray is None, reason="Ray is not installed (pip install -e '.[ray]'; CI installs it)")

from inprocess import euclid_main as _main  # `euclid` in this process

@pytest.fixture
def ray2():
    "A local Ray of 2 CPUs in this process, which `euclid sweep --backend ray` uses (and leaves running)."
    term = signal.getsignal(signal.SIGTERM)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level="ERROR")
    yield
    ray.shutdown(); signal.signal(signal.SIGTERM, term)  # ray.init put in its own

@needs_ray
def test_smoke_manifest_on_ray_runs_then_skips(tmp_path, ray2):
    from euclid_nb.ops.manifest import load_manifest
    runs = load_manifest(SMOKE, tmp_path).runs
    t0 = time.time()
    code, out, err = _main(["sweep", str(SMOKE), "--backend", "ray", "--root", str(tmp_path)])
    print(f"the smoke manifest on Ray: {time.time() - t0:.1f} s")
    assert code == 0, out + err
    assert f"{len(runs)} runs, 2 at a time, 1 thread each" in out, out
    for r in runs:
        cfg = json.loads((r.out / "config.json").read_text())
        assert cfg["experiment"] == "smoke" and cfg["train"]["threads"] == 1 and (r.out / "done.json").exists()
        assert Path(f"{r.out}.log").read_text().startswith("== sweep smoke, attempt 1")
        assert f"start  {r.name}" in out and f"done   {r.name}" in out
    assert out.index("done   pretrain_walker") < out.index("start  finetune_walker")  # the chain's order
    code, again, err = _main(["sweep", str(SMOKE), "--backend", "ray", "--root", str(tmp_path)])
    assert code == 0 and "start" not in again and all(f"skip   {r.name}" in again for r in runs), again + err
    assert f"0 done, {len(runs)} finished before, 0 failed" in again


@needs_ray
def test_killed_run_is_retried_and_resumed_and_ctrl_c_stops_the_sweep(tmp_path):
    m = tmp_path / "kill.toml"
    m.write_text('id = "kill"\nprofile = "smoke"\n[[runs]]\ncommand = "train"\ntask = "walker_stand"\nframes = 600\n')
    runs = tmp_path / "runs"; run_dir, log = runs / "kill" / "tdmpc_walker_stand_s0", runs / "kill" / "tdmpc_walker_stand_s0.log"
    cmd = [sys.executable, "-m", "euclid_nb.cli", "sweep", str(m), "--root", str(runs), "--backend", "ray", "--workers", "1"]
    # 1. the sweep (with a local Ray of its own) runs it; kill -9 the run: the sweep retries it, the retry resumes;
    #    then Ctrl-C (SIGINT to the sweep): the task is cancelled, the run stops, exit 130
    t = time.time(); p = subprocess.Popen(cmd + ["--retries", "1"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV, cwd=ROOT)
    pid = wait_for_checkpoint(run_dir, t); os.kill(int(pid), signal.SIGKILL)
    pid = wait_for_checkpoint(run_dir, time.time(), old_pid=pid); os.kill(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130, out + err
    assert "failed tdmpc_walker_stand_s0: killed by SIGKILL; retrying" in out, out
    assert "stopped tdmpc_walker_stand_s0 (exit 130 (interrupted))" in out, out
    assert "interrupted; rerun the same sweep to resume" in err and not process_alive(pid), err
    assert (run_dir / "checkpoint.pt").exists() and not (run_dir / "done.json").exists()
    # 2. the next sweep resumes it to the end
    r = subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=ROOT, timeout=300)
    assert r.returncode == 0 and "done   tdmpc_walker_stand_s0" in r.stdout, r.stdout + r.stderr
    tries = log.read_text().split("== sweep ")[1:]
    assert len(tries) == 3 and all("frame 0 eval" not in a for a in tries[1:])  # every later attempt resumed
    assert "frame 600 eval" in tries[2]

def test_without_ray_exit_2_and_how_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    code, out, err = _main(["sweep", str(SMOKE), "--backend", "ray", "--root", str(tmp_path)])
    assert code == 2 and "pip install 'euclid_nb[ray]'" in err and err.count("\n") == 1 and err.startswith("euclid: error: "), err
    assert not (tmp_path / "smoke").exists()

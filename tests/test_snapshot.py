"""Snapshots written before the `kind` field (formats `euclid_nb.snapshot/1` and `euclid_nb.ddpg_snapshot/1`) still
read, and a fine-tuning agent is built from them: experiments fine-tune from such files under `results/`. The files
are only read (their bytes are checked unchanged)."""
import hashlib
from pathlib import Path

import pytest
import torch

from euclid_nb.agents.snapshot import LEGACY_FORMATS, read_snapshot, finetune_from_snapshot
from euclid_nb.run.spec import finetune_config

torch.set_num_threads(1)
RESULTS = Path(__file__).resolve().parent.parent / "results"


def committed_snapshot(fmt: str) -> Path:
    "The smallest snapshot under results/ written in the format `fmt` (skip when there is none)."
    for p in sorted(RESULTS.glob("**/snapshot_*.pt"), key=lambda p: p.stat().st_size):
        if torch.load(p, map_location="cpu", weights_only=True, mmap=True).get("format") == fmt: return p
    pytest.skip(f"no snapshot in the format {fmt} under {RESULTS}")


@pytest.mark.parametrize("fmt,kind", sorted(LEGACY_FORMATS.items()))
def test_committed_snapshots_in_the_old_formats_still_load(fmt, kind):
    p = committed_snapshot(fmt)
    before = hashlib.sha256(p.read_bytes()).hexdigest()
    snap = read_snapshot(p)
    assert snap["kind"] == kind and snap["format"] == fmt and snap["domain"] == "walker", (p, snap["kind"])
    cfg = finetune_config(snap, "smoke", "walker_stand")
    agent = finetune_from_snapshot(snap, cfg)
    assert agent.mode == "finetune" and (agent.obs_dim, agent.action_dim) == (snap["obs_dim"], snap["action_dim"])
    if kind == "euclid": assert len(agent.snapshot_policies) == snap["num_phases"]
    else: assert all(torch.equal(agent.critic.state_dict()[k], v) for k, v in snap["critic"].items() if k.startswith("trunk."))
    assert hashlib.sha256(p.read_bytes()).hexdigest() == before, f"{p} was modified"

def test_an_unknown_kind_names_the_agents_kinds_in_a_fresh_process():
    "One table (`agents.base.AGENT_CLASSES`) says where the agents live; their modules register their snapshot kinds on demand."
    import subprocess, sys
    r = subprocess.run([sys.executable, "-c", "from euclid_nb.agents.snapshot import snapshot_kind\n"
                        "try: snapshot_kind('sac')\nexcept ValueError as e: print(e)"], capture_output=True, text=True)
    assert r.stdout.strip() == "unknown snapshot kind 'sac'; known: ddpg, euclid", r.stdout + r.stderr

"`euclid_nb.core.told` on CUDA (skipped without a GPU): the update runs, stays on the device, and resumes bit-identically."
import io
import pytest
import torch
from euclid_nb.core.buffer import ReplayBuffer
from euclid_nb.core.config import make_config
from euclid_nb.core.told import TOLD, TOLDLearner

cuda = pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")


def _buffer(device):
    buf = ReplayBuffer(6, 2, capacity=500, device=device)
    g = torch.Generator().manual_seed(0)
    for e in range(4):
        buf.start_episode(torch.randn(6, generator=g))
        for t in range(40): buf.add(torch.rand(2, generator=g) * 2 - 1, float(t % 3), torch.randn(6, generator=g), tag=e % 2)
    return buf


@pytest.mark.parametrize("device", ["cpu", pytest.param("cuda", marks=cuda)])
def test_update_and_resume(device):
    cfg = make_config("smoke").model
    buf = _buffer(device)
    g = torch.Generator().manual_seed(0)
    bs = [buf.sample(16, cfg.horizon, generator=g) for _ in range(6)]
    torch.manual_seed(0); la = TOLDLearner(TOLD(6, 2, cfg).to(device), cfg, lr=1e-3, seed=0)
    ref = [la.update(b, head=b.tag) for b in bs]
    assert all(torch.isfinite(torch.tensor(list(m.values()))).all() for m in ref)
    torch.manual_seed(0); lb = TOLDLearner(TOLD(6, 2, cfg).to(device), cfg, lr=1e-3, seed=0)
    got = [lb.update(b, head=b.tag) for b in bs[:3]]
    f = io.BytesIO(); torch.save(lb.state_dict(), f); f.seek(0)
    lc = TOLDLearner(TOLD(6, 2, cfg).to(device), cfg, lr=1e-3, seed=9)
    lc.load_state_dict(torch.load(f, weights_only=True, map_location=device))
    got += [lc.update(b, head=b.tag) for b in bs[3:]]
    assert got == ref
    assert all(p.device.type == device for p in lc.target.parameters())

"Randomised checks of `euclid_nb.core.buffer.ReplayBuffer` against a pure-Python reference (many small cases)."
import io
import numpy as np
import pytest
import torch
from euclid_nb.core.buffer import ReplayBuffer


def reference_windows(stored, H, tags=None):
    "Valid windows of a list of (ep, t, tag) in write order: H consecutive steps of one episode."
    out = set()
    for i in range(len(stored) - H + 1):
        e, t, g = stored[i]
        if all(stored[i + k][:2] == (e, t + k) for k in range(H)) and (tags is None or g in tags):
            out.add((e, t))
    return out


def random_run(seed):
    rng = np.random.default_rng(seed)
    C = int(rng.integers(1, 60))
    buf = ReplayBuffer(2, 1, capacity=C, extras={"x": 1})
    log = []
    for e in range(int(rng.integers(1, 15))):
        buf.start_episode([e, 0])
        for t in range(int(rng.integers(0, 30))):  # zero-length episodes too
            g = int(rng.integers(0, 3))
            buf.add([g], e + t, [e, t + 1], tag=g, x=[t])
            log.append((e, t, g))
    return rng, C, buf, log[-C:]


@pytest.mark.parametrize("seed", range(40))
def test_against_reference(seed):
    rng, C, buf, stored = random_run(seed)
    assert len(buf) == len(stored)
    assert buf.num_episodes == len({e for e, _, _ in stored})
    for H in sorted({h for h in (1, 2, 3, 5, 17) if h <= C} | {C}):
        for tags in (None, [0], [1, 2]):
            ref = reference_windows(stored, H, tags)
            assert buf.num_windows(H, tags) == len(ref)
            if not ref:
                with pytest.raises(ValueError, match="cannot sample"):
                    buf.sample(4, H, tags=tags)
                continue
            b = buf.sample(200, H, generator=torch.Generator().manual_seed(seed), tags=tags)
            starts = {(int(e), int(t)) for e, t in b.obs[0].long().tolist()}
            assert starts <= ref  # only valid windows ...
            if len(ref) <= 20: assert starts == ref  # ... and all of them
            # the rest of each window follows from its start
            e0, t0 = b.obs[0, :, 0], b.obs[0, :, 1]
            k = torch.arange(H + 1, dtype=torch.float32)[:, None]
            assert torch.equal(b.obs[..., 0], e0.expand(H + 1, -1)) and torch.equal(b.obs[..., 1], t0 + k)
            assert torch.equal(b.extras["x"][..., 0], t0 + k[:-1]) and torch.equal(b.reward, e0 + t0 + k[:-1])
            assert torch.equal(b.tag, b.action[0, :, 0].long())  # the tag is the first transition's (= its action here)


@pytest.mark.parametrize("seed", range(10))
def test_state_dict_roundtrip(seed):
    rng, C, buf, stored = random_run(seed)
    f = io.BytesIO(); torch.save(buf.state_dict(), f); f.seek(0)
    other = ReplayBuffer(2, 1, capacity=C, extras={"x": 1})
    other.load_state_dict(torch.load(f, weights_only=True))
    for H in (1, 2, 4):
        if H <= C: assert other.num_windows(H) == buf.num_windows(H)
    if buf.can_sample(1):
        a, b = (x.sample(50, 1, generator=torch.Generator().manual_seed(1)) for x in (buf, other))
        assert torch.equal(a.obs, b.obs) and torch.equal(a.tag, b.tag)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")
def test_cuda_buffer():
    buf = ReplayBuffer(2, 1, capacity=100, device="cuda")
    buf.start_episode([0, 0])
    for t in range(30): buf.add([t], t, [0, t + 1])
    b = buf.sample(64, 5, generator=torch.Generator(device="cuda").manual_seed(0))
    assert b.obs.is_cuda and torch.equal(b.obs[1:, :, 1] - b.obs[:-1, :, 1], torch.ones(5, 64, device="cuda"))
    b = buf.sample(64, 5, generator=torch.Generator().manual_seed(0))  # a CPU generator works too
    assert b.obs.is_cuda

def test_prioritized_replay_trains_and_resumes_exactly(tmp_path):
    "TD-MPC with prioritized replay (model.per_alpha=0.6): the priorities move, and a resumed run equals an uninterrupted one."
    import csv
    from euclid_nb.core.config import make_config
    from euclid_nb.run.train import run
    cfg = make_config("smoke", "model.per_alpha=0.6", method="tdmpc", task="walker_stand", seed=2)
    run(cfg, tmp_path / "full", progress=False)
    run(cfg, tmp_path / "cut", progress=False, stop_at_frame=200)
    run(cfg, tmp_path / "cut", progress=False)
    rows = lambda p: [{k: v for k, v in r.items() if k not in ("wall_s", "fps")} for r in csv.DictReader(open(p))]
    for log in ("eval.csv", "train.csv"): assert rows(tmp_path / "full" / log) == rows(tmp_path / "cut" / log), log
    import torch
    from euclid_nb.run.rundir import load_checkpoint
    prio = load_checkpoint(tmp_path / "full" / "checkpoint.pt")["buffer"]["data"]["prio"]
    assert prio.std() > 0, "the learner wrote priorities back"

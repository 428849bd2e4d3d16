"Planner robustness over many seeds and random models (the notebook 08_planner holds the worked tests)."
import pytest
import torch
from euclid_nb.core.config import PlannerConfig, make_config
from euclid_nb.core.planner import Planner, StubModel, bench_planner
from euclid_nb.testing import Bandit  # shared with notebook 08_planner


class Flaky(StubModel):
    "A random model that emits NaN/inf in a random part of its outputs."
    def __init__(self, *a, p=0.3, **kw): super().__init__(*a, **kw); self.p = p
    def _spoil(self, x):
        m = torch.rand(x.shape[0], device=x.device) < self.p
        bad = torch.where(torch.rand(x.shape[0], device=x.device) < 0.5, float("nan"), float("inf")).to(x.dtype)
        return torch.where(m.view(-1, *[1] * (x.dim() - 1)), bad.view(-1, *[1] * (x.dim() - 1)), x)
    def next(self, z, a, head=0): return self._spoil(super().next(z, a, head))
    def reward(self, z, a): return self._spoil(super().reward(z, a))
    def Q(self, z, a, cond=None): q1, q2 = super().Q(z, a); return self._spoil(q1), q2
    def pi(self, z, std=0.0, cond=None): return self._spoil(super().pi(z, std))


@pytest.mark.parametrize("seed", range(8))
def test_random_models_give_bounded_finite_actions(seed):
    torch.manual_seed(seed)
    cfg = make_config("smoke", "planner.horizon_schedule_steps=100", "planner.std_schedule_steps=100").planner
    model = (StubModel if seed % 2 else Flaky)(8, 3, hidden=16, num_heads=2)
    p = Planner(cfg, 3)
    for step in range(6):
        a = p.plan(model, 5 * torch.randn(2, 8), head=step % 2, eval_mode=bool(step % 3 == 0), step=40 * step)
        assert a.shape == (2, 3) and torch.isfinite(a).all() and a.abs().max() <= 1
        assert torch.isfinite(p.mean).all() and p.mean.shape == (2, p.horizon(40 * step), 3)


@pytest.mark.parametrize("seed", range(10))
def test_bandit_optimum_over_seeds(seed):
    torch.manual_seed(100 + seed)
    cfg = make_config("cpu", "planner.horizon=1", "planner.min_std=0.01").planner
    star = 1.6 * torch.rand(3, 4) - 0.8
    a = Planner(cfg, 4).plan(Bandit(), star, eval_mode=True)
    assert (a - star).abs().max() < 0.03


def test_single_latent_and_training_noise():
    torch.manual_seed(0)
    cfg = make_config("cpu", "planner.horizon=1", "planner.min_std=0.2").planner
    star = torch.tensor([0.3, -0.2])
    p = Planner(cfg, 2)
    acts = torch.stack([p.plan(Bandit(), star) for _ in range(40)])
    assert acts.shape == (40, 2)
    assert acts.std(0).min() > 0.1  # training adds sigma (>= min_std) noise
    assert (acts.mean(0) - star).abs().max() < 0.15


def test_bench_planner_runs():
    assert bench_planner(StubModel(8, 2, hidden=16), 8, make_config("smoke").planner, seconds=0.05) > 0


def test_compiled_value_estimate_matches_eager():
    "`planner.compile`: the compiled value estimate gives the eager one's values (up to float reordering), and plans run."
    from euclid_nb.core.planner import compiled_estimate_value, estimate_value, StubModel, Planner
    from euclid_nb.core.config import PlannerConfig
    torch.manual_seed(0)
    model = StubModel(8, 2, hidden=32)
    z, acts = torch.randn(40, 8), torch.rand(3, 40, 2) * 2 - 1
    with torch.no_grad():
        want = estimate_value(model, z, acts, 0.99, 0, None, 0.0)
        got = compiled_estimate_value()(model, z, acts, 0.99, 0, None, 0.0)
    torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-5)
    p = Planner(PlannerConfig(horizon=3, num_samples=16, num_elites=4, iterations=2, compile=True), 2)
    assert p._value is compiled_estimate_value()
    a = p.plan(model, z[:2])
    assert a.shape == (2, 2) and torch.isfinite(a).all() and a.abs().max() <= 1


def test_compile_failure_falls_back_to_eager():
    "A compile that fails (e.g. no C++ compiler) warns once and plans with the eager value estimate, the same plan."
    import torch._dynamo
    from euclid_nb.core.planner import estimate_value
    cfg = PlannerConfig(horizon=3, num_samples=16, num_elites=4, iterations=2, compile=True)
    model = StubModel(8, 2, hidden=32)
    z = torch.randn(2, 8)
    def broken(*a): raise torch._dynamo.exc.TorchDynamoException("inductor: no working C++ compiler")
    p = Planner(cfg, 2); p._value = broken
    torch.manual_seed(1)
    with pytest.warns(UserWarning, match="planner.compile: torch.compile failed"): got = p.plan(model, z)
    assert p._value is estimate_value
    torch.manual_seed(1)
    want = Planner(PlannerConfig(horizon=3, num_samples=16, num_elites=4, iterations=2), 2).plan(model, z)
    torch.testing.assert_close(got, want)

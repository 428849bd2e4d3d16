# One-off check behind 15_bench's "torch.compile does not pay": python tools/bench/compile_told_update.py PRECISION THREADS compile|eager
# (measured 2026-12-13, bf16, 1 thread, machine busy: eager 18.1, compiled 18.9 updates/s after 45.8 s of compilation)
import sys, time, torch
from euclid_nb.ops.bench import _random_buffer, _rate
from euclid_nb.core.config import make_config
from euclid_nb.agents.euclid import Agent
prec = sys.argv[1]; torch.set_num_threads(int(sys.argv[2])); mode = sys.argv[3]
cfg = make_config("cpu", f"train.precision={prec}", "model.num_heads=1", method="tdmpc", task="walker_stand")
ag = Agent(24, 6, cfg, mode="scratch", domain="walker"); buf = _random_buffer(24, 6, "cpu")
if mode == "compile":
    t0 = time.time()
    m = ag.model
    for name in ("encoder", "reward_model", "critic"): setattr(m, name, torch.compile(getattr(m, name), dynamic=False))
    m.policy.net = torch.compile(m.policy.net, dynamic=False)
    m.dynamics.backbone = torch.compile(m.dynamics.backbone, dynamic=False)
    for _ in range(3): ag.update(buf)
    print("compile+3 updates", round(time.time() - t0, 1), "s")
print(prec, mode, "updates/s", round(_rate(lambda: ag.update(buf), 4), 2))

# One-off check behind 15_bench's "torch.compile does not pay": python tools/bench/compile_planner_value.py THREADS PROFILE
# (measured 2026-12-13, cpu profile, 1 thread, machine busy: eager 30.5, compiled estimate_value 38.3 plans/s after 9.7 s)
import sys, time, torch
from euclid_nb.bench import _rate
from euclid_nb.config import make_config
from euclid_nb.agent import Agent
import euclid_nb.planner as P
torch.set_num_threads(int(sys.argv[1])); prof = sys.argv[2]
cfg = make_config(prof, "train.precision=fp32", "model.num_heads=1", method="tdmpc", task="walker_stand")
ag = Agent(24, 6, cfg, mode="scratch", domain="walker")
z = ag.model.encode(torch.randn(1, 24)).detach()
print("eager plans/s", round(_rate(lambda: ag.planner.plan(ag.model, z, frame=10**9), 3), 2))
t0 = time.time()
P.estimate_value = torch.compile(P.estimate_value, dynamic=False)
ag.planner.plan(ag.model, z, frame=10**9); print("compile s", round(time.time() - t0, 1))
print("compiled estimate_value plans/s", round(_rate(lambda: ag.planner.plan(ag.model, z, frame=10**9), 3), 2))

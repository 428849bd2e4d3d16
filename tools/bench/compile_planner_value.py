# planner.compile against the eager planner and TD-MPC's own code, cpu profile (TD-MPC without schedules, one head):
#   python tools/bench/compile_planner_value.py THREADS [TDMPC_DIR] [section.key=value ...]  > results/bench/planner_compile_<date>.json
# Prints one JSON object: the first compiled plan's seconds (compile included), the largest action difference over
# 20 plans drawn with the same seeds (0 where the compiled value estimate picks the same elites), and plans/s of the
# eager and the compiled planner (two rounds each) and of TD-MPC's code (its src/ fetched to TDMPC_DIR; never copied).
# Stored outputs: results/bench/planner_compile_cpu_{1thread,2threads}_*.json (with planner.terminal_noise=false).
import json, sys, time, torch
from euclid_nb.ops.bench import _rate, tdmpc_code_rates
from euclid_nb.core.config import make_config
from euclid_nb.agents.euclid import Agent
torch.set_num_threads(int(sys.argv[1]))
ref_dir = sys.argv[2] if len(sys.argv) > 2 and "=" not in sys.argv[2] else None
sets = [a for a in sys.argv[2:] if "=" in a]
res = {"measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "threads": torch.get_num_threads(), "torch": torch.__version__,
       "command": "python tools/bench/compile_planner_value.py " + " ".join(sys.argv[1:])}
cfg = make_config("cpu", method="tdmpc", variant="no-schedules", task="walker_stand").override("model.num_heads=1", *sets)
torch.manual_seed(0); eager = Agent(24, 6, cfg, mode="scratch", domain="walker", device="cpu")
torch.manual_seed(0); comp = Agent(24, 6, cfg.override("planner.compile=true"), mode="scratch", domain="walker", device="cpu")
z = eager.model.encode(torch.randn(1, 24)).detach()
plan = lambda ag: ag.planner.plan(ag.model, z, step=10**9)
t0 = time.time(); plan(comp); res["first_compiled_plan_s"] = round(time.time() - t0, 1)
diffs = []
for i in range(20):
    torch.manual_seed(i); a = plan(eager)
    torch.manual_seed(i); b = plan(comp)
    diffs.append((a - b).abs().max().item())
res.update(max_action_diff_20_plans=round(max(diffs), 4), plans_identical_of_20=sum(d == 0 for d in diffs))
for r in range(2):
    res[f"eager_plans_per_s_{r}"] = round(_rate(lambda: plan(eager), 5), 2)
    res[f"compiled_plans_per_s_{r}"] = round(_rate(lambda: plan(comp), 5), 2)
if ref_dir: res["tdmpc_code_plans_per_s"] = tdmpc_code_rates(ref_dir, "cpu", seconds=5)["decisions_per_s"]
print(json.dumps(res, indent=1))

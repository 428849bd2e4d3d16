"""Where one update's time goes, ours against TD-MPC's own code, by kernel family (torch.profiler, self CPU time).

    python tools/bench/update_breakdown.py TDMPC_DIR [--profile cpu] [--threads 1] [--updates 40] [--json OUT]

For each of: this project's TD-MPC update in fp32 and in bf16 and TD-MPC's code's update (fp32, as published), at the
profile's sizes on walker's shapes, it prints milliseconds per update in matrix products (addmm, mm, bmm, baddbmm),
ELU (forward and backward), the other element-wise and reduction kernels, the optimiser, and the rest (dispatch and
Python). Issue 11 asks for 1.5x TD-MPC's code at the cpu profile: this shows how much of its time is in kernels both
codes share, which no rewrite of ours can remove.
"""
import argparse, json, sys, time
import torch
from torch.profiler import profile, ProfilerActivity
from euclid_nb.ops.bench import _random_buffer, tdmpc_code_agent, TDMPC_PAST_SCHEDULES
from euclid_nb.core.config import make_config
from euclid_nb.agents.euclid import Agent

FAMILIES = {"matmul": ("aten::addmm", "aten::mm", "aten::bmm", "aten::baddbmm", "aten::_addmm_activation"),
            "elu": ("aten::elu", "aten::elu_backward"),
            "optimiser": ("aten::_fused_adam_", "aten::_foreach_", "Optimizer.step", "aten::_fused_adam")}

def family(name: str) -> str:
    for fam, keys in FAMILIES.items():
        if any(name == k or name.startswith(k) for k in keys): return fam
    return "other_kernels" if name.startswith("aten::") else "rest"

def breakdown(fn, n: int) -> dict:
    "ms per call of `fn` by family: profiler self CPU time over `n` calls; `wall` is the unprofiled time per call."
    for _ in range(3): fn()
    t = time.perf_counter()
    for _ in range(n): fn()
    wall = (time.perf_counter() - t) / n * 1e3
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        for _ in range(n): fn()
    fam = {}
    for e in prof.key_averages():
        f = family(e.key); fam[f] = fam.get(f, 0.0) + e.self_cpu_time_total / 1e3 / n
    prof_total = sum(fam.values())
    out = {k: round(v, 3) for k, v in sorted(fam.items())}
    out.update(wall_ms=round(wall, 3), profiled_ms=round(prof_total, 3),
               matmul_share=round(fam.get("matmul", 0) / prof_total, 3), elu_share=round(fam.get("elu", 0) / prof_total, 3))
    return out

def main():
    a = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    a.add_argument("tdmpc_dir"); a.add_argument("--profile", default="cpu"); a.add_argument("--threads", type=int, default=1)
    a.add_argument("--updates", type=int, default=40); a.add_argument("--json")
    args = a.parse_args()
    torch.set_num_threads(args.threads)
    res = {"command": " ".join(sys.argv), "torch": torch.__version__, "threads": args.threads, "profile": args.profile}
    for prec in ("fp32", "bf16"):
        cfg = make_config(args.profile, f"train.precision={prec}", "model.num_heads=1", method="tdmpc", variant="no-schedules",
                          task="walker_stand")
        ag = Agent(24, 6, cfg, mode="scratch", domain="walker"); buf = _random_buffer(24, 6, "cpu")
        res[f"ours_{prec}"] = breakdown(lambda: ag.update(buf), args.updates)
    with tdmpc_code_agent(args.tdmpc_dir, args.profile) as (agent, buf, _):
        res["tdmpc_code"] = breakdown(lambda: agent.update(buf, TDMPC_PAST_SCHEDULES), args.updates)
    print(json.dumps(res, indent=1))
    if args.json: open(args.json, "w").write(json.dumps(res, indent=1) + "\n")

if __name__ == "__main__": main()

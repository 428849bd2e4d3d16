"""How much faster (or slower) bf16 is than fp32 on this CPU, at the cpu profile's width.

    OMP_NUM_THREADS=1 python tools/bench/bf16_matmul.py [THREADS] [--json OUT]

Prints this machine (`euclid_nb.run.rundir.machine_info`: CPU model, bf16 units, torch's CPU capability) and, for fp32 and
bf16, the GFLOP/s of a (1280, 256) x (256, 256) product (batch 256 x horizon 5 rows, width 256) and the milliseconds of
a 256-wide linear layer's forward and backward on those rows, the bf16 one under `torch.autocast` as the updates run it.
On a CPU with AMX-BF16 or AVX512-BF16 bf16 is the faster; without them torch emulates bf16 and it is many times slower,
which is why `precision=auto` picks fp32 there and `euclid sweep` holds runs that ask for bf16 (nbs/core/03_nets, ops/17a_pool).
"""
import json, sys, time
import torch
from euclid_nb.run.rundir import machine_info

def per_call_s(f, min_s=1.0) -> float:
    for _ in range(3): f()
    n, t = 0, time.perf_counter()
    while time.perf_counter() - t < min_s: f(); n += 1
    return (time.perf_counter() - t) / n

def main(threads: int = 1) -> dict:
    torch.set_num_threads(threads); torch.manual_seed(0)
    rows, width = 1280, 256
    out = {"machine": machine_info(), "threads": threads, "rows": rows, "width": width}
    for name, dt in (("fp32", torch.float32), ("bf16", torch.bfloat16)):
        a, b = torch.randn(rows, width, dtype=dt), torch.randn(width, width, dtype=dt)
        out[f"matmul_gflops_{name}"] = round(2 * rows * width * width / per_call_s(lambda: a @ b) / 1e9, 2)
    x, lin = torch.randn(rows, width), torch.nn.Linear(width, width)
    def step(precision):
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=precision == "bf16"): y = lin(x).float().square().mean()
        y.backward()
    for p in ("fp32", "bf16"): out[f"linear_fwd_bwd_ms_{p}"] = round(per_call_s(lambda: step(p)) * 1e3, 3)
    out["bf16_slowdown_linear"] = round(out["linear_fwd_bwd_ms_bf16"] / out["linear_fwd_bwd_ms_fp32"], 2)
    return out

if __name__ == "__main__":
    args = sys.argv[1:]
    jpath = args[args.index("--json") + 1] if "--json" in args else None
    nums = [a for a in args if a.isdigit()]
    res = main(int(nums[0]) if nums else 1)
    print(json.dumps(res, indent=1))
    if jpath: open(jpath, "w").write(json.dumps(res, indent=1) + "\n")

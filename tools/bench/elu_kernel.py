"""How fast torch's CPU ELU is against other element-wise kernels on the tensor sizes of the cpu profile's update.

    OMP_NUM_THREADS=1 python tools/bench/elu_kernel.py [THREADS] [--json OUT]

A fine-tuning run's profile (issue 11) spends about a sixth of its time in `torch._C._nn.elu`. This prints, per
kernel, microseconds per call on a (1280, 256) fp32 tensor (batch 256 x horizon 5 rows, width 256): ELU (forward,
forward+backward), exp, expm1, relu and the 256x256 linear layer that precedes each ELU; and two replacements for
torch's ELU: `torch.compile(F.elu)` (inductor's fused loop) and ELU composed of cheap kernels,
relu(x) + exp(min(x, 0)) - 1 with the backward g * (min(y, 0) + 1) (an autograd Function). Both differ from torch's ELU
in the last bits (up to 6e-8 here), so neither could replace it without a learning-parity test.
"""
import json, sys, time
import torch, torch.nn.functional as F

def per_call_us(f, n=300) -> float:
    for _ in range(20): f()
    t = time.perf_counter()
    for _ in range(n): f()
    return (time.perf_counter() - t) / n * 1e6

class ComposedELU(torch.autograd.Function):
    "ELU from cheap kernels: relu(x) + exp(min(x, 0)) - 1; backward g * (min(y, 0) + 1) (y > 0 exactly where x > 0)."
    @staticmethod
    def forward(ctx, x):
        y = x.clamp(max=0).exp_().sub_(1).add_(x.relu()); ctx.save_for_backward(y); return y
    @staticmethod
    def backward(ctx, g):
        y, = ctx.saved_tensors
        return y.clamp(max=0).add_(1).mul_(g)

def main(threads: int = 1, out=None):
    torch.set_num_threads(threads)
    x, w, b = torch.randn(1280, 256), torch.randn(256, 256), torch.randn(256)
    xg, g = x.clone().requires_grad_(), torch.randn(1280, 256)
    def fwd_bwd(f):
        def run(): xg.grad = None; f(xg).backward(g)
        return run
    compiled = torch.compile(F.elu, dynamic=False)
    res = {"torch": torch.__version__, "threads": threads, "shape": [1280, 256], "cpu_capability": torch.backends.cpu.get_cpu_capability(),
           "us_per_call": {k: round(per_call_us(f), 1) for k, f in {
               "elu": lambda: F.elu(x), "elu_forward_backward": fwd_bwd(F.elu),
               "elu_compiled": lambda: compiled(x), "elu_compiled_forward_backward": fwd_bwd(compiled),
               "elu_composed": lambda: ComposedELU.apply(x), "elu_composed_forward_backward": fwd_bwd(ComposedELU.apply), "exp": lambda: torch.exp(x),
               "expm1": lambda: torch.expm1(x), "relu": lambda: F.relu(x), "linear_256x256": lambda: F.linear(x, w, b)}.items()}}
    res["elu_over_exp"] = round(res["us_per_call"]["elu"] / res["us_per_call"]["exp"], 1)
    xg.grad = None; F.elu(xg).backward(g); want = xg.grad.clone()
    for name, f in (("compiled", compiled), ("composed", ComposedELU.apply)):
        xg.grad = None; y = f(xg); y.backward(g)
        res[f"max_abs_diff_{name}"] = {"value": (y - F.elu(x)).abs().max().item(), "grad": (xg.grad - want).abs().max().item()}
    print(json.dumps(res, indent=1))
    if out: open(out, "w").write(json.dumps(res, indent=1) + "\n")

if __name__ == "__main__":
    a = sys.argv[1:]
    out = a[a.index("--json") + 1] if "--json" in a else None
    main(int(a[0]) if a and a[0] != "--json" else 1, out)

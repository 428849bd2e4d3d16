"""Forward+backward of a 3-layer ELU MLP (the cpu profile's width, batch 256 x horizon 5 rows), eager against torch.compile, one thread.

    OMP_NUM_THREADS=1 python tools/bench/mlp_compile.py
"""
import torch, time, torch.nn as nn
torch.set_num_threads(1)
def mk(): 
    torch.manual_seed(0)
    return nn.Sequential(nn.Linear(56, 256), nn.ELU(), nn.Linear(256, 256), nn.ELU(), nn.Linear(256, 50))
x = torch.randn(1280, 56); g = torch.randn(1280, 50)
def bench(m, n=100):
    def step():
        for p in m.parameters(): p.grad = None
        m(x).backward(g)
    for _ in range(5): step()
    t = time.perf_counter()
    for _ in range(n): step()
    return (time.perf_counter() - t) / n * 1e3
e = mk(); print("eager fwd+bwd ms", round(bench(e), 3))
c = mk(); t0 = time.time(); cc = torch.compile(c); 
def st():
    for p in c.parameters(): p.grad = None
    cc(x).backward(g)
st(); print("compile s", round(time.time() - t0, 1))
print("compiled fwd+bwd ms", round(bench(type("W", (), {"parameters": c.parameters, "__call__": lambda self, x: cc(x)})()), 3))
with torch.no_grad(): print("max|out diff|", (e(x) - cc(x)).abs().max().item())

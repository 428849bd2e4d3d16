"""Running many runs: manifests, the local pool and its deadline, sweeps (local or Ray), measured
rates and the prices made from them, benchmarks, the demo."""

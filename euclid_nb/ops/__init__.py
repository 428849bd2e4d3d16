"Running many runs: manifests, the local pool and its deadline, sweeps (local or Ray), pricing from measured rates, benchmarks, the demo."

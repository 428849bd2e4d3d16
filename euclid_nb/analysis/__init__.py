"""Reading a store of runs: results and learning curves, intervals and verdicts (stats), rliable
aggregates over tasks, the study helpers."""

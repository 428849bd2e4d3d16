"""A literate, tested reproduction of EUCLID (Yuan et al., ICLR 2023): model-based unsupervised RL with a multi-choice dynamics model

Modules:

- `euclid_nb.sweep`: An experiment's runs declared once in a manifest (`experiments/*.toml`), and `euclid sweep`, which runs them on a local process pool: pre-training before the fine-tuning that starts from it, finished runs skipped, killed or failed ones resumed or retried, never dropped. A finished run whose folder holds other settings than the manifest now declares (a group's `set` or `frames` changed) is neither skipped as if it were that run nor deleted: the sweep names it with each key's folder and manifest values, runs nothing that starts from it, and exits 2."""

__version__ = "0.1.0"

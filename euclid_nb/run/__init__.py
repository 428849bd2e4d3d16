"""One run: its config from a spec, its folder (locks, logs, checkpoints, sittings), the training
loop, zero-shot evaluation, snapshot inspection, rendering."""

"""Agents built from the core: the interface the training loop uses (base), EUCLID / TD-MPC, the
DDPG baselines, and pre-training snapshots."""

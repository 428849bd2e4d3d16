"""The method: the components and the config, environments, replay, networks, TOLD with its
multi-head dynamics, the diversity term, the intrinsic rewards, the planner, and files written
whole. Imports nothing above it."""

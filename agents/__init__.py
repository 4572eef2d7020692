"""Stable-Baselines3 agents: algorithm factory, hyperparameters, residual wrapper (issue 5)."""

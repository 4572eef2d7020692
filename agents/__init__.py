"""Stable-Baselines3 agents for ``TetherLibration-v0``.

* :mod:`agents.algos` -- algorithm factory (``ppo``, ``sac``, ``td3``, ``a2c``, ``ddpg``; ``tqc`` with
  sb3-contrib) and rl-zoo3-style hyperparameters (``agents/hyperparams/<algo>.yml``; what was tried:
  ``docs/learning/record.md``).
* :mod:`agents.residual` -- :class:`~agents.residual.ResidualWrapper`,
  ``action_env = clip(ref_action + scale * agent_action)`` around ``baselines.ReferencePolicy``.
* :mod:`agents.envs` -- Monitor-wrapped (Subproc/Dummy) vector envs built with
  ``gym.make("tether_env:TetherLibration-v0", ...)``.
* :mod:`agents.io` -- :func:`~agents.io.load_agent` (warns: SB3 zip files and VecNormalize
  statistics are pickles; load only agents from a trusted source), shipped agents in ``data/agents/``.
* :mod:`agents.policies` -- the ensemble actor (``EnsembleMlpPolicy``).
* :mod:`agents.imitation` -- behaviour cloning (of the bound, of a teacher law, of the receding-horizon
  plans), with DAgger rounds.
* :mod:`agents.training` -- a training run, what ``python train.py`` does (``--help``: its options);
  :mod:`agents.sweep` -- hyperparameter sweeps on Ray Tune; :mod:`agents.curves` -- learning curves.
* :mod:`agents.evaluate` -- the benchmark, ``python -m agents.evaluate [--agent PATH ...] --episodes N --json FILE``.
"""

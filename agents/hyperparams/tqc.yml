# TQC hyperparameters (sb3-contrib; rl-zoo3 format, agents.algos.load_hyperparams); what was tried:
# docs/learning/record.md
# Each entry starts from SAC's of the same name (sac.yml; `inherit`), TQC's critics over it.
default:
  inherit: sac/default
  top_quantiles_to_drop_per_net: 2
  policy_kwargs: {net_arch: [256, 256], n_quantiles: 25, n_critics: 2}

# Stationkeeping, TQC: docs/learning/record.md
TetherLibration-v0/stationkeeping:
  inherit: sac/TetherLibration-v0/stationkeeping
  policy_kwargs: {net_arch: [64, 64], n_quantiles: 25, n_critics: 2}

# RecurrentPPO hyperparameters (sb3-contrib: PPO with an LSTM policy; rl-zoo3 format,
# agents.algos.load_hyperparams); what was tried: docs/learning/record.md
# Each entry starts from PPO's (ppo.yml; `inherit`), the LSTM policy over it. Every entry is from
# scratch: the clones and residuals of ppo.yml fit a feed-forward policy.
default:
  inherit: ppo/default
  policy: MlpLstmPolicy

TetherLibration-v0:
  inherit: ppo/TetherLibration-v0

# Stationkeeping from scratch, PPO's scratch entry with an LSTM of 64 units: docs/learning/record.md
TetherLibration-v0/stationkeeping:
  inherit: ppo/TetherLibration-v0/stationkeeping/scratch
  env_kwargs: {}
  failure_penalty: 10.0
  residual_channels: null
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0, lstm_hidden_size: 64}

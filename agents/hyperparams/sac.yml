# SAC hyperparameters (rl-zoo3 format, agents.algos.load_hyperparams); what was tried: docs/learning/record.md
default:
  policy: MlpPolicy
  n_timesteps: 50000
  n_envs: 1
  normalize: true
  learning_rate: 3.0e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs: {net_arch: [256, 256]}

TetherLibration-v0:   # same environment and residual set-up as ppo (not tuned)
  env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
  residual: true
  residual_scale: 0.1
  residual_channels: [attach_vy, attach_vz]
  gamma: 0.995

# Stationkeeping, SAC: docs/learning/record.md
TetherLibration-v0/stationkeeping: &sac_slow_task
  env_kwargs: {}
  residual: false
  residual_channels: null
  failure_penalty: 10.0
  libration_shaping: 1.0
  gamma: 0.99
  n_timesteps: 40000
  learning_starts: 2000
  eval_freq: 5000
  policy_kwargs: {net_arch: [64, 64]}

TetherLibration-v0/robust_stationkeeping: *sac_slow_task

# Deployment, SAC: docs/learning/record.md
TetherLibration-v0/deployment:
  <<: *sac_slow_task
  residual: true
  residual_scale: 0.3
  gamma: 0.995
  n_timesteps: 40000
  eval_freq: 10000

# Retrieval, SAC: docs/learning/record.md
TetherLibration-v0/retrieval:
  <<: *sac_slow_task
  time_feature: true
  gamma: 0.995
  n_timesteps: 60000
  eval_freq: 10000

# Electrodynamic, SAC: docs/learning/record.md
TetherLibration-v0/electrodynamic:
  <<: *sac_slow_task
  time_feature: true
  libration_shaping: 1000.0
  gamma: 0.998
  n_timesteps: 60000

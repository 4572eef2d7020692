# TD3 hyperparameters (rl-zoo3 format, agents.algos.load_hyperparams); what was tried: docs/learning/record.md
default:
  policy: MlpPolicy
  n_timesteps: 50000
  n_envs: 1
  normalize: true
  learning_rate: 1.0e-3
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: {net_arch: [256, 256]}

TetherLibration-v0:   # same environment and residual set-up as ppo (not tuned)
  env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
  residual: true
  residual_scale: 0.1
  residual_channels: [attach_vy, attach_vz]
  gamma: 0.995

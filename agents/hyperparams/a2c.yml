# A2C hyperparameters (rl-zoo3 format, agents.algos.load_hyperparams); what was tried: docs/learning/record.md
default:
  policy: MlpPolicy
  n_timesteps: 200000
  n_envs: 2
  normalize: true

TetherLibration-v0:
  env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}

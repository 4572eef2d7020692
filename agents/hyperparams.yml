# Hyperparameters in rl-zoo3 format: one section per algorithm, keyed by env id, with a `default`
# entry that the env id's entry updates. Extra keys (not algorithm arguments): n_timesteps, n_envs,
# normalize (VecNormalize), env_kwargs, residual, residual_scale, noise_type/noise_std (off-policy).
ppo:
  default:
    policy: MlpPolicy
    n_timesteps: 200000
    n_envs: 2
    normalize: true
    n_steps: 1024
    batch_size: 256
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 3.0e-4
    ent_coef: 0.0
    clip_range: 0.2
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh}
  TetherLibration-v0:
    env_kwargs: {control_dt: 5.0, duration: 6.0}
    residual: true
    residual_scale: 0.3
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}
sac:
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
  TetherLibration-v0:
    env_kwargs: {control_dt: 5.0, duration: 6.0}
    residual: true
    residual_scale: 0.3
td3:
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
  TetherLibration-v0:
    env_kwargs: {control_dt: 5.0, duration: 6.0}
    residual: true
    residual_scale: 0.3
a2c:
  default:
    policy: MlpPolicy
    n_timesteps: 200000
    n_envs: 2
    normalize: true
  TetherLibration-v0:
    env_kwargs: {control_dt: 5.0, duration: 6.0}

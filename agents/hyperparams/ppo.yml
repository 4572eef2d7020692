# PPO hyperparameters (rl-zoo3 format, agents.algos.load_hyperparams); what was tried: docs/learning/record.md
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

# The default agent: docs/learning/record.md
TetherLibration-v0:
  n_timesteps: 100000
  env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
  residual: true
  residual_scale: 0.1
  residual_channels: [attach_vy, attach_vz]
  failure_penalty: 10.0   # without a penalty an agent learns to end episodes by a deflection failure
  gamma: 0.995
  eval_freq: 25000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}

# The benchmark tasks; Stationkeeping, Robust stationkeeping (residual PPO): docs/learning/record.md
TetherLibration-v0/slow_tasks: &slow_task   # the 60 s tasks' common part (no task of this name)
  env_kwargs: {}
  residual: false
  residual_channels: null   # with --residual: every channel of the task
  failure_penalty: 10.0
  gamma: 0.99
  n_steps: 512
  batch_size: 128
  n_timesteps: 200000

# Stationkeeping, PPO: docs/learning/record.md
TetherLibration-v0/stationkeeping: &imitation_task
  <<: *slow_task
  residual: true
  residual_scale: 0.3
  time_feature: true
  imitation: {episodes: 120, epochs: 300}
  n_timesteps: 0
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -3.0}

# Robust stationkeeping, PPO: docs/learning/record.md
TetherLibration-v0/robust_stationkeeping:
  <<: *imitation_task
  residual_scale: 1.0
  imitation: {episodes: 240, epochs: 400, weight_decay: 0.0, action_penalty: 0.0, validation_fraction: 0.1}

# Electrodynamic, PPO: docs/learning/record.md
TetherLibration-v0/electrodynamic:
  <<: *imitation_task
  residual_scale: 1.0

# Electrodynamic, --variant demonstrations (the main job; fitted on data/demonstrations/): docs/learning/record.md
TetherLibration-v0/electrodynamic/demonstrations:
  imitation: {demonstrations: data/demonstrations/electrodynamic_bound_s0.npz, episodes: 120, epochs: 300}

# Retrieval, the reel tasks' common part: docs/learning/record.md
TetherLibration-v0/reel_tasks: &reel_task
  env_kwargs: {}
  residual: false
  residual_channels: null
  failure_penalty: 10.0
  gamma: 0.998
  n_steps: 1024
  batch_size: 256
  n_timesteps: 300000

# Retrieval, PPO around the swing retrieval law: docs/learning/record.md
TetherLibration-v0/retrieval:
  <<: *reel_task
  vec: batched
  n_envs: 64
  residual: true
  residual_base: swing_retrieval
  residual_compose: law
  residual_scale: 0.3
  failure_penalty: 100.0
  normalize: {clip_reward: 1000.0}
  train_reward_weights: {theta: 0.0, phi: 0.0, current: 0.0, length: 0.0, deflection: 0.0, thrust: 0.0}
  time_to_target_cost: 1.0
  limit_penalty: 50.0
  n_steps: 256
  batch_size: 2048
  n_timesteps: 3000000
  eval_freq: 500000
  eval_episodes: 10
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.5}

# Retrieval from scratch (--variant scratch), no residual, no clone: docs/learning/record.md
TetherLibration-v0/retrieval/scratch:
  residual: false
  time_feature: true
  early_end_time_cost: true   # an early end pays the time it did not spend: never a shortcut
  train_reward_weights: {theta: 0.0, phi: 0.0, current: 0.0, length: 5.0, deflection: 0.0, thrust: 0.0}
  n_timesteps: 1500000
  eval_freq: 250000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}

# The reel tasks from scratch on the slow time scale, a decision every 120 s: docs/learning/record.md
TetherLibration-v0/coarse_scratch: &coarse_scratch   # their common part (no task of this name)
  residual: false
  time_feature: true
  gamma: 0.98   # 0.998 per 10 s decision, the same horizon in time
  n_steps: 64
  batch_size: 1024
  n_timesteps: 300000
  eval_freq: 50000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}

# Retrieval from scratch on the slow time scale: docs/learning/record.md
TetherLibration-v0/retrieval/scratch_coarse:
  <<: *coarse_scratch
  early_end_time_cost: true
  train_reward_weights: {theta: 0.0, phi: 0.0, current: 0.0, length: 5.0, deflection: 0.0, thrust: 0.0}
  env_kwargs: {control_dt: 120.0, tension_ratio: 4.0}

# Retrieval from scratch, the length's progress as a potential-based shaping: docs/learning/record.md
TetherLibration-v0/retrieval/scratch_shaped:
  residual: false
  time_feature: true
  early_end_time_cost: true
  length_shaping: 20.0
  failure_penalty: 10.0   # an early end already pays the time it did not spend
  limit_penalty: 0.0
  n_timesteps: 1500000
  eval_freq: 250000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}

# Retrieval, clones of the receding-horizon plans: docs/learning/record.md
TetherLibration-v0/retrieval/plans: &plan_clone
  vec: dummy
  n_envs: 1
  residual: false
  n_timesteps: 0
  time_feature: true
  observation_entries: [theta, phi, theta_rate, phi_rate, field_x, field_y, field_z, sin_phase, cos_phase, range,
                        range_rate]
  imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
              tension_units: equilibrium, dagger_rounds: 2, dagger_episodes: 2}
  policy_kwargs: {net_arch: [128, 128], activation_fn: tanh, log_std_init: -2.5}

# Retrieval, --variant plans_coarse: docs/learning/record.md
TetherLibration-v0/retrieval/plans_coarse:
  <<: *plan_clone
  env_kwargs: {control_dt: 120.0}
  imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
              tension_units: equilibrium, teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0},
              dagger_rounds: 2, dagger_episodes: 2}

# Retrieval, --variant plans_ratio: docs/learning/record.md
TetherLibration-v0/retrieval/plans_ratio: &plan_ratio_clone
  <<: *plan_clone
  env_kwargs: {control_dt: 120.0, tension_ratio: 4.0}
  imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
              tension_units: action, teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0},
              dagger_rounds: 2, dagger_episodes: 2}

# Retrieval, --variant plans_ratio_fit: docs/learning/record.md
TetherLibration-v0/retrieval/plans_ratio_fit:
  <<: *plan_ratio_clone
  imitation: {demonstrations: data/demonstrations/retrieval_plans_ratio.npz, epochs: 200, eval_every: 0,
              workers: 2, teacher: receding_horizon, labels: plans, tension_units: action,
              teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0}, dagger_rounds: 0, dagger_episodes: 2}

# Retrieval, --variant plans_ratio_ensemble: docs/learning/record.md
TetherLibration-v0/retrieval/plans_ratio_ensemble: &plan_ratio_ensemble
  <<: *plan_ratio_clone
  policy: EnsembleMlpPolicy
  policy_kwargs: {net_arch: [128, 128], activation_fn: tanh, log_std_init: -2.5, ensemble_size: 4}
  imitation: {demonstrations: data/demonstrations/retrieval_plans_ratio.npz, epochs: 200, eval_every: 0,
              workers: 2, teacher: receding_horizon, labels: plans, tension_units: action, action_penalty: 0.0,
              teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0}, dagger_rounds: 0, dagger_episodes: 2}

# Retrieval, --variant plans_ratio_finetune: docs/learning/record.md
TetherLibration-v0/retrieval/plans_ratio_finetune:
  <<: *plan_ratio_ensemble
  limit_penalty: 20.0
  n_timesteps: 300000
  learning_rate: 1.0e-5
  clip_range: 0.1
  n_steps: 2048
  batch_size: 256
  n_epochs: 5
  value_warmup_steps: 50000
  eval_freq: 50000
  eval_episodes: 10

# Deployment, PPO: docs/learning/record.md
TetherLibration-v0/deployment:
  <<: *reel_task
  vec: batched
  n_envs: 64
  residual: true
  residual_scale: 0.3
  final_length_penalty: 10.0
  n_steps: 256
  batch_size: 2048
  n_timesteps: 1000000
  eval_freq: 200000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.5}

# From scratch (--variant scratch): no residual, no clone; docs/learning/record.md
TetherLibration-v0/stationkeeping/scratch: &slow_scratch
  vec: batched
  n_envs: 32
  residual: false
  imitation: null
  time_feature: true
  libration_shaping: 1.0
  n_steps: 128
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  n_timesteps: 1000000
  eval_freq: 50000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}

# Electrodynamic from scratch (--variant scratch), a terminal libration cost of weight 100: docs/learning/record.md
TetherLibration-v0/electrodynamic/scratch:
  <<: *slow_scratch
  libration_shaping: 100.0
  gamma: 0.998
  n_timesteps: 600000

# Deployment from scratch (--variant scratch): no residual, no clone; docs/learning/record.md
TetherLibration-v0/deployment/scratch:
  residual: false
  time_feature: true
  libration_shaping: 1.0
  n_timesteps: 2000000
  eval_freq: 250000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.5}

# Deployment from scratch on the slow time scale: docs/learning/record.md
TetherLibration-v0/deployment/scratch_coarse:
  <<: *coarse_scratch
  libration_shaping: 1.0
  env_kwargs: {control_dt: 120.0, tension_ratio: 2.0}

# Deployment from scratch, trial 8 of the Optuna study (agents/search_spaces): docs/learning/record.md
TetherLibration-v0/deployment/scratch_tuned:
  residual: false
  time_feature: true
  libration_shaping: 1.0
  final_length_penalty: 30.0
  learning_rate: 0.0003655249434246481
  n_epochs: 3
  batch_size: 1024
  clip_range: 0.2
  gamma: 0.995
  ent_coef: 9.10732922964131e-07
  n_timesteps: 750000
  eval_freq: 150000
  policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.0}

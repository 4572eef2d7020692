algo: ppo
starts_from: 'clone:receding_horizon'
env_id: TetherLibration-v0
task: retrieval
env_kwargs:
  task: retrieval
  control_dt: 120.0
  attachment_law: wave_absorbing
  actuators:
  - current
  - tension
  tension_ratio: 4.0
total_timesteps: 300000
n_envs: 1
vec: dummy
seed: 0
out: runs/ppo_plans_finetune_retrieval_s0
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 2048
  batch_size: 256
  n_epochs: 5
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 1.0e-05
  ent_coef: 0.0
  clip_range: 0.1
  policy_kwargs:
    net_arch:
    - 128
    - 128
    activation_fn: tanh
    log_std_init: -2.5
    ensemble_size: 4
  policy: EnsembleMlpPolicy
residual: false
residual_kwargs: null
normalize:
  clip_reward: 1000.0
failure_penalty: 100.0
eval_freq: 50000
eval_episodes: 10
libration_shaping: 0.0
time_feature: true
observation_entries:
- theta
- phi
- theta_rate
- phi_rate
- field_x
- field_y
- field_z
- sin_phase
- cos_phase
- range
- range_rate
final_angle_penalty: 0.0
final_length_penalty: 0.0
time_to_target_cost: 1.0
limit_penalty: 20.0
train_reward_weights:
  theta: 0.0
  phi: 0.0
  current: 0.0
  length: 0.0
  deflection: 0.0
  thrust: 0.0
imitation:
  episodes: 120
  epochs: 200
  learning_rate: 0.001
  batch_size: 256
  weight_decay: 0.0001
  action_penalty: 0.0
  validation_fraction: 0.2
  eval_every: 0
  workers: 2
  teacher: receding_horizon
  tension_units: action
  dagger_rounds: 0
  dagger_episodes: 2
  labels: plans
  teacher_options:
    replan_steps: 3
    late_arrive_by_rad: 19.0
  freeze_observation_statistics: true
  demonstrations: data/demonstrations/retrieval_plans_ratio.npz
value_warmup_steps: 50000
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: retrieval
  variant: plans_ratio_finetune
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/ppo_plans_finetune_retrieval_s0
  resume: null
  hyperparams: null
  hp: []
  residual: null
  residual_scale: null
  residual_channels: []
  normalize: null
  eval_freq: null
  failure_penalty: null
  eval_episodes: null
  checkpoint_freq: 50000
  final_episodes: 0
  torch_threads: 1
  device: cpu
  tensorboard: true
  progress_bar: false
  verbose: 0
name: ppo_plans_finetune_retrieval_s0
training_wall_time_s: 1239.1
learn_wall_time_s: 902.6
timesteps_done: 301056
steps_per_s: 333.5
eval_wall_time_s: 22.7
training_steps_per_s: 342.2
hardware:
  cpu: AMD EPYC
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v5701-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 1
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-22T10:31:39'
evaluations:
- timesteps: 50000
  wall_s: 472.0277428627014
  return: -1.9612653000000002
  J_theta: 0.3320708616516107
  J_phi: 0.24051813685079626
  J_phi_theta: 0.572588998502407
  J_I: 23.98883159574807
  max_deflection_m: 249.2999944856229
  failures: 0
  successes: 10
- timesteps: 100000
  wall_s: 614.0878465175629
  return: -1.8179977
  J_theta: 0.2774432253084443
  J_phi: 0.2334971351297653
  J_phi_theta: 0.5109403604382096
  J_I: 23.773125967039995
  max_deflection_m: 352.4563236984629
  failures: 0
  successes: 10
- timesteps: 150000
  wall_s: 777.6585042476654
  return: -1.8191802999999998
  J_theta: 0.2946493248082954
  J_phi: 0.23476510122027702
  J_phi_theta: 0.5294144260285726
  J_I: 23.452064957352224
  max_deflection_m: 349.8567769676633
  failures: 0
  successes: 9
- timesteps: 200000
  wall_s: 931.6095969676971
  return: -1.7453081000000001
  J_theta: 0.25670203355140986
  J_phi: 0.2345094743265725
  J_phi_theta: 0.49121150787798235
  J_I: 23.01741371364224
  max_deflection_m: 352.80556379361246
  failures: 0
  successes: 9
- timesteps: 250000
  wall_s: 1085.1628592014313
  return: -1.7669054
  J_theta: 0.3183676441137613
  J_phi: 0.25900857528851573
  J_phi_theta: 0.577376219402277
  J_I: 22.88769769829697
  max_deflection_m: 366.6990355370078
  failures: 0
  successes: 10
- timesteps: 300000
  wall_s: 1229.0573906898499
  return: -1.7979247999999999
  J_theta: 0.36551139946216654
  J_phi: 0.28971010974216055
  J_phi_theta: 0.6552215092043271
  J_I: 23.630542934764957
  max_deflection_m: 340.883889436286
  failures: 0
  successes: 10
- timesteps: 301056
  wall_s: 1236.0408263206482
  return: -1.8742161
  J_theta: 0.44150638692568245
  J_phi: 0.29933045545875825
  J_phi_theta: 0.7408368423844407
  J_I: 23.5620144249195
  max_deflection_m: 324.3876348825729
  failures: 0
  successes: 10
imitation_result:
  demonstrations:
    episodes: 18
    decisions: 49608
    seeds:
    - 500000
    - 500017
    infeasible: 0
    source: data/demonstrations/retrieval_plans_ratio.npz
  dagger: []
  solve_wall_s: 0.0
  fit_wall_s: 330.2
  wall_s: 330.5
  evaluations:
  - epoch: 1
    train_loss: 0.09683389216661453
    val_loss: 0.06570005416870117
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 3.7263123989105225
  - epoch: 200
    train_loss: 0.008235902525484562
    val_loss: 0.009905345737934113
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 326.9973154067993
    return: -1.9612653000000002
    J_theta: 0.3320708616516107
    J_phi: 0.24051813685079626
    J_phi_theta: 0.572588998502407
    J_I: 23.98883159574807
    max_deflection_m: 249.2999944856229
    failures: 0
    successes: 10
reference_eval:
  return: -4.359428599999999
  J_theta: 0.017098538915428108
  J_phi: 0.23088504513754735
  J_phi_theta: 0.24798358405297546
  J_I: 27.585886946815624
  failures: 0
  successes: 0
final_comparison: {}

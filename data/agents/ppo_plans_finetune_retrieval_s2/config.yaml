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
seed: 2
out: runs/ppo_plans_finetune_retrieval_s2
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
  seed: 2
  out: runs/ppo_plans_finetune_retrieval_s2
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
name: ppo_plans_finetune_retrieval_s2
training_wall_time_s: 1238.2
learn_wall_time_s: 899.7
timesteps_done: 301056
steps_per_s: 334.6
eval_wall_time_s: 22.3
training_steps_per_s: 343.1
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
date: '2026-12-22T10:31:38'
evaluations:
- timesteps: 50000
  wall_s: 475.11900424957275
  return: -1.9290276
  J_theta: 0.2765231629317721
  J_phi: 0.228108578081979
  J_phi_theta: 0.5046317410137511
  J_I: 23.74905507786189
  max_deflection_m: 250.68074558051512
  failures: 0
  successes: 8
- timesteps: 100000
  wall_s: 619.3225090503693
  return: -1.7867144
  J_theta: 0.30873703235157035
  J_phi: 0.2350548384734077
  J_phi_theta: 0.5437918708249782
  J_I: 23.368618391257947
  max_deflection_m: 337.5943409514571
  failures: 0
  successes: 10
- timesteps: 150000
  wall_s: 782.3248908519745
  return: -1.7036623000000002
  J_theta: 0.3236940467302808
  J_phi: 0.27783540186813854
  J_phi_theta: 0.6015294485984193
  J_I: 23.060344381519876
  max_deflection_m: 332.6151180194203
  failures: 0
  successes: 10
- timesteps: 200000
  wall_s: 934.0566277503967
  return: -1.669847
  J_theta: 0.3068346076861482
  J_phi: 0.27800216863614824
  J_phi_theta: 0.5848367763222964
  J_I: 23.510747772168585
  max_deflection_m: 467.89419826665255
  failures: 0
  successes: 10
- timesteps: 250000
  wall_s: 1085.0206904411316
  return: -1.6917456000000002
  J_theta: 0.34795490186874856
  J_phi: 0.35225534750943976
  J_phi_theta: 0.7002102493781883
  J_I: 24.180771981494974
  max_deflection_m: 414.21921860270186
  failures: 0
  successes: 10
- timesteps: 300000
  wall_s: 1229.2292091846466
  return: -1.7574101
  J_theta: 0.43308927900438104
  J_phi: 0.40412712910500304
  J_phi_theta: 0.8372164081093842
  J_I: 23.509288352321683
  max_deflection_m: 282.92778789806323
  failures: 0
  successes: 10
- timesteps: 301056
  wall_s: 1235.2999558448792
  return: -1.7752238000000002
  J_theta: 0.45992843574205294
  J_phi: 0.38902323365190583
  J_phi_theta: 0.8489516693939588
  J_I: 23.6971105430493
  max_deflection_m: 316.6849738722308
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
  fit_wall_s: 332.5
  wall_s: 332.8
  evaluations:
  - epoch: 1
    train_loss: 0.09678016602993011
    val_loss: 0.06442427635192871
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 3.3050570487976074
  - epoch: 200
    train_loss: 0.007909687235951424
    val_loss: 0.009271574206650257
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 329.2722647190094
    return: -1.9290276
    J_theta: 0.2765231629317721
    J_phi: 0.228108578081979
    J_phi_theta: 0.5046317410137511
    J_I: 23.74905507786189
    max_deflection_m: 250.68074558051512
    failures: 0
    successes: 8
reference_eval:
  return: -4.359428599999999
  J_theta: 0.017098538915428108
  J_phi: 0.23088504513754735
  J_phi_theta: 0.24798358405297546
  J_I: 27.585886946815624
  failures: 0
  successes: 0
final_comparison: {}

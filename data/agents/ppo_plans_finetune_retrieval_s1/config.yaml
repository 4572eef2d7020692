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
seed: 1
out: runs/ppo_plans_finetune_retrieval_s1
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
  seed: 1
  out: runs/ppo_plans_finetune_retrieval_s1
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
name: ppo_plans_finetune_retrieval_s1
training_wall_time_s: 1249.1
learn_wall_time_s: 910.5
timesteps_done: 301056
steps_per_s: 330.6
eval_wall_time_s: 21.0
training_steps_per_s: 338.5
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
date: '2026-12-22T10:31:49'
evaluations:
- timesteps: 50000
  wall_s: 479.1866285800934
  return: -1.8996641
  J_theta: 0.24664612391037447
  J_phi: 0.2180039664178576
  J_phi_theta: 0.46465009032823196
  J_I: 23.243149096835992
  max_deflection_m: 318.1464440229755
  failures: 0
  successes: 9
- timesteps: 100000
  wall_s: 623.4733371734619
  return: -1.7570316
  J_theta: 0.2605353390117445
  J_phi: 0.2229700632422614
  J_phi_theta: 0.48350540225400584
  J_I: 23.49851007756894
  max_deflection_m: 270.3498643020645
  failures: 0
  successes: 9
- timesteps: 150000
  wall_s: 789.0904545783997
  return: -1.6819125
  J_theta: 0.2521340067082056
  J_phi: 0.2323119605509675
  J_phi_theta: 0.4844459672591731
  J_I: 23.2285207854035
  max_deflection_m: 271.0013953442717
  failures: 0
  successes: 6
- timesteps: 200000
  wall_s: 945.1759588718414
  return: -1.6595486999999998
  J_theta: 0.2623803000227348
  J_phi: 0.2567785222025715
  J_phi_theta: 0.5191588222253063
  J_I: 23.448325055012315
  max_deflection_m: 211.12137255705733
  failures: 0
  successes: 4
- timesteps: 250000
  wall_s: 1099.7666606903076
  return: -1.6718926
  J_theta: 0.3055632763912416
  J_phi: 0.3074076771565452
  J_phi_theta: 0.6129709535477869
  J_I: 23.552350337949456
  max_deflection_m: 222.07046912864408
  failures: 0
  successes: 9
- timesteps: 300000
  wall_s: 1243.2487225532532
  return: -1.7827796
  J_theta: 0.41597669624038336
  J_phi: 0.3646783640521038
  J_phi_theta: 0.7806550602924871
  J_I: 23.975000961259543
  max_deflection_m: 270.0086149686672
  failures: 0
  successes: 10
- timesteps: 301056
  wall_s: 1247.1726517677307
  return: -1.7220574
  J_theta: 0.37106661573305627
  J_phi: 0.3613492983900081
  J_phi_theta: 0.7324159141230643
  J_I: 23.437617477726132
  max_deflection_m: 255.84472154923432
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
  fit_wall_s: 332.2
  wall_s: 332.5
  evaluations:
  - epoch: 1
    train_loss: 0.09751832485198975
    val_loss: 0.0654388964176178
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 3.3828718662261963
  - epoch: 200
    train_loss: 0.008252192288637161
    val_loss: 0.009545419365167618
    reference_train_loss: 0.4744587242603302
    reference_val_loss: 0.4525628387928009
    wall_s: 328.84270095825195
    return: -1.8996641
    J_theta: 0.24664612391037447
    J_phi: 0.2180039664178576
    J_phi_theta: 0.46465009032823196
    J_I: 23.243149096835992
    max_deflection_m: 318.1464440229755
    failures: 0
    successes: 9
reference_eval:
  return: -4.359428599999999
  J_theta: 0.017098538915428108
  J_phi: 0.23088504513754735
  J_phi_theta: 0.24798358405297546
  J_I: 27.585886946815624
  failures: 0
  successes: 0
final_comparison: {}

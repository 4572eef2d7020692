algo: ppo
env_id: TetherLibration-v0
task: robust_stationkeeping
env_kwargs:
  task: robust_stationkeeping
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
  randomize:
    axial_stiffness: 0.2
    subsatellite_mass: 0.2
    linear_density: 0.2
    dipole_tilt_deg: 5.0
    dipole_right_ascension_deg: 180.0
    node_deg: 180.0
  dipole: tilted
  obs_noise_scale: 0.01
  actuator_lag_s: 10.0
total_timesteps: 0
n_envs: 2
vec: auto
seed: 0
out: runs/ppo_rsk_s0
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 512
  batch_size: 128
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -3.0
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.3
normalize: true
failure_penalty: 10.0
eval_freq: 25000
libration_shaping: 0.0
time_feature: true
final_angle_penalty: 0.0
final_length_penalty: 0.0
time_to_target_cost: 0.0
limit_penalty: 0.0
train_reward_weights: {}
imitation:
  episodes: 120
  epochs: 300
  learning_rate: 0.001
  batch_size: 256
  weight_decay: 0.0001
  action_penalty: 0.001
  validation_fraction: 0.2
  eval_every: 50
  workers: null
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: robust_stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/ppo_rsk_s0
  resume: null
  hyperparams: null
  hp: []
  residual: null
  residual_scale: null
  residual_channels: []
  normalize: null
  eval_freq: null
  failure_penalty: null
  eval_episodes: 3
  checkpoint_freq: 50000
  final_episodes: 5
  torch_threads: 1
  device: cpu
  tensorboard: true
  progress_bar: false
  verbose: 0
name: ppo_imitation_robust_stationkeeping_s0
training_wall_time_s: 325.8
learn_wall_time_s: 0.8
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 0.7
training_steps_per_s: 0.0
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v2836-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 2
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-18T09:22:40'
evaluations:
- timesteps: 0
  wall_s: 323.75968742370605
  return: -0.054925
  J_theta: 0.002002503908693141
  J_phi: 0.028327265868837465
  J_phi_theta: 0.030329769777530605
  J_I: 10.633636076547477
  max_deflection_m: 312.49767006667156
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9737166068499666
    replay_J_I_over_reference: 0.9998421522268532
    replay_successes: 120
    seeds:
    - 500000
    - 500119
    infeasible: 0
  solve_wall_s: 266.7
  fit_wall_s: 40.4
  wall_s: 319.1
  evaluations:
  - epoch: 1
    train_loss: 0.02056874707341194
    val_loss: 0.02314799092710018
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 0.11730670928955078
  - epoch: 50
    train_loss: 0.006659188773483038
    val_loss: 0.008677137084305286
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 5.053897142410278
    return: -0.05493033333333333
    J_theta: 0.0019702055112033987
    J_phi: 0.02832394312830421
    J_phi_theta: 0.030294148639507607
    J_I: 10.549926200256941
    max_deflection_m: 317.65066964804214
    failures: 0
  - epoch: 100
    train_loss: 0.006347888149321079
    val_loss: 0.008279304951429367
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 15.939796924591064
    return: -0.055205000000000004
    J_theta: 0.0019834531183099513
    J_phi: 0.028241502338543677
    J_phi_theta: 0.030224955456853626
    J_I: 10.709084058232852
    max_deflection_m: 320.6010159534569
    failures: 0
  - epoch: 150
    train_loss: 0.006329971365630627
    val_loss: 0.008298175409436226
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 21.55534791946411
    return: -0.055094333333333335
    J_theta: 0.0019696935192992614
    J_phi: 0.02829987743230093
    J_phi_theta: 0.030269570951600194
    J_I: 10.646988236345644
    max_deflection_m: 318.0521361819285
    failures: 0
  - epoch: 200
    train_loss: 0.006253722123801708
    val_loss: 0.008225354366004467
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 27.62029528617859
    return: -0.054748333333333336
    J_theta: 0.0020350032221511907
    J_phi: 0.028328427389306788
    J_phi_theta: 0.03036343061145798
    J_I: 10.577916489470352
    max_deflection_m: 311.54459037345174
    failures: 0
  - epoch: 250
    train_loss: 0.006232094950973988
    val_loss: 0.00812322273850441
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 33.743022441864014
    return: -0.05496399999999999
    J_theta: 0.0020233348447533206
    J_phi: 0.028261952144041393
    J_phi_theta: 0.03028528698879471
    J_I: 10.688777242225461
    max_deflection_m: 313.85137960030545
    failures: 0
  - epoch: 300
    train_loss: 0.006218345370143652
    val_loss: 0.008155779913067818
    reference_train_loss: 0.040694840252399445
    reference_val_loss: 0.048218946903944016
    wall_s: 39.67276906967163
    return: -0.05492466666666667
    J_theta: 0.0020023755461141108
    J_phi: 0.028327259010567707
    J_phi_theta: 0.030329634556681816
    J_I: 10.633463222312121
    max_deflection_m: 312.5019787888726
    failures: 0
reference_eval:
  return: -0.05487633333333333
  J_theta: 0.00217218286520986
  J_phi: 0.02859175786930146
  J_phi_theta: 0.03076394073451132
  J_I: 10.590716437931581
  failures: 0
final_comparison:
  agent:
    return: -0.06129180000000001
    J_theta: 0.002306291777587904
    J_phi: 0.0330335824648856
    J_phi_theta: 0.03533987424247351
    J_I: 11.220558084248331
    max_deflection_m: 317.00192333934774
    failures: 0
    episodes: 5
  reference:
    return: -0.061177999999999996
    J_theta: 0.0024798654957655514
    J_phi: 0.03337205042358951
    J_phi_theta: 0.03585191591935506
    J_I: 11.22518592884811
    max_deflection_m: 290.6571901908563
    failures: 0
    episodes: 5

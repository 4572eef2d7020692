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
seed: 1
out: runs/ppo_rsk_s1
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
  seed: 1
  out: runs/ppo_rsk_s1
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
name: ppo_imitation_robust_stationkeeping_s1
training_wall_time_s: 354.4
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
date: '2026-12-18T09:28:38'
evaluations:
- timesteps: 0
  wall_s: 352.34862446784973
  return: -0.05493833333333333
  J_theta: 0.001985095274321717
  J_phi: 0.0282861516739073
  J_phi_theta: 0.030271246948229014
  J_I: 10.600157411818929
  max_deflection_m: 310.8407234915249
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9723689102220289
    replay_J_I_over_reference: 0.9998376090036735
    replay_successes: 120
    seeds:
    - 501000
    - 501119
    infeasible: 0
  solve_wall_s: 292.7
  fit_wall_s: 42.6
  wall_s: 347.6
  evaluations:
  - epoch: 1
    train_loss: 0.02083337865769863
    val_loss: 0.019306205213069916
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 0.1269516944885254
  - epoch: 50
    train_loss: 0.007644230965524912
    val_loss: 0.0069691394455730915
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 6.684480905532837
    return: -0.05488966666666667
    J_theta: 0.0020088840989791433
    J_phi: 0.028301017026512502
    J_phi_theta: 0.030309901125491645
    J_I: 10.575043679099865
    max_deflection_m: 316.20441617912246
    failures: 0
  - epoch: 100
    train_loss: 0.007340427953749895
    val_loss: 0.00672832690179348
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 16.063509702682495
    return: -0.055068000000000006
    J_theta: 0.002032462542008789
    J_phi: 0.028185679579919336
    J_phi_theta: 0.030218142121928127
    J_I: 10.700578596636669
    max_deflection_m: 310.5453666619678
    failures: 0
  - epoch: 150
    train_loss: 0.00712009659036994
    val_loss: 0.006516478024423122
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 22.470941066741943
    return: -0.05485433333333333
    J_theta: 0.002001723113604022
    J_phi: 0.028286635998693296
    J_phi_theta: 0.03028835911229732
    J_I: 10.584803675835536
    max_deflection_m: 309.41162249494954
    failures: 0
  - epoch: 200
    train_loss: 0.007156104780733585
    val_loss: 0.0065432037226855755
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 29.001107454299927
    return: -0.05514466666666667
    J_theta: 0.002054887574778934
    J_phi: 0.02816248195599615
    J_phi_theta: 0.030217369530775084
    J_I: 10.740856046480161
    max_deflection_m: 317.1795055357154
    failures: 0
  - epoch: 250
    train_loss: 0.007018506992608309
    val_loss: 0.006412046030163765
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 35.379119873046875
    return: -0.054956666666666674
    J_theta: 0.0020238756750060836
    J_phi: 0.028258756374419925
    J_phi_theta: 0.03028263204942601
    J_I: 10.606950184013106
    max_deflection_m: 313.12389419206585
    failures: 0
  - epoch: 300
    train_loss: 0.0070291184820234776
    val_loss: 0.006413315888494253
    reference_train_loss: 0.042767904698848724
    reference_val_loss: 0.0409989170730114
    wall_s: 41.82747030258179
    return: -0.05493866666666667
    J_theta: 0.001985074450530084
    J_phi: 0.028286048957679655
    J_phi_theta: 0.03027112340820974
    J_I: 10.60030588509237
    max_deflection_m: 310.84652887736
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
    return: -0.061217200000000006
    J_theta: 0.0022970600269655596
    J_phi: 0.03298222471008895
    J_phi_theta: 0.03527928473705451
    J_I: 11.215275331095384
    max_deflection_m: 314.4085386046946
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

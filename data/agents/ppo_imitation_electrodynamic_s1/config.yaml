algo: ppo
starts_from: 'clone:bound'
env_id: TetherLibration-v0
task: electrodynamic
env_kwargs:
  task: electrodynamic
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
  mission_current: 1.0
  current_cost_weight: 0.0
  thrust_cost_weight: 1.0
total_timesteps: 0
n_envs: 2
vec: auto
seed: 1
out: runs/ppo_ed_s1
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
  scale: 1.0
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
  task: electrodynamic
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 1
  out: runs/ppo_ed_s1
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
name: ppo_imitation_electrodynamic_s1
training_wall_time_s: 624.3
learn_wall_time_s: 1.4
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 1.3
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
date: '2026-12-18T10:02:35'
evaluations:
- timesteps: 0
  wall_s: 620.7254276275635
  return: 14.754022999999998
  J_theta: 0.00895185324851067
  J_phi: 0.06382962288449119
  J_phi_theta: 0.07278147613300186
  J_I: 35.44428325498139
  max_deflection_m: 305.47367711577135
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 51000
    replay_J_phi_theta_over_reference: 2.252226458243561
    replay_J_I_over_reference: 0.7705286652058673
    replay_successes: 35
    seeds:
    - 501000
    - 501119
    infeasible: 0
  solve_wall_s: 343.0
  fit_wall_s: 241.5
  wall_s: 615.1
  evaluations:
  - epoch: 1
    train_loss: 0.13619844615459442
    val_loss: 0.13354714214801788
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 1.321073055267334
  - epoch: 50
    train_loss: 0.04768674448132515
    val_loss: 0.04818102344870567
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 77.62031602859497
    return: 14.63232
    J_theta: 0.007591153963544654
    J_phi: 0.0646928313070167
    J_phi_theta: 0.07228398527056136
    J_I: 34.9406742285307
    max_deflection_m: 303.41526291093584
    failures: 0
  - epoch: 100
    train_loss: 0.0461089089512825
    val_loss: 0.047190792858600616
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 174.1357457637787
    return: 14.929212333333334
    J_theta: 0.008018070795652357
    J_phi: 0.06876592796592146
    J_phi_theta: 0.07678399876157382
    J_I: 35.59848527060273
    max_deflection_m: 331.14585137934586
    failures: 0
  - epoch: 150
    train_loss: 0.04504774510860443
    val_loss: 0.0455557182431221
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 193.39093160629272
    return: 14.876665000000001
    J_theta: 0.008323918694601827
    J_phi: 0.06798156735250098
    J_phi_theta: 0.0763054860471028
    J_I: 35.51508443161552
    max_deflection_m: 339.1244741184341
    failures: 0
  - epoch: 200
    train_loss: 0.04511144757270813
    val_loss: 0.04611659422516823
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 204.2137734889984
    return: 14.956088666666666
    J_theta: 0.007997903717050534
    J_phi: 0.06761796216319521
    J_phi_theta: 0.07561586588024573
    J_I: 35.930418733826066
    max_deflection_m: 331.07179574343303
    failures: 0
  - epoch: 250
    train_loss: 0.04461235553026199
    val_loss: 0.04549529403448105
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 215.28886580467224
    return: 14.940902666666666
    J_theta: 0.008014113417700133
    J_phi: 0.06671696150114294
    J_phi_theta: 0.07473107491884308
    J_I: 35.8184940129751
    max_deflection_m: 289.9806110495668
    failures: 0
  - epoch: 300
    train_loss: 0.04494819790124893
    val_loss: 0.045256346464157104
    reference_train_loss: 0.6767224669456482
    reference_val_loss: 0.673909604549408
    wall_s: 240.13474011421204
    return: 14.743016333333335
    J_theta: 0.008960509554827273
    J_phi: 0.06390614317468897
    J_phi_theta: 0.07286665272951624
    J_I: 35.47484282487126
    max_deflection_m: 306.7864042878908
    failures: 0
reference_eval:
  return: 9.340264666666666
  J_theta: 0.0035312079179414756
  J_phi: 0.04154255499482404
  J_phi_theta: 0.04507376291276551
  J_I: 20.796157736333825
  failures: 0
final_comparison:
  agent:
    return: 14.6207156
    J_theta: 0.009936561646325882
    J_phi: 0.07015891317229532
    J_phi_theta: 0.08009547481862121
    J_I: 35.3495421477329
    max_deflection_m: 323.9562392197472
    failures: 0
    episodes: 5
  reference:
    return: 9.179715400000001
    J_theta: 0.003955417752536445
    J_phi: 0.04717496880787013
    J_phi_theta: 0.05113038656040658
    J_I: 21.088200617275923
    max_deflection_m: 428.81709110027515
    failures: 0
    episodes: 5

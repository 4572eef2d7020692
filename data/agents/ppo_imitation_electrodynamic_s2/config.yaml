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
seed: 2
out: runs/ppo_ed_s2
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
  seed: 2
  out: runs/ppo_ed_s2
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
name: ppo_imitation_electrodynamic_s2
training_wall_time_s: 455.0
learn_wall_time_s: 1.1
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 1.1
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
date: '2026-12-18T10:10:13'
evaluations:
- timesteps: 0
  wall_s: 451.90407705307007
  return: 14.955193
  J_theta: 0.008221892789147858
  J_phi: 0.06745792995657551
  J_phi_theta: 0.07567982274572338
  J_I: 36.021412059155146
  max_deflection_m: 338.3826674869039
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 51000
    replay_J_phi_theta_over_reference: 2.2704211211292185
    replay_J_I_over_reference: 0.772990878264114
    replay_successes: 34
    seeds:
    - 502000
    - 502119
    infeasible: 0
  solve_wall_s: 273.5
  fit_wall_s: 90.0
  wall_s: 446.4
  evaluations:
  - epoch: 1
    train_loss: 0.13463999330997467
    val_loss: 0.135249525308609
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 2.5426268577575684
  - epoch: 50
    train_loss: 0.04740855470299721
    val_loss: 0.04938605800271034
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 32.210115909576416
    return: 14.407007666666667
    J_theta: 0.008863423321896253
    J_phi: 0.06026776886623092
    J_phi_theta: 0.06913119218812717
    J_I: 34.45098443141225
    max_deflection_m: 287.21208920705953
    failures: 0
  - epoch: 100
    train_loss: 0.04517316073179245
    val_loss: 0.04772132635116577
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 42.20971369743347
    return: 14.887731333333333
    J_theta: 0.008041873893882232
    J_phi: 0.06739072983672582
    J_phi_theta: 0.07543260373060806
    J_I: 35.62714445940721
    max_deflection_m: 320.4111066891724
    failures: 0
  - epoch: 150
    train_loss: 0.04440100118517876
    val_loss: 0.04685089364647865
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 62.117775440216064
    return: 15.036046333333333
    J_theta: 0.007903455674531955
    J_phi: 0.0673678401033084
    J_phi_theta: 0.07527129577784035
    J_I: 36.29542651387131
    max_deflection_m: 351.3904815789515
    failures: 0
  - epoch: 200
    train_loss: 0.04421176016330719
    val_loss: 0.04683125764131546
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 70.49744391441345
    return: 15.024998666666667
    J_theta: 0.007875918069065613
    J_phi: 0.06656212684687142
    J_phi_theta: 0.07443804491593703
    J_I: 36.25195774716489
    max_deflection_m: 337.3548776674093
    failures: 0
  - epoch: 250
    train_loss: 0.044620826840400696
    val_loss: 0.047564368695020676
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 79.54707050323486
    return: 14.880377333333334
    J_theta: 0.007795801671783012
    J_phi: 0.06608821294833549
    J_phi_theta: 0.07388401462011851
    J_I: 35.827590196969986
    max_deflection_m: 331.97928078357944
    failures: 0
  - epoch: 300
    train_loss: 0.04443512111902237
    val_loss: 0.0471990592777729
    reference_train_loss: 0.6712895035743713
    reference_val_loss: 0.6903758645057678
    wall_s: 88.82036662101746
    return: 14.931541000000001
    J_theta: 0.00822276684391993
    J_phi: 0.06746702466229197
    J_phi_theta: 0.0756897915062119
    J_I: 36.023615360945996
    max_deflection_m: 338.989912879202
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
    return: 14.755036199999997
    J_theta: 0.009247668918731184
    J_phi: 0.07324236577727145
    J_phi_theta: 0.08249003469600263
    J_I: 35.791832641479786
    max_deflection_m: 329.87089204164795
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

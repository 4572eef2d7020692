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
seed: 0
out: runs/ppo_ed_s0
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
  seed: 0
  out: runs/ppo_ed_s0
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
name: ppo_imitation_electrodynamic_s0
training_wall_time_s: 423.0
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
date: '2026-12-18T09:52:07'
evaluations:
- timesteps: 0
  wall_s: 419.8378894329071
  return: 14.977829666666667
  J_theta: 0.008287815846404839
  J_phi: 0.06748578752833209
  J_phi_theta: 0.07577360337473693
  J_I: 35.98523538649632
  max_deflection_m: 319.07511916310494
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 51000
    replay_J_phi_theta_over_reference: 2.2476446928240774
    replay_J_I_over_reference: 0.7696271547563177
    replay_successes: 42
    seeds:
    - 500000
    - 500119
    infeasible: 0
  solve_wall_s: 340.0
  fit_wall_s: 57.0
  wall_s: 414.8
  evaluations:
  - epoch: 1
    train_loss: 0.13503751158714294
    val_loss: 0.13747937977313995
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 0.20153427124023438
  - epoch: 50
    train_loss: 0.04790938273072243
    val_loss: 0.04957935959100723
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 7.320569038391113
    return: 13.936950000000001
    J_theta: 0.008207087042829448
    J_phi: 0.05842690437852183
    J_phi_theta: 0.06663399142135128
    J_I: 34.108763680957345
    max_deflection_m: 297.9871157023447
    failures: 0
  - epoch: 100
    train_loss: 0.04697927460074425
    val_loss: 0.048259809613227844
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 15.984454870223999
    return: 14.079148000000002
    J_theta: 0.008138208178258468
    J_phi: 0.059306801297072664
    J_phi_theta: 0.06744500947533114
    J_I: 34.14162339480815
    max_deflection_m: 300.8498240396079
    failures: 0
  - epoch: 150
    train_loss: 0.04529593139886856
    val_loss: 0.046761784702539444
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 25.80496907234192
    return: 14.413004333333333
    J_theta: 0.007880620103245523
    J_phi: 0.061144216417538394
    J_phi_theta: 0.06902483652078391
    J_I: 34.77150308837515
    max_deflection_m: 284.7359343703923
    failures: 0
  - epoch: 200
    train_loss: 0.0446101576089859
    val_loss: 0.046360425651073456
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 35.689743518829346
    return: 14.701652333333334
    J_theta: 0.007637858441043492
    J_phi: 0.06353616072492291
    J_phi_theta: 0.0711740191659664
    J_I: 35.187473255882914
    max_deflection_m: 305.82281617207514
    failures: 0
  - epoch: 250
    train_loss: 0.04549282416701317
    val_loss: 0.04752151295542717
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 45.766363859176636
    return: 14.450857333333333
    J_theta: 0.009357468697905253
    J_phi: 0.06141894853179202
    J_phi_theta: 0.07077641722969728
    J_I: 34.83000830359325
    max_deflection_m: 317.92625184805837
    failures: 0
  - epoch: 300
    train_loss: 0.0439719632267952
    val_loss: 0.04603133350610733
    reference_train_loss: 0.6749701499938965
    reference_val_loss: 0.6743525266647339
    wall_s: 55.78488302230835
    return: 14.982262
    J_theta: 0.008289199596522481
    J_phi: 0.06749663404613454
    J_phi_theta: 0.07578583364265702
    J_I: 35.99476650686907
    max_deflection_m: 319.178611870044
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
    return: 14.795889599999999
    J_theta: 0.00919630057031957
    J_phi: 0.07385486304273274
    J_phi_theta: 0.08305116361305233
    J_I: 35.78094522872577
    max_deflection_m: 319.3211654558144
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

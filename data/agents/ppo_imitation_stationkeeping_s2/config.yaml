algo: ppo
starts_from: 'clone:bound'
env_id: TetherLibration-v0
task: stationkeeping
env_kwargs:
  task: stationkeeping
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
total_timesteps: 0
n_envs: 2
vec: auto
seed: 2
out: runs/ppo_sk_s2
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
  task: stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 2
  out: runs/ppo_sk_s2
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
name: ppo_imitation_stationkeeping_s2
training_wall_time_s: 221.5
learn_wall_time_s: 0.7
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
date: '2026-12-18T09:17:02'
evaluations:
- timesteps: 0
  wall_s: 219.53246569633484
  return: -0.059888
  J_theta: 0.00198844221369507
  J_phi: 0.03341318128981137
  J_phi_theta: 0.03540162350350643
  J_I: 11.389867501144296
  max_deflection_m: 278.4300352077491
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9724581561076602
    replay_J_I_over_reference: 1.0000000065871568
    replay_successes: 120
    seeds:
    - 502000
    - 502119
    infeasible: 0
  solve_wall_s: 147.8
  fit_wall_s: 53.9
  wall_s: 214.9
  evaluations:
  - epoch: 1
    train_loss: 0.010405960492789745
    val_loss: 0.009337974712252617
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 0.16304540634155273
  - epoch: 50
    train_loss: 0.0042079538106918335
    val_loss: 0.004085304215550423
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 6.068042516708374
    return: -0.059902333333333335
    J_theta: 0.0019873421909599076
    J_phi: 0.03335346292763461
    J_phi_theta: 0.03534080511859452
    J_I: 11.434563093766192
    max_deflection_m: 277.2289080186597
    failures: 0
  - epoch: 100
    train_loss: 0.004066666588187218
    val_loss: 0.003883745288476348
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 22.414137363433838
    return: -0.05987833333333333
    J_theta: 0.0020160554331699067
    J_phi: 0.03333467995141321
    J_phi_theta: 0.03535073538458312
    J_I: 11.401005570809858
    max_deflection_m: 283.5524710316848
    failures: 0
  - epoch: 150
    train_loss: 0.00397118367254734
    val_loss: 0.0037632978055626154
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 30.94864535331726
    return: -0.05987066666666666
    J_theta: 0.0020102777545518906
    J_phi: 0.0333684655782445
    J_phi_theta: 0.03537874333279639
    J_I: 11.42594378917925
    max_deflection_m: 273.7962187356784
    failures: 0
  - epoch: 200
    train_loss: 0.0038031996227800846
    val_loss: 0.003656268585473299
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 39.0073447227478
    return: -0.059958333333333336
    J_theta: 0.001994285589118707
    J_phi: 0.03336587440824298
    J_phi_theta: 0.03536015999736169
    J_I: 11.433844404824063
    max_deflection_m: 279.75864864274223
    failures: 0
  - epoch: 250
    train_loss: 0.0038125391583889723
    val_loss: 0.003660104935988784
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 47.21754837036133
    return: -0.059981
    J_theta: 0.0020057560173234045
    J_phi: 0.03333104161921168
    J_phi_theta: 0.03533679763653508
    J_I: 11.457876711933748
    max_deflection_m: 280.06618137172217
    failures: 0
  - epoch: 300
    train_loss: 0.0038048913702368736
    val_loss: 0.0036696523893624544
    reference_train_loss: 0.031046001240611076
    reference_val_loss: 0.02874215506017208
    wall_s: 53.11401915550232
    return: -0.05988833333333333
    J_theta: 0.0019884655259613895
    J_phi: 0.033413017156970426
    J_phi_theta: 0.03540148268293181
    J_I: 11.390041402980742
    max_deflection_m: 278.42630751857774
    failures: 0
reference_eval:
  return: -0.06092633333333333
  J_theta: 0.0021687850384172133
  J_phi: 0.03402616613503684
  J_phi_theta: 0.03619495117345405
  J_I: 11.573304369238935
  failures: 0
final_comparison:
  agent:
    return: -0.0660288
    J_theta: 0.0023242427705669364
    J_phi: 0.03785846633800099
    J_phi_theta: 0.04018270910856792
    J_I: 11.890834560425242
    max_deflection_m: 285.81169952696325
    failures: 0
    episodes: 5
  reference:
    return: -0.06711039999999999
    J_theta: 0.0025250710192270417
    J_phi: 0.03844457524110481
    J_phi_theta: 0.04096964626033185
    J_I: 12.166843101676358
    max_deflection_m: 258.8009709019372
    failures: 0
    episodes: 5

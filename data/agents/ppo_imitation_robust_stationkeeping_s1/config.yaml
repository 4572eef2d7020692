algo: ppo
starts_from: 'clone:bound'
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
out: runs/ppo_rsk4_s1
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
  episodes: 240
  epochs: 400
  learning_rate: 0.001
  batch_size: 256
  weight_decay: 0.0
  action_penalty: 0.0
  validation_fraction: 0.1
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
  out: runs/ppo_rsk4_s1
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
training_wall_time_s: 511.0
learn_wall_time_s: 0.8
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 0.8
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
date: '2026-12-18T12:38:37'
evaluations:
- timesteps: 0
  wall_s: 507.74532079696655
  return: -0.05678933333333334
  J_theta: 0.001928039195306975
  J_phi: 0.028233540896598092
  J_phi_theta: 0.03016158009190507
  J_I: 10.815301045093578
  max_deflection_m: 351.67972615636876
  failures: 0
imitation_result:
  demonstrations:
    episodes: 240
    decisions: 68160
    replay_J_phi_theta_over_reference: 0.9719836521806492
    replay_J_I_over_reference: 0.9998385852410742
    replay_successes: 240
    seeds:
    - 501000
    - 501239
    infeasible: 0
  solve_wall_s: 375.6
  fit_wall_s: 105.2
  wall_s: 504.0
  evaluations:
  - epoch: 1
    train_loss: 0.009741055779159069
    val_loss: 0.008795262314379215
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 0.3079080581665039
  - epoch: 50
    train_loss: 0.0008970032795332372
    val_loss: 0.0011241843458265066
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 11.870569229125977
    return: -0.05638533333333332
    J_theta: 0.0019791645516813766
    J_phi: 0.028293850188342396
    J_phi_theta: 0.03027301474002377
    J_I: 10.722557854913964
    max_deflection_m: 351.8956937475262
    failures: 0
  - epoch: 100
    train_loss: 0.0007462569046765566
    val_loss: 0.0010495266178622842
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 24.836700677871704
    return: -0.056946
    J_theta: 0.0019163947808729378
    J_phi: 0.02845134511202013
    J_phi_theta: 0.030367739892893066
    J_I: 10.489741375518483
    max_deflection_m: 354.80798186432065
    failures: 0
  - epoch: 150
    train_loss: 0.0006136317970231175
    val_loss: 0.0009723491966724396
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 37.61758899688721
    return: -0.05666066666666667
    J_theta: 0.001940693530318549
    J_phi: 0.028284998066975122
    J_phi_theta: 0.03022569159729367
    J_I: 10.615808508389366
    max_deflection_m: 357.01844416311746
    failures: 0
  - epoch: 200
    train_loss: 0.0005513314390555024
    val_loss: 0.0009356432128697634
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 50.50897836685181
    return: -0.056755333333333345
    J_theta: 0.0018926190704492806
    J_phi: 0.02827327053426891
    J_phi_theta: 0.030165889604718193
    J_I: 10.719790384923883
    max_deflection_m: 353.2660356691101
    failures: 0
  - epoch: 250
    train_loss: 0.0005538972327485681
    val_loss: 0.0009374292567372322
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 64.78787612915039
    return: -0.05791333333333334
    J_theta: 0.0019877408460724616
    J_phi: 0.02805440740009961
    J_phi_theta: 0.03004214824617207
    J_I: 10.950739243364401
    max_deflection_m: 360.4848239297051
    failures: 0
  - epoch: 300
    train_loss: 0.0005589697975665331
    val_loss: 0.0009761318797245622
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 78.45749115943909
    return: -0.057767000000000006
    J_theta: 0.00199045673295432
    J_phi: 0.027994366252747895
    J_phi_theta: 0.02998482298570222
    J_I: 11.002787541338797
    max_deflection_m: 356.3773241362542
    failures: 0
  - epoch: 350
    train_loss: 0.0004333555407356471
    val_loss: 0.0008904439164325595
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 91.33108186721802
    return: -0.056911666666666666
    J_theta: 0.0019254259864657098
    J_phi: 0.02814077413192739
    J_phi_theta: 0.0300662001183931
    J_I: 10.780175463828044
    max_deflection_m: 355.28351319100784
    failures: 0
  - epoch: 400
    train_loss: 0.0004573091573547572
    val_loss: 0.0009159501641988754
    reference_train_loss: 0.044097788631916046
    reference_val_loss: 0.0409989170730114
    wall_s: 104.31368494033813
    return: -0.056789
    J_theta: 0.0019280231055958605
    J_phi: 0.02823339064209278
    J_phi_theta: 0.030161413747688635
    J_I: 10.815037945544164
    max_deflection_m: 351.68721512708026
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
    return: -0.06379240000000001
    J_theta: 0.0021431787117506575
    J_phi: 0.0330164841838651
    J_phi_theta: 0.03515966289561576
    J_I: 11.408807222339153
    max_deflection_m: 373.42273282114485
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

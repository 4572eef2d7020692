algo: ppo
starts_from: 'residual:reference'
env_id: TetherLibration-v0
task: deployment
env_kwargs:
  task: deployment
  control_dt: 10.0
  attachment_law: wave_absorbing
  actuators:
  - current
  - tension
total_timesteps: 1000000
n_envs: 64
vec: batched
seed: 0
out: runs/ppo_deployment_s0
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 256
  batch_size: 2048
  n_epochs: 10
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -2.5
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.3
normalize: true
failure_penalty: 10.0
eval_freq: 200000
libration_shaping: 0.0
time_feature: false
final_angle_penalty: 0.0
final_length_penalty: 10.0
train_reward_weights: {}
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: deployment
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/ppo_deployment_s0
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
name: ppo_deployment_s0
training_wall_time_s: 283.7
learn_wall_time_s: 273.6
timesteps_done: 1015808
steps_per_s: 3713.1
eval_wall_time_s: 22.8
training_steps_per_s: 4051.0
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 2
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-15T06:26:44'
evaluations:
- timesteps: 200000
  wall_s: 35.68608355522156
  return: -1.6597833333333334
  J_theta: 0.5518455728375199
  J_phi: 0.11421620463276576
  J_phi_theta: 0.6660617774702856
  J_I: 3.9302691904506433
  max_deflection_m: 78.36624666008133
  failures: 0
- timesteps: 400000
  wall_s: 105.14847564697266
  return: -1.6548473333333333
  J_theta: 0.5452170407556106
  J_phi: 0.11461694345924028
  J_phi_theta: 0.659833984214851
  J_I: 3.9695593939977982
  max_deflection_m: 79.153005160978
  failures: 0
- timesteps: 600000
  wall_s: 174.67679834365845
  return: -1.650151
  J_theta: 0.5382008992237148
  J_phi: 0.1153691442431873
  J_phi_theta: 0.6535700434669023
  J_I: 4.023617905037536
  max_deflection_m: 84.99483266759462
  failures: 0
- timesteps: 800000
  wall_s: 226.1725208759308
  return: -1.6594923333333333
  J_theta: 0.5410305084499355
  J_phi: 0.11545099148498006
  J_phi_theta: 0.6564814999349156
  J_I: 3.948802550389962
  max_deflection_m: 81.59839834216622
  failures: 0
- timesteps: 1000000
  wall_s: 271.030832529068
  return: -1.6519383333333335
  J_theta: 0.5396377541317028
  J_phi: 0.11544259981918063
  J_phi_theta: 0.6550803539508833
  J_I: 3.9311875963061316
  max_deflection_m: 80.89422303506605
  failures: 0
- timesteps: 1015808
  wall_s: 276.06273579597473
  return: -1.6489706666666668
  J_theta: 0.5387736748788136
  J_phi: 0.11545511511100327
  J_phi_theta: 0.6542287899898169
  J_I: 3.944461877443859
  max_deflection_m: 82.19249795581085
  failures: 0
reference_eval:
  return: -1.6610976666666666
  J_theta: 0.5493268096986738
  J_phi: 0.11455386520233823
  J_phi_theta: 0.6638806749010119
  J_I: 3.781504380835902
  failures: 0
final_comparison:
  agent:
    return: -1.6521518
    J_theta: 0.5380339061738084
    J_phi: 0.11869381606219095
    J_phi_theta: 0.6567277222359994
    J_I: 3.9973001798981587
    max_deflection_m: 83.28055437139793
    failures: 0
    episodes: 5
  reference:
    return: -1.6642516
    J_theta: 0.5486395194476217
    J_phi: 0.11776913274783589
    J_phi_theta: 0.6664086521954575
    J_I: 3.8302211865539086
    max_deflection_m: 72.54746932381207
    failures: 0
    episodes: 5

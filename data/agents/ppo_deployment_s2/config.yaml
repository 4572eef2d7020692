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
seed: 2
out: runs/ppo_deployment_s2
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
  seed: 2
  out: runs/ppo_deployment_s2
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
name: ppo_deployment_s2
training_wall_time_s: 244.5
learn_wall_time_s: 233.0
timesteps_done: 1015808
steps_per_s: 4359.9
eval_wall_time_s: 21.8
training_steps_per_s: 4809.6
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
date: '2026-12-15T06:35:44'
evaluations:
- timesteps: 200000
  wall_s: 51.445552587509155
  return: -1.655318
  J_theta: 0.548377323507614
  J_phi: 0.11450075465599817
  J_phi_theta: 0.6628780781636121
  J_I: 3.692720801230543
  max_deflection_m: 70.97441023216238
  failures: 0
- timesteps: 400000
  wall_s: 91.30238223075867
  return: -1.662291
  J_theta: 0.550281447964064
  J_phi: 0.11445721359191319
  J_phi_theta: 0.6647386615559772
  J_I: 3.68920287789456
  max_deflection_m: 73.02354321974767
  failures: 0
- timesteps: 600000
  wall_s: 136.12807703018188
  return: -1.653549
  J_theta: 0.5453832217544664
  J_phi: 0.11500941191188131
  J_phi_theta: 0.6603926336663478
  J_I: 3.721424097398111
  max_deflection_m: 74.8050154788928
  failures: 0
- timesteps: 800000
  wall_s: 182.43411540985107
  return: -1.6496253333333335
  J_theta: 0.5478161560022708
  J_phi: 0.11468145424857057
  J_phi_theta: 0.6624976102508415
  J_I: 3.76992575754284
  max_deflection_m: 70.2252233340377
  failures: 0
- timesteps: 1000000
  wall_s: 232.1370096206665
  return: -1.6447746666666667
  J_theta: 0.5443311305395201
  J_phi: 0.11496990749296532
  J_phi_theta: 0.6593010380324854
  J_I: 3.8160988931188506
  max_deflection_m: 71.3621850239257
  failures: 0
- timesteps: 1015808
  wall_s: 238.34473514556885
  return: -1.6468976666666666
  J_theta: 0.5455534148578397
  J_phi: 0.11479964200392702
  J_phi_theta: 0.6603530568617667
  J_I: 3.8044506020760753
  max_deflection_m: 71.32737463035366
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
    return: -1.6502044000000002
    J_theta: 0.5449480469770126
    J_phi: 0.11800600375543432
    J_phi_theta: 0.662954050732447
    J_I: 3.8531174258936596
    max_deflection_m: 72.22745008818602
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

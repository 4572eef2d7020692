algo: ppo
env_id: TetherLibration-v0
env_kwargs:
  control_dt: 10.0
  duration: 20.0
  phi_range_deg: 5.0
total_timesteps: 300000
n_envs: 2
seed: 0
out: runs/default
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -1.0
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.5
  channels:
  - attach_vy
  - attach_vz
normalize: true
failure_penalty: 2.0
eval_freq: 50000
options:
  algo: ppo
  env_id: TetherLibration-v0
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  seed: 0
  out: runs/default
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
  progress_bar: true
  verbose: 0
name: ppo_residual_offset
training_wall_time_s: 423.5
learn_wall_time_s: 398.9
timesteps_done: 301056
steps_per_s: 752.1
hardware:
  cpu: AMD EPYC
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 1
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.4.0
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-13T17:31:35'
evaluations:
- timesteps: 50000
  wall_s: 88.00347709655762
  return: -0.441713
  J_theta: 0.0020529765964881277
  J_phi: 0.04104774019685081
  J_phi_theta: 0.04310071679333894
  J_I: 13.688791534712974
  max_deflection_m: 995.3540084886504
  failures: 0
- timesteps: 100000
  wall_s: 171.64902019500732
  return: -0.36812
  J_theta: 0.0020959845754103773
  J_phi: 0.04069107791188538
  J_phi_theta: 0.04278706248729575
  J_I: 13.045055062738712
  max_deflection_m: 313.78547846299165
  failures: 0
- timesteps: 150000
  wall_s: 237.44888734817505
  return: -0.552947
  J_theta: 0.0022793284064081105
  J_phi: 0.0414474406386126
  J_phi_theta: 0.04372676904502071
  J_I: 13.866747363258733
  max_deflection_m: 1360.3054636466782
  failures: 0
- timesteps: 200000
  wall_s: 286.7336211204529
  return: -0.42086700000000005
  J_theta: 0.002002562517916641
  J_phi: 0.04106775759460885
  J_phi_theta: 0.043070320112525484
  J_I: 13.353392081768645
  max_deflection_m: 695.3480545656822
  failures: 0
- timesteps: 250000
  wall_s: 341.142541885376
  return: -0.4003663333333334
  J_theta: 0.0018995358344958224
  J_phi: 0.0406466760569422
  J_phi_theta: 0.04254621189143803
  J_I: 13.272146747981886
  max_deflection_m: 604.8091020928222
  failures: 0
- timesteps: 300000
  wall_s: 403.62021827697754
  return: -0.4329483333333333
  J_theta: 0.002210628790703721
  J_phi: 0.040857600765186866
  J_phi_theta: 0.04306822955589059
  J_I: 13.631514973172145
  max_deflection_m: 841.2478163883708
  failures: 0
- timesteps: 301056
  wall_s: 409.91544485092163
  return: -0.44601
  J_theta: 0.0019656820802013337
  J_phi: 0.04064722107215046
  J_phi_theta: 0.0426129031523518
  J_I: 13.562637440615037
  max_deflection_m: 999.2983221802989
  failures: 0
reference_eval:
  return: -0.525531
  J_theta: 0.002141714095563375
  J_phi: 0.0419965188537945
  J_phi_theta: 0.044138232949357877
  J_I: 13.946990781183294
  failures: 0
final_comparison:
  agent:
    return: -0.5740634
    J_theta: 0.0027241881914226787
    J_phi: 0.06267194510303885
    J_phi_theta: 0.06539613329446152
    J_I: 14.781924521467712
    max_deflection_m: 734.1541994321116
    failures: 0
    episodes: 5
  reference:
    return: -0.6439807999999999
    J_theta: 0.003156023628929496
    J_phi: 0.0650335263676174
    J_phi_theta: 0.0681895499965469
    J_I: 15.192929669678879
    max_deflection_m: 890.3778058326882
    failures: 0
    episodes: 5

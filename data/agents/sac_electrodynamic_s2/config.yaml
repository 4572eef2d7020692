algo: sac
starts_from: 'scratch'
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
total_timesteps: 60000
n_envs: 1
vec: auto
seed: 2
out: runs/sac_electrodynamic_s2
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.998
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch:
    - 64
    - 64
  policy: MlpPolicy
residual: false
residual_kwargs: null
normalize: true
failure_penalty: 10.0
eval_freq: 5000
libration_shaping: 1000.0
time_feature: true
final_angle_penalty: 0.0
options:
  algo: sac
  env_id: TetherLibration-v0
  task: electrodynamic
  env_kwargs: []
  total_timesteps: 60000
  n_envs: null
  vec: auto
  seed: 2
  out: runs/sac_electrodynamic_s2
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
name: sac_electrodynamic_s2
training_wall_time_s: 1706.2
learn_wall_time_s: 1684.0
timesteps_done: 60000
steps_per_s: 35.6
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 1
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-15T03:50:38'
evaluations:
- timesteps: 5000
  wall_s: 94.50949811935425
  return: 9.881018000000001
  J_theta: 0.005497763415357443
  J_phi: 0.1692266565299966
  J_phi_theta: 0.17472441994535406
  J_I: 13.932140763735816
  max_deflection_m: 141.6998863561665
  failures: 0
- timesteps: 10000
  wall_s: 225.33285927772522
  return: 10.728634333333334
  J_theta: 0.00565730822825383
  J_phi: 0.11033159258413135
  J_phi_theta: 0.11598890081238517
  J_I: 17.553106539082112
  max_deflection_m: 189.5561830459313
  failures: 0
- timesteps: 15000
  wall_s: 373.6792953014374
  return: 9.750302666666666
  J_theta: 0.006364063834929031
  J_phi: 0.054211422959747756
  J_phi_theta: 0.06057548679467678
  J_I: 21.45772253006888
  max_deflection_m: 258.6789112488441
  failures: 0
- timesteps: 20000
  wall_s: 510.88684010505676
  return: 10.720720333333333
  J_theta: 0.0044593804101903224
  J_phi: 0.08262332931437016
  J_phi_theta: 0.08708270972456049
  J_I: 24.903940675526133
  max_deflection_m: 827.1923197917193
  failures: 0
- timesteps: 25000
  wall_s: 649.1525859832764
  return: 12.380823333333334
  J_theta: 0.005862725665461495
  J_phi: 0.09167889249886023
  J_phi_theta: 0.09754161816432172
  J_I: 29.883889130177334
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 30000
  wall_s: 798.6884384155273
  return: 11.683877333333333
  J_theta: 0.005681235461433453
  J_phi: 0.055924427145711775
  J_phi_theta: 0.06160566260714523
  J_I: 30.606649916398467
  max_deflection_m: 315.7150471799843
  failures: 0
- timesteps: 35000
  wall_s: 941.9172704219818
  return: 9.655370666666666
  J_theta: 0.006706348422749173
  J_phi: 0.05247643172171109
  J_phi_theta: 0.05918278014446027
  J_I: 24.767443864377793
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 40000
  wall_s: 1097.6262760162354
  return: 10.443330000000001
  J_theta: 0.00842908517432607
  J_phi: 0.0447047846705663
  J_phi_theta: 0.05313386984489238
  J_I: 28.659758385857334
  max_deflection_m: 278.1072482997162
  failures: 0
- timesteps: 45000
  wall_s: 1257.7368409633636
  return: 11.405073666666667
  J_theta: 0.00590858412035923
  J_phi: 0.055320927612284944
  J_phi_theta: 0.06122951173264418
  J_I: 29.88610577015898
  max_deflection_m: 373.42941876035576
  failures: 0
- timesteps: 50000
  wall_s: 1404.8490948677063
  return: 11.533683000000002
  J_theta: 0.006899300254397801
  J_phi: 0.06468046239198098
  J_phi_theta: 0.07157976264637878
  J_I: 30.3692080245697
  max_deflection_m: 266.54379020800997
  failures: 0
- timesteps: 55000
  wall_s: 1549.4843883514404
  return: 11.788866666666665
  J_theta: 0.004343266148100649
  J_phi: 0.08000460966916241
  J_phi_theta: 0.08434787581726307
  J_I: 30.094423355282334
  max_deflection_m: 362.82519357930636
  failures: 0
- timesteps: 60000
  wall_s: 1694.2932617664337
  return: 10.893968
  J_theta: 0.004670209683577587
  J_phi: 0.05325136980612186
  J_phi_theta: 0.05792157948969945
  J_I: 28.596896353058813
  max_deflection_m: 365.75870700490424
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
    return: 10.705848200000002
    J_theta: 0.005004970645989837
    J_phi: 0.060193631070485566
    J_phi_theta: 0.0651986017164754
    J_I: 28.56109612075428
    max_deflection_m: 332.2541851524891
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

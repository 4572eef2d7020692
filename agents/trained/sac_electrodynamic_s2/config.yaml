algo: sac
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
total_timesteps: 40000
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
  gamma: 0.99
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
libration_shaping: 1.0
options:
  algo: sac
  env_id: TetherLibration-v0
  task: electrodynamic
  env_kwargs: []
  total_timesteps: null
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
  progress_bar: true
  verbose: 0
name: sac_electrodynamic_s2
training_wall_time_s: 316.8
learn_wall_time_s: 308.8
timesteps_done: 40000
steps_per_s: 129.6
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
date: '2026-12-15T00:51:38'
evaluations:
- timesteps: 5000
  wall_s: 41.51730680465698
  return: 11.635280666666667
  J_theta: 0.0068959574899392605
  J_phi: 0.1953654245638455
  J_phi_theta: 0.20226138205378474
  J_I: 18.515244359265278
  max_deflection_m: 157.1269063122398
  failures: 0
- timesteps: 10000
  wall_s: 92.75100612640381
  return: 15.598823666666666
  J_theta: 0.012064047295302196
  J_phi: 0.18673249020627922
  J_phi_theta: 0.19879653750158136
  J_I: 32.48455728714914
  max_deflection_m: 228.14698561236764
  failures: 0
- timesteps: 15000
  wall_s: 132.1774196624756
  return: 18.41664533333333
  J_theta: 0.012650088195519766
  J_phi: 0.17580048039265495
  J_phi_theta: 0.1884505685881747
  J_I: 45.90858207318539
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 20000
  wall_s: 168.54787683486938
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 25000
  wall_s: 203.4220027923584
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 30000
  wall_s: 240.10914158821106
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 35000
  wall_s: 277.7160918712616
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 40000
  wall_s: 312.7554142475128
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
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
    return: 18.38031
    J_theta: 0.014749658661340509
    J_phi: 0.19266582288347567
    J_phi_theta: 0.20741548154481615
    J_I: 45.940427417124226
    max_deflection_m: 265.0582974147686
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

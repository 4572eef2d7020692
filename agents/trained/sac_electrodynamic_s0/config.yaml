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
seed: 0
out: runs/sac_electrodynamic_s0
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
  seed: 0
  out: runs/sac_electrodynamic_s0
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
name: sac_electrodynamic_s0
training_wall_time_s: 546.2
learn_wall_time_s: 532.0
timesteps_done: 40000
steps_per_s: 75.2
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
date: '2026-12-15T00:39:18'
evaluations:
- timesteps: 5000
  wall_s: 54.09388446807861
  return: 11.847625666666667
  J_theta: 0.0075297427558270735
  J_phi: 0.19618055318101288
  J_phi_theta: 0.20371029593683995
  J_I: 19.135332505252634
  max_deflection_m: 160.4314015524216
  failures: 0
- timesteps: 10000
  wall_s: 123.23995614051819
  return: 15.382130666666667
  J_theta: 0.01150761028499595
  J_phi: 0.19654767692330136
  J_phi_theta: 0.20805528720829733
  J_I: 31.66618838965067
  max_deflection_m: 214.41275805783536
  failures: 0
- timesteps: 15000
  wall_s: 190.19757843017578
  return: 18.411575666666668
  J_theta: 0.01275510558285934
  J_phi: 0.17560670317918034
  J_phi_theta: 0.18836180876203965
  J_I: 45.86934469724537
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 20000
  wall_s: 263.2034161090851
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 25000
  wall_s: 339.89256024360657
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 30000
  wall_s: 412.34202909469604
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 35000
  wall_s: 479.01305651664734
  return: 18.42143
  J_theta: 0.012729623862769658
  J_phi: 0.17571106833713726
  J_phi_theta: 0.18844069219990692
  J_I: 45.940427417124226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 40000
  wall_s: 537.2714211940765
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

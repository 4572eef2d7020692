algo: sac
starts_from: 'scratch'
env_id: TetherLibration-v0
task: stationkeeping
env_kwargs:
  task: stationkeeping
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
total_timesteps: 40000
n_envs: 1
vec: auto
seed: 0
out: runs/sac_stationkeeping_s0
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
  task: stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/sac_stationkeeping_s0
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
name: sac_stationkeeping_s0
training_wall_time_s: 440.7
learn_wall_time_s: 432.2
timesteps_done: 40000
steps_per_s: 92.6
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
date: '2026-12-15T00:24:49'
evaluations:
- timesteps: 5000
  wall_s: 44.90944695472717
  return: -0.140338
  J_theta: 0.00126319326956703
  J_phi: 0.13933101734880282
  J_phi_theta: 0.14059421061836985
  J_I: 0.04539889585303297
  max_deflection_m: 8.107119103029016
  failures: 0
- timesteps: 10000
  wall_s: 95.82164311408997
  return: -0.11855333333333333
  J_theta: 0.0019175854148070555
  J_phi: 0.11599799718802366
  J_phi_theta: 0.1179155826028307
  J_I: 0.4979824828771442
  max_deflection_m: 33.35769255475087
  failures: 0
- timesteps: 15000
  wall_s: 146.66248083114624
  return: -0.07802966666666666
  J_theta: 0.0018824182629483864
  J_phi: 0.06749200720537836
  J_phi_theta: 0.06937442546832673
  J_I: 4.383889770967696
  max_deflection_m: 95.73715342108183
  failures: 0
- timesteps: 20000
  wall_s: 197.96178770065308
  return: -0.07057966666666667
  J_theta: 0.002391855274553667
  J_phi: 0.045245194354380104
  J_phi_theta: 0.04763704962893378
  J_I: 11.538507147511828
  max_deflection_m: 128.28987241463696
  failures: 0
- timesteps: 25000
  wall_s: 255.00414514541626
  return: -0.07158633333333332
  J_theta: 0.0030169663092671525
  J_phi: 0.03900224776244338
  J_phi_theta: 0.04201921407171053
  J_I: 14.780581847222473
  max_deflection_m: 149.95329105281414
  failures: 0
- timesteps: 30000
  wall_s: 311.33351159095764
  return: -0.07105
  J_theta: 0.002915695681254562
  J_phi: 0.039559627567656984
  J_phi_theta: 0.04247532324891154
  J_I: 14.38925428072217
  max_deflection_m: 137.1430308227515
  failures: 0
- timesteps: 35000
  wall_s: 363.8829960823059
  return: -0.06850466666666666
  J_theta: 0.0028112625232343496
  J_phi: 0.03940386712159056
  J_phi_theta: 0.04221512964482491
  J_I: 12.971371336598777
  max_deflection_m: 134.58508749354283
  failures: 0
- timesteps: 40000
  wall_s: 436.4658033847809
  return: -0.06985200000000001
  J_theta: 0.003332209740693422
  J_phi: 0.03904069145050755
  J_phi_theta: 0.04237290119120097
  J_I: 13.491580674428343
  max_deflection_m: 145.7632001563063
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
    return: -0.0751992
    J_theta: 0.003566720588368989
    J_phi: 0.043604233962216146
    J_phi_theta: 0.047170954550585134
    J_I: 13.814242947246424
    max_deflection_m: 143.68773245591788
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

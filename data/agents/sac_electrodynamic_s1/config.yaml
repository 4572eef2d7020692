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
seed: 1
out: runs/sac_electrodynamic_s1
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
  seed: 1
  out: runs/sac_electrodynamic_s1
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
name: sac_electrodynamic_s1
training_wall_time_s: 1698.3
learn_wall_time_s: 1670.8
timesteps_done: 60000
steps_per_s: 35.9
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
date: '2026-12-15T03:50:30'
evaluations:
- timesteps: 5000
  wall_s: 95.2133731842041
  return: 10.397198666666666
  J_theta: 0.005665983102326133
  J_phi: 0.17638430073992442
  J_phi_theta: 0.18205028384225055
  J_I: 14.966298376797035
  max_deflection_m: 136.75607485809974
  failures: 0
- timesteps: 10000
  wall_s: 227.21030831336975
  return: 12.298982
  J_theta: 0.005947166169489654
  J_phi: 0.10632459776612062
  J_phi_theta: 0.11227176393561027
  J_I: 22.981032520063025
  max_deflection_m: 201.66490670528637
  failures: 0
- timesteps: 15000
  wall_s: 373.76123666763306
  return: 11.29513
  J_theta: 0.005713092323996992
  J_phi: 0.056811871975139504
  J_phi_theta: 0.0625249642991365
  J_I: 26.25650516233
  max_deflection_m: 261.6957622048481
  failures: 0
- timesteps: 20000
  wall_s: 510.08404636383057
  return: 4.539366333333334
  J_theta: 0.004236409809472686
  J_phi: 0.049509645595465175
  J_phi_theta: 0.05374605540493787
  J_I: 15.555685693981866
  max_deflection_m: 141.46736209125888
  failures: 0
- timesteps: 25000
  wall_s: 645.8356256484985
  return: 12.051455333333335
  J_theta: 0.007690127064663987
  J_phi: 0.0952539412584726
  J_phi_theta: 0.10294406832313659
  J_I: 28.618472794662452
  max_deflection_m: 629.9973183430973
  failures: 0
- timesteps: 30000
  wall_s: 793.8534908294678
  return: 13.698177666666666
  J_theta: 0.007291954303095586
  J_phi: 0.04999553054428962
  J_phi_theta: 0.057287484847385196
  J_I: 34.329083440825094
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 35000
  wall_s: 937.874552488327
  return: 13.311726666666667
  J_theta: 0.006657719636302867
  J_phi: 0.060963127706146064
  J_phi_theta: 0.06762084734244893
  J_I: 33.289325266552524
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 40000
  wall_s: 1088.530138015747
  return: 11.488916000000001
  J_theta: 0.006677340800794018
  J_phi: 0.050981340042007835
  J_phi_theta: 0.057658680842801846
  J_I: 31.20325024571937
  max_deflection_m: 445.6398724890096
  failures: 0
- timesteps: 45000
  wall_s: 1247.9464945793152
  return: 11.539352666666666
  J_theta: 0.004233234802434846
  J_phi: 0.053598838502658314
  J_phi_theta: 0.05783207330509316
  J_I: 30.69187696474212
  max_deflection_m: 806.8561076441065
  failures: 0
- timesteps: 50000
  wall_s: 1396.7706899642944
  return: 15.398005333333332
  J_theta: 0.011485448930871021
  J_phi: 0.06612994607917441
  J_phi_theta: 0.07761539501004544
  J_I: 38.300938871403226
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 55000
  wall_s: 1541.2513508796692
  return: 13.409699666666667
  J_theta: 0.008064100950037395
  J_phi: 0.06467286246809223
  J_phi_theta: 0.07273696341812962
  J_I: 34.36328754752663
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 60000
  wall_s: 1681.5750391483307
  return: 14.737160666666666
  J_theta: 0.007854189177354504
  J_phi: 0.06511508157125613
  J_phi_theta: 0.07296927074861063
  J_I: 36.878539489437735
  max_deflection_m: 268.787217268358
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
    return: 14.606540200000001
    J_theta: 0.009419559110278516
    J_phi: 0.07224680523472847
    J_phi_theta: 0.08166636434500699
    J_I: 36.812812690183016
    max_deflection_m: 268.2195250427896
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

algo: sac
starts_from: 'scratch'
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
total_timesteps: 40000
n_envs: 1
vec: auto
seed: 0
out: runs/sac_robust_stationkeeping_s0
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
time_feature: false
final_angle_penalty: 0.0
options:
  algo: sac
  env_id: TetherLibration-v0
  task: robust_stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/sac_robust_stationkeeping_s0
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
name: sac_robust_stationkeeping_s0
training_wall_time_s: 280.5
learn_wall_time_s: 275.0
timesteps_done: 40000
steps_per_s: 145.4
eval_wall_time_s: 7.2
training_steps_per_s: 149.4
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
date: '2026-12-15T05:16:54'
evaluations:
- timesteps: 5000
  wall_s: 28.28282141685486
  return: -0.14392066666666667
  J_theta: 0.0012656338822196415
  J_phi: 0.14293860664600228
  J_phi_theta: 0.14420424052822192
  J_I: 0.02364379749365564
  max_deflection_m: 12.536015136073521
  failures: 0
- timesteps: 10000
  wall_s: 63.8890917301178
  return: -0.136605
  J_theta: 0.0011119904447940874
  J_phi: 0.13553126626664216
  J_phi_theta: 0.1366432567114362
  J_I: 0.12952252594663108
  max_deflection_m: 27.92321936449099
  failures: 0
- timesteps: 15000
  wall_s: 98.95246839523315
  return: -0.109871
  J_theta: 0.0015189800540269785
  J_phi: 0.10408689701234637
  J_phi_theta: 0.10560587706637335
  J_I: 2.0477030401879506
  max_deflection_m: 91.89324683690195
  failures: 0
- timesteps: 20000
  wall_s: 136.8465280532837
  return: -0.07872966666666667
  J_theta: 0.005185321880624683
  J_phi: 0.05502314381181559
  J_phi_theta: 0.06020846569244028
  J_I: 8.319970185745214
  max_deflection_m: 160.33813424371206
  failures: 0
- timesteps: 25000
  wall_s: 171.77261543273926
  return: -0.12213266666666667
  J_theta: 0.026846808866918315
  J_phi: 0.05479023456864742
  J_phi_theta: 0.08163704343556573
  J_I: 17.591669644695248
  max_deflection_m: 323.489608948959
  failures: 0
- timesteps: 30000
  wall_s: 206.42772912979126
  return: -0.08181500000000001
  J_theta: 0.006293223305858787
  J_phi: 0.04202773243290809
  J_phi_theta: 0.04832095573876688
  J_I: 14.348743798847364
  max_deflection_m: 287.08499841399674
  failures: 0
- timesteps: 35000
  wall_s: 244.58031845092773
  return: -0.08021133333333333
  J_theta: 0.005611137833536196
  J_phi: 0.04158684959490761
  J_phi_theta: 0.047197987428443805
  J_I: 15.140394464991358
  max_deflection_m: 252.80072455098374
  failures: 0
- timesteps: 40000
  wall_s: 278.2870054244995
  return: -0.07778766666666666
  J_theta: 0.004251641860548009
  J_phi: 0.03987588607241354
  J_phi_theta: 0.04412752793296155
  J_I: 15.822834112137647
  max_deflection_m: 206.07654600646774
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
    return: -0.085735
    J_theta: 0.004856464382140423
    J_phi: 0.04513607824606271
    J_phi_theta: 0.04999254262820313
    J_I: 16.786228282087148
    max_deflection_m: 211.48495185796045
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

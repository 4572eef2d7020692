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
seed: 1
out: runs/sac_robust_stationkeeping_s1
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
  seed: 1
  out: runs/sac_robust_stationkeeping_s1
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
name: sac_robust_stationkeeping_s1
training_wall_time_s: 279.4
learn_wall_time_s: 273.9
timesteps_done: 40000
steps_per_s: 146.1
eval_wall_time_s: 6.8
training_steps_per_s: 149.8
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
date: '2026-12-15T05:16:53'
evaluations:
- timesteps: 5000
  wall_s: 28.34915852546692
  return: -0.14296266666666665
  J_theta: 0.0012370458771715773
  J_phi: 0.14196915927282655
  J_phi_theta: 0.14320620514999813
  J_I: 0.04668631249924873
  max_deflection_m: 13.039412266130796
  failures: 0
- timesteps: 10000
  wall_s: 63.09921622276306
  return: -0.128718
  J_theta: 0.0015362490423677423
  J_phi: 0.12707684058658744
  J_phi_theta: 0.1286130896289552
  J_I: 0.21308620366710465
  max_deflection_m: 27.951136141368863
  failures: 0
- timesteps: 15000
  wall_s: 97.48181653022766
  return: -0.08772166666666666
  J_theta: 0.001767465132687801
  J_phi: 0.07994793536995125
  J_phi_theta: 0.08171540050263905
  J_I: 2.9049488736436295
  max_deflection_m: 111.37171619929195
  failures: 0
- timesteps: 20000
  wall_s: 134.25195026397705
  return: -0.06726766666666667
  J_theta: 0.0019772658874148115
  J_phi: 0.04522317550160913
  J_phi_theta: 0.04720044138902394
  J_I: 9.628074000487306
  max_deflection_m: 173.95721474459222
  failures: 0
- timesteps: 25000
  wall_s: 169.89678287506104
  return: -0.07345533333333333
  J_theta: 0.003176530761537077
  J_phi: 0.038437949987679486
  J_phi_theta: 0.041614480749216566
  J_I: 15.18781683618725
  max_deflection_m: 189.47076236534585
  failures: 0
- timesteps: 30000
  wall_s: 204.08919715881348
  return: -0.07532433333333334
  J_theta: 0.0036200322583370657
  J_phi: 0.0353831001693072
  J_phi_theta: 0.03900313242764427
  J_I: 17.267491867003976
  max_deflection_m: 202.55661696010483
  failures: 0
- timesteps: 35000
  wall_s: 243.47470617294312
  return: -0.07314033333333333
  J_theta: 0.0035472575709949365
  J_phi: 0.03371521856042393
  J_phi_theta: 0.037262476131418865
  J_I: 16.77764198543359
  max_deflection_m: 190.0459271372838
  failures: 0
- timesteps: 40000
  wall_s: 277.1721742153168
  return: -0.072336
  J_theta: 0.0039537082703839
  J_phi: 0.03149483566946232
  J_phi_theta: 0.03544854393984622
  J_I: 17.481287204032558
  max_deflection_m: 209.02871177584234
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
    return: -0.07927959999999999
    J_theta: 0.004109964785859429
    J_phi: 0.03748026520880941
    J_phi_theta: 0.04159022999466885
    J_I: 18.033794406945617
    max_deflection_m: 203.22689579933314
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

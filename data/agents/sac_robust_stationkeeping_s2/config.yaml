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
seed: 2
out: runs/sac_robust_stationkeeping_s2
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
  seed: 2
  out: runs/sac_robust_stationkeeping_s2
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
name: sac_robust_stationkeeping_s2
training_wall_time_s: 313.8
learn_wall_time_s: 308.0
timesteps_done: 40000
steps_per_s: 129.9
eval_wall_time_s: 8.3
training_steps_per_s: 133.5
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
date: '2026-12-15T05:23:21'
evaluations:
- timesteps: 5000
  wall_s: 33.00261402130127
  return: -0.14555433333333334
  J_theta: 0.001450461061541245
  J_phi: 0.14434961423006176
  J_phi_theta: 0.14580007529160302
  J_I: 0.038890041157476185
  max_deflection_m: 17.362533592761874
  failures: 0
- timesteps: 10000
  wall_s: 69.50084257125854
  return: -0.12798966666666667
  J_theta: 0.0018617299699051461
  J_phi: 0.1253930698233087
  J_phi_theta: 0.12725479979321386
  J_I: 0.49026307048553425
  max_deflection_m: 50.320142851378385
  failures: 0
- timesteps: 15000
  wall_s: 104.0595805644989
  return: -0.09814666666666667
  J_theta: 0.002816580532193301
  J_phi: 0.08921273580482732
  J_phi_theta: 0.0920293163370206
  J_I: 3.036147452492242
  max_deflection_m: 90.5374299328886
  failures: 0
- timesteps: 20000
  wall_s: 135.31966471672058
  return: -0.078695
  J_theta: 0.003786871495346212
  J_phi: 0.05509542122636412
  J_phi_theta: 0.05888229272171033
  J_I: 9.524789818247358
  max_deflection_m: 181.11117789774326
  failures: 0
- timesteps: 25000
  wall_s: 167.3990833759308
  return: -0.08060566666666667
  J_theta: 0.005669841917834453
  J_phi: 0.04091329288696663
  J_phi_theta: 0.046583134804801085
  J_I: 15.946911428230914
  max_deflection_m: 218.37822186489691
  failures: 0
- timesteps: 30000
  wall_s: 201.50351548194885
  return: -0.07449066666666666
  J_theta: 0.0025796528725947968
  J_phi: 0.0397747029939411
  J_phi_theta: 0.0423543558665359
  J_I: 14.200674435499872
  max_deflection_m: 274.23875650884463
  failures: 0
- timesteps: 35000
  wall_s: 258.3527500629425
  return: -0.07904
  J_theta: 0.004311879039107618
  J_phi: 0.04170492135001527
  J_phi_theta: 0.04601680038912289
  J_I: 15.132321180416042
  max_deflection_m: 235.80270416250292
  failures: 0
- timesteps: 40000
  wall_s: 310.3830816745758
  return: -0.07935566666666667
  J_theta: 0.004263855112203253
  J_phi: 0.04120863676921862
  J_phi_theta: 0.04547249188142186
  J_I: 15.559551161163514
  max_deflection_m: 253.21002815511233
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
    return: -0.0849966
    J_theta: 0.00450210788389249
    J_phi: 0.046415520319970004
    J_phi_theta: 0.050917628203862496
    J_I: 16.000739165804173
    max_deflection_m: 212.09540873761642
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

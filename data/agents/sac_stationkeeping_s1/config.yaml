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
seed: 1
out: runs/sac_stationkeeping_s1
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
  seed: 1
  out: runs/sac_stationkeeping_s1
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
name: sac_stationkeeping_s1
training_wall_time_s: 447.7
learn_wall_time_s: 437.7
timesteps_done: 40000
steps_per_s: 91.4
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
date: '2026-12-15T00:32:23'
evaluations:
- timesteps: 5000
  wall_s: 43.226484298706055
  return: -0.142045
  J_theta: 0.001211843596556792
  J_phi: 0.1410767922958489
  J_phi_theta: 0.1422886358924057
  J_I: 0.052024472473537094
  max_deflection_m: 9.10314156490952
  failures: 0
- timesteps: 10000
  wall_s: 97.2277307510376
  return: -0.123207
  J_theta: 0.001715152189858663
  J_phi: 0.12109960497472709
  J_phi_theta: 0.12281475716458573
  J_I: 0.3788436376600357
  max_deflection_m: 28.11676905413972
  failures: 0
- timesteps: 15000
  wall_s: 152.5320634841919
  return: -0.09051
  J_theta: 0.003229492850036452
  J_phi: 0.08146705622739638
  J_phi_theta: 0.0846965490774328
  J_I: 2.9798693128626486
  max_deflection_m: 71.77066920335727
  failures: 0
- timesteps: 20000
  wall_s: 204.41389513015747
  return: -0.07692466666666667
  J_theta: 0.0028802011414481676
  J_phi: 0.05399973734377617
  J_phi_theta: 0.056879938485224345
  J_I: 9.982766871895032
  max_deflection_m: 132.06046126053684
  failures: 0
- timesteps: 25000
  wall_s: 256.52199363708496
  return: -0.077498
  J_theta: 0.003845050743861885
  J_phi: 0.042753207667189486
  J_phi_theta: 0.04659825841105137
  J_I: 15.253350544886752
  max_deflection_m: 159.5420315896921
  failures: 0
- timesteps: 30000
  wall_s: 307.17285203933716
  return: -0.07605766666666666
  J_theta: 0.0028125649704140152
  J_phi: 0.04111954066879021
  J_phi_theta: 0.043932105639204216
  J_I: 15.967546227383236
  max_deflection_m: 159.6455919674965
  failures: 0
- timesteps: 35000
  wall_s: 374.44418454170227
  return: -0.07866733333333333
  J_theta: 0.003043665656110408
  J_phi: 0.04136141712914749
  J_phi_theta: 0.0444050827852579
  J_I: 16.79812589165206
  max_deflection_m: 162.88659709505868
  failures: 0
- timesteps: 40000
  wall_s: 441.94496297836304
  return: -0.07741933333333333
  J_theta: 0.004465492996724686
  J_phi: 0.03995632099586654
  J_phi_theta: 0.04442181399259123
  J_I: 16.21958789170644
  max_deflection_m: 163.37618179382363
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
    return: -0.08358639999999999
    J_theta: 0.004396194476972919
    J_phi: 0.04469215693489252
    J_phi_theta: 0.04908835141186545
    J_I: 16.85674637023556
    max_deflection_m: 171.67046751321166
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

algo: ppo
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
total_timesteps: 0
n_envs: 2
vec: auto
seed: 2
out: runs/ppo_rsk_s2
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 512
  batch_size: 128
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -3.0
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.3
normalize: true
failure_penalty: 10.0
eval_freq: 25000
libration_shaping: 0.0
time_feature: true
final_angle_penalty: 0.0
final_length_penalty: 0.0
time_to_target_cost: 0.0
limit_penalty: 0.0
train_reward_weights: {}
imitation:
  episodes: 120
  epochs: 300
  learning_rate: 0.001
  batch_size: 256
  weight_decay: 0.0001
  action_penalty: 0.001
  validation_fraction: 0.2
  eval_every: 50
  workers: null
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: robust_stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 2
  out: runs/ppo_rsk_s2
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
name: ppo_imitation_robust_stationkeeping_s2
training_wall_time_s: 248.7
learn_wall_time_s: 0.9
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 0.8
training_steps_per_s: 0.0
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v2836-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 2
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-18T09:32:50'
evaluations:
- timesteps: 0
  wall_s: 246.57364630699158
  return: -0.055030666666666665
  J_theta: 0.0020313101345230894
  J_phi: 0.028244258094132103
  J_phi_theta: 0.030275568228655195
  J_I: 10.679123395302126
  max_deflection_m: 314.3958076569997
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9738785548466903
    replay_J_I_over_reference: 0.9998437551172696
    replay_successes: 119
    seeds:
    - 502000
    - 502119
    infeasible: 0
  solve_wall_s: 183.3
  fit_wall_s: 46.1
  wall_s: 242.1
  evaluations:
  - epoch: 1
    train_loss: 0.019672870635986328
    val_loss: 0.018664401024580002
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 0.1517179012298584
  - epoch: 50
    train_loss: 0.0071328929625451565
    val_loss: 0.0064580682665109634
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 6.59602689743042
    return: -0.05490166666666666
    J_theta: 0.0019855976635491904
    J_phi: 0.02841141298708443
    J_phi_theta: 0.030397010650633622
    J_I: 10.539239823125051
    max_deflection_m: 318.72710598335715
    failures: 0
  - epoch: 100
    train_loss: 0.006819467525929213
    val_loss: 0.005966905504465103
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 17.636687994003296
    return: -0.054837666666666667
    J_theta: 0.001985970802430311
    J_phi: 0.028383076745328095
    J_phi_theta: 0.030369047547758404
    J_I: 10.539312963577133
    max_deflection_m: 313.60592567469075
    failures: 0
  - epoch: 150
    train_loss: 0.006674874108284712
    val_loss: 0.005724805407226086
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 25.908445835113525
    return: -0.055149000000000004
    J_theta: 0.0020535721168006746
    J_phi: 0.028193896599619267
    J_phi_theta: 0.03024746871641994
    J_I: 10.714981044307725
    max_deflection_m: 314.7894631991788
    failures: 0
  - epoch: 200
    train_loss: 0.006611613091081381
    val_loss: 0.005730187054723501
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 32.571640729904175
    return: -0.054664333333333336
    J_theta: 0.0019837553899067673
    J_phi: 0.02840013257502628
    J_phi_theta: 0.030383887964933045
    J_I: 10.456423217002017
    max_deflection_m: 309.88684738939963
    failures: 0
  - epoch: 250
    train_loss: 0.006596612744033337
    val_loss: 0.0057314541190862656
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 39.0613226890564
    return: -0.05474500000000001
    J_theta: 0.0019872296658291944
    J_phi: 0.028395098346800107
    J_phi_theta: 0.0303823280126293
    J_I: 10.493483092393928
    max_deflection_m: 313.98232197038334
    failures: 0
  - epoch: 300
    train_loss: 0.006566936615854502
    val_loss: 0.0056596789509058
    reference_train_loss: 0.042758140712976456
    reference_val_loss: 0.037985507398843765
    wall_s: 45.28060007095337
    return: -0.055031
    J_theta: 0.002031311367671158
    J_phi: 0.028244120315481746
    J_phi_theta: 0.0302754316831529
    J_I: 10.679198445602168
    max_deflection_m: 314.39706478426524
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
    return: -0.061343999999999996
    J_theta: 0.002338727356568284
    J_phi: 0.032904173805598166
    J_phi_theta: 0.035242901162166454
    J_I: 11.297057098126826
    max_deflection_m: 316.74422342938635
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

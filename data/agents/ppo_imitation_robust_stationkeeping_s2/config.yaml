algo: ppo
starts_from: 'clone:bound'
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
out: runs/ppo_rsk4_s2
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
  scale: 1.0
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
  episodes: 240
  epochs: 400
  learning_rate: 0.001
  batch_size: 256
  weight_decay: 0.0
  action_penalty: 0.0
  validation_fraction: 0.1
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
  out: runs/ppo_rsk4_s2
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
training_wall_time_s: 816.6
learn_wall_time_s: 0.8
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 0.7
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
date: '2026-12-18T12:52:19'
evaluations:
- timesteps: 0
  wall_s: 813.6348600387573
  return: -0.056286
  J_theta: 0.0018802864621372626
  J_phi: 0.028222713213373052
  J_phi_theta: 0.030102999675510316
  J_I: 10.692816744256822
  max_deflection_m: 353.02968105967665
  failures: 0
imitation_result:
  demonstrations:
    episodes: 240
    decisions: 68160
    replay_J_phi_theta_over_reference: 0.9751354953561889
    replay_J_I_over_reference: 0.9998427897171623
    replay_successes: 239
    seeds:
    - 502000
    - 502239
    infeasible: 0
  solve_wall_s: 521.5
  fit_wall_s: 250.7
  wall_s: 809.1
  evaluations:
  - epoch: 1
    train_loss: 0.008471525274217129
    val_loss: 0.009326445870101452
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 3.3591535091400146
  - epoch: 50
    train_loss: 0.0008514274377375841
    val_loss: 0.000966120685916394
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 102.99284839630127
    return: -0.05614466666666667
    J_theta: 0.001840123352641299
    J_phi: 0.028572613952439343
    J_phi_theta: 0.03041273730508064
    J_I: 10.572552555052214
    max_deflection_m: 349.7779173388637
    failures: 0
  - epoch: 100
    train_loss: 0.0006381578859873116
    val_loss: 0.0007751748198643327
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 172.204008102417
    return: -0.05668733333333333
    J_theta: 0.0019125986517307585
    J_phi: 0.028513226553776694
    J_phi_theta: 0.03042582520550745
    J_I: 10.637763996567188
    max_deflection_m: 355.9242396007123
    failures: 0
  - epoch: 150
    train_loss: 0.00048240559408441186
    val_loss: 0.0006728980224579573
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 186.00025367736816
    return: -0.05718633333333334
    J_theta: 0.002053906015359767
    J_phi: 0.0282927246447723
    J_phi_theta: 0.030346630660132063
    J_I: 10.635257625392496
    max_deflection_m: 360.80398739444246
    failures: 0
  - epoch: 200
    train_loss: 0.00046253460459411144
    val_loss: 0.0006594719015993178
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 198.50735020637512
    return: -0.05701733333333333
    J_theta: 0.002098444370537922
    J_phi: 0.028283090009193646
    J_phi_theta: 0.03038153437973157
    J_I: 10.611758135470907
    max_deflection_m: 359.0366627027972
    failures: 0
  - epoch: 250
    train_loss: 0.0004052199947182089
    val_loss: 0.0006047971546649933
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 210.64240550994873
    return: -0.056354666666666664
    J_theta: 0.001905964391483326
    J_phi: 0.02830297795553671
    J_phi_theta: 0.030208942347020037
    J_I: 10.578494005093614
    max_deflection_m: 358.4560813459229
    failures: 0
  - epoch: 300
    train_loss: 0.0004029741103295237
    val_loss: 0.0006106413202360272
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 223.45877146720886
    return: -0.056124
    J_theta: 0.0018781269515475924
    J_phi: 0.028805653934000017
    J_phi_theta: 0.030683780885547605
    J_I: 10.33763396082135
    max_deflection_m: 357.2385130019201
    failures: 0
  - epoch: 350
    train_loss: 0.00035699401632882655
    val_loss: 0.0005831181770190597
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 237.15815949440002
    return: -0.05671166666666667
    J_theta: 0.001953076983084709
    J_phi: 0.028233061909616636
    J_phi_theta: 0.03018613889270134
    J_I: 10.72443412843892
    max_deflection_m: 356.1962943779038
    failures: 0
  - epoch: 400
    train_loss: 0.0003650828148238361
    val_loss: 0.0006232537562027574
    reference_train_loss: 0.04073548689484596
    reference_val_loss: 0.037985507398843765
    wall_s: 249.91524362564087
    return: -0.05628766666666666
    J_theta: 0.001880292590004276
    J_phi: 0.02822238509796876
    J_phi_theta: 0.030102677687973034
    J_I: 10.693210694412636
    max_deflection_m: 353.0469880820089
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
    return: -0.0637992
    J_theta: 0.0021131482013446185
    J_phi: 0.03303096055220344
    J_phi_theta: 0.03514410875354806
    J_I: 11.297003931153391
    max_deflection_m: 374.73650875878667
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

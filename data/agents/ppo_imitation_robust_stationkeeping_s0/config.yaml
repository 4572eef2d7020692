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
seed: 0
out: runs/ppo_rsk4_s0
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
  weight_decay: 0
  action_penalty: 0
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
  seed: 0
  out: runs/ppo_rsk4_s0
  resume: null
  hyperparams: null
  hp:
  - imitation={"episodes":240,"epochs":400,"weight_decay":0,"action_penalty":0,"validation_fraction":0.1}
  residual: null
  residual_scale: 1.0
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
name: ppo_imitation_robust_stationkeeping_s0
training_wall_time_s: 484.7
learn_wall_time_s: 0.8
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
date: '2026-12-18T12:27:41'
evaluations:
- timesteps: 0
  wall_s: 481.85948157310486
  return: -0.056320666666666665
  J_theta: 0.001865202000978011
  J_phi: 0.02828488489788597
  J_phi_theta: 0.03015008689886398
  J_I: 10.611165242955229
  max_deflection_m: 355.301405622965
  failures: 0
imitation_result:
  demonstrations:
    episodes: 240
    decisions: 68160
    replay_J_phi_theta_over_reference: 0.9734251243569306
    replay_J_I_over_reference: 0.9998436981069309
    replay_successes: 239
    seeds:
    - 500000
    - 500239
    infeasible: 0
  solve_wall_s: 359.5
  fit_wall_s: 95.9
  wall_s: 478.3
  evaluations:
  - epoch: 1
    train_loss: 0.00857868604362011
    val_loss: 0.008573002181947231
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 0.3611767292022705
  - epoch: 50
    train_loss: 0.0007430905243381858
    val_loss: 0.0011202997993677855
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 12.49788784980774
    return: -0.056529666666666666
    J_theta: 0.001957538574567718
    J_phi: 0.028205410127579943
    J_phi_theta: 0.030162948702147665
    J_I: 10.7096503831705
    max_deflection_m: 351.0594173013838
    failures: 0
  - epoch: 100
    train_loss: 0.0005711491103284061
    val_loss: 0.0009496173006482422
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 23.881351232528687
    return: -0.05642666666666666
    J_theta: 0.0019025994977095364
    J_phi: 0.028222771344802406
    J_phi_theta: 0.030125370842511944
    J_I: 10.891701294517361
    max_deflection_m: 348.0327438955422
    failures: 0
  - epoch: 150
    train_loss: 0.0004806099459528923
    val_loss: 0.0009030030923895538
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 35.33179807662964
    return: -0.05564
    J_theta: 0.0018624480145503315
    J_phi: 0.02835857480205525
    J_phi_theta: 0.030221022816605585
    J_I: 10.55427223581618
    max_deflection_m: 345.88700106688776
    failures: 0
  - epoch: 200
    train_loss: 0.0004156813083682209
    val_loss: 0.0008472679764963686
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 46.80111575126648
    return: -0.05611966666666667
    J_theta: 0.0019330393897081099
    J_phi: 0.028206485002196566
    J_phi_theta: 0.030139524391904676
    J_I: 10.767052193655088
    max_deflection_m: 349.08313627693155
    failures: 0
  - epoch: 250
    train_loss: 0.0004077114281244576
    val_loss: 0.0008554055239073932
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 58.49491739273071
    return: -0.055956000000000006
    J_theta: 0.0019060284603767007
    J_phi: 0.028287007375505477
    J_phi_theta: 0.030193035835882176
    J_I: 10.543452073947426
    max_deflection_m: 352.05743542728493
    failures: 0
  - epoch: 300
    train_loss: 0.0003547611413523555
    val_loss: 0.0008129821508191526
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 70.28164839744568
    return: -0.05585966666666667
    J_theta: 0.0018848525234138943
    J_phi: 0.028342063122969777
    J_phi_theta: 0.030226915646383672
    J_I: 10.516601722186161
    max_deflection_m: 352.6989967607987
    failures: 0
  - epoch: 350
    train_loss: 0.0003544556675478816
    val_loss: 0.0008137024124152958
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 82.67202115058899
    return: -0.05582633333333333
    J_theta: 0.0018740529198161624
    J_phi: 0.028269818373779895
    J_phi_theta: 0.030143871293596053
    J_I: 10.634436620804822
    max_deflection_m: 349.14081723933896
    failures: 0
  - epoch: 400
    train_loss: 0.0003268643340561539
    val_loss: 0.0008123655570670962
    reference_train_loss: 0.04214225336909294
    reference_val_loss: 0.048218946903944016
    wall_s: 94.97976040840149
    return: -0.056322000000000004
    J_theta: 0.001865298349389518
    J_phi: 0.02828465381747346
    J_phi_theta: 0.03014995216686298
    J_I: 10.61143078362513
    max_deflection_m: 355.30983667685337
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
    return: -0.064128
    J_theta: 0.002164404230445809
    J_phi: 0.033085579373317214
    J_phi_theta: 0.03524998360376302
    J_I: 11.253812079387187
    max_deflection_m: 376.28998942112696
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

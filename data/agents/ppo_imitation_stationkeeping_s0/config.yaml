algo: ppo
starts_from: 'clone:bound'
env_id: TetherLibration-v0
task: stationkeeping
env_kwargs:
  task: stationkeeping
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
total_timesteps: 0
n_envs: 2
vec: auto
seed: 0
out: runs/ppo_sk_s0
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
  task: stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 0
  out: runs/ppo_sk_s0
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
name: ppo_imitation_stationkeeping_s0
training_wall_time_s: 488.2
learn_wall_time_s: 1.3
timesteps_done: 0
steps_per_s: 0.0
eval_wall_time_s: 1.2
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
date: '2026-12-18T09:09:19'
evaluations:
- timesteps: 0
  wall_s: 484.2537364959717
  return: -0.05998233333333334
  J_theta: 0.001995694081405066
  J_phi: 0.03336258349436649
  J_phi_theta: 0.03535827757577156
  J_I: 11.47242611939692
  max_deflection_m: 269.2911869965565
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9722326588225461
    replay_J_I_over_reference: 1.0000000065744363
    replay_successes: 120
    seeds:
    - 500000
    - 500119
    infeasible: 0
  solve_wall_s: 322.6
  fit_wall_s: 137.9
  wall_s: 475.2
  evaluations:
  - epoch: 1
    train_loss: 0.010700847022235394
    val_loss: 0.011495543643832207
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 0.19741559028625488
  - epoch: 50
    train_loss: 0.003932026214897633
    val_loss: 0.004231021739542484
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 5.987857103347778
    return: -0.059757000000000005
    J_theta: 0.00198412906711058
    J_phi: 0.03350075591657963
    J_phi_theta: 0.03548488498369021
    J_I: 11.326887564753987
    max_deflection_m: 272.86987678691077
    failures: 0
  - epoch: 100
    train_loss: 0.0037835179828107357
    val_loss: 0.004101169295608997
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 31.175137996673584
    return: -0.059881
    J_theta: 0.0019978461971631362
    J_phi: 0.03347308901373724
    J_phi_theta: 0.035470935210900376
    J_I: 11.383153030667321
    max_deflection_m: 268.73059798707754
    failures: 0
  - epoch: 150
    train_loss: 0.003760887309908867
    val_loss: 0.0041037374176084995
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 63.03883409500122
    return: -0.059773
    J_theta: 0.001989350805626853
    J_phi: 0.03344891684511143
    J_phi_theta: 0.035438267650738285
    J_I: 11.35784356059083
    max_deflection_m: 266.7743447103657
    failures: 0
  - epoch: 200
    train_loss: 0.0037663972470909357
    val_loss: 0.0040545472875237465
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 96.41520357131958
    return: -0.059983
    J_theta: 0.0020155360241702713
    J_phi: 0.033312259911933484
    J_phi_theta: 0.03532779593610375
    J_I: 11.516066027189199
    max_deflection_m: 270.9860228120273
    failures: 0
  - epoch: 250
    train_loss: 0.00377133977599442
    val_loss: 0.004062389023602009
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 120.5139102935791
    return: -0.05998033333333334
    J_theta: 0.001994088886031535
    J_phi: 0.033342037588576214
    J_phi_theta: 0.035336126474607744
    J_I: 11.482422153763459
    max_deflection_m: 271.9799968068267
    failures: 0
  - epoch: 300
    train_loss: 0.0037424499168992043
    val_loss: 0.004047232214361429
    reference_train_loss: 0.03023182414472103
    reference_val_loss: 0.03145729750394821
    wall_s: 136.99537301063538
    return: -0.05998233333333334
    J_theta: 0.001995687611337931
    J_phi: 0.03336256281682136
    J_phi_theta: 0.03535825042815929
    J_I: 11.47241224579146
    max_deflection_m: 269.2860163143448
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
    return: -0.0659942
    J_theta: 0.0023060266490515435
    J_phi: 0.037871902401003174
    J_phi_theta: 0.04017792905005472
    J_I: 11.955015562170754
    max_deflection_m: 276.33986855687505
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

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
seed: 1
out: runs/ppo_sk_s1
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
  seed: 1
  out: runs/ppo_sk_s1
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
name: ppo_imitation_stationkeeping_s1
training_wall_time_s: 207.9
learn_wall_time_s: 0.7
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
date: '2026-12-18T09:13:17'
evaluations:
- timesteps: 0
  wall_s: 205.9115390777588
  return: -0.05998833333333334
  J_theta: 0.0019871614323513837
  J_phi: 0.03339010278778728
  J_phi_theta: 0.03537726422013866
  J_I: 11.434569211993718
  max_deflection_m: 273.1944730938873
  failures: 0
imitation_result:
  demonstrations:
    episodes: 120
    decisions: 34080
    replay_J_phi_theta_over_reference: 0.9727015638021602
    replay_J_I_over_reference: 1.0000000066852435
    replay_successes: 120
    seeds:
    - 501000
    - 501119
    infeasible: 0
  solve_wall_s: 147.6
  fit_wall_s: 40.6
  wall_s: 201.0
  evaluations:
  - epoch: 1
    train_loss: 0.010499249212443829
    val_loss: 0.010130265727639198
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 0.1427750587463379
  - epoch: 50
    train_loss: 0.004080518614500761
    val_loss: 0.003934897948056459
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 5.399112224578857
    return: -0.06007766666666666
    J_theta: 0.0019744901113023954
    J_phi: 0.0336050258245088
    J_phi_theta: 0.03557951593581119
    J_I: 11.396886115610727
    max_deflection_m: 279.67368523752265
    failures: 0
  - epoch: 100
    train_loss: 0.003981577232480049
    val_loss: 0.003852121764793992
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 14.573718547821045
    return: -0.05998566666666666
    J_theta: 0.0019987658492702062
    J_phi: 0.03346871207011421
    J_phi_theta: 0.03546747791938442
    J_I: 11.41163027256748
    max_deflection_m: 280.59803556545677
    failures: 0
  - epoch: 150
    train_loss: 0.003950461279600859
    val_loss: 0.0038153238128870726
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 21.908496141433716
    return: -0.05984766666666667
    J_theta: 0.0019992184497242362
    J_phi: 0.033375760280799076
    J_phi_theta: 0.03537497873052331
    J_I: 11.397215985756082
    max_deflection_m: 280.05291111063616
    failures: 0
  - epoch: 200
    train_loss: 0.003941328730434179
    val_loss: 0.003804773325100541
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 28.020829439163208
    return: -0.059858666666666664
    J_theta: 0.0019795430879586957
    J_phi: 0.033473980114532315
    J_phi_theta: 0.03545352320249101
    J_I: 11.372263308949622
    max_deflection_m: 274.97020509413727
    failures: 0
  - epoch: 250
    train_loss: 0.003942934330552816
    val_loss: 0.0038092180620878935
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 33.784883975982666
    return: -0.05985533333333334
    J_theta: 0.0019934274610249104
    J_phi: 0.03341767048043714
    J_phi_theta: 0.03541109794146205
    J_I: 11.371083305913842
    max_deflection_m: 277.1273916421158
    failures: 0
  - epoch: 300
    train_loss: 0.003941586706787348
    val_loss: 0.003789254231378436
    reference_train_loss: 0.030799023807048798
    reference_val_loss: 0.030086837708950043
    wall_s: 39.8202440738678
    return: -0.05998833333333334
    J_theta: 0.0019871653577245934
    J_phi: 0.03338990747458698
    J_phi_theta: 0.03537707283231157
    J_I: 11.43466076071168
    max_deflection_m: 273.19818082569185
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
    return: -0.06607539999999999
    J_theta: 0.0023069249185382404
    J_phi: 0.03788195384286139
    J_phi_theta: 0.04018887876139963
    J_I: 11.938243273515265
    max_deflection_m: 280.2682060440234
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

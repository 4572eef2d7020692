algo: ppo
starts_from: 'residual:swing_retrieval'
env_id: TetherLibration-v0
task: retrieval
env_kwargs:
  task: retrieval
  control_dt: 10.0
  attachment_law: wave_absorbing
  actuators:
  - current
  - tension
total_timesteps: 3000000
n_envs: 64
vec: batched
seed: 1
out: runs/ppo_rt2_s1
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 256
  batch_size: 2048
  n_epochs: 10
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -2.5
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.3
  base: swing_retrieval
  compose: law
normalize:
  clip_reward: 1000.0
failure_penalty: 100.0
eval_freq: 500000
eval_episodes: 10
libration_shaping: 0.0
time_feature: false
final_angle_penalty: 0.0
final_length_penalty: 0.0
time_to_target_cost: 1.0
limit_penalty: 50.0
train_reward_weights:
  theta: 0.0
  phi: 0.0
  current: 0.0
  length: 0.0
  deflection: 0.0
  thrust: 0.0
imitation: null
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: retrieval
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 1
  out: runs/ppo_rt2_s1
  resume: null
  hyperparams: null
  hp: []
  residual: null
  residual_scale: null
  residual_channels: []
  normalize: null
  eval_freq: null
  failure_penalty: null
  eval_episodes: null
  checkpoint_freq: 50000
  final_episodes: 5
  torch_threads: 1
  device: cpu
  tensorboard: true
  progress_bar: false
  verbose: 0
name: ppo_retrieval_s1
training_wall_time_s: 422.5
learn_wall_time_s: 412.5
timesteps_done: 3014656
steps_per_s: 7307.5
eval_wall_time_s: 52.6
training_steps_per_s: 8376.0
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
date: '2026-12-18T15:44:05'
evaluations:
- timesteps: 500032
  wall_s: 68.03710722923279
  return: -2.5611508
  J_theta: 0.4807264816673367
  J_phi: 0.9905540707084372
  J_phi_theta: 1.471280552375774
  J_I: 5.804177607343506
  max_deflection_m: 734.3145500901757
  failures: 0
  successes: 9
- timesteps: 1000064
  wall_s: 136.1906566619873
  return: -2.5516518
  J_theta: 0.5003973281066876
  J_phi: 0.9640671060729227
  J_phi_theta: 1.4644644341796105
  J_I: 5.72604038650476
  max_deflection_m: 669.9847432284357
  failures: 1
  successes: 8
- timesteps: 1500096
  wall_s: 201.85320377349854
  return: -2.6443481
  J_theta: 0.5516180815522901
  J_phi: 0.9959262928285064
  J_phi_theta: 1.5475443743807964
  J_I: 5.599410226200105
  max_deflection_m: 762.4561269385981
  failures: 1
  successes: 5
- timesteps: 2000128
  wall_s: 266.98391795158386
  return: -2.4972462
  J_theta: 0.48454434905861277
  J_phi: 0.889657080211337
  J_phi_theta: 1.3742014292699498
  J_I: 5.812111065025367
  max_deflection_m: 719.9249345233626
  failures: 0
  successes: 8
- timesteps: 2500160
  wall_s: 334.28415632247925
  return: -2.7101394
  J_theta: 0.5758704052795085
  J_phi: 1.01854588693598
  J_phi_theta: 1.5944162922154888
  J_I: 5.635772152579063
  max_deflection_m: 743.7508426799393
  failures: 2
  successes: 7
- timesteps: 3000192
  wall_s: 400.5239062309265
  return: -2.5826652
  J_theta: 0.5024070745540886
  J_phi: 0.9661774832463841
  J_phi_theta: 1.4685845578004728
  J_I: 5.767651927084659
  max_deflection_m: 739.8556911120817
  failures: 1
  successes: 8
- timesteps: 3014656
  wall_s: 409.43176007270813
  return: -2.5209462
  J_theta: 0.4888515022452487
  J_phi: 0.9235553330141488
  J_phi_theta: 1.4124068352593977
  J_I: 5.718151602820937
  max_deflection_m: 715.9481816775243
  failures: 2
  successes: 7
imitation_result: null
reference_eval:
  return: -4.0260031
  J_theta: 0.018988496304264017
  J_phi: 0.21427729284422087
  J_phi_theta: 0.2332657891484849
  J_I: 27.662447900066248
  failures: 0
final_comparison:
  agent:
    return: -2.5953376000000006
    J_theta: 0.505614833171713
    J_phi: 0.9932640833240913
    J_phi_theta: 1.4988789164958045
    J_I: 5.741884524146512
    max_deflection_m: 710.3990695984013
    failures: 1
    episodes: 5
  reference:
    return: -4.0011662
    J_theta: 0.018679867051322324
    J_phi: 0.21366475279705308
    J_phi_theta: 0.2323446198483754
    J_I: 27.655057337514837
    max_deflection_m: 322.5988772294018
    failures: 0
    episodes: 5

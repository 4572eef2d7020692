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
seed: 0
out: runs/ppo_rt2_s0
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
  seed: 0
  out: runs/ppo_rt2_s0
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
name: ppo_retrieval_s0
training_wall_time_s: 430.6
learn_wall_time_s: 420.7
timesteps_done: 3014656
steps_per_s: 7166.5
eval_wall_time_s: 54.0
training_steps_per_s: 8221.0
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
date: '2026-12-18T15:36:58'
evaluations:
- timesteps: 500032
  wall_s: 66.17916822433472
  return: -2.6537444
  J_theta: 0.5244538044587311
  J_phi: 1.0190633973251697
  J_phi_theta: 1.5435172017839007
  J_I: 5.632991301481916
  max_deflection_m: 745.6626134969122
  failures: 1
  successes: 9
- timesteps: 1000064
  wall_s: 136.43633270263672
  return: -3.0944867
  J_theta: 0.8400973064171442
  J_phi: 1.1478830460177925
  J_phi_theta: 1.9879803524349366
  J_I: 5.551275359210028
  max_deflection_m: 716.148730459862
  failures: 2
  successes: 6
- timesteps: 1500096
  wall_s: 205.9495918750763
  return: -2.6097252
  J_theta: 0.4762654729149414
  J_phi: 1.0039826448104507
  J_phi_theta: 1.4802481177253923
  J_I: 5.81786755994896
  max_deflection_m: 784.8926440426897
  failures: 0
  successes: 8
- timesteps: 2000128
  wall_s: 275.2197849750519
  return: -2.3847704
  J_theta: 0.37885785980632836
  J_phi: 0.8580056927934478
  J_phi_theta: 1.236863552599776
  J_I: 5.555914491200634
  max_deflection_m: 793.4498899965884
  failures: 1
  successes: 7
- timesteps: 2500160
  wall_s: 340.88871335983276
  return: -2.43803
  J_theta: 0.42400582813761967
  J_phi: 0.8482846071014674
  J_phi_theta: 1.272290435239087
  J_I: 5.650614169118813
  max_deflection_m: 860.8808141707253
  failures: 1
  successes: 7
- timesteps: 3000192
  wall_s: 409.710072517395
  return: -2.4757862
  J_theta: 0.45939494708062023
  J_phi: 0.8522123925206507
  J_phi_theta: 1.3116073396012708
  J_I: 5.698570539944091
  max_deflection_m: 792.873071568372
  failures: 1
  successes: 8
- timesteps: 3014656
  wall_s: 418.2767210006714
  return: -2.4075002000000003
  J_theta: 0.3769800723097827
  J_phi: 0.8569110368627323
  J_phi_theta: 1.2338911091725149
  J_I: 5.750468971245069
  max_deflection_m: 794.8376687826434
  failures: 1
  successes: 8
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
    return: -2.4130656
    J_theta: 0.3498532814839814
    J_phi: 0.9036062846601679
    J_phi_theta: 1.2534595661441492
    J_I: 5.826117179180234
    max_deflection_m: 793.31934505532
    failures: 0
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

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
seed: 2
out: runs/ppo_rt2_s2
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
  seed: 2
  out: runs/ppo_rt2_s2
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
name: ppo_retrieval_s2
training_wall_time_s: 417.1
learn_wall_time_s: 407.5
timesteps_done: 3014656
steps_per_s: 7397.4
eval_wall_time_s: 51.5
training_steps_per_s: 8467.8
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
date: '2026-12-18T15:51:06'
evaluations:
- timesteps: 500032
  wall_s: 62.030693769454956
  return: -2.7026101999999996
  J_theta: 0.6390005415453843
  J_phi: 0.9821027235478926
  J_phi_theta: 1.6211032650932768
  J_I: 5.639026248545514
  max_deflection_m: 731.2982347268912
  failures: 1
  successes: 8
- timesteps: 1000064
  wall_s: 133.0735034942627
  return: -2.6166025999999993
  J_theta: 0.46226871804937597
  J_phi: 1.069893806780674
  J_phi_theta: 1.5321625248300499
  J_I: 5.698287116354445
  max_deflection_m: 782.1825436980226
  failures: 0
  successes: 10
- timesteps: 1500096
  wall_s: 197.1929886341095
  return: -2.6410359
  J_theta: 0.5505368316963952
  J_phi: 1.009691828964567
  J_phi_theta: 1.5602286606609623
  J_I: 5.406091954885181
  max_deflection_m: 699.3043176876329
  failures: 3
  successes: 7
- timesteps: 2000128
  wall_s: 263.5921936035156
  return: -2.6431084999999994
  J_theta: 0.5634536755697266
  J_phi: 0.9865797948247519
  J_phi_theta: 1.5500334703944785
  J_I: 5.634941539855492
  max_deflection_m: 755.4427092909319
  failures: 1
  successes: 7
- timesteps: 2500160
  wall_s: 328.87865447998047
  return: -2.5381205
  J_theta: 0.45393006849158174
  J_phi: 0.9896132617387297
  J_phi_theta: 1.4435433302303118
  J_I: 5.762468818273454
  max_deflection_m: 724.5906352561694
  failures: 0
  successes: 8
- timesteps: 3000192
  wall_s: 395.5972545146942
  return: -2.3828166
  J_theta: 0.36692589212320353
  J_phi: 0.9237539800096203
  J_phi_theta: 1.2906798721328236
  J_I: 5.787916010346442
  max_deflection_m: 751.5352281593593
  failures: 0
  successes: 8
- timesteps: 3014656
  wall_s: 404.6356611251831
  return: -2.7316914999999997
  J_theta: 0.6628325497414231
  J_phi: 0.9667270421943492
  J_phi_theta: 1.6295595919357726
  J_I: 5.842822938682103
  max_deflection_m: 777.8545436293005
  failures: 1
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
    return: -2.3691936
    J_theta: 0.4209515472956924
    J_phi: 0.8628240307167712
    J_phi_theta: 1.2837755780124636
    J_I: 5.797025308830039
    max_deflection_m: 746.7032142130499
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

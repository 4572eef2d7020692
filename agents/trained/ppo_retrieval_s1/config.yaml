algo: ppo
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
out: runs/ppo_rt_s1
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
  out: runs/ppo_rt_s1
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
name: ppo_retrieval_s1
training_wall_time_s: 465.9
learn_wall_time_s: 458.6
timesteps_done: 3014656
steps_per_s: 6572.9
eval_wall_time_s: 19.4
training_steps_per_s: 6862.5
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
date: '2026-12-18T14:56:23'
evaluations:
- timesteps: 500032
  wall_s: 70.67658400535583
  return: -2.6075773333333334
  J_theta: 0.5795692149840025
  J_phi: 0.9491791466232596
  J_phi_theta: 1.528748361607262
  J_I: 5.7754167256033995
  max_deflection_m: 640.4165658240184
  failures: 0
- timesteps: 1000064
  wall_s: 139.9779224395752
  return: -2.56078
  J_theta: 0.5287056945633234
  J_phi: 0.9447062621156214
  J_phi_theta: 1.4734119566789448
  J_I: 5.9063806844484645
  max_deflection_m: 750.058300817535
  failures: 0
- timesteps: 1500096
  wall_s: 200.47107601165771
  return: -2.5978966666666667
  J_theta: 0.5592080424785938
  J_phi: 0.9597401919323033
  J_phi_theta: 1.518948234410897
  J_I: 5.265382471837097
  max_deflection_m: 860.5093407797382
  failures: 1
- timesteps: 2000128
  wall_s: 262.78098702430725
  return: -2.3385926666666665
  J_theta: 0.40426935095118144
  J_phi: 0.8255232526512218
  J_phi_theta: 1.2297926036024034
  J_I: 5.7923474444135366
  max_deflection_m: 748.6611953514648
  failures: 0
- timesteps: 2500160
  wall_s: 332.58058404922485
  return: -2.8258073333333336
  J_theta: 0.722515465461337
  J_phi: 0.9987851331913721
  J_phi_theta: 1.7213005986527092
  J_I: 5.614139342364413
  max_deflection_m: 694.1722163851219
  failures: 1
- timesteps: 3000192
  wall_s: 453.23762369155884
  return: -2.782488666666666
  J_theta: 0.6743124647595112
  J_phi: 0.9953861426917445
  J_phi_theta: 1.6696986074512556
  J_I: 5.863332315885291
  max_deflection_m: 783.307566966574
  failures: 0
- timesteps: 3014656
  wall_s: 458.9093577861786
  return: -2.663710333333334
  J_theta: 0.6003393081801521
  J_phi: 0.9713771782973878
  J_phi_theta: 1.5717164864775401
  J_I: 5.619590508550178
  max_deflection_m: 685.5842659808023
  failures: 1
imitation_result: null
reference_eval:
  return: -3.8976450000000002
  J_theta: 0.01961555876008192
  J_phi: 0.20503616674198863
  J_phi_theta: 0.22465172550207055
  J_I: 27.54179323476467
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

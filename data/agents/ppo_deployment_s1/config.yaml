algo: ppo
starts_from: 'residual:reference'
env_id: TetherLibration-v0
task: deployment
env_kwargs:
  task: deployment
  control_dt: 10.0
  attachment_law: wave_absorbing
  actuators:
  - current
  - tension
total_timesteps: 1000000
n_envs: 64
vec: batched
seed: 1
out: runs/ppo_deployment_s1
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
normalize: true
failure_penalty: 10.0
eval_freq: 200000
libration_shaping: 0.0
time_feature: false
final_angle_penalty: 0.0
final_length_penalty: 10.0
train_reward_weights: {}
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: deployment
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 1
  out: runs/ppo_deployment_s1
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
name: ppo_deployment_s1
training_wall_time_s: 283.6
learn_wall_time_s: 267.3
timesteps_done: 1015808
steps_per_s: 3800.5
eval_wall_time_s: 31.3
training_steps_per_s: 4303.8
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 2
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-15T06:31:32'
evaluations:
- timesteps: 200000
  wall_s: 51.906490087509155
  return: -1.6785546666666666
  J_theta: 0.5504323530685645
  J_phi: 0.11450209699232518
  J_phi_theta: 0.6649344500608897
  J_I: 3.8002087944321565
  max_deflection_m: 72.80349108720141
  failures: 0
- timesteps: 400000
  wall_s: 104.63670420646667
  return: -1.6816433333333334
  J_theta: 0.5502218380029675
  J_phi: 0.11438869138307435
  J_phi_theta: 0.6646105293860418
  J_I: 3.829560339554986
  max_deflection_m: 75.84866807245184
  failures: 0
- timesteps: 600000
  wall_s: 153.09468126296997
  return: -1.680218
  J_theta: 0.5466648175486477
  J_phi: 0.11482859966518166
  J_phi_theta: 0.6614934172138294
  J_I: 3.7563762741582614
  max_deflection_m: 80.67807456614234
  failures: 0
- timesteps: 800000
  wall_s: 209.2145495414734
  return: -1.6685679999999998
  J_theta: 0.5431582574001629
  J_phi: 0.11511311247561173
  J_phi_theta: 0.6582713698757746
  J_I: 3.8209368320172055
  max_deflection_m: 80.84305352408364
  failures: 0
- timesteps: 1000000
  wall_s: 261.4711537361145
  return: -1.6550573333333334
  J_theta: 0.540377402048541
  J_phi: 0.11534929732404196
  J_phi_theta: 0.655726699372583
  J_I: 3.9372320073040115
  max_deflection_m: 82.0824896628149
  failures: 0
- timesteps: 1015808
  wall_s: 270.6916859149933
  return: -1.6568313333333335
  J_theta: 0.5423453833875888
  J_phi: 0.11525523922287055
  J_phi_theta: 0.6576006226104592
  J_I: 3.9101494950159243
  max_deflection_m: 82.63300063763107
  failures: 0
reference_eval:
  return: -1.6610976666666666
  J_theta: 0.5493268096986738
  J_phi: 0.11455386520233823
  J_phi_theta: 0.6638806749010119
  J_I: 3.781504380835902
  failures: 0
final_comparison:
  agent:
    return: -1.6598996
    J_theta: 0.5415876792990455
    J_phi: 0.11849246361521595
    J_phi_theta: 0.6600801429142613
    J_I: 3.962787345149585
    max_deflection_m: 83.50388572714522
    failures: 0
    episodes: 5
  reference:
    return: -1.6642516
    J_theta: 0.5486395194476217
    J_phi: 0.11776913274783589
    J_phi_theta: 0.6664086521954575
    J_I: 3.8302211865539086
    max_deflection_m: 72.54746932381207
    failures: 0
    episodes: 5

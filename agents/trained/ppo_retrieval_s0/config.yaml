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
seed: 0
out: runs/ppo_rt_s0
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
  seed: 0
  out: runs/ppo_rt_s0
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
name: ppo_retrieval_s0
training_wall_time_s: 473.7
learn_wall_time_s: 465.1
timesteps_done: 3014656
steps_per_s: 6482.3
eval_wall_time_s: 18.1
training_steps_per_s: 6745.2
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
date: '2026-12-18T14:48:33'
evaluations:
- timesteps: 500032
  wall_s: 62.398102045059204
  return: -2.8532903333333337
  J_theta: 0.64194004008727
  J_phi: 1.129461563011869
  J_phi_theta: 1.7714016030991389
  J_I: 5.5068450607056265
  max_deflection_m: 628.7930485141017
  failures: 1
- timesteps: 1000064
  wall_s: 147.81309843063354
  return: -3.5929900000000004
  J_theta: 1.1872610994077528
  J_phi: 1.3136418138595272
  J_phi_theta: 2.50090291326728
  J_I: 5.413235201154702
  max_deflection_m: 655.4233196286956
  failures: 1
- timesteps: 1500096
  wall_s: 229.6538827419281
  return: -2.644327
  J_theta: 0.43687998278432977
  J_phi: 1.091148038009775
  J_phi_theta: 1.5280280207941044
  J_I: 5.857373589463276
  max_deflection_m: 713.5481419808074
  failures: 0
- timesteps: 2000128
  wall_s: 317.13160943984985
  return: -2.3798366666666664
  J_theta: 0.36778224374312507
  J_phi: 0.848744710974425
  J_phi_theta: 1.2165269547175501
  J_I: 5.712393031199759
  max_deflection_m: 938.4100589992589
  failures: 0
- timesteps: 2500160
  wall_s: 389.56748819351196
  return: -2.3982786666666667
  J_theta: 0.4230506816726672
  J_phi: 0.8353204586995729
  J_phi_theta: 1.2583711403722402
  J_I: 5.573652561660048
  max_deflection_m: 842.4308215938332
  failures: 0
- timesteps: 3000192
  wall_s: 460.082754611969
  return: -2.4809086666666667
  J_theta: 0.47134072891953255
  J_phi: 0.8658132409424996
  J_phi_theta: 1.337153969862032
  J_I: 5.66190690347895
  max_deflection_m: 756.4340610394411
  failures: 0
- timesteps: 3014656
  wall_s: 464.9642581939697
  return: -2.3477003333333335
  J_theta: 0.3619405260334789
  J_phi: 0.8164491262492012
  J_phi_theta: 1.1783896522826802
  J_I: 5.759494928566569
  max_deflection_m: 864.5849153446725
  failures: 0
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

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
seed: 2
out: runs/ppo_rt_s2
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
  seed: 2
  out: runs/ppo_rt_s2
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
name: ppo_retrieval_s2
training_wall_time_s: 421.8
learn_wall_time_s: 412.3
timesteps_done: 3014656
steps_per_s: 7311.0
eval_wall_time_s: 21.6
training_steps_per_s: 7715.2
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
date: '2026-12-18T15:03:29'
evaluations:
- timesteps: 500032
  wall_s: 64.45215845108032
  return: -2.6972213333333332
  J_theta: 0.6450573736000115
  J_phi: 0.9823420157719491
  J_phi_theta: 1.6273993893719607
  J_I: 5.814018447027685
  max_deflection_m: 784.6501710892777
  failures: 0
- timesteps: 1000064
  wall_s: 128.7546043395996
  return: -2.5201473333333335
  J_theta: 0.3842830833274071
  J_phi: 1.0605779907472104
  J_phi_theta: 1.4448610740746173
  J_I: 5.863999888338721
  max_deflection_m: 732.2356475586834
  failures: 0
- timesteps: 1500096
  wall_s: 191.14240908622742
  return: -2.571066333333333
  J_theta: 0.516329058007044
  J_phi: 0.9717183584163878
  J_phi_theta: 1.4880474164234319
  J_I: 5.587809417871539
  max_deflection_m: 752.1282653715492
  failures: 0
- timesteps: 2000128
  wall_s: 252.65232253074646
  return: -2.3813709999999997
  J_theta: 0.392508625437419
  J_phi: 0.9272674456171964
  J_phi_theta: 1.3197760710546154
  J_I: 5.758790648460702
  max_deflection_m: 697.1937291627919
  failures: 0
- timesteps: 2500160
  wall_s: 317.6122999191284
  return: -2.5279356666666666
  J_theta: 0.49270638505965153
  J_phi: 0.9291719357627528
  J_phi_theta: 1.4218783208224046
  J_I: 5.81263141139716
  max_deflection_m: 899.5739149502757
  failures: 0
- timesteps: 3000192
  wall_s: 404.189049243927
  return: -2.388991
  J_theta: 0.397848337169516
  J_phi: 0.9168286144303445
  J_phi_theta: 1.3146769515998604
  J_I: 5.793713741950962
  max_deflection_m: 700.3982112486523
  failures: 0
- timesteps: 3014656
  wall_s: 410.4855902194977
  return: -2.347392333333333
  J_theta: 0.4274245440569082
  J_phi: 0.8314848431251987
  J_phi_theta: 1.2589093871821069
  J_I: 5.834620030891024
  max_deflection_m: 717.578189604579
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

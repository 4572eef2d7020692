algo: ppo
starts_from: 'residual:reference'
env_id: TetherLibration-v0
env_kwargs:
  control_dt: 2.0
  duration: 20.0
  phi_range_deg: 5.0
  actuators:
  - current
  - offset
total_timesteps: 100000
n_envs: 2
seed: 0
out: runs/default_final3
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  n_steps: 1024
  batch_size: 256
  n_epochs: 10
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -1.0
  policy: MlpPolicy
residual: true
residual_kwargs:
  scale: 0.1
  channels:
  - attach_vy
  - attach_vz
normalize: true
failure_penalty: 10.0
eval_freq: 25000
options:
  algo: ppo
  env_id: TetherLibration-v0
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  seed: 0
  out: runs/default_final3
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
  progress_bar: true
  verbose: 0
name: ppo_residual_offset
training_wall_time_s: 282.7
learn_wall_time_s: 228.0
timesteps_done: 100352
steps_per_s: 438.5
hardware:
  cpu: AMD EPYC
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 1
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.4.0
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-13T18:27:21'
evaluations:
- timesteps: 25000
  wall_s: 50.89489817619324
  return: -0.06374333333333333
  J_theta: 0.0021732038603765815
  J_phi: 0.03413017843415724
  J_phi_theta: 0.03630338229453382
  J_I: 12.472938145258658
  max_deflection_m: 261.80148600731394
  failures: 0
- timesteps: 50000
  wall_s: 107.86670112609863
  return: -0.15832933333333332
  J_theta: 0.0021696213718768484
  J_phi: 0.033994465054363036
  J_phi_theta: 0.03616408642623988
  J_I: 12.474906597360649
  max_deflection_m: 1070.0846814988324
  failures: 0
- timesteps: 75000
  wall_s: 166.69870138168335
  return: -0.17147066666666666
  J_theta: 0.0021898784536433145
  J_phi: 0.03394268518287129
  J_phi_theta: 0.036132563636514604
  J_I: 12.459335112883482
  max_deflection_m: 1286.9295521771683
  failures: 0
- timesteps: 100000
  wall_s: 222.68001174926758
  return: -0.21028866666666668
  J_theta: 0.002195471970319161
  J_phi: 0.03391187461998716
  J_phi_theta: 0.03610734659030632
  J_I: 12.611868410915639
  max_deflection_m: 1371.592394797568
  failures: 0
- timesteps: 100352
  wall_s: 241.09314465522766
  return: -0.14882033333333333
  J_theta: 0.0021963275668571065
  J_phi: 0.033903512059813484
  J_phi_theta: 0.03609983962667059
  J_I: 12.222921877082063
  max_deflection_m: 1001.9557231143104
  failures: 0
reference_eval:
  return: -0.063419
  J_theta: 0.0022088931947868407
  J_phi: 0.0342971184140666
  J_phi_theta: 0.036506011608853445
  J_I: 12.311343748875066
  failures: 0
final_comparison:
  agent:
    return: -0.14783020000000002
    J_theta: 0.0028830761592620524
    J_phi: 0.0480797917519682
    J_phi_theta: 0.050962867911230246
    J_I: 13.493866475938953
    max_deflection_m: 884.1844386040655
    failures: 0
    episodes: 5
  reference:
    return: -0.10544780000000001
    J_theta: 0.002872940803995986
    J_phi: 0.04853452840236487
    J_phi_theta: 0.051407469206360856
    J_I: 13.664488548676673
    max_deflection_m: 448.6812401877267
    failures: 0
    episodes: 5

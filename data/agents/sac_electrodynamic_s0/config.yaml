algo: sac
starts_from: 'scratch'
env_id: TetherLibration-v0
task: electrodynamic
env_kwargs:
  task: electrodynamic
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
  mission_current: 1.0
  current_cost_weight: 0.0
  thrust_cost_weight: 1.0
total_timesteps: 60000
n_envs: 1
vec: auto
seed: 0
out: runs/sac_electrodynamic_s0
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.998
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch:
    - 64
    - 64
  policy: MlpPolicy
residual: false
residual_kwargs: null
normalize: true
failure_penalty: 10.0
eval_freq: 5000
libration_shaping: 1000.0
time_feature: true
final_angle_penalty: 0.0
options:
  algo: sac
  env_id: TetherLibration-v0
  task: electrodynamic
  env_kwargs: []
  total_timesteps: 60000
  n_envs: null
  vec: auto
  seed: 0
  out: runs/sac_electrodynamic_s0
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
name: sac_electrodynamic_s0
training_wall_time_s: 1688.3
learn_wall_time_s: 1660.2
timesteps_done: 60000
steps_per_s: 36.1
hardware:
  cpu: Intel(R) Xeon(R) Processor
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 1
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-15T03:50:20'
evaluations:
- timesteps: 5000
  wall_s: 94.86621069908142
  return: 10.399454
  J_theta: 0.005374992354281645
  J_phi: 0.16928688010195267
  J_phi_theta: 0.1746618724562343
  J_I: 14.973498990974852
  max_deflection_m: 128.7180201520175
  failures: 0
- timesteps: 10000
  wall_s: 224.01298093795776
  return: 11.006039666666666
  J_theta: 0.005282403573154103
  J_phi: 0.09163512512513301
  J_phi_theta: 0.09691752869828714
  J_I: 19.713176423400878
  max_deflection_m: 195.44433732628985
  failures: 0
- timesteps: 15000
  wall_s: 370.9300546646118
  return: 8.914347000000001
  J_theta: 0.0034626267582131636
  J_phi: 0.06496989663356136
  J_phi_theta: 0.06843252339177451
  J_I: 17.23601857594559
  max_deflection_m: 196.68400789858552
  failures: 0
- timesteps: 20000
  wall_s: 504.5839891433716
  return: 3.965780666666667
  J_theta: 0.0049641287578636095
  J_phi: 0.04776866077129598
  J_phi_theta: 0.052732789529159586
  J_I: 16.477317724569634
  max_deflection_m: 235.95032098548063
  failures: 0
- timesteps: 25000
  wall_s: 640.8181219100952
  return: 9.728088333333334
  J_theta: 0.006962383803198681
  J_phi: 0.07202512756450281
  J_phi_theta: 0.07898751136770149
  J_I: 26.287643884014035
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 30000
  wall_s: 787.3070032596588
  return: 10.459562333333333
  J_theta: 0.013180965390080493
  J_phi: 0.04285393598302569
  J_phi_theta: 0.05603490137310618
  J_I: 28.70909811212356
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 35000
  wall_s: 929.6917335987091
  return: 7.606483333333333
  J_theta: 0.007316448800698309
  J_phi: 0.05587375762237685
  J_phi_theta: 0.06319020642307516
  J_I: 24.15666320460615
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 40000
  wall_s: 1080.1662228107452
  return: 8.096827666666668
  J_theta: 0.009243571659920395
  J_phi: 0.04861038750904701
  J_phi_theta: 0.057853959168967406
  J_I: 27.274993313096928
  max_deflection_m: 263.510176696838
  failures: 0
- timesteps: 45000
  wall_s: 1238.2113027572632
  return: 8.877633666666666
  J_theta: 0.00496480174136199
  J_phi: 0.04754658227588716
  J_phi_theta: 0.05251138401724915
  J_I: 25.663362630503432
  max_deflection_m: 269.2003500102557
  failures: 0
- timesteps: 50000
  wall_s: 1385.1364486217499
  return: 11.724798999999999
  J_theta: 0.005349736552514181
  J_phi: 0.05210044846515146
  J_phi_theta: 0.057450185017665634
  J_I: 30.226169595353323
  max_deflection_m: 253.7516937467029
  failures: 0
- timesteps: 55000
  wall_s: 1528.8453378677368
  return: 12.807884000000001
  J_theta: 0.004656578046786787
  J_phi: 0.05881553283157904
  J_phi_theta: 0.06347211087836584
  J_I: 30.87951052900607
  max_deflection_m: 293.2125882430833
  failures: 0
- timesteps: 60000
  wall_s: 1670.8160152435303
  return: 11.449640000000002
  J_theta: 0.0056002476200932875
  J_phi: 0.05141620053092716
  J_phi_theta: 0.057016448151020444
  J_I: 29.361852227517982
  max_deflection_m: 269.8412732119212
  failures: 0
reference_eval:
  return: 9.340264666666666
  J_theta: 0.0035312079179414756
  J_phi: 0.04154255499482404
  J_phi_theta: 0.04507376291276551
  J_I: 20.796157736333825
  failures: 0
final_comparison:
  agent:
    return: 11.310277000000001
    J_theta: 0.005902369721610239
    J_phi: 0.057912035530605
    J_phi_theta: 0.06381440525221524
    J_I: 29.21605831733583
    max_deflection_m: 265.0582974147686
    failures: 0
    episodes: 5
  reference:
    return: 9.179715400000001
    J_theta: 0.003955417752536445
    J_phi: 0.04717496880787013
    J_phi_theta: 0.05113038656040658
    J_I: 21.088200617275923
    max_deflection_m: 428.81709110027515
    failures: 0
    episodes: 5

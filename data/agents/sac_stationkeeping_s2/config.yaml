algo: sac
starts_from: 'scratch'
env_id: TetherLibration-v0
task: stationkeeping
env_kwargs:
  task: stationkeeping
  control_dt: 60.0
  attachment_law: wave_absorbing
  actuators:
  - current
total_timesteps: 40000
n_envs: 1
vec: auto
seed: 2
out: runs/sac_stationkeeping_s2
resume: null
hyperparams_file: agents/hyperparams.yml
hyperparams:
  learning_rate: 0.0003
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  gamma: 0.99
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
libration_shaping: 1.0
options:
  algo: sac
  env_id: TetherLibration-v0
  task: stationkeeping
  env_kwargs: []
  total_timesteps: null
  n_envs: null
  vec: auto
  seed: 2
  out: runs/sac_stationkeeping_s2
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
name: sac_stationkeeping_s2
training_wall_time_s: 525.1
learn_wall_time_s: 517.5
timesteps_done: 40000
steps_per_s: 77.3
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
date: '2026-12-15T00:41:14'
evaluations:
- timesteps: 5000
  wall_s: 49.671934843063354
  return: -0.14533066666666666
  J_theta: 0.0011121297711309721
  J_phi: 0.14452395304670562
  J_phi_theta: 0.1456360828178366
  J_I: 0.01966037331989783
  max_deflection_m: 6.50292006403214
  failures: 0
- timesteps: 10000
  wall_s: 123.14230442047119
  return: -0.12618533333333334
  J_theta: 0.0012498569400072287
  J_phi: 0.12444968899866217
  J_phi_theta: 0.12569954593866942
  J_I: 0.40512699876965286
  max_deflection_m: 29.279364983398825
  failures: 0
- timesteps: 15000
  wall_s: 196.72874069213867
  return: -0.09505333333333332
  J_theta: 0.0024177586023184624
  J_phi: 0.0862214655365207
  J_phi_theta: 0.08863922413883916
  J_I: 3.2533335238391836
  max_deflection_m: 84.5766336679694
  failures: 0
- timesteps: 20000
  wall_s: 267.59331154823303
  return: -0.09259233333333333
  J_theta: 0.004129782040319436
  J_phi: 0.06598709857624992
  J_phi_theta: 0.07011688061656937
  J_I: 11.406186998831723
  max_deflection_m: 130.99273368575388
  failures: 0
- timesteps: 25000
  wall_s: 331.960889339447
  return: -0.08128666666666667
  J_theta: 0.0038797614099737843
  J_phi: 0.047961429321801835
  J_phi_theta: 0.05184119073177562
  J_I: 14.655567828229222
  max_deflection_m: 142.92165801974696
  failures: 0
- timesteps: 30000
  wall_s: 386.52378726005554
  return: -0.07949666666666666
  J_theta: 0.003885969958267558
  J_phi: 0.045199974527576604
  J_phi_theta: 0.04908594448584416
  J_I: 15.283790816889265
  max_deflection_m: 159.06134496058726
  failures: 0
- timesteps: 35000
  wall_s: 464.25695538520813
  return: -0.078402
  J_theta: 0.004472976030378748
  J_phi: 0.0420762664660985
  J_phi_theta: 0.046549242496477246
  J_I: 15.914518549214415
  max_deflection_m: 156.1487313867618
  failures: 0
- timesteps: 40000
  wall_s: 521.9302995204926
  return: -0.07896833333333332
  J_theta: 0.004267168563207338
  J_phi: 0.043687759142377575
  J_phi_theta: 0.047954927705584904
  J_I: 15.441619000547334
  max_deflection_m: 152.79055037626947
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
    return: -0.0859062
    J_theta: 0.0046096188914952225
    J_phi: 0.04974892614049782
    J_phi_theta: 0.054358545031993034
    J_I: 15.680595707866463
    max_deflection_m: 161.2917157302421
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

algo: ppo
starts_from: scratch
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
total_timesteps: 300000
n_envs: 32
vec: batched
seed: 2
out: runs/ft_lr5e5_s2
resume: runs/ed_w100_s2_600k/model.zip
hyperparams_file: agents/hyperparams/ppo.yml
hyperparams:
  n_steps: 128
  batch_size: 1024
  n_epochs: 10
  gamma: 0.998
  gae_lambda: 0.95
  learning_rate: 5.0e-05
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch:
    - 64
    - 64
    activation_fn: tanh
    log_std_init: -1.0
  policy: MlpPolicy
  log_std_init_channels:
  - -2.0
residual: false
residual_kwargs: null
normalize: true
failure_penalty: 50.0
eval_freq: 50000
eval_episodes: 3
libration_shaping: 100.0
out_of_plane_shaping: 0.0
length_shaping: 0.0
time_feature: true
observation_entries: null
final_angle_penalty: 30.0
final_length_penalty: 0.0
time_to_target_cost: 0.0
limit_penalty: 0.0
early_end_time_cost: false
train_reward_weights: {}
imitation: null
value_warmup_steps: 0
resume_overrides:
  learning_rate: 5.0e-05
  log_std_init_channels:
  - -2.0
options:
  algo: ppo
  env_id: TetherLibration-v0
  task: electrodynamic
  variant: scratch
  env_kwargs: []
  total_timesteps: 300000
  n_envs: null
  vec: auto
  seed: 2
  out: runs/ft_lr5e5_s2
  resume: runs/ed_w100_s2_600k/model.zip
  hyperparams: null
  hp:
  - libration_shaping=100
  - final_angle_penalty=30
  - log_std_init_channels=[-2.0]
  - learning_rate=5e-5
  residual: null
  residual_scale: null
  residual_channels: []
  normalize: null
  eval_freq: 50000
  failure_penalty: 50.0
  eval_episodes: null
  checkpoint_freq: 50000
  final_episodes: 5
  torch_threads: 1
  device: cpu
  tensorboard: true
  progress_bar: true
  verbose: 0
training_wall_time_s: 1822.9
learn_wall_time_s: 652.6
timesteps_done: 656192
steps_per_s: 464.5
eval_wall_time_s: 28.5
training_steps_per_s: 485.7
hardware:
  cpu: AMD EPYC
  cpu_count: 2
  cpus_available: 2
  platform: Linux-6.18.44-fc-v5725-x86_64-with-glibc2.36
  python: 3.11.7
  torch: 2.13.0+cpu
  torch_threads: 2
  device: cpu
versions:
  stable_baselines3: 2.9.2
  gymnasium: 1.2.2
  tether_env: 0.1.0
  numpy: 2.4.6
date: '2026-12-24T19:16:10'
imitation_result: null
reference_eval:
  return: 9.340264666666666
  J_theta: 0.0035312079179414756
  J_phi: 0.04154255499482404
  J_phi_theta: 0.04507376291276551
  J_I: 15.103028019399792
  failures: 0
  successes: 3
name: ppo_scratch_electrodynamic_s2
lineage:
- out: runs/ed_w100_s2
  resume: null
  timesteps_done: 303104
  training_wall_time_s: 599.4
  date: '2026-12-24T13:57:54'
  options:
    variant: scratch
    total_timesteps: null
    seed: 2
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ed_w100_s2_600k
  resume: runs/ed_w100_s2/model.zip
  timesteps_done: 606208
  training_wall_time_s: 558.6
  date: '2026-12-24T14:09:43'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 2
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ft_lr5e5_s2
  resume: runs/ed_w100_s2_600k/model.zip
  timesteps_done: 909312
  training_wall_time_s: 664.9
  date: '2026-12-24T19:16:10'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 2
    hp:
    - libration_shaping=100
    - final_angle_penalty=30
    - log_std_init_channels=[-2.0]
    - learning_rate=5e-5
    failure_penalty: 50.0
selected_checkpoint:
  timesteps: 656192
  model: checkpoints/rl_model_656192_steps.zip
  rule: among the final-angle fine-tune's checkpoints (every 50k steps) and its final
    model, the one with the most successes on the tuning seeds 30000-30099 (100 episodes),
    ties to the higher drag impulse
  tuning_successes: 100
  tuning_drag_vs_reference: 1.534
evaluations:
- timesteps: 50016
  wall_s: 120.90330171585083
  return: 11.925569666666666
  J_theta: 0.007251719392833367
  J_phi: 0.15081679612607155
  J_phi_theta: 0.1580685155189049
  J_I: 0.9479273079317126
  max_deflection_m: 162.22559793542746
  failures: 0
  successes: 0
- timesteps: 100032
  wall_s: 228.51736116409302
  return: 10.978418666666668
  J_theta: 0.004890086296202323
  J_phi: 0.12419586681524215
  J_phi_theta: 0.12908595311144447
  J_I: 1.72543436504974
  max_deflection_m: 176.70378571982909
  failures: 0
  successes: 0
- timesteps: 150048
  wall_s: 321.2700457572937
  return: 12.499112666666667
  J_theta: 0.004618196016509516
  J_phi: 0.0906406152075217
  J_phi_theta: 0.09525881122403122
  J_I: 4.86948064078922
  max_deflection_m: 239.52001252544264
  failures: 0
  successes: 1
- timesteps: 200064
  wall_s: 415.4813437461853
  return: 12.389671
  J_theta: 0.004929672059122214
  J_phi: 0.07526021025975026
  J_phi_theta: 0.08018988231887246
  J_I: 9.086650982624048
  max_deflection_m: 251.5262097340536
  failures: 0
  successes: 3
- timesteps: 250080
  wall_s: 510.1585502624512
  return: 13.573937
  J_theta: 0.005148836875181387
  J_phi: 0.08197627731483778
  J_phi_theta: 0.08712511419001917
  J_I: 12.46625501754051
  max_deflection_m: 251.0477014538541
  failures: 0
  successes: 2
- timesteps: 300096
  wall_s: 593.3270442485809
  return: 13.763474333333335
  J_theta: 0.004979909977724426
  J_phi: 0.07784372852076758
  J_phi_theta: 0.082823638498492
  J_I: 14.073305433685737
  max_deflection_m: 242.12281327519761
  failures: 0
  successes: 3
- timesteps: 303104
  wall_s: 596.0941977500916
  return: 14.062863666666667
  J_theta: 0.004957022559526649
  J_phi: 0.08163130096967403
  J_phi_theta: 0.08658832352920066
  J_I: 14.123553279889569
  max_deflection_m: 244.2294860002637
  failures: 0
  successes: 2
- timesteps: 303136
  wall_s: 2.75238037109375
  return: 14.072296333333332
  J_theta: 0.004971902888230025
  J_phi: 0.081629680272467
  J_phi_theta: 0.08660158316069703
  J_I: 14.183888810249508
  max_deflection_m: 244.23301840615224
  failures: 0
  successes: 2
- timesteps: 353152
  wall_s: 86.19556260108948
  return: 14.03362
  J_theta: 0.004869255283046874
  J_phi: 0.07714926370262203
  J_phi_theta: 0.0820185189856689
  J_I: 16.110131553123967
  max_deflection_m: 263.510176696838
  failures: 0
  successes: 2
- timesteps: 403168
  wall_s: 171.72868585586548
  return: 13.177457666666667
  J_theta: 0.004740107502439654
  J_phi: 0.06616277527149488
  J_phi_theta: 0.07090288277393451
  J_I: 12.523952113921064
  max_deflection_m: 216.62217528302224
  failures: 0
  successes: 3
- timesteps: 453184
  wall_s: 255.6887366771698
  return: 14.479610666666666
  J_theta: 0.005023720182718888
  J_phi: 0.06871917784722857
  J_phi_theta: 0.07374289802994745
  J_I: 13.802183342670283
  max_deflection_m: 233.15906806866417
  failures: 0
  successes: 3
- timesteps: 503200
  wall_s: 330.77926301956177
  return: 13.999823666666666
  J_theta: 0.004879828519750583
  J_phi: 0.06561580660362173
  J_phi_theta: 0.07049563512337231
  J_I: 13.748381999216742
  max_deflection_m: 235.63129373308473
  failures: 0
  successes: 3
- timesteps: 553216
  wall_s: 422.67289686203003
  return: 15.026306333333332
  J_theta: 0.005025209330074589
  J_phi: 0.06794144640272984
  J_phi_theta: 0.07296665573280443
  J_I: 16.47018338469385
  max_deflection_m: 249.32328277422562
  failures: 0
  successes: 3
- timesteps: 603232
  wall_s: 542.5861723423004
  return: 14.155329666666667
  J_theta: 0.004740431294004509
  J_phi: 0.062154415169859645
  J_phi_theta: 0.06689484646386416
  J_I: 15.435476368432333
  max_deflection_m: 230.1089840014126
  failures: 0
  successes: 3
- timesteps: 606208
  wall_s: 552.1815428733826
  return: 14.375508000000002
  J_theta: 0.00484742484260186
  J_phi: 0.06332729253408853
  J_phi_theta: 0.0681747173766904
  J_I: 15.49734393338146
  max_deflection_m: 236.47541659906423
  failures: 0
  successes: 3
- timesteps: 606240
  wall_s: 5.709758281707764
  return: 14.376365333333332
  J_theta: 0.004846842765230805
  J_phi: 0.06332912961797856
  J_phi_theta: 0.06817597238320937
  J_I: 15.499317459302508
  max_deflection_m: 236.4818935087452
  failures: 0
  successes: 3

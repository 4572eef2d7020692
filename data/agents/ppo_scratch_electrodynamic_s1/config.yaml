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
seed: 1
out: runs/ft_lr5e5_s1
resume: runs/ed_w100_s1_600k/model.zip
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
  seed: 1
  out: runs/ft_lr5e5_s1
  resume: runs/ed_w100_s1_600k/model.zip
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
training_wall_time_s: 1821.4
learn_wall_time_s: 658.6
timesteps_done: 756160
steps_per_s: 460.3
eval_wall_time_s: 28.3
training_steps_per_s: 480.9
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
date: '2026-12-24T19:16:15'
imitation_result: null
reference_eval:
  return: 9.340264666666666
  J_theta: 0.0035312079179414756
  J_phi: 0.04154255499482404
  J_phi_theta: 0.04507376291276551
  J_I: 15.103028019399792
  failures: 0
  successes: 3
name: ppo_scratch_electrodynamic_s1
lineage:
- out: runs/ed_w100_s1
  resume: null
  timesteps_done: 303104
  training_wall_time_s: 591.4
  date: '2026-12-24T13:57:46'
  options:
    variant: scratch
    total_timesteps: null
    seed: 1
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ed_w100_s1_600k
  resume: runs/ed_w100_s1/model.zip
  timesteps_done: 606208
  training_wall_time_s: 560.1
  date: '2026-12-24T14:09:44'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 1
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ft_lr5e5_s1
  resume: runs/ed_w100_s1_600k/model.zip
  timesteps_done: 909312
  training_wall_time_s: 669.9
  date: '2026-12-24T19:16:15'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 1
    hp:
    - libration_shaping=100
    - final_angle_penalty=30
    - log_std_init_channels=[-2.0]
    - learning_rate=5e-5
    failure_penalty: 50.0
selected_checkpoint:
  timesteps: 756160
  model: checkpoints/rl_model_756160_steps.zip
  rule: among the final-angle fine-tune's checkpoints (every 50k steps) and its final
    model, the one with the most successes on the tuning seeds 30000-30099 (100 episodes),
    ties to the higher drag impulse
  tuning_successes: 100
  tuning_drag_vs_reference: 1.509
evaluations:
- timesteps: 50016
  wall_s: 97.63724303245544
  return: 12.153057666666667
  J_theta: 0.003494011963673429
  J_phi: 0.15703839484431917
  J_phi_theta: 0.1605324068079926
  J_I: 1.175713600085401
  max_deflection_m: 273.2661589195124
  failures: 0
  successes: 0
- timesteps: 100032
  wall_s: 199.5221610069275
  return: 13.450982000000002
  J_theta: 0.0037442534589407638
  J_phi: 0.11369055909644628
  J_phi_theta: 0.11743481255538706
  J_I: 4.593575982196966
  max_deflection_m: 147.85819302388037
  failures: 0
  successes: 0
- timesteps: 150048
  wall_s: 299.0666832923889
  return: 13.386540333333334
  J_theta: 0.004166015647393281
  J_phi: 0.0990924603484062
  J_phi_theta: 0.10325847599579947
  J_I: 7.166796727583145
  max_deflection_m: 178.44645985897964
  failures: 0
  successes: 0
- timesteps: 200064
  wall_s: 393.59305334091187
  return: 13.553335666666667
  J_theta: 0.004602010115459645
  J_phi: 0.08844293685704185
  J_phi_theta: 0.0930449469725015
  J_I: 10.168177310451641
  max_deflection_m: 195.17926339859733
  failures: 0
  successes: 0
- timesteps: 250080
  wall_s: 487.77479124069214
  return: 14.030573666666667
  J_theta: 0.004637537441069212
  J_phi: 0.08704962829665225
  J_phi_theta: 0.09168716573772145
  J_I: 13.45744712692111
  max_deflection_m: 226.047088529545
  failures: 0
  successes: 1
- timesteps: 300096
  wall_s: 579.8003401756287
  return: 14.025029666666667
  J_theta: 0.004584592010245712
  J_phi: 0.08093227974954785
  J_phi_theta: 0.08551687175979356
  J_I: 13.617378170058634
  max_deflection_m: 205.52179294757136
  failures: 0
  successes: 1
- timesteps: 303104
  wall_s: 585.2879021167755
  return: 13.985477666666668
  J_theta: 0.004603520298787091
  J_phi: 0.07998354872976611
  J_phi_theta: 0.08458706902855319
  J_I: 14.244607395620163
  max_deflection_m: 199.94737970605777
  failures: 0
  successes: 1
- timesteps: 303136
  wall_s: 3.0412919521331787
  return: 13.991838333333334
  J_theta: 0.004603386862179522
  J_phi: 0.07999110191501392
  J_phi_theta: 0.08459448877719344
  J_I: 14.252113739460546
  max_deflection_m: 199.9616659984019
  failures: 0
  successes: 1
- timesteps: 353152
  wall_s: 85.26112389564514
  return: 14.102228333333334
  J_theta: 0.004676625058933255
  J_phi: 0.07806192571226962
  J_phi_theta: 0.08273855077120287
  J_I: 15.461487680192372
  max_deflection_m: 233.6319165807092
  failures: 0
  successes: 2
- timesteps: 403168
  wall_s: 182.21872639656067
  return: 14.242637
  J_theta: 0.00482941709388805
  J_phi: 0.07585586048440583
  J_phi_theta: 0.08068527757829387
  J_I: 16.16861262487393
  max_deflection_m: 231.66297151411786
  failures: 0
  successes: 2
- timesteps: 453184
  wall_s: 262.54925656318665
  return: 14.461322333333333
  J_theta: 0.004897120134634305
  J_phi: 0.07511780147165409
  J_phi_theta: 0.0800149216062884
  J_I: 16.71141025094043
  max_deflection_m: 224.23977261754476
  failures: 0
  successes: 2
- timesteps: 503200
  wall_s: 344.5053369998932
  return: 13.744732999999998
  J_theta: 0.004929792783317473
  J_phi: 0.06526813641087678
  J_phi_theta: 0.07019792919419425
  J_I: 15.867562263912447
  max_deflection_m: 226.09422072220264
  failures: 0
  successes: 3
- timesteps: 553216
  wall_s: 430.66420698165894
  return: 13.697840666666666
  J_theta: 0.005115924909969801
  J_phi: 0.0641460041633037
  J_phi_theta: 0.0692619290732735
  J_I: 16.113249358809863
  max_deflection_m: 223.60342624254
  failures: 0
  successes: 3
- timesteps: 603232
  wall_s: 547.5777232646942
  return: 13.968882
  J_theta: 0.005378416918114713
  J_phi: 0.06527500608466054
  J_phi_theta: 0.07065342300277527
  J_I: 16.4223126956819
  max_deflection_m: 214.61866505246795
  failures: 0
  successes: 3
- timesteps: 606208
  wall_s: 554.3484303951263
  return: 13.954616666666666
  J_theta: 0.005407358018367454
  J_phi: 0.06460665736002845
  J_phi_theta: 0.0700140153783959
  J_I: 16.909415611523546
  max_deflection_m: 216.35076057145452
  failures: 0
  successes: 3
- timesteps: 606240
  wall_s: 5.953668832778931
  return: 13.953829333333333
  J_theta: 0.005407091497780563
  J_phi: 0.0646086265918472
  J_phi_theta: 0.07001571808962777
  J_I: 16.90745553525706
  max_deflection_m: 216.36012468388267
  failures: 0
  successes: 3
- timesteps: 656256
  wall_s: 113.65517139434814
  return: 13.946999666666665
  J_theta: 0.0054071727991623535
  J_phi: 0.0633079717885789
  J_phi_theta: 0.06871514458774126
  J_I: 17.39835156971421
  max_deflection_m: 220.19848241779232
  failures: 0
  successes: 3
- timesteps: 706272
  wall_s: 218.12635159492493
  return: 13.868698666666667
  J_theta: 0.005440833996432688
  J_phi: 0.060702981636594495
  J_phi_theta: 0.06614381563302718
  J_I: 17.623471850155845
  max_deflection_m: 224.31138095316575
  failures: 0
  successes: 3

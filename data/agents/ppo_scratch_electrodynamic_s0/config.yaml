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
seed: 0
out: runs/ft_lr5e5_s0
resume: runs/ed_w100_s0_600k/model.zip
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
  seed: 0
  out: runs/ft_lr5e5_s0
  resume: runs/ed_w100_s0_600k/model.zip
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
training_wall_time_s: 1813.1
learn_wall_time_s: 658.0
timesteps_done: 909312
steps_per_s: 460.7
eval_wall_time_s: 26.0
training_steps_per_s: 479.6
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
date: '2026-12-24T19:16:14'
imitation_result: null
reference_eval:
  return: 9.340264666666666
  J_theta: 0.0035312079179414756
  J_phi: 0.04154255499482404
  J_phi_theta: 0.04507376291276551
  J_I: 15.103028019399792
  failures: 0
  successes: 3
name: ppo_scratch_electrodynamic_s0
lineage:
- out: runs/ed_w100_s0
  resume: null
  timesteps_done: 303104
  training_wall_time_s: 592.5
  date: '2026-12-24T13:57:47'
  options:
    variant: scratch
    total_timesteps: null
    seed: 0
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ed_w100_s0_600k
  resume: runs/ed_w100_s0/model.zip
  timesteps_done: 606208
  training_wall_time_s: 552.1
  date: '2026-12-24T14:09:36'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 0
    hp:
    - libration_shaping=100
    failure_penalty: null
- out: runs/ft_lr5e5_s0
  resume: runs/ed_w100_s0_600k/model.zip
  timesteps_done: 909312
  training_wall_time_s: 668.5
  date: '2026-12-24T19:16:14'
  options:
    variant: scratch
    total_timesteps: 300000
    seed: 0
    hp:
    - libration_shaping=100
    - final_angle_penalty=30
    - log_std_init_channels=[-2.0]
    - learning_rate=5e-5
    failure_penalty: 50.0
selected_checkpoint:
  timesteps: 909312
  model: final
  rule: among the final-angle fine-tune's checkpoints (every 50k steps) and its final
    model, the one with the most successes on the tuning seeds 30000-30099 (100 episodes),
    ties to the higher drag impulse
  tuning_successes: 100
  tuning_drag_vs_reference: 1.519
evaluations:
- timesteps: 50016
  wall_s: 106.36009454727173
  return: 10.521030666666666
  J_theta: 0.0038894643175651947
  J_phi: 0.14004278916617968
  J_phi_theta: 0.14393225348374486
  J_I: 0.9624724241135351
  max_deflection_m: 128.94638365183283
  failures: 0
  successes: 0
- timesteps: 100032
  wall_s: 200.78143095970154
  return: 10.531876666666667
  J_theta: 0.004253290708182372
  J_phi: 0.1121296808213323
  J_phi_theta: 0.11638297152951467
  J_I: 2.1440791500182126
  max_deflection_m: 128.94251393915638
  failures: 0
  successes: 0
- timesteps: 150048
  wall_s: 301.19737911224365
  return: 10.959189
  J_theta: 0.0033128571960239724
  J_phi: 0.08407445345937463
  J_phi_theta: 0.0873873106553986
  J_I: 4.989865187157992
  max_deflection_m: 139.22628509171818
  failures: 0
  successes: 2
- timesteps: 200064
  wall_s: 394.11770272254944
  return: 12.214205666666667
  J_theta: 0.0038152008419051844
  J_phi: 0.07908792546599877
  J_phi_theta: 0.08290312630790396
  J_I: 7.771747688387204
  max_deflection_m: 157.03434924245957
  failures: 0
  successes: 3
- timesteps: 250080
  wall_s: 491.66683864593506
  return: 12.758607666666668
  J_theta: 0.004072884446913597
  J_phi: 0.07539480790626345
  J_phi_theta: 0.07946769235317704
  J_I: 8.725765668278749
  max_deflection_m: 175.76607052064244
  failures: 0
  successes: 3
- timesteps: 300096
  wall_s: 578.9897499084473
  return: 13.416694999999999
  J_theta: 0.004335343115552195
  J_phi: 0.0751755681930697
  J_phi_theta: 0.07951091130862188
  J_I: 10.8175044919722
  max_deflection_m: 169.1493262175227
  failures: 0
  successes: 3
- timesteps: 303104
  wall_s: 586.3840968608856
  return: 13.369594333333334
  J_theta: 0.004352949941228693
  J_phi: 0.07501607481064661
  J_phi_theta: 0.07936902475187531
  J_I: 10.611255047529834
  max_deflection_m: 168.09183632331428
  failures: 0
  successes: 3
- timesteps: 303136
  wall_s: 2.8723580837249756
  return: 13.369598000000002
  J_theta: 0.0043528709038892005
  J_phi: 0.07501763787758779
  J_phi_theta: 0.079370508781477
  J_I: 10.612729695412048
  max_deflection_m: 168.19577372905562
  failures: 0
  successes: 3
- timesteps: 353152
  wall_s: 79.66042566299438
  return: 13.908384333333332
  J_theta: 0.004377114655710494
  J_phi: 0.07763586584947905
  J_phi_theta: 0.08201298050518954
  J_I: 14.519504564320988
  max_deflection_m: 172.7149317197449
  failures: 0
  successes: 2
- timesteps: 403168
  wall_s: 160.24842882156372
  return: 13.378350666666668
  J_theta: 0.004351428737795025
  J_phi: 0.06865703745460124
  J_phi_theta: 0.07300846619239626
  J_I: 14.23109518935945
  max_deflection_m: 162.69252312357267
  failures: 0
  successes: 3
- timesteps: 453184
  wall_s: 240.99922227859497
  return: 13.225617666666666
  J_theta: 0.004028264203113816
  J_phi: 0.06521674727658427
  J_phi_theta: 0.06924501147969808
  J_I: 14.985015510608042
  max_deflection_m: 165.38954715683437
  failures: 0
  successes: 3
- timesteps: 503200
  wall_s: 327.52466464042664
  return: 14.056007000000001
  J_theta: 0.004158623447483575
  J_phi: 0.06794393847438213
  J_phi_theta: 0.0721025619218657
  J_I: 17.43410638460052
  max_deflection_m: 171.43187805190152
  failures: 0
  successes: 3
- timesteps: 553216
  wall_s: 415.87083864212036
  return: 14.380740000000001
  J_theta: 0.004478997478769273
  J_phi: 0.06771767048136533
  J_phi_theta: 0.0721966679601346
  J_I: 20.212351628224024
  max_deflection_m: 173.38397040584073
  failures: 0
  successes: 3
- timesteps: 603232
  wall_s: 529.5014493465424
  return: 14.653512333333333
  J_theta: 0.004599617547275406
  J_phi: 0.06490168155995561
  J_phi_theta: 0.06950129910723102
  J_I: 21.25530531321667
  max_deflection_m: 196.9888724250549
  failures: 0
  successes: 3
- timesteps: 606208
  wall_s: 540.4231061935425
  return: 14.926076333333334
  J_theta: 0.00468864839056374
  J_phi: 0.06596372100622704
  J_phi_theta: 0.07065236939679077
  J_I: 21.77559740754529
  max_deflection_m: 192.7117419445833
  failures: 0
  successes: 3
- timesteps: 606240
  wall_s: 5.78943657875061
  return: 14.929771
  J_theta: 0.004688020605146839
  J_phi: 0.06596885125661132
  J_phi_theta: 0.07065687186175816
  J_I: 21.787367513562547
  max_deflection_m: 192.9827868062993
  failures: 0
  successes: 3
- timesteps: 656256
  wall_s: 118.42259168624878
  return: 15.022843
  J_theta: 0.004703425962912308
  J_phi: 0.06709547184786353
  J_phi_theta: 0.07179889781077585
  J_I: 21.94578463934566
  max_deflection_m: 190.0471563208362
  failures: 0
  successes: 2
- timesteps: 706272
  wall_s: 219.12571740150452
  return: 14.918702000000001
  J_theta: 0.0046812855762435115
  J_phi: 0.06567168917020734
  J_phi_theta: 0.07035297474645084
  J_I: 22.88015963583325
  max_deflection_m: 214.87444575809658
  failures: 0
  successes: 3
- timesteps: 756288
  wall_s: 330.5898759365082
  return: 14.600458666666666
  J_theta: 0.0045418176717721285
  J_phi: 0.06171844464896318
  J_phi_theta: 0.0662602623207353
  J_I: 24.265115766132542
  max_deflection_m: 199.45218699089082
  failures: 0
  successes: 3
- timesteps: 806304
  wall_s: 453.17069268226624
  return: 14.224138666666667
  J_theta: 0.00451437581931989
  J_phi: 0.058075445860882015
  J_phi_theta: 0.0625898216802019
  J_I: 25.38270098929515
  max_deflection_m: 208.1653041776551
  failures: 0
  successes: 3
- timesteps: 856320
  wall_s: 562.9583098888397
  return: 14.465459333333333
  J_theta: 0.004370785091703868
  J_phi: 0.05935129522541924
  J_phi_theta: 0.0637220803171231
  J_I: 26.381896750738786
  max_deflection_m: 200.63168943989805
  failures: 0
  successes: 3
- timesteps: 906336
  wall_s: 654.958767414093
  return: 14.419770666666667
  J_theta: 0.004463810757901154
  J_phi: 0.05908500861564279
  J_phi_theta: 0.06354881937354394
  J_I: 27.21439063379729
  max_deflection_m: 213.3531232239643
  failures: 0
  successes: 3
- timesteps: 909312
  wall_s: 661.3677687644958
  return: 14.289527000000001
  J_theta: 0.0044917798420789174
  J_phi: 0.05863514641624961
  J_phi_theta: 0.06312692625832854
  J_I: 26.822771176070717
  max_deflection_m: 206.44304538475868
  failures: 0
  successes: 3
final_comparison:
  agent:
    return: 14.179168400000004
    J_theta: 0.004733147461047029
    J_phi: 0.06777823870190582
    J_phi_theta: 0.07251138616295284
    J_I: 27.121730590497418
    max_deflection_m: 207.38332092432083
    failures: 0
    successes: 5
    episodes: 5
    drag_impulse_Ns: 11800.872438675553
  reference:
    return: 9.179715400000001
    J_theta: 0.003955417752536462
    J_phi: 0.04717496880787013
    J_phi_theta: 0.051130386560406596
    J_I: 16.10618129361233
    max_deflection_m: 428.81709110027515
    failures: 0
    successes: 5
    episodes: 5
    drag_impulse_Ns: 7654.328871848144

# Hyperparameters in rl-zoo3 format: one section per algorithm, keyed by env id, with a `default`
# entry that the env id's entry updates. Extra keys (not algorithm arguments): n_timesteps, n_envs,
# normalize (VecNormalize), env_kwargs, residual, residual_scale, noise_type/noise_std (off-policy),
# value_warmup_steps (PPO, A2C: the first updates change only the critic) and the others of
# agents.algos.META_KEYS.
ppo:
  default:
    policy: MlpPolicy
    n_timesteps: 200000
    n_envs: 2
    normalize: true
    n_steps: 1024
    batch_size: 256
    n_epochs: 10
    gamma: 0.99
    gae_lambda: 0.95
    learning_rate: 3.0e-4
    ent_coef: 0.0
    clip_range: 0.2
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh}
  # The default agent (`python train.py`): residual PPO around the reference policy, correcting only
  # the attachment-point velocities (current and tension follow the reference law) at scale 0.1,
  # 2 s control steps over the full 20 rad episode (8493 steps), phi reset range widened to +-5 deg.
  # Evidence (pilot runs of 40-80k steps, then full runs; eval on 3 training-eval seeds, benchmark on
  # the 10 held-out seeds):
  # - correcting all channels at scale 0.3 got worse than the reference (tension noise drives the
  #   length, J_theta+J_phi +50 %, a failure); a current weight of 0.3 made the agent cut the current
  #   and lose J_theta+J_phi (+40 %); so only the attachment channels are corrected.
  # - at 10 s steps (scale 0.5, 300k): J_theta+J_phi -10 % against the reference at 10 s, but 2/10
  #   held-out failures, and the reference at its own 1 s step is better (J_I -6 %, no failure):
  #   a 10 s step cripples the reference's wave absorption, which is what the agent won back.
  # - at 2 s steps with scale 0.5 the corrections broke the wave absorption (3/3 eval failures).
  # - at 2 s steps with scale 0.1 and failure penalty 10: best evaluation at 100k steps (J_theta+J_phi
  #   -1.1 %, J_I -4 % on the eval seeds), degrading afterwards (1 failure at 300k); so 100k steps.
  # - with all three actuators the tension channel (at the reference's T_eq(l)) leaves the reel
  #   free, and the in-plane libration grows to 25 deg in 20 rad (J_theta 0.015 against 0.002 with
  #   the reel locked): the default uses Case 2's actuators, current and attachment (reel locked).
  TetherLibration-v0:
    n_timesteps: 100000
    env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
    residual: true
    residual_scale: 0.1
    residual_channels: [attach_vy, attach_vz]
    failure_penalty: 10.0   # without a penalty an agent learns to end episodes by a deflection failure
    gamma: 0.995
    eval_freq: 25000
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}
  # The benchmark tasks (train.py --task NAME): the task's benchmark env kwargs (tether_env.tasks) apply;
  # these entries undo the stationkeeping agent's residual setup and set the discount from the task's time
  # scales: 60 s decisions, a 3081 s libration period (51 decisions), so gamma = 0.99 (a 100-step horizon,
  # two periods). Starting points, not tuned values.
  # Stationkeeping with residual PPO on 64 batched copies (n_steps 128, batch 2048; seed 100, the 3
  # training-time evaluation seeds; reference return -0.0609, J_theta+J_phi 0.0362 at J_I 11.57),
  # not shipped (the SAC agents are):
  # - scale 0.3, log_std_init -2.5, 300k steps (2.6 min): return -0.0609, J_theta+J_phi +0.6 %,
  #   J_I -0.6 % on the 5 final-comparison seeds: it stays on the reference;
  # - scale 0.5, log_std_init -2.0, 1M steps (8 min): return -0.0607 (marginally better) by cutting the
  #   current, J_theta+J_phi +5.4 % at J_I -6.4 %: a move along the reward's trade-off, not below it;
  # - the same with a training current weight of 0.0025 (half the task's): the same move (J_I -5 %,
  #   J_theta+J_phi +4 % at 400k steps; stopped).
  # Robust stationkeeping with the same residual PPO on the randomized task (300k steps): it stays on
  # the reference there too; on the 10 tuning seeds its cost rises from the nominal task by -7.5 %
  # against the reference's -7.6 % (the goal asks for less than the reference's).
  TetherLibration-v0/slow_tasks: &slow_task   # the 60 s tasks' common part (no task of this name)
    env_kwargs: {}
    residual: false
    residual_channels: null   # with --residual: every channel of the task
    failure_penalty: 10.0
    gamma: 0.99
    n_steps: 512
    batch_size: 128
    n_timesteps: 200000
  # Stationkeeping, the shipped PPO agents: behaviour cloning of the bound (agents.imitation), a
  # residual around the reference at scale 0.3 with the time left observed: the bound solved on 120
  # demonstration episodes (seeds 500000 + 1000 * seed ..), replayed on the flexible tether, the
  # actor fitted to reproduce the optimal current. Evidence (train.py's final comparison on the 5
  # training-time evaluation seeds 10000..10004, where the reference has J_theta+J_phi 0.0410 at
  # J_I 12.17): seeds 0, 1, 2: J_theta+J_phi -1.9 %, -1.9 %, -1.9 % at J_I -1.7 %, -1.9 %, -2.3 %, in
  # 208-488 s a seed (the 120 solves 148-323 s, the fit 41-138 s, the machine shared). A first clone
  # with the same recipe (the bound on the training seeds 0..119) gave 0.979 x the reference's
  # J_theta+J_phi at 0.997 x its J_I on the tuning seeds 10000..10049, 50 of 50 successes.
  # - PPO fine-tuning of the seed-0 clone with the env's reward (--resume, 100k steps, 3.5 min):
  #   the evaluations go from J_theta+J_phi 0.0354 at J_I 11.47 (the clone) to 0.0359, 0.0360,
  #   0.0362 and 0.0365 at J_I 11.2 (the reference: 0.0362 at 11.57): back along the reward's
  #   trade-off, less current for more libration; the final comparison +1.3 % at J_I -4.3 %. So the
  #   shipped agents are the clones (n_timesteps 0). With the observation statistics fixed at the
  #   fit's (imitation freeze_observation_statistics, the default since): 0.0357, 0.0358, 0.0359 and
  #   0.0361 at J_I 11.1-11.2, the same move, smaller.
  # - The robust entry's fit (residual scale 1, 240 episodes, 400 epochs, no weight decay or action
  #   penalty), seed 0, on the tuning seeds 20000..20029 (`python -m agents.evaluate --task
  #   stationkeeping --seed0 20000 --episodes 30 --bounds none --agent RUN`): 0.03571, 0.974 x the
  #   reference (the seed-0 clone of this entry: 0.981 x; the bound there 0.03581) but at J_I 11.56
  #   against the reference's 11.57 (this entry's: 11.45): it follows the bound, whose J_I is the
  #   reference's, so its current would sit on the goal's J_I <= reference limit. This entry stays.
  TetherLibration-v0/stationkeeping: &imitation_task
    <<: *slow_task
    residual: true
    residual_scale: 0.3
    time_feature: true
    imitation: {episodes: 120, epochs: 300}
    n_timesteps: 0
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -3.0}
  # Robust stationkeeping: the same cloning, the bound solved on the randomized demonstration
  # episodes (each with its drawn system, the actuators ideal) and replayed with the noise and the
  # lag; but residual scale 1, 240 episodes, no weight decay and no action penalty. Evidence
  # (seed 0; tuning seeds 20000..20029, `python -m agents.evaluate --task robust_stationkeeping
  # --seed0 20000 --episodes 30 --bounds none --agent RUN`): there the bound is 0.03484 on the
  # randomized task and 0.03581 on the nominal one (its cost falls -2.7 %), the reference 0.03576
  # and 0.03666 (-2.5 %).
  # - The stationkeeping entry (scale 0.3, shipped before): 0.03520 randomized (1.010 x the
  #   bound), 0.03585 nominal: -1.8 %. On the held-out seeds +5.5 % against the reference's +5.0 %.
  # - Its fit, without weight decay and action penalty, 600 epochs: 0.03506 (1.006 x), -2.2 %.
  #   Refits of its demonstrations (python tools/clone_ablation.py RUN ...): as trained 1.010 x;
  #   the drawn system observed (--observe-system) 1.009 x; scored without the sensor noise
  #   1.010 x; no weight decay or action penalty, 600 epochs, 1.005 x (with a 256x256 actor
  #   1.006 x, with 1500 epochs 1.005 x); that at --scale 1: 1.002 x (with the system observed
  #   1.004 x, without the noise 1.003 x). The residual scale is the limit: 13 % of the
  #   demonstrations' decisions need more than 0.3 I_max of correction, and those alone leave a
  #   loss of 0.0052 on the fitted episodes (scale_floor_loss), 85 % of the scale-0.3 fit's
  #   training loss (0.0062).
  # - Scale 1, 120 episodes, 600 epochs: training loss 0.00025 (validation 0.0014); 0.03494
  #   randomized (1.003 x the bound) at J_I 11.19 (the reference 11.15), 0.03570 nominal: -2.1 %.
  # - This entry (240 episodes, 400 epochs): 0.03493 randomized at J_I 11.11, 0.03572 nominal:
  #   -2.2 %. Better on both tasks, within 0.3 % of the full-knowledge bound on the randomized
  #   one, and still rising 0.3 points more than the reference: on the nominal task the clone is
  #   at the bound's level too (it spends 0.4 % more current than the reference there).
  #   Shipped (seeds 0-2, 8-14 min a seed): -1.7 %, -1.9 %, -2.0 % against the reference on the 5
  #   evaluation seeds at J_I +0.3 %, +1.6 %, +0.6 %.
  TetherLibration-v0/robust_stationkeeping:
    <<: *imitation_task
    residual_scale: 1.0
    imitation: {episodes: 240, epochs: 400, weight_decay: 0.0, action_penalty: 0.0, validation_fraction: 0.1}
  # Electrodynamic: the same at residual scale 1 (the bound drives the total current to its top
  # for most of the episode, further from the reference's than 0.3 I_max). A first clone on 40
  # demonstration episodes (seed 0): 1.55 x the reference's drag impulse on the tuning seeds
  # 20000..20019, 20 of 20 successes. Shipped (120 episodes, seeds 0-2, 7-10 min a seed): on the 5
  # evaluation seeds J_theta+J_phi +57-62 % and J_I +68-70 % against the reference, the price of the
  # drag (the return 14.7-15.0 against 9.3).
  # Without weight decay and action penalty (600 epochs; `python tools/clone_ablation.py` on the
  # seed-0 run, tuning seeds 20000..20029): 11,952 N s against 12,365 N s as trained, the training
  # loss 0.060 against 0.044: unlike the robust task, the penalties help here.
  TetherLibration-v0/electrodynamic:
    <<: *imitation_task
    residual_scale: 1.0
  # 10 s decisions: gamma = 0.998 keeps a horizon of 500 steps (5000 s, one and a half periods)
  TetherLibration-v0/reel_tasks: &reel_task
    env_kwargs: {}
    residual: false
    residual_channels: null
    failure_penalty: 10.0
    gamma: 0.998
    n_steps: 1024
    batch_size: 256
    n_timesteps: 300000
  # Retrieval (the shipped agents: the configuration at the end of this list, the entry below).
  # PPO on 64 batched copies, 1M steps (seed 100; 10 tuning seeds, where the reference ends at
  # 6.27 km, 0 of 10 successes):
  # - from scratch (n_steps 256, batch 2048, final_length_penalty 10): the length barely moves until 750k steps
  #   (return -9.9 against the reference's -3.9), then it reels in fast and tumbles: 6.55 km at the
  #   end, 10 of 10 episodes ended by the libration;
  # - residual at scale 0.5, log_std_init -2.5: return -3.42 (better than the reference's), 7.06 km
  #   at the end, 0 of 10 successes, the bow up to 1.4 km.
  # - from scratch for 3M steps (12 min) with a training length weight of 5 (train_reward_weights):
  #   from 1.5M steps the return passes the reference's (-2.6 at 1.5M, -0.92 at 3M) because every
  #   episode ends early (after about 130 decisions, 3 of 3 evaluation episodes): staying costs
  #   more than the failure penalty of 10; with a failure penalty of 100 the same (-1.9 at 1.5M,
  #   3 of 3 failures): VecNormalize clips the normalized reward at 10, which caps the penalty;
  # - the same with the clip lifted (normalize: {clip_reward: 1000}) and the penalty 100: the same
  #   policy (return -1.59 against -4.00 on the 5 final-comparison seeds, 5 of 5 failures): on 4
  #   tuning seeds it reels in from 20 to 9.3 km in 2.6 rad, faster than the rigid model's minimum
  #   time allows at 60 deg, without current (J_I 0.85), and tumbles in plane (J_theta 0.65);
  # - residual at scale 0.5 (log_std_init -1.5) with the same costs: return -4.17 at 500k steps
  #   (the reference's -3.90, no failure), then -8.6 and -9.8 at 1M and 1.5M with 3 and 2 of 3
  #   episodes ending early; stopped.
  # - from scratch for 3M steps with those costs and a libration-energy shaping of weight 10: the
  #   same (return -2.09 against -3.90 at 2.75M, 3 of 3 episodes ending early).
  # Around the swing retrieval law (residual_base: swing_retrieval; the law alone succeeds on 15 of
  # 16 tuning seeds 10000..10015), 64 batched copies, 1M steps (2 min), log_std_init -2.5,
  # failure penalty 100 (clip lifted), final_length_penalty 10; successes on those 16 seeds:
  # - scale 0.3, both channels, the env's reward: 7 (the agent slows the retrieval to lower J_theta);
  # - the same with train_reward_weights {theta: 0, length: 20}: 4; {theta: 0.2, length: 5}: 3;
  # - the current channel alone (the law's tension kept): 11.
  # A tension residual in action units is coarse at short lengths (a = +0.025 adds 0.85 N where
  # T_eq(400 m) is 0.33 N), and the env's reward, quadratic in the length error, barely sees the
  # last kilometre: none of these learned to keep the law's successes.
  # Composing in the law's own terms (residual_compose: law; reel rate x exp(0.3 a0), current +
  # 0.3 a1 I_max) with success costs instead of the J terms (train_reward_weights all 0,
  # time_to_target_cost 1, limit_penalty 50, failure penalty 100), scored on the tuning seeds
  # 20000..20049 where the law alone has 38 of 50:
  # - log_std_init -1.5, 1M steps (2.5 min): 26 of 50 (it slows down: 17 of the 24 failures reach
  #   the target only after 20 rad);
  # - log_std_init -2.5, 3M steps (8 min): 38 of 50, the law's own count: it stays on the law.
  # The shipped agents are that last configuration (this entry), seeds 0-2 in 7-8 min each: 39,
  # 38 and 35 of 50 on the tuning seeds 20000..20049 (the law 38), at the law's level.
  TetherLibration-v0/retrieval:
    <<: *reel_task
    vec: batched
    n_envs: 64
    residual: true
    residual_base: swing_retrieval
    residual_compose: law
    residual_scale: 0.3
    failure_penalty: 100.0
    normalize: {clip_reward: 1000.0}
    train_reward_weights: {theta: 0.0, phi: 0.0, current: 0.0, length: 0.0, deflection: 0.0, thrust: 0.0}
    time_to_target_cost: 1.0
    limit_penalty: 50.0
    n_steps: 256
    batch_size: 2048
    n_timesteps: 3000000
    eval_freq: 500000
    eval_episodes: 10
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.5}
  # Retrieval, a clone of the receding-horizon controller's plans (--variant plans; over the entry
  # above): every node of every plan the controller solved is a (state, time) -> control row
  # (imitation labels: plans), the agent sees what a node determines and the time left, the
  # whole action is fitted (no residual, no reinforcement learning), and DAgger rounds have the
  # controller plan from the clone's own states. Evidence (seed 0, the 10 training-time evaluation
  # seeds 10000..; the reference: return -4.03, no failure):
  # - 6 teacher episodes, the deployed length and length rate also observed (equal to the range
  #   and its rate on every node, not on the flexible tether): the first fit ends 10 of 10 early;
  # - this entry (4 teacher episodes, 15,975 nodes; two DAgger rounds of 2 episodes, 6,070 and
  #   6,142 nodes; 90 min in all on 2 cores): no evaluation episode ends early after any of the
  #   three fits (return -2.45, -2.24, -2.29) but none succeeds either, nor does any of the 4
  #   DAgger episodes; on the tuning seeds 20000-20049 the final agent succeeds on 0 of 50: 39
  #   too slow (5.4-7.6 km at 20 rad on the first 20; on 20002 it stalls at 4.6-7.1 km from
  #   8 rad on), 6 end early (reeled in past the target, 0.12-0.23 km, then tumbled), 5 bow past
  #   1 km. From the stalled clone's states on 20002 at 11.8 and 14.1 rad the teacher's plan is
  #   infeasible (the target by 15 rad), so DAgger gets no labels where the clone lags most.
  TetherLibration-v0/retrieval/plans: &plan_clone
    vec: dummy
    n_envs: 1
    residual: false
    n_timesteps: 0
    time_feature: true
    observation_entries: [theta, phi, theta_rate, phi_rate, field_x, field_y, field_z, sin_phase, cos_phase, range,
                          range_rate]
    imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
                tension_units: equilibrium, dagger_rounds: 2, dagger_episodes: 2}
    policy_kwargs: {net_arch: [128, 128], activation_fn: tanh, log_std_init: -2.5}
  # Retrieval, the same clone deciding every 120 s (--variant plans_coarse): the decision interval
  # is the plans' hold, so the nodes are the decisions, and the teacher re-plans every 3 decisions
  # (360 s; at 120 s decisions it retrieves on tuning seed 20002, within 40 m by 16 rad).
  # Evidence (seed 0, tuning seeds 20000-20009; the teacher's episodes recorded without
  # late_arrive_by_rad, the DAgger rounds with it, fitted again from the saved episodes with
  # imitation.demonstrations): the teacher's 4 episodes (all successes, 13,158 nodes, 18 min)
  # fitted alone give a clone that reels in at the teacher's pace (0.33-1.6 km at the end) but
  # tumbles on 9 of 10 (one reaches the target at 11.3 rad first), 0 successes; with two DAgger
  # rounds of 2 episodes (2,093 and 1,046 nodes, 10 and 9 min): 0 of 10, 6 too slow (1.1-5.3 km
  # at 20 rad), 4 tumbling. 39 min in all on 2 cores. A third round (6,466 nodes, 14 min): 0 of 10,
  # 7 reeling in past the target (0.06-0.34 km) and tumbling, 3 too slow (2.5-2.8 km). Two more
  # rounds of 2 from those (870 and 4,158 nodes, 20 min): 0 of 10, 7 too slow (1.1-3.3 km), 3 tumbling;
  # two more (6,150 and 2,747 nodes, 51 min): 1 of 10 (at the target by 15.1 rad), 7 too slow
  # (1.3-2.2 km), 2 tumbling.
  TetherLibration-v0/retrieval/plans_coarse:
    <<: *plan_clone
    env_kwargs: {control_dt: 120.0}
    imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
                tension_units: equilibrium, teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0},
                dagger_rounds: 2, dagger_episodes: 2}
  # Retrieval, the 120 s plan clone with the tension channel mapped T = T_eq(l) 4^a (--variant
  # plans_ratio; the env's tension_ratio): the same relative step at every length, where the default
  # map's positive half spans 104 T_eq at 400 m. Fitted on the saved demonstrations of the 7-round
  # run above (re-encoded on loading; imitation.demonstrations), scored on the tuning seeds
  # 20000-20049, three fit seeds each: 13, 19 and 4 of 50 successes, against 2, 1 and 4 of 50 with
  # the default map (tension_units: equilibrium). Two DAgger rounds in this map (seed 0; 5,306 and
  # 6,478 nodes, 35 min), fits of the 48,472 rows: 8, 27, 15, 17 of 50 (fit seeds 0-3); two more
  # (seed 1; 6,793 and 5,213 nodes, 30 min), the 60,478 rows: 27, 38, 20, 35 (the swing law: 38);
  # a fifth (6,798 nodes), the 67,276 rows: 28, 9, 25, 43 (fit seed 3: 43 of 50 on 30000-30049 too).
  # Recorded in this map from the start (this entry, seed 0, dagger_rounds 5; 81 min): 37,895 rows,
  # the run's clone 42, refits (seeds 1-3) 35, 24, 38; two more rounds (37 min), 49,608 rows, shipped
  # as data/demonstrations/retrieval_plans_ratio.npz: the run's clone 38, plans_ratio_fit seeds 0-3
  # 23, 37, 25, 43.
  TetherLibration-v0/retrieval/plans_ratio: &plan_ratio_clone
    <<: *plan_clone
    env_kwargs: {control_dt: 120.0, tension_ratio: 4.0}
    imitation: {episodes: 4, epochs: 200, eval_every: 0, workers: 2, teacher: receding_horizon, labels: plans,
                tension_units: action, teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0},
                dagger_rounds: 2, dagger_episodes: 2}
  # Retrieval, the same clone fitted on the plan demonstrations that ship with the project
  # (--variant plans_ratio_fit; data/demonstrations/retrieval_plans_ratio.npz, its recording in
  # the .yaml beside it): a fit of about a minute instead of the teacher's hours. DAgger rounds on top
  # (imitation dagger_rounds) fly the training seed's demonstration seeds the file does not hold.
  # The counts above were measured while the env sampled the slack once a 120 s step (one moment of
  # slack at a step's end ended the episode); with the slack timed within the step the fit seeds
  # 0-3 succeed on 23, 37, 27 and 50 of the tuning seeds 20000-20049 (were 23, 37, 25, 43), and
  # without the action penalty (imitation action_penalty 0) on 29, 43, 44 and 46 (36, 40, 41 and 49
  # on 30000-30049): most failures are at 0.43-0.57 km at 20 rad, a few tumble.
  TetherLibration-v0/retrieval/plans_ratio_fit:
    <<: *plan_ratio_clone
    imitation: {demonstrations: data/demonstrations/retrieval_plans_ratio.npz, epochs: 200, eval_every: 0,
                workers: 2, teacher: receding_horizon, labels: plans, tension_units: action,
                teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0}, dagger_rounds: 0, dagger_episodes: 2}
  # Retrieval, the plan clone as an ensemble (--variant plans_ratio_ensemble): the actor is 4 MLPs
  # fitted side by side on the shipped demonstrations, each on its own minibatches and loss, the
  # action their mean (policy EnsembleMlpPolicy, agents/policies.py), without the action penalty
  # (which pulls the tension towards T_eq, a = 0, where the last few hundred metres need a little
  # more). 5-6 min a fit here. Seeds 0-2: 44, 40 and 45 of 50 on the tuning seeds 20000-20049, 46, 43
  # and 47 on 30000-30049 (the single fits above: 29-46 and 36-49); with the members on the same
  # minibatches 42, 43 and 29. Every failure but one (a tumble) is at 0.43-0.58 km at 20 rad.
  # Fitted on those rows plus one DAgger round whose teacher keeps an arrival by 19.5 rad in every
  # plan (teacher_options final_arrive_by_rad 19.5; 4 episodes, 13,651 nodes, 35 min): 43, 46, 38
  # (47, 47, 36), no better.
  TetherLibration-v0/retrieval/plans_ratio_ensemble: &plan_ratio_ensemble
    <<: *plan_ratio_clone
    policy: EnsembleMlpPolicy
    policy_kwargs: {net_arch: [128, 128], activation_fn: tanh, log_std_init: -2.5, ensemble_size: 4}
    imitation: {demonstrations: data/demonstrations/retrieval_plans_ratio.npz, epochs: 200, eval_every: 0,
                workers: 2, teacher: receding_horizon, labels: plans, tension_units: action, action_penalty: 0.0,
                teacher_options: {replan_steps: 3, late_arrive_by_rad: 19.0}, dagger_rounds: 0, dagger_episodes: 2}
  # Retrieval, the ensemble clone fine-tuned with PPO (--variant plans_ratio_finetune): the fit above,
  # then 300k steps (about 2,000 episodes) on the task's training costs (time to the target, limit and
  # failure penalties), the observation statistics fixed at the demonstrations' (the default), the
  # first 50k steps' updates on the critic alone (value_warmup_steps), a small step size. Evidence
  # (seed 0; training-time evaluation seeds 10000-10009, where the clone has 10 of 10):
  # - without the warm-up, learning rate 3e-5: 10, 10, 10, 8, 1 of 10 at 50k-250k steps; 1e-4: 2 of 10
  #   at 100k;
  # - with the running observation statistics (before they were fixed), learning rate 0: 0 of 10 at 50k;
  # - warm-up 50k, 3e-5: 10 of 10 to 200k, then 6, 3, 0;
  # - warm-up 50k, 1e-5: 10 of 10 at every evaluation; on the tuning seeds 20000-20049 50 of 50 at
  #   16.1 rad to the target (the clone alone: 44 of 50). Seeds 1 and 2 with the same: 0 and 49 of 50
  #   (seed 1 from 9 of 10 at 50k to 0 of 10 at 150k, slower: 0.59 km at 20 rad). Its clone flown
  #   with the exploration noise reaches the target on 4 of 8 tuning episodes (deterministic: 8 of
  #   8) and breaks a limit on one; at a limit penalty of 50 (against at most 20 rad of time cost)
  #   a risky fast retrieval costs more than a safe slow one, which PPO learned;
  # - limit_penalty 20 (this entry: a broken limit costs at least what never arriving does): seeds 0-2
  #   49, 48, 50 of 50 on 20000-20049 and 48, 50, 48 on 30000-30049 (15.0-17.0 rad; one tumble).
  TetherLibration-v0/retrieval/plans_ratio_finetune:
    <<: *plan_ratio_ensemble
    limit_penalty: 20.0
    n_timesteps: 300000
    learning_rate: 1.0e-5
    clip_range: 0.1
    n_steps: 2048
    batch_size: 256
    n_epochs: 5
    value_warmup_steps: 50000
    eval_freq: 50000
    eval_episodes: 10
  # Deployment, the shipped agents: residual PPO around the reference (current and tension, scale
  # 0.3), 64 batched copies (1M steps in about 3.5 min here), a small exploration noise
  # (log_std_init -2.5: with -1 the exploration noise itself ended episodes, and the learner spent
  # itself avoiding that), and a training-only cost on a final length more than half the success
  # tolerance from 20 km (final_length_penalty). Evidence (seed 100, 10 tuning seeds 10000..;
  # reference J_theta+J_phi 0.672, 10 of 10 successes):
  # - log_std_init -1, 500k steps: 0.692, 8 of 10 (the return degrading while training);
  # - the same with the length cost weight 0.1: the return degrading, J_theta+J_phi 0.711 at 1M;
  # - log_std_init -2.5, 1M steps: 0.649 (0.966 x) but 0 of 10: the agent deploys slower (19.13 km
  #   at the end) to lower J_theta;
  # - the same with the training length cost weight 5 (train_reward_weights): 0.660, 0 of 10 (19.32 km);
  # - with final_length_penalty 10 instead (this entry): 0.654 (0.973 x), 10 of 10 (19.82 km).
  TetherLibration-v0/deployment:
    <<: *reel_task
    vec: batched
    n_envs: 64
    residual: true
    residual_scale: 0.3
    final_length_penalty: 10.0
    n_steps: 256
    batch_size: 2048
    n_timesteps: 1000000
    eval_freq: 200000
    policy_kwargs: {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.5}
sac:
  default: &sac_default
    policy: MlpPolicy
    n_timesteps: 50000
    n_envs: 1
    normalize: true
    learning_rate: 3.0e-4
    buffer_size: 300000
    batch_size: 256
    learning_starts: 1000
    gamma: 0.99
    tau: 0.005
    train_freq: 1
    gradient_steps: 1
    policy_kwargs: {net_arch: [256, 256]}
  TetherLibration-v0:   # same environment and residual set-up as ppo (not tuned)
    env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
    residual: true
    residual_scale: 0.1
    residual_channels: [attach_vy, attach_vz]
    gamma: 0.995
  # From scratch on the current-only tasks (60 s decisions, 283 a 20 rad episode): SAC's sample
  # efficiency at a 1-D action; a small network keeps a gradient step cheap on 2 CPU cores.
  # Evidence (seed 0, the 3 training-time evaluation seeds, J_theta+J_phi; reference 0.0362 at J_I 11.6):
  # - without shaping the agent learns to switch the current off (0.158 at J_I 4.5 after 20k steps:
  #   the cost of the current is immediate, the damping it buys arrives periods later);
  # - libration_shaping 1.0: 0.048 at 20k, a plateau of 0.042-0.046 (J_I 13-14) from 25k to 80k steps;
  # - libration_shaping 5.0: 0.045 at 20k, then worse (0.052 at 40k, J_I 16.9): the agent over-spends;
  # - residual around the reference (scale 0.3, shaping 1.0): starts at the reference, ends at 0.0386
  #   (+9 %, J_I +4 %) after 30k: exploration around a law within 2.5 % of the bound only loses.
  TetherLibration-v0/stationkeeping: &sac_slow_task
    env_kwargs: {}
    residual: false
    residual_channels: null
    failure_penalty: 10.0
    libration_shaping: 1.0
    gamma: 0.99
    n_timesteps: 40000
    learning_starts: 2000
    eval_freq: 5000
    policy_kwargs: {net_arch: [64, 64]}
  TetherLibration-v0/robust_stationkeeping: *sac_slow_task
  # Deployment (10 s decisions, 1,699 a 20 rad episode; the libration period is 308 decisions):
  # residual around the reference (current and tension, scale 0.3), gamma 0.995 (a 200-decision
  # horizon). Not shipped: no setting tried matched the reference. Evidence (40k steps, about 5 min;
  # 10 tuning seeds 10000.. or the 5 final-comparison seeds; reference J_theta+J_phi 0.672, 10 of 10):
  # - this entry, seed 0: 0.700 and 0 of 10 successes (final length 17.5 km, bow 1.09 km: the current
  #   residual bows the tether, J_I 10.7 against 3.8);
  # - residual scale 0.1, seed 100: +2.1 % (5 seeds), the return falling from the reference's
  #   -1.66 at 10k steps to -1.87 at 40k;
  # - tension channel only at 0.3, seed 100: +6.5 % (5 seeds).
  TetherLibration-v0/deployment:
    <<: *sac_slow_task
    residual: true
    residual_scale: 0.3
    gamma: 0.995
    n_timesteps: 40000
    eval_freq: 10000
  # Retrieval (10 s decisions, 1,699 a 20 rad episode): the reference never reaches 0.44 km in
  # 20 rad; the time left is observed (the target must be reached by the end). Not shipped.
  # Evidence (seed 100, 3 training-time evaluation seeds; reference return -3.90, 0 failures; 45
  # steps/s here, two runs sharing the cores, so stopped at 30k of 60k steps):
  # - from scratch (this entry): return -7.3, -10.0, -9.8 at 10k, 20k, 30k (the length barely
  #   moves), 3, 0 and 2 failures of 3;
  # - residual around the reference at scale 0.5: -5.7, -2.9 (reeling faster, but all 3 episodes
  #   failing by the libration), -10.0.
  TetherLibration-v0/retrieval:
    <<: *sac_slow_task
    time_feature: true
    gamma: 0.995
    n_timesteps: 60000
    eval_freq: 10000
  # Electrodynamic: the success criterion holds the final angle (2 deg), so the agent sees the time
  # left (time_feature; the time limit is terminal in training) and gamma = 0.998 spans the whole
  # 425-decision episode; with the episode's end terminal the shaping adds -W E(s_T), a terminal
  # libration-energy cost. Evidence (seed 100, 10 tuning seeds 10000.., drag [N s] / success;
  # reference 7,682 / 10 of 10):
  # - time feature off, W = 1 (40k steps): total current pinned at +1.75 A, 15,410 / 0 (held-out seeds);
  # - W = 300, 30k: 10,810 / 0 of 10 (final angle too large);
  # - W = 1000, 30k: 9,057 / 7 of 10 (final angle 1.95 deg on average);
  # - W = 2000 and 5000, 40k: 6,082 and 5,944 / 0 of 10: the per-step shaping then swamps the drag;
  # - W = 1000, 30k, seeds 0-2: 8,867-11,110 / 0, 8 and 10 of 10 (final angle 1.8-2.4 deg);
  # - the same with final_angle_penalty 10: 4,201-9,581 / 7, 0 and 0 of 10;
  # - W = 1000, 60k, seeds 0-2 (shipped): 9,004-12,140 / 10, 10 and 10 of 10 (final angle 0.6-1.1 deg).
  TetherLibration-v0/electrodynamic:
    <<: *sac_slow_task
    time_feature: true
    libration_shaping: 1000.0
    gamma: 0.998
    n_timesteps: 60000
# TQC (sb3-contrib, pip install -e '.[tqc]'): SAC with distributional critics whose top quantiles
# are dropped against overestimation (Kuznetsov et al. 2020). The SAC entries' settings, TQC's own
# defaults for the critics (2 critics of 25 quantiles, 2 dropped per critic). Not shipped: on
# stationkeeping from scratch (seeds 0-2, 40k steps, 36-39 min a seed with three seeds and the test
# suite sharing the 2 cores; the tuning seeds 20000-20049) J_theta+J_phi 0.0550, 0.0470, 0.0456
# (1.31 +- 0.34 x the reference) at J_I 17.0-18.5, 131 of 150 successes, against the shipped SAC
# agents' 0.0461, 0.0474, 0.0533 (1.30 +- 0.26 x) at J_I 13.8-16.4, 145 of 150: no better, at more
# current.
tqc:
  default:
    <<: *sac_default
    top_quantiles_to_drop_per_net: 2
    policy_kwargs: {net_arch: [256, 256], n_quantiles: 25, n_critics: 2}
  TetherLibration-v0/stationkeeping:
    <<: *sac_slow_task
    policy_kwargs: {net_arch: [64, 64], n_quantiles: 25, n_critics: 2}
td3:
  default:
    policy: MlpPolicy
    n_timesteps: 50000
    n_envs: 1
    normalize: true
    learning_rate: 1.0e-3
    buffer_size: 300000
    batch_size: 256
    learning_starts: 1000
    gamma: 0.99
    train_freq: 1
    gradient_steps: 1
    noise_type: normal
    noise_std: 0.1
    policy_kwargs: {net_arch: [256, 256]}
  TetherLibration-v0:   # same environment and residual set-up as ppo (not tuned)
    env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}
    residual: true
    residual_scale: 0.1
    residual_channels: [attach_vy, attach_vz]
    gamma: 0.995
a2c:
  default:
    policy: MlpPolicy
    n_timesteps: 200000
    n_envs: 2
    normalize: true
  TetherLibration-v0:
    env_kwargs: {control_dt: 2.0, duration: 20.0, phi_range_deg: 5.0, actuators: [current, offset]}

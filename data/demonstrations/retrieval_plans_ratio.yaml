# The receding-horizon teacher's plan nodes for the retrieval task, as (observation, action) rows of
# the 120 s plan clone in the ratio tension map (--variant plans_ratio: control_dt 120 s,
# tension_ratio 4, the observation entries of that entry plus the time left). Fitted by
# --variant plans_ratio_fit (agents/hyperparams/ppo.yml).
file: retrieval_plans_ratio.npz
recorded_by: >-
  python train.py --task retrieval --algo ppo --variant plans_ratio --seed 0 --eval-episodes 0
  --final-episodes 0 --hp 'imitation={"episodes": 4, "epochs": 200, "eval_every": 0, "workers": 2,
  "teacher": "receding_horizon", "labels": "plans", "tension_units": "action", "teacher_options":
  {"replan_steps": 3, "late_arrive_by_rad": 19.0}, "dagger_rounds": 5, "dagger_episodes": 2}'
continued_by: >-
  python train.py --task retrieval --algo ppo --variant plans_ratio_fit --seed 0 --eval-episodes 0
  --final-episodes 0 --hp 'imitation={"demonstrations": "FILE_OF_THE_FIRST_RUN", "epochs": 200,
  "eval_every": 0, "workers": 2, "teacher": "receding_horizon", "labels": "plans", "tension_units":
  "action", "teacher_options": {"replan_steps": 3, "late_arrive_by_rad": 19.0}, "dagger_rounds": 2,
  "dagger_episodes": 2}'
tension_ratio: 4.0
rows: 49608
seeds: [500000, 500017]  # demonstration seeds of training seed 0; none is a tuning or held-out seed
teacher_episodes: {seeds: [500000, 500003], plan_nodes: 13656, successes: 4, wall_s: 1129}
dagger_rounds:  # each: the clone fitted on the rows so far flies 2 episodes, the teacher plans from its states
  - {round: 1, seeds: [500004, 500005], plan_nodes: 3617, clone_successes: 1, wall_s: 809}
  - {round: 2, seeds: [500006, 500007], plan_nodes: 6862, clone_successes: 0, wall_s: 830}
  - {round: 3, seeds: [500008, 500009], plan_nodes: 440, clone_successes: 0, wall_s: 479}
  - {round: 4, seeds: [500010, 500011], plan_nodes: 6710, clone_successes: 2, wall_s: 670}
  - {round: 5, seeds: [500012, 500013], plan_nodes: 6610, clone_successes: 1, wall_s: 782}
  - {round: 6, seeds: [500014, 500015], plan_nodes: 4914, clone_successes: 1, wall_s: 925}  # the continuation
  - {round: 7, seeds: [500016, 500017], plan_nodes: 6799, clone_successes: 2, wall_s: 864}
wall_s: 7068  # the two runs (4,872 s and 2,196 s), fits included
machine: AMD EPYC, 2 cores, no GPU

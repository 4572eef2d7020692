# The optimal-control bound's controls on the electrodynamic task, as (observation, action) rows of
# the bound clone (agents/hyperparams/ppo.yml, TetherLibration-v0/electrodynamic: the residual around
# the reference, scale 1, the time feature). Fitted by --variant demonstrations (the README's main job)
# instead of solving the 120 bound problems again.
file: electrodynamic_bound_s0.npz
recorded_by: python train.py --task electrodynamic --seed 0 --out runs/electrodynamic_s0
fitted_by: python train.py --task electrodynamic --variant demonstrations --seed S
rows: 51000
episodes: 120
seeds: [500000, 500119]  # demonstration seeds of training seed 0; none is a tuning or held-out seed
infeasible: 0
solve_wall_s: 1642  # the 120 bound solves, with other jobs sharing the cores (about 6 min on a quiet host)
machine: AMD EPYC, 2 cores, no GPU

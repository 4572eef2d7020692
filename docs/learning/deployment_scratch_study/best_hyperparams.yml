# Best of 10 trials of python -m agents.sweep (trial a8065e42): objective 1.15675, J_phi_theta 0.756752 (min), failures 0/5, successes 4
# on the evaluation seeds 10000..10004 after 753664 steps (n_timesteps below: the trial budget).
# Sampled: {"learning_rate": 0.00025147076589574895, "n_epochs": 10, "batch_size": 1024, "clip_range": 0.1, "gamma": 0.999, "ent_coef": 6.929406508731716e-07, "policy_kwargs": {"activation_fn": "tanh", "log_std_init": -1.5, "net_arch": [128, 128]}, "final_length_penalty": 10.0}
# Train it: python train.py --algo ppo --hyperparams runs/sweep-deployment-scratch/best_hyperparams.yml
ppo:
  TetherLibration-v0:
    n_steps: 256
    batch_size: 1024
    n_epochs: 10
    gamma: 0.999
    gae_lambda: 0.95
    learning_rate: 0.00025147076589574895
    ent_coef: 6.929406508731716e-07
    clip_range: 0.1
    policy_kwargs:
      activation_fn: tanh
      log_std_init: -1.5
      net_arch:
      - 128
      - 128
    policy: MlpPolicy
    n_timesteps: 750000
    n_envs: 64
    normalize: true
    env_kwargs:
      task: deployment
      control_dt: 10.0
      attachment_law: wave_absorbing
      actuators:
      - current
      - tension
    residual: false
    failure_penalty: 10.0

# Search space of the Optuna study on PPO deployment from scratch (python -m agents.sweep --search-space FILE);
# the study, its command and its results: docs/learning/record.md, "Deployment", "The Optuna study".
# The dimensions are the ones the hand-tuning moved (learning rate, exploration noise) and the ones
# that set the size of each update, which the late drift of the hand-tuned runs points to.
ppo:
  learning_rate: {loguniform: [3.0e-5, 1.0e-3]}
  n_epochs: {choice: [3, 5, 10]}
  batch_size: {choice: [1024, 2048, 4096]}
  clip_range: {choice: [0.1, 0.2, 0.3]}
  gamma: {choice: [0.99, 0.995, 0.999]}
  ent_coef: {loguniform: [1.0e-7, 1.0e-3]}
  policy_kwargs:
    choice:
      - {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.0}
      - {net_arch: [64, 64], activation_fn: tanh, log_std_init: -1.5}
      - {net_arch: [64, 64], activation_fn: tanh, log_std_init: -2.0}
      - {net_arch: [128, 128], activation_fn: tanh, log_std_init: -1.5}
  final_length_penalty: {choice: [3.0, 10.0, 30.0]}

"""``python -m baselines.optimal``: the command line of :mod:`baselines.optimal.cli`."""
from .cli import main

main()

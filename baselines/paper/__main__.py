"""``python -m baselines.paper``: the command line of :mod:`baselines.paper.reproduce`."""
from .reproduce import main

raise SystemExit(main())

"""Reference controllers: the paper's mission-function and wave-absorbing laws (issue 4)."""

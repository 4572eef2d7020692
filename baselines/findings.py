"""Findings written next to the measured claims in ``claims.md`` (investigations, not tuning).

Keys are those of :func:`baselines.reproduce_report.claims_markdown`. Each entry explains a
mechanism established by a run or a check, and stays valid whatever the exact numbers are.
"""

FINDINGS: dict[str, str] = {}

"""Findings written next to the measured claims in ``claims.md`` (investigations, not tuning).

Keys are those of :func:`baselines.paper.report.claims_markdown`. Each entry states a
mechanism or a check; the numbers themselves are always the measured ones in the table.
"""

FINDINGS: dict[str, str] = {
    "case1_alike": (
        "The tilted dipole (10.3 deg, Earth rotation, epoch 12:00 UT 1 Jan 2003) changes the field seen "
        "over the 20 rad, and the costs then depend on the epoch and node (the paper says so too); the "
        "curves share the minimum region (45-55 deg) but not the detailed shape. Not tuned."),
    "cc_growth": (
        "Sudden 0.5 A on a straight tether launches an oscillation about the static bow (about 25 m) with "
        "peak about twice the bow; without structural damping it persists and exchanges slowly between "
        "the planes. Over 3 orbits the peak in-plane deflection stays at the level of the first transient: "
        "no secular growth is seen at 0.5 A in this model."),
    "case2_unstable": (
        "Qualitatively reproduced: the run without wave absorption goes unstable (skip-rope, slack-snap) "
        "and reaches 2.5-3 km. Onset at the same w t with half the integrator step, so it is physical in "
        "this model, not an integrator artefact (the late amplitudes, in slack-snap motion, are sensitive "
        "to every detail). The onset time depends on the 500 m threshold; the paper gives no definition."),
    "case2_wa": (
        "The offset also saturates at times with small current (the wave law keeps absorbing the "
        "residual waves), but far less often than with large current."),
    "dep_same": (
        "Only with the subsatellite range rate as lam' (the rigid model's lam'): feeding back the "
        "servo reel rate with k3/k4 = 8 goes unstable through the axial waves within 150 s "
        "(see baselines/policy.py)."),
    "ret_lost": (
        "The retrieval is slow with the Table 1 gains (k2 = 1.5 weights the libration energy, so "
        "the length waits for phi to be damped): after 25 rad the rigid model is still at 4.2 km. "
        "The paper does not state the retrieval duration."),
    "ret_wa": (
        "Wave absorption delays but does not prevent the transverse growth late in the retrieval "
        "(short tether, offset bang-bang at +-10 m: the 10 m stroke is not enough to absorb the waves "
        "the 1.75 A current excites). The half-step rerun grows too (earlier), so this is not an "
        "artefact of the default step; the energy budget closes to 1e-5 J in both."),
    "ret_numerics": (
        "Up to 17.5 rad the two steps agree to 0.4 % in maximum deflection and 0.02 % in length "
        "(verification table), and the deflection histories agree within 1.6 % of their peak up to 15.4 rad, "
        "where a 1e-9 rad change of the start begins to move them (accuracy page). Later the motion is "
        "chaotic: seven starts up to 1e-5 deg apart at the same step end up to 323 m apart in maximum "
        "deflection and 444 m in final length, more than the two steps differ. The late phase is "
        "sensitive, not under-resolved; the 5 % criterion over the whole run cannot be met by any step."),
    "_general": (
        "Length rate used by the mission-function law in the flexible runs: the range rate of the "
        "subsatellite (Measurements.range_rate, the rate of its distance from the attachment point); rigid runs use the "
        "model's lam'. T0 of Eq. 39: the tension command when the tension is controlled, else Eq. 40."),
}

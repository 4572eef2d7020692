"""Status codes returned by the simulation kernels, and what they mean."""

STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_TUMBLING = 2
STATUS_UNRESOLVED = 3  # the state needs a time step below the integrator's smallest (rigid model)
STATUS_NEWTON = 4  # the implicit integrator's Newton solve failed at its smallest step (state restored)
STATUS_DIVERGED = 5  # the tether stretched beyond DIVERGED_LENGTH times its full length (a runaway)
STATUS_WORK = 6  # the implicit integrator used up the Newton iterations a step may take (state restored)

# A state whose chord or summed element lengths exceed this many full lengths ``L_f`` has run away:
# a tether too soft for the gravity gradient, or an integration that diverges. Such a state is outside
# the model (a tether near its natural length, in Hill's equations), and ten times the full length is far
# from any state the model describes (measured: the Table 1 tether stretches by 0.04 %).
DIVERGED_LENGTH = 10.0

STATUS_MESSAGES = {
    STATUS_NONFINITE: "state became non-finite (numerical divergence)",
    STATUS_TUMBLING: "tether tumbling: chord beyond the tumble angle from the local vertical",
    STATUS_UNRESOLVED: ("state beyond the resolution of the model (numerical divergence): its time scales are "
                        "shorter than the smallest step (length near zero or rates without bound)"),
    STATUS_NEWTON: ("the implicit integrator's Newton solve did not converge, even at 1/64 of the step (raise "
                    "newton_max_iterations or use smaller steps); the state is finite and restored to the start "
                    "of the interval"),
    STATUS_WORK: ("the implicit integrator used up the Newton iterations one step may take (its solves kept "
                  "failing and halving the step, or the rtol step-size control kept shrinking it: the motion is "
                  "stiffer than the time step resolves or the tolerance allows; use a smaller "
                  "control_dt or time_step, a larger rtol, or fewer n_elements); the state is finite and restored "
                  "to the start "
                  "of the interval"),
    STATUS_DIVERGED: (f"state diverged: the tether stretched beyond {DIVERGED_LENGTH:g} times its full length (a "
                      "tether too soft for the gravity gradient, or an unstable integration); the state is finite"),
}

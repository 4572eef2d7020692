"""Status codes returned by the simulation kernels, and what they mean."""

STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_TUMBLING = 2
STATUS_UNRESOLVED = 3  # the state needs a time step below the integrator's smallest (rigid model)

STATUS_MESSAGES = {
    STATUS_NONFINITE: "state became non-finite (numerical divergence)",
    STATUS_TUMBLING: "tether tumbling: chord beyond the tumble angle from the local vertical",
    STATUS_UNRESOLVED: ("state beyond the resolution of the model (numerical divergence): its time scales are "
                        "shorter than the smallest step (length near zero or rates without bound)"),
}

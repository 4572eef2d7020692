"""Status codes returned by the simulation kernels, and what they mean."""

STATUS_OK = 0
STATUS_NONFINITE = 1
STATUS_TUMBLING = 2

STATUS_MESSAGES = {
    STATUS_NONFINITE: "state became non-finite (numerical divergence)",
    STATUS_TUMBLING: "tether tumbling: chord beyond the tumble angle from the local vertical",
}

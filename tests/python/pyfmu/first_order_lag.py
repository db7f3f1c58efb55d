"""A third-party FMU written with pythonfmu: a first-order lag with gain,

    T * dy/dt + y = K * u,

integrated exactly for an input held over each communication step (zero-order hold):

    y(t + h) = K u + (y(t) - K u) * exp(-h / T).

Built by tests/python/test_pythonfmu.py with `pythonfmu build -f first_order_lag.py`, then run in
our master (`cosim run`) and in fmpy, and compared with the closed form.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class FirstOrderLag(Fmi2Slave):
    author = "seismic-cosim tests"
    description = "First-order lag T y' + y = K u, exact for a held input"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.K = 1.0
        self.T = 0.5
        self.u = 0.0
        self.y = 0.0
        self.register_variable(Real("K", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
                                    description="gain [-]"))
        self.register_variable(Real("T", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable,
                                    description="time constant [s]"))
        self.register_variable(Real("u", causality=Fmi2Causality.input, description="input"))
        self.register_variable(Real("y", causality=Fmi2Causality.output, description="output, y(0) = 0"))

    def do_step(self, current_time, step_size):
        y_inf = self.K * self.u
        self.y = y_inf + (self.y - y_inf) * math.exp(-step_size / self.T)
        return True

"""tractor-ride: ride vibration of an agricultural tractor with implement and hydropneumatic front axle.

Public API::

    params = tr.default_params()              # CF700: Table 1 plus documented assumptions
    params = tr.load_params("my.toml")        # overrides, values with units allowed
    road = tr.Profile(distance=x, elevation=z)
    res = tr.simulate(params, road, speed=2.0, case="IV", valve9="closed")
    many = tr.simulate_many([p1, p2], road, speed=2.0, case="IV")
    modes = tr.modes(params, case="IV")
"""

from . import errors, units, params as _params_module
from .errors import *  # noqa: F401,F403
from .params import Params, default_params, load_params, dump_params
from .road import Profile, WheelInputs
from . import road, comfort, spectra, identify
from .road import Track
from .response import Response
from .model import SolverOptions, simulate, simulate_many, switches_for, build, CASES, CHANNELS, METRIC_CHANNELS, metric_channels, channels_of
from .linear import modes, linearise
from . import studies, plots, report

__version__ = "0.1.0"

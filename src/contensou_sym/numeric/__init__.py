"""Fast float64 evaluators of the derived results (NumPy only; SymPy is never imported here).

Functions accept scalars or arrays (broadcasting), return float64, and raise ``ValueError``
naming the argument for input outside the domain of the law.
"""

# the friction law (1.3)–(1.6) and the dimensional law
from .hertz import backend, contact_friction, force, force_pade, friction, moment, moment_about_ic, moment_pade
from ._validate import as_float_array

# rational laws: law(tol), the cheapest law good to a tolerance
from .laws import law

# the rolling sphere (2.6) under any law, and the slip model a scene needs
from .sphere import Motion, motion, slip_distance, stop_time, trajectory
from .slip_models import SlipModel, slip_model

# the sliding–spinning disk (uniform or Hertz pressure)
from .disk import DiskMotion, disk_motion, disk_terminal_ratio

# small-μ asymptotics
from .asymptotics import AsymptoticLaw, asymptotic_law, psi, stop_time_asymptotic, stop_time_error_bound, trajectory_asymptotic

"""Fast float64 evaluators of the derived results (NumPy only; SymPy is never imported here).

Functions accept scalars or arrays (broadcasting), return float64, and raise ``ValueError``
naming the argument for input outside the domain of the law.
"""

# --- friction law (issue 3) ---
from .friction import (  # noqa: E402
    backend,
    contact_friction,
    force,
    force_pade,
    friction,
    moment,
    moment_about_ic,
    moment_pade,
)
from ._validate import as_float_array  # noqa: E402
# --- end friction law (issue 3) ---

# --- rational laws and law(tol) (issue 4) ---
from .laws import law  # noqa: E402  (the cheapest law good to a tolerance)
# --- end rational laws (issue 4) ---

# --- the rolling sphere (issue 5) ---
from .sphere import Motion, motion, slip_distance, stop_time, trajectory  # noqa: E402
from .slip_models import SlipModel, slip_model  # noqa: E402
# --- end rolling sphere (issue 5) ---

# --- small-μ asymptotics (issue 6) ---
from .asymptotics import (  # noqa: E402
    AsymptoticLaw,
    asymptotic_law,
    psi,
    stop_time_asymptotic,
    stop_time_error_bound,
    trajectory_asymptotic,
)
# --- end small-μ asymptotics (issue 6) ---

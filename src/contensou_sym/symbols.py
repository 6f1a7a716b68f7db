"""The one symbol table of the package.

Every SymPy symbol used by a derivation is created here, once, with the assumptions the
mathematics needs.  Modules import the symbols they use from here and never call
``sympy.Symbol`` themselves, so that two derivations that speak of ``k`` mean the same ``k``.

Notation follows Zhuravlev (1999):

========  ===================================================================
symbol    meaning
========  ===================================================================
k         h/ε = v/(ε|ω|): distance of the instantaneous centre of velocities
          from the centre of the contact, in contact radii (k ≥ 0)
theta     polar angle about the instantaneous centre, measured from the line
          joining it to the contact centre
q         r/ε: distance from the instantaneous centre, in contact radii
t         q − k cos θ: the shifted radial variable that completes the square
eps       ε, radius of the Hertz contact circle
N, f      normal load and coefficient of dry friction
h         distance of the instantaneous centre from the contact centre
v         sliding speed of the contact centre (|slip velocity|)
omega     pivoting (spin) angular velocity, ω > 0 without loss of generality
rho       distance from the contact centre
x, y      Cartesian coordinates with origin at the instantaneous centre,
          x towards the contact centre
========  ===================================================================
"""

from __future__ import annotations

import sympy as sp

# --- section 1: the contact ------------------------------------------------------------------
k = sp.Symbol("k", positive=True)
theta = sp.Symbol("theta", real=True)
q = sp.Symbol("q", real=True)
t = sp.Symbol("t", real=True)
a = sp.Symbol("a", positive=True)  # half-chord a = sqrt(1 - k² sin²θ) in units of ε

eps = sp.Symbol("epsilon", positive=True)
N = sp.Symbol("N", positive=True)
f = sp.Symbol("f", positive=True)
h = sp.Symbol("h", positive=True)
v = sp.Symbol("v", positive=True)
omega = sp.Symbol("omega", positive=True)
rho = sp.Symbol("rho", nonnegative=True)
x, y = sp.symbols("x y", real=True)

# --- section 2: the sphere (added by sphere.py / similarity.py) -------------------------------

# --- section 1: expansions of analysis.py (issue 2) -------------------------------------------
e_k1 = sp.Symbol("e", positive=True)                  # k = 1 + e², e = sqrt(k − 1): Puiseux variable at k = 1+
w_inf = sp.Symbol("w", positive=True)                 # w = 1/k: expansion variable at k = ∞
j_index = sp.Symbol("j", integer=True, nonnegative=True)  # index of a general term of a series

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
phi       sin φ = k sin θ (k > 1): the angle that turns the θ-integrals of the
          uniform-pressure law into complete elliptic integrals of parameter 1/k²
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
phi = sp.Symbol("phi", real=True)  # sin φ = k sin θ: the angle of the reciprocal-modulus substitution (k > 1)

eps = sp.Symbol("epsilon", positive=True)
N = sp.Symbol("N", positive=True)
f = sp.Symbol("f", positive=True)
h = sp.Symbol("h", positive=True)
v = sp.Symbol("v", positive=True)
omega = sp.Symbol("omega", positive=True)
rho = sp.Symbol("rho", nonnegative=True)
x, y = sp.symbols("x y", real=True)

# --- section 2: the sphere (added by sphere.py / similarity.py) -------------------------------
# Section 2.  The paper reuses letters of section 1 with new meanings; where a name is
# taken the section-2 symbol differs by its assumptions (and prints the same), e.g. ``q_ratio``
# (positive, v/u) is not section 1's ``q`` (real, r/ε), and ``time`` is not the shifted variable t.
R = sp.Symbol("R", positive=True)                     # radius of the sphere
m = sp.Symbol("m", positive=True)                     # mass of the sphere
J = sp.Symbol("J", positive=True)                     # moment of inertia about a diameter, 2/5 m R²
mu = sp.Symbol("mu", positive=True)                   # μ = ε/R
u = sp.Symbol("u", real=True)                         # u = R ω_z, the pivoting speed (signed)
up = sp.Symbol("u", positive=True)                    # u on the half-plane u > 0 (similarity reduction)
alpha = sp.Symbol("alpha", real=True)                 # direction of the slip velocity, (2.2)
omega_x, omega_y, omega_z = sp.symbols("omega_x omega_y omega_z", real=True)
v_x, v_y = sp.symbols("v_x v_y", real=True)           # slip velocity of the contact point, (2.1)
xdot, ydot = sp.symbols("xdot ydot", real=True)       # velocity of the centre of the sphere
time = sp.Symbol("t", nonnegative=True)               # physical time
tau = sp.Symbol("tau", nonnegative=True)              # τ = (3πNf/(2m)) t
beta = sp.Symbol("beta", positive=True)               # the time of the homogeneous system (2.7)
lam = sp.Symbol("lambda", positive=True)              # parameter of the similarity group
q_ratio = sp.Symbol("q", positive=True)               # q = v/u, canonical coordinate, section 2
p = sp.Symbol("p", real=True)                         # p = ln v, canonical coordinate, section 2
A_ray, B_ray = sp.symbols("A B", real=True)           # ray solutions u = A/β, v = B/β of (2.7)
C_x, C_y = sp.symbols("C_x C_y", real=True)           # constants of the first integrals
x0, y0 = sp.symbols("x_0 y_0", real=True)             # initial position of the centre
u_0, v_0, q_0 = sp.symbols("u_0 v_0 q_0", positive=True)  # initial u, v and q = v_0/u_0

# --- beyond Hertz: uniform pressure and the sliding–spinning disk (uniform.py) -----------------
kappa2 = sp.Symbol("kappa2", positive=True)           # κ²: the disk's I = κ² m ε² (1/2 for a uniform disk)
g_grav = sp.Symbol("g", positive=True)                # gravity; the disk's normal load is m g
m_param = sp.Symbol("m_ell", positive=True)           # parameter m of K(m), E(m) (m = k² or 1/k²; not the mass m)
E_ell, K_ell = sp.symbols("E K", positive=True)       # E(m), K(m) as plain symbols in generated code
psi = sp.Symbol("psi", real=True)                     # angle along a thin ring contact, from the line IC
c_psi = sp.Symbol("c", positive=True)                 # a positive value of cos ψ on the ring (pairing ψ, π − ψ)

# --- section 1: expansions of analysis.py -----------------------------------------------------
e_k1 = sp.Symbol("e", positive=True)                  # k = 1 + e², e = sqrt(k − 1): Puiseux variable at k = 1+
w_inf = sp.Symbol("w", positive=True)                 # w = 1/k: expansion variable at k = ∞
j_index = sp.Symbol("j", integer=True, nonnegative=True)  # index of a general term of a series
z_inf = sp.Symbol("z", positive=True)                 # z = 1/k²: variable of the large-k series of the kernels
x_horner = sp.Symbol("x_h", nonnegative=True)         # Horner variable of a polynomial piece: k² or 1 − k²
S_root = sp.Symbol("S", nonnegative=True)             # S = sqrt((k − 1)(k + 1)) in the k > 1 kernels
theta_star = sp.Symbol("theta_star", positive=True)   # θ* = asin(1/k) = 2 atan(1/(k + S)), k > 1

# --- section 2: small-μ asymptotics -----------------------------------------------------------
k_0 = sp.Symbol("k_0", positive=True)                 # initial k = v_0/(μ u_0): ratio of slip to pivoting
Z_0 = sp.Symbol("Z_0", positive=True)                 # Z_0 = 15π k_0/16 (Padé law): argument of the logarithms
T_layer = sp.Symbol("T", real=True)                   # stretched time of the inner layer, τ = τ_1 + μ T
sigma_slow = sp.Symbol("sigma", nonnegative=True)     # slow time of the pivot stage, σ = μ τ
mu2 = sp.Symbol("mu2", positive=True)                 # μ²: the expansion variable of the small-μ series

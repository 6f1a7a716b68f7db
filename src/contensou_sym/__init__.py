"""contensou-sym: the Contensou-Zhuravlev model of combined dry friction, derived and verified.

Layers (see ``DESIGN.md``): derive (``contact``, ``analysis``, ``pade``, ``sphere``,
``similarity``, ``asymptotics``; SymPy) → generate (``codegen``) → run (``numeric``; NumPy only),
all checked against ``reference`` (mpmath only, first principles).  ``paper`` holds the formulas
as printed in Zhuravlev (1999), for comparison.

Submodules are not imported here, so ``import contensou_sym.numeric`` stays free of SymPy.
"""

__version__ = "0.1.0"

"""The Contensou–Zhuravlev law inside MuJoCo: every contact of chosen geoms driven by the law.

Optional: needs the extra ``mujoco`` (``pip install "contensou-sym[mujoco]"``); :mod:`mujoco` is
imported inside the functions that run a model, never at import of this module or of the package.
This module is the public face (``contensou_sym.mujoco``); the work is in one module per job:

* :mod:`.coefficients`: MuJoCo's condim-4 torsional coefficient matched to the law,
  μ_3 = f ε M(0) = (3π/16) f ε (:func:`torsional_coefficient`, :func:`pivot_moment_ratio`), and the
  Hertz radius ε = (3 N R*/(4 E*))^(1/3) (:func:`hertz_radius`, :class:`Hertz`);
* :mod:`.implicit`: the law's backward-Euler step at one contact, s⁺ = s − P F(k),
  w⁺ = w − Q M(k), k = s⁺/(ε w⁺), one root in ln k (:func:`implicit_step`; compiled);
* :mod:`.contacts`: that step at every contact of a step, over MuJoCo's arrays: the relative slip
  and spin of the two bodies, their mobilities from MuJoCo's factor of M, the wrench on both
  bodies, equal and opposite, as a generalised force (compiled);
* :mod:`.driver`: :class:`LawContacts`, which runs it in MuJoCo's step (``mj_step1``, the law into
  ``qfrc_applied``, ``mj_step2``; N of the previous step);
* :mod:`.scenes`: the MJCF files shipped in ``engines/data`` (one ball on a plane, a row of balls,
  a break at pool) and their variants with MuJoCo's own friction;
* :mod:`.runs`: the runs measured in ``docs/mujoco.md`` (a ball's stop times against the
  package's exact solution :func:`package_solution`, every row of MuJoCo's own cones beside the
  law, :func:`balls_scene` for many balls, :func:`billiard_break`).

Units SI.
"""

from __future__ import annotations

from .coefficients import Hertz, hertz_radius, pivot_moment_ratio, torsional_coefficient
from .contacts import RECORD
from .driver import LawContact, LawContacts, require_mujoco
from .implicit import implicit_step
from .runs import (ROWS, STOP_FRACTION, TIGHT_IMPRATIO, TIGHT_SOLREF, Ball, BreakRun, SceneResult,
                   ball_scene, balls_scene, billiard_break, billiard_contacts, comparison, package_solution,
                   row_of_balls)
from .scenes import (G, SCENES, STEEL_DENSITY, ball_names, balls_xml, billiard_parameters, native_variant,
                     scene)

__all__ = ["torsional_coefficient", "hertz_radius", "pivot_moment_ratio", "Hertz", "implicit_step",
           "LawContacts", "LawContact", "RECORD", "SceneResult", "Ball", "ball_scene", "balls_scene", "row_of_balls",
           "package_solution", "comparison", "ROWS", "STOP_FRACTION", "TIGHT_SOLREF", "TIGHT_IMPRATIO",
           "G", "STEEL_DENSITY", "SCENES", "scene", "balls_xml", "billiard_parameters", "ball_names",
           "native_variant",
           "BreakRun", "billiard_break", "billiard_contacts", "require_mujoco"]

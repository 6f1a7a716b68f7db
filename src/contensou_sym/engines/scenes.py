"""MJCF scenes shipped with the package: balls on a plane, and a break at pool.

* ``data/ball_scene.xml``: one homogeneous ball on a level plane (the scene of Zhuravlev 1999,
  section 2); :func:`balls_xml` makes from it a row of balls, each with its own radius, friction
  and lane (spaced so that none meets another while it slides, spins and rolls along x).
* ``data/billiard.xml``: fifteen balls racked and the cue ball struck with side spin
  (:func:`scene`); its ``<custom>`` block holds the law's ε and f for ball on cloth and ball on
  ball, which :func:`billiard_parameters` reads and :func:`native_variant` turns into MuJoCo's
  own condim-4 friction.

Every scene is in its law form: all geoms at ``condim="1"``, friction zero (MuJoCo computes the
normal forces, :class:`~.driver.LawContacts` the friction).
"""

from __future__ import annotations

import copy
from importlib import resources
from typing import Sequence
from xml.etree import ElementTree

from ..base.args import choice
from .coefficients import torsional_coefficient

__all__ = ["SCENES", "G", "STEEL_DENSITY", "scene", "balls_xml", "billiard_parameters", "ball_names",
           "native_variant", "set_friction"]

G = 9.81
STEEL_DENSITY = 7800.0
#: the scenes shipped as MJCF files in ``engines/data``
SCENES = ("ball_scene", "billiard")


def scene(name: str) -> str:
    """The MJCF text of the shipped scene ``name`` (:data:`SCENES`)."""
    choice("scene", name, SCENES)
    return resources.files("contensou_sym").joinpath(f"engines/data/{name}.xml").read_text()


def _floats(values: Sequence[float]) -> str:
    return " ".join(repr(float(x)) for x in values)


def set_friction(geom: ElementTree.Element, condim: int, friction: Sequence[float],
                 solref: Sequence[float] | None = None) -> None:
    """Set a geom's contact dimension, friction (sliding, torsional, rolling) and ``solref``."""
    geom.set("condim", str(condim))
    geom.set("friction", _floats(friction))
    if solref is not None:
        geom.set("solref", _floats(solref))


def balls_xml(radii: Sequence[float], *, names: Sequence[str] | None = None, condim: int = 1,
              frictions: Sequence[Sequence[float]] | None = None, cone: str = "elliptic",
              timestep: float = 0.002, solref: Sequence[float] | None = None,
              impratio: float = 1.0, density: float = STEEL_DENSITY) -> str:
    """Balls of the given radii on the plane of ``data/ball_scene.xml``, ball i in the lane
    y_i = Σ_{j<i} 3(R_j + R_{j+1})/2, at rest on the plane, named ``names`` (default ball0, ...).
    ``condim`` and ``solref`` for every geom; ``frictions``: each ball's (sliding, torsional,
    rolling) coefficients (the plane's are zero: a pair takes the larger of its geoms')."""
    root = ElementTree.fromstring(scene("ball_scene"))
    opt = root.find("option")
    opt.set("timestep", repr(float(timestep)))
    opt.set("cone", cone)
    opt.set("impratio", repr(float(impratio)))
    opt.set("gravity", f"0 0 {-G!r}")
    world = root.find("worldbody")
    template = world.find("body")
    world.remove(template)
    set_friction(world.find("geom"), condim, (0.0, 0.0, 0.0), solref)
    names = list(names) if names is not None else [f"ball{i}" for i in range(len(radii))]
    y = 0.0
    for i, R in enumerate(radii):
        if i:
            y += 1.5 * (radii[i - 1] + R)
        body = copy.deepcopy(template)
        body.set("name", names[i])
        body.set("pos", f"0 {y!r} {float(R)!r}")
        body.find("freejoint").set("name", names[i])
        geom = body.find("geom")
        geom.set("name", names[i])
        geom.set("size", repr(float(R)))
        geom.set("density", repr(float(density)))
        set_friction(geom, condim, frictions[i] if frictions is not None else (0.0, 0.0, 0.0), solref)
        world.append(body)
    return ElementTree.tostring(root, encoding="unicode")


def billiard_parameters(xml: str | None = None) -> dict[str, float]:
    """The law's parameters of the billiard scene (its ``<custom>`` numerics without the
    ``contensou_`` prefix): ``eps_cloth``, ``f_cloth`` (ball on cloth and on a cushion),
    ``eps_ball``, ``f_ball`` (ball on ball)."""
    root = ElementTree.fromstring(xml or scene("billiard"))
    return {n.get("name").removeprefix("contensou_"): float(n.get("data"))
            for n in root.iter("numeric") if n.get("name", "").startswith("contensou_")}


def ball_names(xml: str | None = None) -> list[str]:
    """The names of the ball geoms of the billiard scene (class ``ball``), cue ball first."""
    root = ElementTree.fromstring(xml or scene("billiard"))
    return [g.get("name") for g in root.iter("geom") if g.get("class") == "ball"]


def native_variant(xml: str, condim: int = 4, cone: str = "elliptic", roll: float = 1e-4) -> str:
    """The billiard scene with MuJoCo's own friction instead of the law: every geom at ``condim``
    with the law's f and the torsional coefficient :func:`~.coefficients.torsional_coefficient`
    (ball geoms the ball-on-ball values, cloth and cushions the ball-on-cloth ones: MuJoCo gives a
    pair the larger of its geoms' coefficients, and the cloth's are the larger)."""
    choice("cone", cone, ("elliptic", "pyramidal"))
    p = billiard_parameters(xml)
    root = ElementTree.fromstring(xml)
    root.find("option").set("cone", cone)
    ball = (p["f_ball"], torsional_coefficient(p["eps_ball"], p["f_ball"]), roll)
    cloth = (p["f_cloth"], torsional_coefficient(p["eps_cloth"], p["f_cloth"]), roll)
    if not all(c >= b for c, b in zip(cloth, ball)):
        raise ValueError("the cloth's coefficients must not be below the balls' (a pair takes the larger)")
    for g in root.iter("geom"):
        set_friction(g, condim, ball if g.get("class") == "ball" else cloth)
    return ElementTree.tostring(root, encoding="unicode")

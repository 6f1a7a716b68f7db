"""The law driving every contact of chosen geoms in a MuJoCo model: :class:`LawContacts`.

MuJoCo keeps the driven geoms at ``condim`` 1 (frictionless: it computes the normal force N
only); each step the friction force and pivoting moment of the law at every active contact of a
driven geom are added as a generalised force, ``mjData.qfrc_applied`` (:mod:`.contacts`: the
wrench at the contact point on both bodies, equal and opposite, mapped by their Jacobians, as
``mj_applyFT`` would), computed implicitly (:mod:`.implicit`).  ``qfrc_applied`` is chosen over
``mjcb_passive`` (a process-wide C callback, so it would act on every model in the process and
re-enter Python once per integrator stage) and over ``xfrc_applied`` (a wrench at each body's
centre of mass, so the moment of the contact force about it would have to be formed by hand).
The user's own ``qfrc_applied`` is kept: the law's part is added for the step and taken off after.

Each step runs ``mj_step1`` (kinematics, contacts, velocities of the current state), then
:meth:`LawContacts.apply`, then ``mj_step2`` (constraint forces, integration), then
:meth:`LawContacts.after_step`: the contact points, the Jacobians and the bodies' orientations are
those of the state the velocities belong to.  After a whole ``mj_step`` they would be those of
the state before, and a ball spinning at ω would see the wrench turned by ω h about the normal
(0.2 rad at 100 rad/s and h = 2 ms: the slip direction then drifts, which the law's dα/dτ = 0
forbids).  The integrator must be one that ``mj_step1``/``mj_step2`` split (not RK4).

N lags one step: MuJoCo computes the normal force in ``mj_step2``, after the wrench is set, so
the contact of step n uses its force of step n − 1 (read after ``mj_step2``; before the first
step, after an ``mj_forward``).  A contact is the same from one step to the next if it joins the
same two geoms (and holds the same rank among the contacts of that pair); a contact that has just
appeared has no N yet and gets no friction in its first step.  On a level plane the friction is
tangential and leaves N = mg unchanged, so the lag only repeats the steady value.

The contacts of a body are solved one by one (each with its own mobilities, the others' forces of
the same step unseen), and within one contact the mobilities are the diagonal of
A = J M⁻¹ Jᵀ along the slip and about the normal (exact for spheres, where the coupling terms
vanish); the velocity the step would have without friction is taken as the current one (exact
when no other force acts along the contact, as on a level plane).
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..base.args import integer, real, show
from .coefficients import Hertz
from .contacts import RECORD, inverse_mass_form, law_wrench, normal_forces
from .implicit import law_code, python_solver, python_twin

__all__ = ["LawContacts", "LawContact", "require_mujoco"]


def require_mujoco() -> Any:
    """The :mod:`mujoco` module, or ``ModuleNotFoundError`` with the one line that says how to get it."""
    try:
        import mujoco
    except ModuleNotFoundError:
        raise ModuleNotFoundError(
            'contensou_sym.mujoco needs MuJoCo: pip install "contensou-sym[mujoco]"') from None
    return mujoco


def _geom_ids(mj: Any, model: Any, geoms: Any) -> list[int]:
    """Geom ids of ``geoms`` (a name or id, or a sequence of them): distinct, at condim 1."""
    items = [geoms] if isinstance(geoms, (str, numbers.Integral)) else list(geoms) \
        if isinstance(geoms, Sequence) or isinstance(geoms, np.ndarray) else None
    if not items:
        raise ValueError(f"geoms must name one or more geoms of the model, got {show(geoms)}")
    ids = []
    for g in items:
        if isinstance(g, str):
            i = mj.mj_name2id(model, mj.mjtObj.mjOBJ_GEOM, g)
        elif isinstance(g, numbers.Integral) and not isinstance(g, bool) and 0 <= g < model.ngeom:
            i = int(g)
        else:
            i = -1
        if i < 0:
            raise ValueError(f"geoms must name geoms of the model, {show(g)} is not one")
        if i in ids:
            raise ValueError(f"geoms must be distinct, {show(g)} is given twice")
        if int(model.geom_condim[i]) != 1:
            raise ValueError(f"geoms must have condim 1 (MuJoCo computes the normal force only), "
                             f"geom {_name(mj, model, i)!r} has condim {int(model.geom_condim[i])}")
        ids.append(i)
    return ids


def _name(mj: Any, model: Any, geom: int) -> str:
    return mj.mj_id2name(model, mj.mjtObj.mjOBJ_GEOM, geom) or f"geom {geom}"


def _per_geom(mj: Any, model: Any, name: str, value: Any, ids: list[int], *, positive: bool):
    """(per-geom values, NaN where none; {(lo, hi) geom pair: value}) of ``eps`` or ``f``:
    a number, one number per driven geom (a sequence in the order of ``geoms``), or a mapping
    from driven geom names (every one) and pairs (name1, name2) of geom names to numbers."""
    kw = {"positive": True} if positive else {"nonnegative": True}
    per = np.full(model.ngeom, np.nan)
    pairs: dict[tuple[int, int], float] = {}
    if isinstance(value, Mapping):
        for key, v in value.items():
            if isinstance(key, tuple) and len(key) == 2:
                a, b = (mj.mj_name2id(model, mj.mjtObj.mjOBJ_GEOM, k) if isinstance(k, str) else -1 for k in key)
                if a < 0 or b < 0 or a == b or (a not in ids and b not in ids):
                    raise ValueError(f"{name}: the pair {show(key)} must join two geoms of the model, "
                                     "one of them in geoms")
                pairs[(min(a, b), max(a, b))] = real(f"{name}[{key!r}]", v, **kw)
            else:
                g = mj.mj_name2id(model, mj.mjtObj.mjOBJ_GEOM, key) if isinstance(key, str) else -1
                if g not in ids:
                    raise ValueError(f"{name}: {show(key)} is not one of geoms")
                per[g] = real(f"{name}[{key!r}]", v, **kw)
        missing = [_name(mj, model, g) for g in ids if math.isnan(per[g])]
        if missing:
            raise ValueError(f"{name} has no value for the geoms {missing}")
    elif isinstance(value, (Sequence, np.ndarray)) and not isinstance(value, str):
        vals = list(value)
        if len(vals) != len(ids):
            raise ValueError(f"{name} must have one value per geom ({len(ids)}), got {len(vals)}")
        for g, v in zip(ids, vals):
            per[g] = real(f"{name}[{_name(mj, model, g)!r}]", v, **kw)
    else:
        per[ids] = real(name, value, **kw)
    return per, pairs


_CURVED = ("mjGEOM_SPHERE", "mjGEOM_CAPSULE")


class LawContacts:
    """Drives every active contact that involves one of ``geoms`` with the law (module docstring).

    ``geoms``: geom names (or ids), each at ``condim="1"`` in the model; their contacts against
    planes, boxes, meshes and other geoms, driven or not, are driven.  ``eps``: the contact
    radius ε (m), a number, one per geom (sequence in the order of ``geoms``), a mapping from each
    geom's name and from geom pairs ``(name1, name2)`` to numbers (a pair's own value first, else
    the larger of its two geoms' values), or :class:`~.coefficients.Hertz` materials (ε from the
    Hertz radius of the pair at its normal force; driven geoms must be spheres or capsules, whose
    radius is the curvature; other geoms they touch count as flat unless spheres or capsules);
    ``f``: the friction coefficient, a number, one per geom or a mapping like ``eps``.  ``law``:
    "exact" (1.3)/(1.5), "pade" (1.4)/(1.6) (both compiled) or a law object with ``force(k)``,
    ``moment(k)`` (e.g. :func:`contensou_sym.numeric.law`, run as Python: slower).  ``substeps``
    > 1 splits the backward-Euler friction step into that many (the contacts' velocities only; the
    mean force over the step is applied): the law's own time-discretisation error shrinks like
    h/substeps while MuJoCo keeps its step h.

    A loop is ``for _ in range(n): lc.step()``; or call :meth:`apply` between ``mj_step1`` and
    ``mj_step2`` and :meth:`after_step` after it.  :attr:`qfrc` is the law's generalised force of
    the last step, :meth:`contacts` the driven contacts of the last step.
    """

    def __init__(self, model: Any, data: Any, geoms: Any, *, eps: Any, f: Any, law: Any = "exact",
                 substeps: int = 1):
        mj = require_mujoco()
        if not isinstance(model, mj.MjModel):
            raise ValueError(f"model must be a mujoco.MjModel, got {show(model)}")
        if not isinstance(data, mj.MjData) or data.qpos.shape[0] != model.nq or data.qvel.shape[0] != model.nv:
            raise ValueError("data must be the mujoco.MjData of model")
        if int(model.opt.integrator) == int(mj.mjtIntegrator.mjINT_RK4):
            raise ValueError("model: the integrator must not be RK4 (mj_step1/mj_step2 split only "
                             "Euler and the implicit integrators)")
        self._mj, self.m, self.d = mj, model, data
        self.geoms = _geom_ids(mj, model, geoms)
        code = law_code(law)
        self.law = law
        self.substeps = integer("substeps", substeps, minimum=1)
        ff, fpairs = _per_geom(mj, model, "f", f, self.geoms, positive=False)
        self.hertz = isinstance(eps, Hertz)
        ngeom = model.ngeom
        compliance, curvature = np.zeros(ngeom), np.zeros(ngeom)
        if self.hertz:
            ee, epairs = np.full(ngeom, np.nan), {}
            for g in range(ngeom):
                kind = mj.mjtGeom(int(model.geom_type[g])).name
                if g in self.geoms and kind not in _CURVED:
                    raise ValueError(f"eps: a Hertz radius needs driven spheres or capsules, geom "
                                     f"{_name(mj, model, g)!r} is a {kind[7:].lower()}")
                curvature[g] = 1.0 / model.geom_size[g, 0] if kind in _CURVED else 0.0
                compliance[g] = eps.compliance if g in self.geoms else eps.partner_compliance
        else:
            ee, epairs = _per_geom(mj, model, "eps", eps, self.geoms, positive=True)
        driven = np.zeros(ngeom, np.int8)
        driven[self.geoms] = 1
        keys = sorted(set(fpairs) | set(epairs))
        self._params = (driven, ee, ff,
                        np.array([lo * ngeom + hi for lo, hi in keys], np.int64),
                        np.array([epairs.get(k, np.nan) for k in keys]),
                        np.array([fpairs.get(k, np.nan) for k in keys]),
                        self.hertz, compliance, curvature)
        if not all(hasattr(model, a) for a in ("M_rownnz", "M_rowadr", "M_colind")):
            raise ValueError("model: LawContacts reads the reduced sparse inertia of MuJoCo's mjModel "
                             "(M_rownnz, M_rowadr, M_colind), which this MuJoCo does not have")
        self._model_arrays = tuple(np.ascontiguousarray(a) for a in (
            model.geom_bodyid, model.body_parentid, model.body_rootid, model.body_dofnum,
            model.body_dofadr, model.dof_parentid, model.M_rownnz, model.M_rowadr, model.M_colind))
        self._data_arrays = (data.qvel, data.cdof, data.subtree_com, data.qLD, data.qLDiagInv)
        self._qfrc_applied = data.qfrc_applied
        nv = model.nv
        self.qfrc = np.zeros(nv)
        self._saved = np.zeros(nv)
        self._jac, self._vec = np.zeros((nv, 6)), np.zeros((nv, 4))
        self._mark, self._dofs = np.zeros(nv, np.int8), np.zeros(max(nv, 1), np.int64)
        self._code = max(code, 0)
        self._kernel = law_wrench if code >= 0 else python_twin(law_wrench, implicit_solve=python_solver(law))
        self._cap = 0
        self._grow(max(16, data.ncon))
        self._m, self._nprev, self._applied = 0, 0, False
        mj.mj_forward(model, data)
        self._check_factor()
        self.after_step()

    def _check_factor(self) -> None:
        """xᵀ M⁻¹ x from the factor as :mod:`.contacts` reads it against ``mj_solveM`` (a
        MuJoCo that stored its factor otherwise would give wrong mobilities)."""
        m, d = self.m, self.d
        if not m.nv:
            return
        x = np.random.default_rng(0).uniform(-1.0, 1.0, m.nv)
        y = np.zeros((1, m.nv))
        self._mj.mj_solveM(m, d, y, x[None, :])
        expect = float(x @ y[0])
        got = inverse_mass_form(x.copy(), d.qLD, d.qLDiagInv, *self._model_arrays[6:])
        if not abs(got - expect) <= 1e-9 * abs(expect):
            raise RuntimeError("LawContacts: this MuJoCo's factor of the inertia (qLD) is not in the "
                               f"layout read here (x'M^-1 x = {got!r}, mj_solveM gives {expect!r})")

    def _grow(self, n: int) -> None:
        cap = max(n, 2 * self._cap)
        old = (self._prev_keys, self._prev_N, self._prev_z) if self._cap else None
        self._keys, self._rec = np.zeros(cap, np.int64), np.zeros((cap, len(RECORD)))
        self._index, self._work = np.zeros(cap, np.int64), np.zeros(cap, np.int64)
        self._prev_keys, self._prev_N, self._prev_z = np.zeros(cap, np.int64), np.zeros(cap), np.zeros(cap)
        if old is not None:
            for new, o in zip((self._prev_keys, self._prev_N, self._prev_z), old):
                new[:self._nprev] = o[:self._nprev]
        self._cap = cap

    def apply(self) -> None:
        """Add the law's generalised force for the coming step to ``qfrc_applied`` (backward
        Euler).  Call it between ``mj_step1`` and ``mj_step2``, and :meth:`after_step` after
        ``mj_step2`` (which takes the law's part off ``qfrc_applied`` again)."""
        d = self.d
        ncon = d.ncon
        if ncon > self._cap:
            self._grow(ncon)
        c = d.contact
        m = self._kernel(ncon, c.geom, c.pos, c.frame, c.efc_address, c.dim, *self._data_arrays,
                         *self._model_arrays, *self._params, self._prev_keys, self._prev_N,
                         self._prev_z, self._nprev, self.m.opt.timestep, self._code, self.substeps,
                         self.qfrc, self._qfrc_applied, self._saved, self._keys, self._index, self._rec,
                         self._jac, self._vec, self._mark, self._dofs)
        if m < 0:
            i = -1 - m
            g1, g2 = (int(x) for x in c.geom[i])
            raise ValueError(f"model: the contact of geoms {_name(self._mj, self.m, g1)!r} and "
                             f"{_name(self._mj, self.m, g2)!r} has condim {int(c.dim[i])} (a pair takes "
                             "the larger condim of its geoms, or the one of higher priority): MuJoCo's "
                             "friction would act besides the law; give the other geom condim=\"1\" too")
        self._m, self._applied = m, True

    def after_step(self) -> None:
        """After ``mj_step2``: restore the user's ``qfrc_applied`` and keep the normal force of
        each driven contact for the next step (the one-step lag)."""
        d = self.d
        if self._applied:
            self._qfrc_applied[:] = self._saved
        ncon = d.ncon
        if ncon > self._cap:
            self._grow(ncon)
        c = d.contact
        self._nprev = normal_forces(ncon, c.geom, c.efc_address, d.efc_force, self._params[0], self._rec,
                                    self._m if self._applied else -1, self._prev_keys, self._prev_N,
                                    self._prev_z, self._work, self._index)
        self._applied = False

    def step(self) -> None:
        """Advance the model one step with the law applied (``mj_step1``, :meth:`apply`,
        ``mj_step2``, :meth:`after_step`)."""
        mj = self._mj
        mj.mj_step1(self.m, self.d)
        self.apply()
        mj.mj_step2(self.m, self.d)
        self.after_step()

    def contacts(self) -> dict[str, np.ndarray]:
        """The driven contacts of the last :meth:`apply`: ``geom1``, ``geom2`` (MuJoCo's order;
        the frame's normal points from geom1 to geom2) and the columns of
        :data:`.contacts.RECORD` (the force and moment act on geom2's body at the contact point,
        their opposites on geom1's)."""
        rec = self._rec[:self._m]
        idx = rec[:, 0].astype(np.int64)
        geom = np.asarray(self.d.contact.geom)[idx] if self._m else np.zeros((0, 2), np.int64)
        out = {"geom1": geom[:, 0].copy(), "geom2": geom[:, 1].copy()}
        out.update({name: rec[:, i].copy() for i, name in enumerate(RECORD)})
        out["contact"] = idx
        return out


class LawContact(LawContacts):
    """One driven geom, in the earlier interface: ``LawContacts(model, data, [body_geom], eps=eps,
    f=f, law=law, substeps=substeps)``; :attr:`normal_force` is N of its first contact."""

    def __init__(self, model: Any, data: Any, body_geom: str, eps: float, f: float, law: Any = "exact",
                 substeps: int = 1):
        super().__init__(model, data, [body_geom], eps=eps, f=f, law=law, substeps=substeps)

    @property
    def normal_force(self) -> float:
        return float(self._prev_N[0]) if self._nprev else 0.0

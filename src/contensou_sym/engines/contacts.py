"""The law at many contacts of a MuJoCo model, over MuJoCo's own arrays (compiled by numba).

For each active contact i (``efc_address ≥ 0``) that involves a driven geom, with p the contact
point and n the frame's normal (from geom1 to geom2):

* **Relative motion.**  The Jacobian of body b at p is assembled from MuJoCo's ``cdof`` (the
  com-based motion axes, rotation then translation) along the dof chain of b: for each dof j of b
  and its ancestors, J_r[:, j] = cdof_j,rot and J_p[:, j] = cdof_j,lin + cdof_j,rot × (p − c),
  c the centre of mass of b's kinematic tree (``subtree_com`` of ``body_rootid``), as ``mj_jac``
  does.  J = J(b₂) − J(b₁) gives the slip of body 2's material point relative to body 1's,
  v_t = (1 − n nᵀ) J_p q̇, s = |v_t|, t = v_t/s, and the relative spin ω = nᵀ J_r q̇.
* **Mobilities.**  The rows r_t = tᵀ J_p and r_n = nᵀ J_r have a = r_t M⁻¹ r_tᵀ and
  b = r_n M⁻¹ r_nᵀ.  With MuJoCo's factor M = Lᵀ D L (``qLD``, ``qLDiagInv``, rows in the
  reduced sparse layout ``M_rownnz``/``M_rowadr``/``M_colind``: dof j's row holds j's
  ancestors), rᵀ M⁻¹ r = Σ_j y_j²/D_j with y = L⁻ᵀ r.  Solving Lᵀ y = r runs from the last dof
  down and only writes ancestors, so it stays on the union of the two chains: a few dofs per
  contact whatever the size of the model.
* **The law.**  P = h a N f, Q = h b N f ε and :func:`.implicit.implicit_solve` give the
  dimensionless F_eff, M_eff; the force −N f F_eff t and the moment −N f ε M_eff sign(ω) n act
  on body 2 at p and their opposites on body 1 at p (equal and opposite at one point: the pair's
  linear and angular momenta are unchanged by them).  As a generalised force that is
  (−N f F_eff) r_t + (−N f ε M_eff sign ω) r_n, what ``mj_applyFT`` on both bodies would give.

N is the previous step's normal force of the same contact (matched by the geom pair and the
contact's rank within the pair's run in the contact list, the key of :func:`contact_key`); ε and
f come from per-pair and per-geom tables or from the Hertz radius (:func:`pair_eps`).
"""

from __future__ import annotations

import math

import numpy as np

from ..numeric._kernels import jit
from .implicit import implicit_solve

__all__ = ["RECORD", "MAX_RANK", "law_wrench", "normal_forces", "driven_contacts", "contact_key",
           "inverse_mass_form"]

#: columns of a contact's record (``rec`` of :func:`law_wrench`): contact index, N, ε, f, slip s
#: and signed spin at the start, s⁺ and signed spin at the end, F_eff, M_eff, ln k⁺, the force on
#: geom2's body (world, 3) and the moment on it (world, 3; geom1's body gets the opposites), the
#: mobilities a along the slip and b about the normal
RECORD = ("contact", "N", "eps", "f", "slip", "spin", "slip_end", "spin_end", "F", "M", "z",
          "force_x", "force_y", "force_z", "torque_x", "torque_y", "torque_z", "mobility_slip",
          "mobility_spin")
_Z = RECORD.index("z")
#: contacts of one geom pair told apart by their rank in the pair's run (at most this many)
MAX_RANK = 64


@jit
def contact_key(g1, g2, rank, ngeom):
    """The key of a contact between geoms g1, g2 (in MuJoCo's order) of rank ``rank`` in its pair."""
    return (np.int64(g1) * ngeom + g2) * MAX_RANK + min(rank, MAX_RANK - 1)


@jit
def driven_contacts(ncon, cgeom, cefc, driven, keys, index):
    """The active contacts (``efc_address`` ≥ 0) between two geoms, one of them driven, in the
    order of the contact list (a flex's contacts, geom −1, are not driven): their
    :func:`contact_key` into ``keys``, their index into ``index``; returns their number."""
    ngeom = driven.shape[0]
    m = 0
    last, rank = np.int64(-1), 0
    for i in range(ncon):
        g1, g2 = cgeom[i, 0], cgeom[i, 1]
        pair = np.int64(g1) * ngeom + g2
        rank = rank + 1 if pair == last else 0
        last = pair
        if cefc[i] >= 0 and g1 >= 0 and g2 >= 0 and (driven[g1] or driven[g2]):
            keys[m] = contact_key(g1, g2, rank, ngeom)
            index[m] = i
            m += 1
    return m


@jit
def _lookup(keys, key):
    """Index of ``key`` in the sorted ``keys``, or −1."""
    j = np.searchsorted(keys, key)
    if j < keys.shape[0] and keys[j] == key:
        return j
    return -1


@jit
def _larger(a, b):
    """The larger of two values, NaN meaning "no value" (NaN if neither has one)."""
    if a != a:
        return b
    if b != b:
        return a
    return max(a, b)


@jit
def pair_eps(g1, g2, N, geom_eps, pair_index, pair_eps_, hertz, compliance, curvature):
    """ε of a contact: the Hertz radius (3 N (c₁ + c₂)/(4 (κ₁ + κ₂)))^(1/3) with c = (1 − ν²)/E
    and κ = 1/R of each geom (``hertz``), else the pair's own value, else the larger of the two
    geoms' values."""
    if hertz:
        kap = curvature[g1] + curvature[g2]
        if N <= 0.0 or kap <= 0.0:
            return 0.0
        return (3.0 * N * (compliance[g1] + compliance[g2]) / (4.0 * kap)) ** (1.0 / 3.0)
    if pair_index >= 0 and pair_eps_[pair_index] == pair_eps_[pair_index]:
        return pair_eps_[pair_index]
    return _larger(geom_eps[g1], geom_eps[g2])


@jit
def _add_chain(body, sign, p, cdof, subtree_com, body_parentid, body_rootid, body_dofnum,
               body_dofadr, dof_parentid, jac, mark, dofs, count):
    """Add sign × body's Jacobian at p into jac (rows: dofs; columns J_p, J_r); list new dofs."""
    root = body_rootid[body]
    while body > 0 and body_dofnum[body] == 0:
        body = body_parentid[body]
    if body <= 0:
        return count
    ox = p[0] - subtree_com[root, 0]
    oy = p[1] - subtree_com[root, 1]
    oz = p[2] - subtree_com[root, 2]
    j = body_dofadr[body] + body_dofnum[body] - 1
    while j >= 0:
        rx, ry, rz = cdof[j, 0], cdof[j, 1], cdof[j, 2]
        jac[j, 0] += sign * (cdof[j, 3] + ry * oz - rz * oy)
        jac[j, 1] += sign * (cdof[j, 4] + rz * ox - rx * oz)
        jac[j, 2] += sign * (cdof[j, 5] + rx * oy - ry * ox)
        jac[j, 3] += sign * rx
        jac[j, 4] += sign * ry
        jac[j, 5] += sign * rz
        if mark[j] == 0:
            mark[j] = 1
            dofs[count] = j
            count += 1
        j = dof_parentid[j]
    return count


@jit
def law_wrench(ncon, cgeom, cpos, cframe, cefc, cdim,
               qvel, cdof, subtree_com, qLD, qLDiagInv,
               geom_bodyid, body_parentid, body_rootid, body_dofnum, body_dofadr, dof_parentid,
               rownnz, rowadr, colind,
               driven, geom_eps, geom_f, pair_keys, pair_eps_, pair_f, hertz, compliance, curvature,
               prev_keys, prev_N, prev_z, nprev, h, code, substeps,
               qfrc, qfrc_applied, saved, keys, index, rec, jac, vec, mark, dofs):
    """The law's generalised force ``qfrc`` (nv) for the contacts of one step (module docstring),
    added to ``qfrc_applied`` after copying it to ``saved``.

    N and the warm start of ln k⁺ come from the first ``nprev`` entries of the previous step's
    sorted ``prev_keys``, ``prev_N``, ``prev_z`` (:func:`normal_forces`).  Writes one row of
    ``rec`` (columns :data:`RECORD`), ``keys`` and ``index`` per driven contact
    (:func:`driven_contacts`) and returns their number; returns −1 − i (and changes nothing
    else) if contact i involves a driven geom and has ``dim`` ≠ 1 (MuJoCo's own friction would
    act as well).  ``jac`` (nv × 6), ``vec`` (nv × 4), ``mark`` (nv) must be zero and are left zero.
    """
    ngeom = driven.shape[0]
    m = driven_contacts(ncon, cgeom, cefc, driven, keys, index)
    for a in range(m):
        if cdim[index[a]] != 1:
            return -1 - index[a]
    for j in range(qfrc.shape[0]):
        qfrc[j] = 0.0
    pk = prev_keys[:nprev]
    for row in range(m):
        i = index[row]
        g1, g2 = cgeom[i, 0], cgeom[i, 1]
        jp = _lookup(pk, keys[row])
        N = prev_N[jp] if jp >= 0 else 0.0
        zg = prev_z[jp] if jp >= 0 else math.nan
        jq = _lookup(pair_keys, np.int64(min(g1, g2)) * ngeom + max(g1, g2)) if pair_keys.shape[0] else -1
        f = pair_f[jq] if jq >= 0 and pair_f[jq] == pair_f[jq] else _larger(geom_f[g1], geom_f[g2])
        eps = pair_eps(g1, g2, N, geom_eps, jq, pair_eps_, hertz, compliance, curvature)
        r = rec[row]
        r[:] = 0.0
        r[0], r[1], r[2], r[3], r[_Z] = i, N, eps, f, zg
        nx, ny, nz = cframe[i, 0], cframe[i, 1], cframe[i, 2]
        p = cpos[i]
        count = _add_chain(geom_bodyid[g2], 1.0, p, cdof, subtree_com, body_parentid, body_rootid,
                           body_dofnum, body_dofadr, dof_parentid, jac, mark, dofs, 0)
        count = _add_chain(geom_bodyid[g1], -1.0, p, cdof, subtree_com, body_parentid, body_rootid,
                           body_dofnum, body_dofadr, dof_parentid, jac, mark, dofs, count)
        vx = vy = vz = wx = wy = wz = 0.0
        for a in range(count):
            j = dofs[a]
            q = qvel[j]
            vx += jac[j, 0] * q
            vy += jac[j, 1] * q
            vz += jac[j, 2] * q
            wx += jac[j, 3] * q
            wy += jac[j, 4] * q
            wz += jac[j, 5] * q
        vn = nx * vx + ny * vy + nz * vz
        tx, ty, tz = vx - vn * nx, vy - vn * ny, vz - vn * nz
        s = math.sqrt(tx * tx + ty * ty + tz * tz)
        spin = nx * wx + ny * wy + nz * wz
        w = abs(spin)
        r[4], r[5], r[6], r[7] = s, spin, s, spin
        if count > 0 and N > 0.0 and f > 0.0 and eps > 0.0 and (s > 0.0 or w > 0.0):
            if s > 0.0:
                tx, ty, tz = tx / s, ty / s, tz / s
            else:
                tx = ty = tz = 0.0
            for a in range(count):                 # rows r_t, r_n, and y = L⁻ᵀ r below
                j = dofs[a]
                vec[j, 0] = tx * jac[j, 0] + ty * jac[j, 1] + tz * jac[j, 2]
                vec[j, 1] = nx * jac[j, 3] + ny * jac[j, 4] + nz * jac[j, 5]
                vec[j, 2] = vec[j, 0]
                vec[j, 3] = vec[j, 1]
            for a in range(1, count):              # the chains' dofs in decreasing order
                j = dofs[a]
                b = a
                while b > 0 and dofs[b - 1] < j:
                    dofs[b] = dofs[b - 1]
                    b -= 1
                dofs[b] = j
            am = bm = 0.0
            for a in range(count):                 # Lᵀ y = r from the last dof down
                j = dofs[a]
                yt, yn = vec[j, 2], vec[j, 3]
                for adr in range(rowadr[j], rowadr[j] + rownnz[j]):
                    c = colind[adr]
                    if c != j:
                        vec[c, 2] -= qLD[adr] * yt
                        vec[c, 3] -= qLD[adr] * yn
                am += yt * yt * qLDiagInv[j]
                bm += yn * yn * qLDiagInv[j]
            r[17], r[18] = am, bm
            P, Q = h * am * N * f, h * bm * N * f * eps
            if not (s > 0.0 and P <= 0.0 or w > 0.0 and Q <= 0.0):
                Ps = (P if P > 0.0 else 1.0) / substeps
                Qs = (Q if Q > 0.0 else 1.0) / substeps
                sp, wp, Fe, Me, z = s, w, 0.0, 0.0, zg
                for _ in range(substeps):          # backward Euler on the contact's velocities
                    sp, wp, Fe, Me, z = implicit_solve(sp, wp, Ps, Qs, eps, code, z)
                if substeps > 1:                   # the mean force and moment over the step
                    Fe, Me = (s - sp) / (Ps * substeps), (w - wp) / (Qs * substeps)
                sgn = 1.0 if spin >= 0.0 else -1.0
                ft = -N * f * Fe
                tn = -N * f * eps * Me * sgn
                for a in range(count):
                    j = dofs[a]
                    qfrc[j] += ft * vec[j, 0] + tn * vec[j, 1]
                r[6], r[7], r[8], r[9], r[10] = sp, sgn * wp, Fe, Me, z
                r[11], r[12], r[13] = ft * tx, ft * ty, ft * tz
                r[14], r[15], r[16] = tn * nx, tn * ny, tn * nz
        for a in range(count):
            j = dofs[a]
            mark[j] = 0
            for c in range(6):
                jac[j, c] = 0.0
            for c in range(4):
                vec[j, c] = 0.0
    for j in range(qfrc.shape[0]):
        saved[j] = qfrc_applied[j]
        qfrc_applied[j] += qfrc[j]
    return m


@jit
def inverse_mass_form(x, qLD, qLDiagInv, rownnz, rowadr, colind):
    """xᵀ M⁻¹ x from MuJoCo's factor M = Lᵀ D L by the sweep of :func:`law_wrench` over every dof
    (``x`` is overwritten with L⁻ᵀ x): the check that the factor is in the layout read here."""
    out = 0.0
    for j in range(x.shape[0] - 1, -1, -1):
        y = x[j]
        for adr in range(rowadr[j], rowadr[j] + rownnz[j]):
            c = colind[adr]
            if c != j:
                x[c] -= qLD[adr] * y
        out += y * y * qLDiagInv[j]
    return out


@jit
def normal_forces(ncon, cgeom, cefc, efc_force, driven, rec, m_applied, keys, N, z, work, index):
    """The normal force of each driven contact after a step (condim 1: its row's ``efc_force``)
    into ``keys``, ``N``, ``z`` sorted by :func:`contact_key`, z the ln k⁺ of ``rec`` if
    :func:`law_wrench` wrote ``m_applied`` rows for these contacts (else NaN); returns their
    number.  ``work`` and ``index`` (int64) are work arrays of the same size."""
    m = driven_contacts(ncon, cgeom, cefc, driven, work, index)
    perm = np.argsort(work[:m])
    for a in range(m):
        keys[a] = work[perm[a]]
        N[a] = efc_force[cefc[index[perm[a]]]]
        z[a] = rec[perm[a], _Z] if m == m_applied else math.nan
    return m

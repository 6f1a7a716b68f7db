"""contensou_sym.mujoco.LawContacts: many contacts driven by the law (skipped without MuJoCo).

The kinematics, mobilities and generalised force of every contact against MuJoCo's own mj_jac,
mj_solveM and mj_applyFT on a branched model; contacts that come and go; a ball–ball collision
that conserves the pair's linear momentum to rounding; the Hertz radius at each contact's N; each
ball's stop times in a row of balls against the package's exact solution; the billiard scene;
bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

import contensou_sym.numeric as cn
from contensou_sym import mujoco as cm
from contensou_sym.numeric._sphere_generated import F_SLOPE_AT_ZERO    # 3π/8, generated

mujoco = pytest.importorskip("mujoco", reason="MuJoCo not installed (pip install 'contensou-sym[mujoco]')")

G = cm.G


def _model(xml: str):
    m = mujoco.MjModel.from_xml_string(xml)
    return m, mujoco.MjData(m)


# A free base with two legs (hinge–hinge, ball joint–hinge) standing on the floor; the second
# foot also touches a free ball resting on the floor.  Every geom at condim 1.
LEGS = """<mujoco><option timestep="0.002"/>
<default><geom condim="1" friction="0 0 0"/></default>
<worldbody>
  <geom name="floor" type="plane" size="0 0 1"/>
  <body name="base" pos="0 0 0.4999"><freejoint/>
    <geom type="box" size="0.1 0.1 0.05" mass="5" contype="0" conaffinity="0"/>
    <body name="thigh1" pos="0.1 0 0"><joint type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" contype="0" conaffinity="0"/>
      <body name="shin1" pos="0 0 -0.2"><joint type="hinge" axis="1 0 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.02" contype="0" conaffinity="0"/>
        <geom name="foot1" type="sphere" pos="0.01 0.02 -0.27" size="0.03"/>
      </body>
    </body>
    <body name="thigh2" pos="-0.1 0 0"><joint type="ball"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" contype="0" conaffinity="0"/>
      <body name="shin2" pos="0 0 -0.2"><joint type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.25" size="0.02" contype="0" conaffinity="0"/>
        <geom name="foot2" type="sphere" pos="0 0 -0.27" size="0.03"/>
      </body>
    </body>
  </body>
  <body name="ball" pos="-0.1 0.0773 0.0499"><freejoint/><geom name="ball" type="sphere" size="0.05"/></body>
</worldbody></mujoco>"""


def _legs(seed: int = 1):
    m, d = _model(LEGS)
    mujoco.mj_forward(m, d)
    d.qvel[:] = np.random.default_rng(seed).normal(0.0, 1.0, m.nv)
    d.qvel[6:12] *= 0.1        # the legs' joints slowly,
    d.qvel[2] = -1.0           # the base down: both feet pressed on the floor
    return m, d


def test_every_contact_against_mujocos_jacobian_factor_and_applyft():
    m, d = _legs()
    lc = cm.LawContacts(m, d, ["foot1", "foot2"], eps=0.004, f=0.5)
    mujoco.mj_step1(m, d)
    user = np.random.default_rng(2).normal(0.0, 1.0, m.nv)
    d.qfrc_applied[:] = user
    lc.apply()
    c = lc.contacts()
    names = {tuple(sorted(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, int(g)) for g in pair))
             for pair in zip(c["geom1"], c["geom2"])}
    assert names == {("floor", "foot1"), ("floor", "foot2"), ("ball", "foot2")}
    assert np.all(c["N"] > 0) and np.all(c["F"] > 0) and np.all(c["M"] > 0)
    expect = np.zeros(m.nv)
    for row in range(len(c["N"])):
        i = int(c["contact"][row])
        con = d.contact[i]
        p, n = np.array(con.pos), np.array(con.frame[:3])
        b1, b2 = (int(m.geom_bodyid[g]) for g in con.geom)
        jac = []
        for b in (b1, b2):
            jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
            mujoco.mj_jac(m, d, jp, jr, p, b)
            jac.append((jp, jr))
        jp, jr = jac[1][0] - jac[0][0], jac[1][1] - jac[0][1]
        v = jp @ d.qvel
        vt = v - n * (n @ v)
        s, spin = np.linalg.norm(vt), n @ (jr @ d.qvel)
        assert c["slip"][row] == pytest.approx(s, rel=1e-12)
        assert c["spin"][row] == pytest.approx(spin, rel=1e-12)
        rows = np.stack([(vt / s) @ jp, n @ jr])
        x = np.zeros_like(rows)
        mujoco.mj_solveM(m, d, x, rows)
        assert c["mobility_slip"][row] == pytest.approx(rows[0] @ x[0], rel=1e-12)
        assert c["mobility_spin"][row] == pytest.approx(rows[1] @ x[1], rel=1e-12)
        force = np.array([c["force_x"][row], c["force_y"][row], c["force_z"][row]])
        torque = np.array([c["torque_x"][row], c["torque_y"][row], c["torque_z"][row]])
        assert force @ vt < 0 and torque @ n * spin < 0               # against the slip and the spin
        for b, sign in ((b2, 1.0), (b1, -1.0)):                        # equal and opposite at p
            if b:
                mujoco.mj_applyFT(m, d, sign * force, sign * torque, p, b, expect)
    np.testing.assert_allclose(lc.qfrc, expect, rtol=1e-12, atol=1e-12 * np.abs(expect).max())
    np.testing.assert_array_equal(d.qfrc_applied, user + lc.qfrc)      # the user's force kept
    mujoco.mj_step2(m, d)
    lc.after_step()
    np.testing.assert_array_equal(d.qfrc_applied, user)


def test_the_wrench_is_the_laws_at_the_end_of_step_velocities():
    m, d = _legs(3)
    lc = cm.LawContacts(m, d, ["foot1", "foot2"], eps=0.004, f=0.5)
    lc.step()
    c = lc.contacts()
    pressed = np.nonzero(c["N"] > 0)[0]
    assert len(pressed) >= 2
    for row in pressed:
        k = c["slip_end"][row] / (c["eps"][row] * abs(c["spin_end"][row]))
        F, M = cn.friction(k)
        assert c["F"][row] == pytest.approx(float(F), rel=1e-11)      # k⁺ found to 1e-12
        assert c["M"][row] == pytest.approx(float(M), rel=1e-11)
        h, N, f, e = m.opt.timestep, c["N"][row], c["f"][row], c["eps"][row]
        assert c["slip_end"][row] == pytest.approx(c["slip"][row] - h * c["mobility_slip"][row] * N * f * F,
                                                   rel=1e-12)
        assert abs(c["spin_end"][row]) == pytest.approx(
            abs(c["spin"][row]) - h * c["mobility_spin"][row] * N * f * e * M, rel=1e-12)


TABLE = """<mujoco><option timestep="0.001"/>
<default><geom condim="1" friction="0 0 0"/></default>
<worldbody>
  <geom name="floor" type="plane" size="0 0 1"/>
  <geom name="table" type="box" pos="0 0 0.05" size="0.2 0.2 0.05"/>
  <body name="A" pos="-0.1 0 0.12"><freejoint/><geom name="A" type="sphere" size="0.02" density="7800"/></body>
  <body name="B" pos="0.05 0 0.12"><freejoint/><geom name="B" type="sphere" size="0.02" density="7800"/></body>
</worldbody></mujoco>"""


def test_contacts_come_and_go():
    """Ball A slides and spins into ball B on a table; both roll off its edge onto the floor."""
    m, d = _model(TABLE)
    for _ in range(200):
        mujoco.mj_step(m, d)
    d.qvel[:] = 0.0
    d.qvel[0], d.qvel[5] = 1.5, 50.0
    lc = cm.LawContacts(m, d, ["A", "B"], eps=0.001, f=0.3)
    name = {g: mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)}
    wrench = np.zeros(6)

    def forces():
        out = {}
        for i in range(d.ncon):
            mujoco.mj_contactForce(m, d, i, wrench)
            out[frozenset(name[int(g)] for g in d.contact.geom[i])] = wrench[0]
        return out

    runs, last, flying, pressed = [], forces(), 0, set()     # N of the mj_forward of LawContacts
    for _ in range(800):
        mujoco.mj_step1(m, d)
        lc.apply()
        c = lc.contacts()
        pairs = {frozenset((name[a], name[b])): N for a, b, N in zip(c["geom1"], c["geom2"], c["N"])}
        for pair, N in pairs.items():           # N: MuJoCo's normal force of that contact a step ago
            assert N == last.get(pair, 0.0)
            pressed |= {pair} if N > 0 else set()
        if not pairs:
            flying += 1
            assert not lc.qfrc.any()
        if not runs or set(pairs) != runs[-1]:
            runs.append(frozenset(pairs))
        mujoco.mj_step2(m, d)
        lc.after_step()
        last = forces()
    fs = frozenset
    AB, At, Bt, Af, Bf = (fs(p) for p in (("A", "B"), ("A", "table"), ("B", "table"), ("A", "floor"),
                                            ("B", "floor")))
    assert runs[0] == {At, Bt}
    assert {At, Bt, AB} in runs and runs.index({At, Bt, AB}) < runs.index({At, Bt}, 1)   # they touch, then part
    assert flying > 0 and runs[-1] == {Af, Bf} and pressed == {AB, At, Bt, Af, Bf}
    # B was driven off at an angle by A's spin (the law's ball–ball friction), A the other way
    assert d.xpos[m.body("B").id, 1] > 0.01 and d.xpos[m.body("A").id, 1] < -0.01


def test_ball_ball_contact_conserves_the_pairs_linear_momentum():
    """Two balls of different size and density collide in zero gravity, sliding and spinning
    against each other: the law's force and MuJoCo's normal force are equal and opposite."""
    m, d = _model("""<mujoco><option timestep="0.0005" gravity="0 0 0"/>
        <default><geom condim="1" friction="0 0 0" solref="0.005 1"/></default><worldbody>
        <body name="a" pos="0 0 0"><freejoint/><geom name="a" type="sphere" size="0.03" density="2000"/></body>
        <body name="b" pos="0.079 0.02 0.01"><freejoint/><geom name="b" type="sphere" size="0.05" density="7800"/></body>
        </worldbody></mujoco>""")
    d.qvel[:] = [1.0, 0.3, -0.2, 5.0, -40.0, 80.0, -0.5, 0.1, 0.2, -30.0, 10.0, 20.0]
    lc = cm.LawContacts(m, d, ["a"], eps=0.002, f=0.4)
    masses = m.body_mass[[m.body("a").id, m.body("b").id]]

    def momentum():
        return masses[0] * d.qvel[0:3] + masses[1] * d.qvel[6:9]

    p0, scale = momentum(), masses[0] * np.linalg.norm(d.qvel[0:3]) + masses[1] * np.linalg.norm(d.qvel[6:9])
    w0 = d.qvel[[3, 4, 5, 9, 10, 11]].copy()
    touching, worst = 0, 0.0
    for _ in range(400):
        lc.step()
        c = lc.contacts()
        if len(c["N"]) and c["F"][0] > 0:
            touching += 1
        worst = max(worst, np.abs(momentum() - p0).max() / scale)
    assert touching >= 5                                   # the law acted over several steps
    assert not np.allclose(d.qvel[[3, 4, 5, 9, 10, 11]], w0, rtol=1e-3)   # and changed the spins
    assert worst <= 400 * 2.0**-52                         # to rounding


def test_hertz_radius_at_each_contacts_normal_force():
    E, nu, R = 210e9, 0.3, 0.02
    m, d = _model(f"""<mujoco><default><geom condim="1" friction="0 0 0"/></default><worldbody>
        <geom name="floor" type="plane" size="0 0 1"/>
        <body pos="0 0 {R}"><freejoint/><geom name="a" type="sphere" size="{R}" density="7800"/></body>
        <body pos="0 0 {3 * R}"><freejoint/><geom name="b" type="sphere" size="{R}" density="7800"/></body>
        </worldbody></mujoco>""")
    for _ in range(300):
        mujoco.mj_step(m, d)
    d.qvel[5], d.qvel[11] = 10.0, -10.0
    lc = cm.LawContacts(m, d, ["a", "b"], eps=cm.Hertz(E, nu), f=0.3)
    lc.step()
    c = lc.contacts()
    assert len(c["N"]) == 2
    for row in range(2):
        ball_ball = {int(c["geom1"][row]), int(c["geom2"][row])} == {1, 2}
        N = c["N"][row]
        expect = cm.hertz_radius(R / 2 if ball_ball else R, N, E, nu)     # 1/R* = 1/R + 1/R
        assert c["eps"][row] == pytest.approx(expect, rel=1e-14)
        assert N == pytest.approx((1 if ball_ball else 2) * m.body_mass[1] * G, rel=1e-3)


BALLS = (cm.Ball(0.02, 0.002, 0.3, 50.0, 0.2), cm.Ball(0.015, 0.0015, 0.5, 80.0, 0.1),
         cm.Ball(0.03, 0.003, 0.2, 40.0, 0.3))


def test_each_ball_stops_as_the_packages_exact_solution():
    """Spin stop within 0.1 % of the package's exact solution at h = 2 ms; slip stop later, by
    at most the first-order error of backward Euler on the slip's exponential decay at its end,
    λh/2 (λh/ln(1 + λh) ≤ 1 + λh/2), λ = (7/2) g f F'(0)/(ε ω_s) with ω_s the package's spin at
    the slip stop (MuJoCo's tightened contact, whose lever-arm error is below 0.1 %)."""
    rows = cm.balls_scene(BALLS, "exact", solver="tight")
    for ball, r in zip(BALLS, rows):
        pk = cm.package_solution(ball.R, ball.eps, ball.f, ball.spin, ball.slip)
        assert r.spin_stop_time == pytest.approx(pk.spin_stop_time, rel=1e-3)
        c = 3 * math.pi * ball.f * G / 2                                   # dτ/dt
        u = cn.trajectory(ball.eps / ball.R, ball.R * ball.spin, ball.slip, np.array([pk.slip_stop_time * c]))[0]
        lam = 3.5 * G * ball.f * F_SLOPE_AT_ZERO / (ball.eps * float(u[0]) / ball.R)
        assert 0 < r.slip_stop_time / pk.slip_stop_time - 1 <= lam * 0.002 / 2
        assert r.final_velocity == pytest.approx(pk.final_velocity, rel=1e-3)
    assert len({r.steps for r in rows}) == 1


def test_billiard_scene_file():
    xml = cm.scene("billiard")
    m, d = _model(xml)
    names = cm.ball_names(xml)
    assert len(names) == 16 and names[0] == "cue"
    assert set(m.geom_condim) == {1}
    p = cm.billiard_parameters(xml)
    assert set(p) == {"eps_cloth", "f_cloth", "eps_ball", "f_ball"}
    mujoco.mj_resetDataKeyframe(m, d, m.key("break").id)
    mujoco.mj_forward(m, d)
    centres = np.array([d.xpos[m.geom_bodyid[m.geom(nm).id]] for nm in names])
    R = m.geom_size[m.geom("cue").id, 0]
    gaps = np.linalg.norm(centres[:, None] - centres[None], axis=2)[np.triu_indices(16, 1)] - 2 * R
    assert gaps.min() > 0 and np.sort(gaps)[29] < 2e-4      # the rack: 30 neighbour pairs 0.1 mm apart
    native = _model(cm.native_variant(xml))[0]
    assert set(native.geom_condim) == {4}
    ball, cloth = native.geom("cue").id, native.geom("cloth").id
    assert native.geom_friction[ball, 0] == p["f_ball"] and native.geom_friction[cloth, 0] == p["f_cloth"]
    assert native.geom_friction[cloth, 1] == pytest.approx(cm.torsional_coefficient(p["eps_cloth"], p["f_cloth"]),
                                                           rel=1e-15)


def test_billiard_break_starts():
    run = cm.billiard_break("exact", t_end=0.3)
    cue = run.xy[:, 0]
    assert cue[-1, 0] > cue[0, 0] + 0.5                    # the cue ball travelled to the rack
    moved = np.linalg.norm(run.xy[-1] - run.xy[0], axis=1)
    assert (moved[1:] > 1e-3).sum() >= 3                   # and broke it
    assert abs(run.spin[0, 0]) == pytest.approx(60.0)
    hit = run.first_impact()
    f_ball = cm.billiard_parameters()["f_ball"]
    assert 0 < hit["throw"] <= f_ball                       # Coulomb: |J_t| ≤ f J_n
    assert abs(hit["spin_after"]) < abs(hit["spin_before"])
    assert cm.billiard_break("exact", t_end=0.2).first_impact() is None


def test_cli_scene(tmp_path, capsys):
    from contensou_sym import cli

    out = tmp_path / "break.png"
    assert cli.main(["mujoco", "--scene", "billiard", "--t-end", "0.2", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "cue" in text and "native condim 4, elliptic" in text
    assert out.stat().st_size > 0


# ------------------------------------------------------------------ bad input ------------------

def _plane_ball(condim_plane: int = 1, integrator: str = "Euler"):
    return _model(f"""<mujoco><option integrator="{integrator}"/><worldbody>
        <geom name="floor" type="plane" size="0 0 1" condim="{condim_plane}" friction="0 0 0"/>
        <geom name="box" type="box" pos="1 0 0.1" size="0.1 0.1 0.1" condim="1"/>
        <body pos="0 0 0.02"><freejoint/><geom name="ball" type="sphere" size="0.02" condim="1"/></body>
        <body pos="2 0 0.02"><freejoint/><geom name="ball3" type="sphere" size="0.02" condim="3"/></body>
        </worldbody></mujoco>""")


@pytest.mark.parametrize("kw, name", [
    ({"geoms": "nothing"}, "geoms"), ({"geoms": []}, "geoms"), ({"geoms": ["ball", "ball"]}, "geoms"),
    ({"geoms": ["ball3"]}, "geoms"), ({"geoms": [99]}, "geoms"), ({"geoms": 1.5}, "geoms"),
    ({"eps": -1.0}, "eps"), ({"eps": float("nan")}, "eps"), ({"eps": [1e-3, 2e-3]}, "eps"),
    ({"eps": {"floor": 1e-3}}, "eps"), ({"eps": {("ball", "nothing"): 1e-3}}, "eps"),
    ({"eps": {("floor", "box"): 1e-3, "ball": 1e-3}}, "eps"), ({"eps": cm.Hertz(1e9, 0.3), "geoms": ["box"]}, "eps"),
    ({"f": -0.1}, "f"), ({"f": "high"}, "f"), ({"law": "coulomb"}, "law"), ({"law": 3}, "law"),
    ({"substeps": 0}, "substeps"), ({"substeps": 1.5}, "substeps"),
])
def test_law_contacts_rejects_bad_input(kw, name):
    m, d = _plane_ball()
    args = {"geoms": ["ball"], "eps": 1e-3, "f": 0.3, **kw}
    geoms = args.pop("geoms")
    with pytest.raises(ValueError, match=name):
        cm.LawContacts(m, d, geoms, **args)


def test_law_contacts_rejects_a_model_it_cannot_drive():
    m, d = _plane_ball(integrator="RK4")
    with pytest.raises(ValueError, match="model"):
        cm.LawContacts(m, d, ["ball"], eps=1e-3, f=0.3)
    m, d = _plane_ball()
    with pytest.raises(ValueError, match="data"):
        cm.LawContacts(m, mujoco.MjData(mujoco.MjModel.from_xml_string("<mujoco/>")), ["ball"], eps=1e-3, f=0.3)
    with pytest.raises(ValueError, match="model"):
        cm.LawContacts("model", d, ["ball"], eps=1e-3, f=0.3)
    m, d = _plane_ball(condim_plane=3)                    # the pair takes condim 3: MuJoCo's friction too
    lc = cm.LawContacts(m, d, ["ball"], eps=1e-3, f=0.3)
    with pytest.raises(ValueError, match=r"model: the contact of geoms 'floor' and 'ball' has condim 3"):
        for _ in range(5):        # (the ball sinks into the floor: the contact becomes active)
            lc.step()


def test_a_factor_in_another_layout_is_refused(monkeypatch):
    from contensou_sym.engines import driver

    m, d = _legs()
    monkeypatch.setattr(driver, "inverse_mass_form", lambda x, *a: 2.0 * float(x @ x))
    with pytest.raises(RuntimeError, match="qLD"):
        cm.LawContacts(m, d, ["foot1"], eps=0.004, f=0.5)

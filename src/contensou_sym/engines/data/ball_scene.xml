<!-- A homogeneous ball on a level plane (the scene of Zhuravlev 1999, section 2).
     contensou_sym.mujoco.ball_scene sets the radius, the density, the contact dimension and
     friction, the cone and the solver parameters on this template before compiling it. -->
<mujoco model="contensou_ball">
  <option timestep="0.002" gravity="0 0 -9.81" cone="elliptic" impratio="1"/>
  <worldbody>
    <geom name="plane" type="plane" size="0 0 1" condim="1" friction="0 0 0"/>
    <body name="ball" pos="0 0 0.02">
      <freejoint name="ball"/>
      <geom name="ball" type="sphere" size="0.02" density="7800" condim="1" friction="0 0 0"/>
    </body>
  </worldbody>
</mujoco>

<!-- A break at pool: fifteen balls racked in a triangle on the foot spot, the cue ball struck
     from the head spot towards the apex ball with side spin (keyframe "break").  Nine-foot table
     (2.54 m x 1.27 m playing surface), balls 57.15 mm across and 170 g, cushions as boxes.

     Every geom is at condim="1": MuJoCo computes the normal forces only, and the friction is the
     Contensou-Zhuravlev law, driven by contensou_sym.mujoco.LawContacts with the parameters of the
     <custom> block (contensou_sym.mujoco.billiard_parameters reads them; the command
     "contensou-sym mujoco" with the option "scene billiard" runs the break with the law and with
     MuJoCo's own condim-4 cones side by side).  The contacts are stiff and lightly damped (solref -4e6 -80: a ball-ball restitution
     near 0.93 at 5 m/s), hence the 0.5 ms step. -->
<mujoco model="contensou_billiard">
  <option timestep="0.0005" gravity="0 0 -9.81" cone="elliptic" impratio="1"/>
  <custom>
    <!-- ball on cloth (and on a cushion): contact radius (m) and friction coefficient -->
    <numeric name="contensou_eps_cloth" data="0.004"/>
    <numeric name="contensou_f_cloth" data="0.2"/>
    <!-- ball on ball -->
    <numeric name="contensou_eps_ball" data="0.0005"/>
    <numeric name="contensou_f_ball" data="0.05"/>
  </custom>
  <default>
    <geom condim="1" friction="0 0 0" solref="-4e6 -80"/>
    <default class="ball">
      <geom type="sphere" size="0.028575" mass="0.17"/>
    </default>
    <default class="cushion">
      <geom type="box" rgba="0.1 0.35 0.15 1"/>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="cloth" type="plane" size="1.27 0.635 0.01" rgba="0.1 0.45 0.2 1"/>
    <geom name="cushion_head" class="cushion" pos="-1.32 0 0.05" size="0.05 0.735 0.05"/>
    <geom name="cushion_foot" class="cushion" pos="1.32 0 0.05" size="0.05 0.735 0.05"/>
    <geom name="cushion_left" class="cushion" pos="0 0.685 0.05" size="1.27 0.05 0.05"/>
    <geom name="cushion_right" class="cushion" pos="0 -0.685 0.05" size="1.27 0.05 0.05"/>
    <body name="cue" pos="-0.635 0.0 0.028575">
      <freejoint name="cue"/>
      <geom name="cue" class="ball" rgba="1 1 1 1"/>
    </body>
    <body name="ball1" pos="0.635 0.0 0.028575">
      <freejoint name="ball1"/>
      <geom name="ball1" class="ball"/>
    </body>
    <body name="ball9" pos="0.6845799543666591 -0.028625 0.028575">
      <freejoint name="ball9"/>
      <geom name="ball9" class="ball"/>
    </body>
    <body name="ball2" pos="0.6845799543666591 0.028625 0.028575">
      <freejoint name="ball2"/>
      <geom name="ball2" class="ball"/>
    </body>
    <body name="ball10" pos="0.7341599087333183 -0.05725 0.028575">
      <freejoint name="ball10"/>
      <geom name="ball10" class="ball"/>
    </body>
    <body name="ball8" pos="0.7341599087333183 0.0 0.028575">
      <freejoint name="ball8"/>
      <geom name="ball8" class="ball"/>
    </body>
    <body name="ball3" pos="0.7341599087333183 0.05725 0.028575">
      <freejoint name="ball3"/>
      <geom name="ball3" class="ball"/>
    </body>
    <body name="ball11" pos="0.7837398630999773 -0.085875 0.028575">
      <freejoint name="ball11"/>
      <geom name="ball11" class="ball"/>
    </body>
    <body name="ball7" pos="0.7837398630999773 -0.028625 0.028575">
      <freejoint name="ball7"/>
      <geom name="ball7" class="ball"/>
    </body>
    <body name="ball14" pos="0.7837398630999773 0.028625 0.028575">
      <freejoint name="ball14"/>
      <geom name="ball14" class="ball"/>
    </body>
    <body name="ball4" pos="0.7837398630999773 0.085875 0.028575">
      <freejoint name="ball4"/>
      <geom name="ball4" class="ball"/>
    </body>
    <body name="ball5" pos="0.8333198174666364 -0.1145 0.028575">
      <freejoint name="ball5"/>
      <geom name="ball5" class="ball"/>
    </body>
    <body name="ball13" pos="0.8333198174666364 -0.05725 0.028575">
      <freejoint name="ball13"/>
      <geom name="ball13" class="ball"/>
    </body>
    <body name="ball15" pos="0.8333198174666364 0.0 0.028575">
      <freejoint name="ball15"/>
      <geom name="ball15" class="ball"/>
    </body>
    <body name="ball6" pos="0.8333198174666364 0.05725 0.028575">
      <freejoint name="ball6"/>
      <geom name="ball6" class="ball"/>
    </body>
    <body name="ball12" pos="0.8333198174666364 0.1145 0.028575">
      <freejoint name="ball12"/>
      <geom name="ball12" class="ball"/>
    </body>
  </worldbody>
  <keyframe>
    <!-- the cue ball sliding at 5 m/s towards the apex ball, without rolling, with side spin
         -60 rad/s about the vertical (struck right of centre) -->
    <key name="break"
         qpos="-0.635 0 0.028575 1 0 0 0 0.635 0 0.028575 1 0 0 0 0.6845799543666591 -0.028625 0.028575 1 0 0 0 0.6845799543666591 0.028625 0.028575 1 0 0 0 0.7341599087333183 -0.05725 0.028575 1 0 0 0 0.7341599087333183 0 0.028575 1 0 0 0 0.7341599087333183 0.05725 0.028575 1 0 0 0 0.7837398630999773 -0.085875 0.028575 1 0 0 0 0.7837398630999773 -0.028625 0.028575 1 0 0 0 0.7837398630999773 0.028625 0.028575 1 0 0 0 0.7837398630999773 0.085875 0.028575 1 0 0 0 0.8333198174666364 -0.1145 0.028575 1 0 0 0 0.8333198174666364 -0.05725 0.028575 1 0 0 0 0.8333198174666364 0 0.028575 1 0 0 0 0.8333198174666364 0.05725 0.028575 1 0 0 0 0.8333198174666364 0.1145 0.028575 1 0 0 0"
         qvel="5.0 0 0 0 0 -60.0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>

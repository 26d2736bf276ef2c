<!-- Two-link roll benchmark of thesis §5 (Fig 5.2, Table 5.1; thesis §5.3):
     support ankle roll O1 (joint theta1) and support waist roll O2 (theta2),
     both about +x, fixed base. Link 1 points up (+z) at qpos = 0, i.e. the
     model's angles are convention V of docs/ERRATA.md E5; convention H is
     theta1_H = theta1_V + 90 deg (the test maps it).
     Table 5.1: m1 1.32 kg, l1 0.92 m, lc1 0.46 m, I1 0.2793 kg m^2;
     m2 4.08 kg, l2 0.68 m, lc2 0.12 m (docs/ERRATA.md E6), I2 0.0587 kg m^2;
     g 9.81. I1, I2 are read as inertias about each link's COM, as the text
     says (roll2link::kTable51Reading; E6). The other two principal
     inertias only keep the tensors valid: the motion is a pure rotation
     about x. O1 sits h_a = 0.10 m above the ground (z = 0). No damping, no
     armature: eq 5.17 has neither. Used by tests/compare_roll2link_test.cc. -->
<mujoco model="roll2link">
  <compiler angle="radian" inertiafromgeom="false" autolimits="false"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <geom name="ground" type="plane" size="1 1 0.1" rgba="0.8 0.8 0.8 1"/>
    <body name="link1" pos="0 0 0.10">
      <joint name="theta1" type="hinge" axis="1 0 0"/>
      <inertial pos="0 0 0.46" mass="1.32" diaginertia="0.2793 0.15 0.15"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.92" size="0.02" contype="0" conaffinity="0"/>
      <body name="link2" pos="0 0 0.92">
        <joint name="theta2" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 0.12" mass="4.08" diaginertia="0.0587 0.03 0.03"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.68" size="0.03" contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="theta1" joint="theta1" gear="1"/>
    <motor name="theta2" joint="theta2" gear="1"/>
  </actuator>
</mujoco>

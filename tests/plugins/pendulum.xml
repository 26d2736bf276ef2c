<!-- A one-joint rig for the runner's plugin tests: a motor-driven pendulum.
     No feet, no linkage: the runner must still log and summarise. -->
<mujoco model="pendulum">
  <option timestep="0.001"/>
  <worldbody>
    <body name="pelvis" pos="0 0 1">
      <joint name="swing" type="hinge" axis="0 1 0" damping="0.1"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.03" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="swing" joint="swing" gear="1"/>
  </actuator>
  <keyframe>
    <key name="tilted" qpos="0.3"/>
  </keyframe>
</mujoco>

<!-- The test pendulum with a ctrlrange: the runner clamps controls of inf or
     beyond mjMAXVAL to it. -->
<mujoco model="pendulum_limited">
  <option timestep="0.001"/>
  <worldbody>
    <body name="pelvis" pos="0 0 1">
      <joint name="swing" type="hinge" axis="0 1 0" damping="0.1"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.5" size="0.03" mass="1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="swing" joint="swing" gear="1" ctrllimited="true" ctrlrange="-5 5"/>
  </actuator>
  <keyframe>
    <key name="tilted" qpos="0.3"/>
  </keyframe>
</mujoco>

<!-- A differential-drive robot for the studies' MuJoCo plant (studies/mujoco/plant.hpp): a 10 kg
     box chassis, two driven wheels of radius 0.1 m on a 0.5 m track (hinge joints, 1 kg each,
     torque-limited motors), a low-friction ball caster at the back (priority 1: its friction, not the floor's, sets the contact's), a floor with ordinary
     friction. Forward is the chassis' +x, the wheels' axle its y; 1 ms steps. -->
<mujoco model="unicycle_control_diff_drive">
  <compiler angle="degree"/>
  <option timestep="0.001" integrator="implicit"/>
  <default>
    <geom friction="1 0.005 0.0001" condim="3"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 1"/>
    <body name="chassis" pos="0 0 0.1">
      <freejoint name="base"/>
      <geom name="body" type="box" size="0.3 0.2 0.05" pos="-0.1 0 0.05" mass="10"/>
      <geom name="caster" type="sphere" size="0.05" pos="-0.25 0 -0.05" mass="0.2"
            friction="0.02 0.001 0.0001" priority="1"/>
      <body name="left_wheel" pos="0 0.25 0">
        <joint name="left" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="left_tyre" type="cylinder" size="0.1 0.02" euler="90 0 0" mass="1"/>
      </body>
      <body name="right_wheel" pos="0 -0.25 0">
        <joint name="right" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="right_tyre" type="cylinder" size="0.1 0.02" euler="90 0 0" mass="1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_motor" joint="left" gear="1" ctrllimited="true" ctrlrange="-1.5 1.5"/>
    <motor name="right_motor" joint="right" gear="1" ctrllimited="true" ctrlrange="-1.5 1.5"/>
  </actuator>
</mujoco>

<?xml version="1.0"?>
<!--
  Qball-X4: take off with the on-board stabiliser (systems/QballX4-stabiliser.xml),
  hover at 1 m, and lose 25 % of rotor 4's effectiveness at t = 10 s (book ch. 5,
  the fault of section 4.6). Runs with the plain JSBSim program from the
  repository root (the command is in the description below, since an XML
  comment cannot hold a double dash) and writes QballX4_hover_fault.csv
  (50 Hz) in the JSBSim output path (the root unless outputpath is given).
-->
<runscript name="Qball-X4 hover with a rotor 4 fault">
  <description>Take-off, 1 m hover, 25 % loss of rotor 4 at t = 10 s.
    Run: .venv/bin/jsbsim --root=. --script=scripts/QballX4_hover_fault.xml --simulation-rate=400</description>
  <use aircraft="QballX4" initialize="QballX4-ground"/>

  <run start="0.0" end="20.0" dt="0.0025">
    <event name="engage the stabiliser">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="ap/qballx4/altitude-setpoint-m" value="1.0"/>
      <set name="ap/qballx4/psi-setpoint-rad" value="0.0"/>
      <set name="ap/qballx4/engage" value="1"/>
    </event>
    <event name="rotor 4 loses 25 % of its effectiveness">
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="failures/rotor[4]/effectiveness" value="0.75"/>
      <notify>
        <property caption="height (ft)">position/h-agl-ft</property>
        <property caption="roll (rad)">attitude/phi-rad</property>
      </notify>
    </event>
    <event name="end">
      <condition> simulation/sim-time-sec ge 19.99 </condition>
      <notify>
        <property caption="height (ft)">position/h-agl-ft</property>
        <property caption="roll (rad)">attitude/phi-rad</property>
        <property caption="yaw rate (rad/s)">velocities/r-rad_sec</property>
        <property caption="thrust 4 (N)">propulsion/rotor[4]/thrust-N</property>
      </notify>
    </event>
  </run>

  <output name="QballX4_hover_fault.csv" type="CSV" rate="50">
    <property caption="h-agl-ft">position/h-agl-ft</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>attitude/psi-rad</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/q-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>position/lat-geod-deg</property>
    <property>position/long-gc-deg</property>
    <property>fcs/rotor[1]/pwm</property>
    <property>fcs/rotor[2]/pwm</property>
    <property>fcs/rotor[3]/pwm</property>
    <property>fcs/rotor[4]/pwm</property>
    <property>propulsion/rotor[1]/thrust-N</property>
    <property>propulsion/rotor[2]/thrust-N</property>
    <property>propulsion/rotor[3]/thrust-N</property>
    <property>propulsion/rotor[4]/thrust-N</property>
    <property>failures/rotor[4]/effectiveness</property>
  </output>
</runscript>

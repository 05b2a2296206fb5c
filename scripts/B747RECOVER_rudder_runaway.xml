<?xml version="1.0"?>
<!--
  B747RECOVER: upper rudder runaway (a RECOVER failure case). Level at 280 KIAS
  and 10,000 ft, 614,000 lb; at t = 10 s the upper rudder runs at its maximum
  rate to its blow-down limit, trailing edge left, and stays there; no pilot
  or yaw-damper action. Writes B747RECOVER_rudder_runaway.csv (10 Hz). Runs with
  the plain JSBSim program from the repository root (command in the
  description). The start is a trim of the compiled model (afcs trim).
-->
<runscript name="B747RECOVER upper rudder runaway">
  <description>Upper rudder runaway to the blow-down limit at t = 10 s, hands off.
    Run: .venv/bin/jsbsim --root=. --script=scripts/B747RECOVER_rudder_runaway.xml --simulation-rate=120</description>
  <use aircraft="B747RECOVER" initialize="cruise10000"/>
  <run start="0.0" end="40.0" dt="0.008333333333333333">
    <property value="150000"> inertia/fuel-lbs </property>
    <property value="100000"> inertia/payload-lbs </property>
    <property value="-0.65117"> fcs/stabilizer-cmd-deg </property>
    <property value="0.299651"> fcs/throttle-cmd-norm[1] </property>
    <property value="0.299651"> fcs/throttle-cmd-norm[2] </property>
    <property value="0.299651"> fcs/throttle-cmd-norm[3] </property>
    <property value="0.299651"> fcs/throttle-cmd-norm[4] </property>
    <event name="upper rudder runaway">
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="failures/rudder-upper/runaway" value="1"/>
    </event>
    <event name="end">
      <condition> simulation/sim-time-sec ge 39.99 </condition>
      <notify>
        <property caption="roll (deg)">attitude/phi-deg</property>
        <property caption="sideslip (deg)">aero/beta-deg</property>
        <property caption="heading (deg)">attitude/psi-deg</property>
      </notify>
    </event>
  </run>
  <output name="B747RECOVER_rudder_runaway.csv" type="CSV" rate="10">
    <property>position/h-sl-ft</property>
    <property>velocities/vc-kts</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>attitude/psi-rad</property>
    <property>aero/beta-rad</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>fcs/rudder-upper-pos-rad</property>
    <property>fcs/rudder-lower-pos-rad</property>
    <property>hydraulics/rudder-upper/blowdown-rad</property>
  </output>
</runscript>

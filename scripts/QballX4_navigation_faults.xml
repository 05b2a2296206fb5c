<?xml version="1.0"?>
<!--
  Qball-X4: the navigation sensors' failure channels (systems/navigation-sensors.xml)
  from a plain JSBSim script. Take off with the on-board stabiliser, hover at 1 m;
  at t = 5 s the roll gyro gains a 0.02 rad/s bias step, at t = 8 s the GNSS is
  lost, at t = 10 s it returns with three satellites tracked. JSBSim has no
  navigation filter: the output shows the faulted gyro (the inertial roll rate
  plus the bias) and the receiver's tracking limit that afcs.nav's Navigator reads.
  Writes QballX4_navigation_faults.csv (50 Hz) in the JSBSim output path. The
  command is in the description (an XML comment cannot hold a double dash).
-->
<runscript name="Qball-X4 hover with navigation sensor faults">
  <description>Hover at 1 m; roll gyro bias step at 5 s, GNSS outage at 8 s, three satellites from 10 s.
    Run: .venv/bin/jsbsim --root=. --script=scripts/QballX4_navigation_faults.xml --simulation-rate=400</description>
  <use aircraft="QballX4" initialize="QballX4-ground"/>

  <run start="0.0" end="12.0" dt="0.0025">
    <event name="engage the stabiliser">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="ap/qballx4/altitude-setpoint-m" value="1.0"/>
      <set name="ap/qballx4/psi-setpoint-rad" value="0.0"/>
      <set name="ap/qballx4/engage" value="1"/>
    </event>
    <event name="roll gyro bias step">
      <condition> simulation/sim-time-sec ge 5.0 </condition>
      <set name="failures/imu/gyro-bias-x-rad_sec" value="0.02"/>
    </event>
    <event name="GNSS lost">
      <condition> simulation/sim-time-sec ge 8.0 </condition>
      <set name="failures/gnss/outage" value="1"/>
    </event>
    <event name="GNSS back on three satellites">
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="failures/gnss/outage" value="0"/>
      <set name="failures/gnss/satellites" value="3"/>
      <notify>
        <property caption="gyro x (rad/s)">sensors/imu/gyro-x-rad_sec</property>
        <property caption="inertial roll rate (rad/s)">velocities/pi-rad_sec</property>
        <property caption="satellites trackable">sensors/gnss/tracking-limit</property>
      </notify>
    </event>
  </run>

  <output name="QballX4_navigation_faults.csv" type="CSV" rate="50">
    <property caption="h-agl-ft">position/h-agl-ft</property>
    <property>velocities/pi-rad_sec</property>
    <property>velocities/qi-rad_sec</property>
    <property>velocities/ri-rad_sec</property>
    <property>sensors/imu/gyro-x-rad_sec</property>
    <property>sensors/imu/gyro-y-rad_sec</property>
    <property>sensors/imu/gyro-z-rad_sec</property>
    <property>sensors/gnss/tracking-limit</property>
    <property>failures/imu/gyro-bias-x-rad_sec</property>
  </output>
</runscript>

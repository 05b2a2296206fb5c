<?xml version="1.0"?>
<!--
  B747RECOVER: the Flight 1862 engine separation (book ch. 7). Level at 260 KIAS
  and 6,500 ft, 725,000 lb; at t = 10 s engines 3 and 4 separate, hydraulic
  systems 3 and 4 are lost and the right wing's leading edge is damaged. After a
  2 s reaction the pilot applies the controls our damaged trim needs (full rudder,
  65 % left wheel, 93 % TOGA on engines 1 and 2: docs/vehicles/B747RECOVER.md);
  with these fixed controls and no stabilisation the aircraft is flown open loop.
  Writes B747RECOVER_flight1862.csv (10 Hz). Runs with the plain JSBSim program
  from the repository root (command in the description below).
  The commands at start are the trim of the intact aircraft (afcs trim), so the
  run starts in equilibrium: JSBSim's actuators start on their inputs.
-->
<runscript name="B747RECOVER Flight 1862 engine separation">
  <description>Flight 1862: separation of engines 3 and 4 at t = 10 s, fixed recovery controls at 12 s.
    Run: .venv/bin/jsbsim --root=. --script=scripts/B747RECOVER_flight1862.xml --simulation-rate=120</description>
  <use aircraft="B747RECOVER" initialize="climb6500"/>
  <run start="0.0" end="60.0" dt="0.008333333333333333">
    <property value="240968"> inertia/fuel-lbs </property>
    <property value="-1.47121"> fcs/stabilizer-cmd-deg </property>
    <property value="0.321834"> fcs/throttle-cmd-norm[1] </property>
    <property value="0.321834"> fcs/throttle-cmd-norm[2] </property>
    <property value="0.321834"> fcs/throttle-cmd-norm[3] </property>
    <property value="0.321834"> fcs/throttle-cmd-norm[4] </property>
    <event name="engines 3 and 4 separate">
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="failures/engine[3]/separated" value="1"/>
      <set name="failures/engine[4]/separated" value="1"/>
      <set name="failures/hydraulics[3]/lost" value="1"/>
      <set name="failures/hydraulics[4]/lost" value="1"/>
      <set name="failures/wing-right/leading-edge-damage" value="1"/>
    </event>
    <!-- a step later: the mass properties are those of the aircraft without the engines (a notify
         in the event itself prints the values of the step before the change) -->
    <event name="after the separation">
      <condition> simulation/sim-time-sec ge 10.05 </condition>
      <notify>
        <property caption="weight (lb)">inertia/weight-lbs</property>
        <property caption="CG y (in)">inertia/cg-y-in</property>
      </notify>
    </event>
    <event name="pilot: full rudder, 65 % left wheel, 93 % TOGA on engines 1 and 2">
      <condition> simulation/sim-time-sec ge 12.0 </condition>
      <set name="fcs/rudder-cmd-norm" value="1.0"/>
      <set name="fcs/aileron-cmd-norm" value="-0.6508"/>
      <set name="fcs/throttle-cmd-norm[1]" value="0.927547"/>
      <set name="fcs/throttle-cmd-norm[2]" value="0.927547"/>
      <set name="fcs/stabilizer-cmd-deg" value="-1.75036"/>
      <notify>
        <property caption="roll (deg)">attitude/phi-deg</property>
        <property caption="heading (deg)">attitude/psi-deg</property>
      </notify>
    </event>
    <event name="end">
      <condition> simulation/sim-time-sec ge 59.99 </condition>
      <notify>
        <property caption="roll (deg)">attitude/phi-deg</property>
        <property caption="altitude (ft)">position/h-sl-ft</property>
        <property caption="KCAS">velocities/vc-kts</property>
        <property caption="sideslip (deg)">aero/beta-deg</property>
        <property caption="rudder (rad)">fcs/rudder-upper-pos-rad</property>
      </notify>
    </event>
  </run>
  <output name="B747RECOVER_flight1862.csv" type="CSV" rate="10">
    <property>position/h-sl-ft</property>
    <property>velocities/vc-kts</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>attitude/psi-rad</property>
    <property>aero/beta-rad</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>fcs/rudder-upper-pos-rad</property>
    <property>fcs/aileron-left-inboard-pos-rad</property>
    <property>fcs/spoiler-left-outboard-pos-rad</property>
    <property>fcs/spoiler-right-outboard-pos-rad</property>
    <property>propulsion/engine[1]/thrust-lbs</property>
    <property>propulsion/engine[3]/thrust-lbs</property>
    <property>inertia/weight-lbs</property>
    <property>inertia/cg-y-in</property>
  </output>
</runscript>

<?xml version="1.0"?>
<!--
  FA18AAW: a trailing-edge flap pulse in level flight at Mach 0.6 and
  15,000 ft. Both flaps go 2 deg down at t = 5 s for 0.1 s (at the production
  18 deg/s rate limit); the elastic modes ring at the wing folds (mode 1,
  5.92 Hz, dominates) and decay with their Table 4 damping, hands off.
  Writes FA18AAW_flap_pulse.csv (200 Hz). Runs with the plain JSBSim program
  from the repository root (command in the description). The start is a trim
  of the compiled model (afcs.scenarios.gust_ortfir.design_trim); the JSBSim
  step is 1 ms, as in the Python experiments.
-->
<runscript name="FA18AAW trailing-edge flap pulse">
  <description>Flap pulse at t = 5 s, the wing-fold accelerometers ring.
    Run: .venv/bin/jsbsim --root=. --script=scripts/FA18AAW_flap_pulse.xml --simulation-rate=1000</description>
  <use aircraft="FA18AAW" initialize="cruise15000"/>
  <run start="0.0" end="10.0" dt="0.001">
    <property value="-0.0715751157331246"> fcs/stabilator-cmd-rad </property>
    <property value="0.2585329601963737"> fcs/throttle-cmd-norm </property>
    <property value="0.06075883466935769"> aeroelastic/reference/alpha-rad </property>
    <event name="flaps down">
      <condition> simulation/sim-time-sec ge 5.0 </condition>
      <set name="fcs/tef-cmd-rad" value="0.03490658503988659"/>
    </event>
    <event name="flaps back">
      <condition> simulation/sim-time-sec ge 5.1 </condition>
      <set name="fcs/tef-cmd-rad" value="0"/>
    </event>
  </run>
  <output name="FA18AAW_flap_pulse.csv" type="CSV" rate="200">
    <property>position/h-sl-ft</property>
    <property>aero/alpha-rad</property>
    <property>fcs/tef-sym-pos-rad</property>
    <property>aeroelastic/mode1/eta-ft</property>
    <property>sensors/nz-fold-right-g</property>
    <property>sensors/nz-fold-left-g</property>
    <property>sensors/nz-cg-g</property>
    <property>sensors/gla-error-g</property>
  </output>
</runscript>

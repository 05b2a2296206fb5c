<?xml version="1.0"?>
<!--
  Qball-X4 failure channels (book ch. 5 sections 4.1-4.6).

  Each channel is a property under failures/. Write it from a JSBSim script
  <event> or from Python (afcs.sim.Simulation.set_failure, or a scenario Event);
  both routes act through the same properties, so a failure behaves the same
  either way. The attributes min, max and unit are read by afcs to list the
  channels and to reject out-of-range values; JSBSim itself ignores them, and
  the motors system clips the values to the same range.

    failures/rotor[i]/effectiveness  1 healthy .. 0 no thrust. A loss of
        effectiveness of rotor i: its thrust is scaled by this factor (book
        sections 3.6.4 and 4.5: delta_i = 1 - effectiveness).
    failures/rotor[i]/prop-damage    0 intact .. 1 destroyed. A damaged
        propeller: at any speed rotor i gives (1 - prop-damage) of its healthy
        thrust, so a law must spin it faster to hold the lift, up to the motor's
        top speed, where it gives (1 - prop-damage) T_max (book section 4.2:
        "the controller tries to speed up the 4th rotor ... the maximal speed
        that a rotor can reach is a critical factor"). In this first-order motor
        model its effect equals a loss of effectiveness; the two channels stand
        for the real damage and the fault simulated in software.
    failures/rotors/effectiveness    1 healthy .. 0. A loss of total thrust:
        all four rotors are scaled (book sections 4.1 and 4.2: 18 %, 30 %, 40 %).
-->
<system name="QballX4-failures">
  <property value="1" min="0" max="1" unit="1" kind="effectiveness">failures/rotor[1]/effectiveness</property>
  <property value="1" min="0" max="1" unit="1" kind="effectiveness">failures/rotor[2]/effectiveness</property>
  <property value="1" min="0" max="1" unit="1" kind="effectiveness">failures/rotor[3]/effectiveness</property>
  <property value="1" min="0" max="1" unit="1" kind="effectiveness">failures/rotor[4]/effectiveness</property>
  <property value="0" min="0" max="1" unit="1" kind="prop-damage">failures/rotor[1]/prop-damage</property>
  <property value="0" min="0" max="1" unit="1" kind="prop-damage">failures/rotor[2]/prop-damage</property>
  <property value="0" min="0" max="1" unit="1" kind="prop-damage">failures/rotor[3]/prop-damage</property>
  <property value="0" min="0" max="1" unit="1" kind="prop-damage">failures/rotor[4]/prop-damage</property>
  <property value="1" min="0" max="1" unit="1" kind="effectiveness">failures/rotors/effectiveness</property>
</system>

<?xml version="1.0"?>
<!--
  Quanser Qball-X4 quadrotor (book chapter 5, "Fault tolerant flight control
  techniques with application to a quadrotor UAV testbed").

  What it is
    A 1.4 kg indoor quadrotor in a protective carbon-fibre cage, four 10-inch
    propellers in the "+" layout of ch. 5 Fig. 1(b): rotor 1 at the back,
    rotor 2 at the front (both spin clockwise seen from above), rotor 3 on the
    left and rotor 4 on the right (both counter-clockwise), each at L = 0.2 m
    from the centre of mass.

  Physics (ch. 5 eqs (1), (7)-(9))
    * Rigid body: JSBSim's 6-DoF equations with m, Jx, Jy, Jz below.
    * Rotors: each thrust T_i is a body-axis force along -z at its arm end; its
      magnitude is computed in systems/QballX4-motors.xml from the PWM input
      through T_i = K w/(s+w) u_i (eq. 7) and the failure channels.
    * Yaw: each rotor applies the reaction torque tau_i = (K_psi/K) T_i against
      its spin, so that u_psi = tau_1 + tau_2 - tau_3 - tau_4 (eq. 8).
    * Drag: -k v on the air-relative velocity and -k_p p on the body rates
      (eq. 1), computed in systems/QballX4-drag.xml.
    * Ground: four contact points on the bottom of the cage.

  Sources
    m = 1.4 kg, L = 0.2 m, Jx = Jy = 0.03 kg m2, Jz = 0.04 kg m2, K = 120 N,
    w = 15 rad/s, K_psi = 4 N m: the Qball-X4 parameters as cited in the
    Concordia NAV Lab papers and collected in shared/reference/FACTS.md.
    Other numbers are cited where they appear (systems/QballX4-*.xml).

  Frames
    JSBSim structural frame: x aft, y right, z up. So rotor 1 (back) sits at
    x = +L, rotor 2 (front) at x = -L, rotor 3 (left) at y = -L, rotor 4
    (right) at y = +L. The book's body frame has y to the left and z up, so
    its pitch angle is the negative of JSBSim's (see docs/vehicles/QballX4.md).

  Failure channels (systems/QballX4-failures.xml)
    failures/rotor[i]/effectiveness  0..1  fraction of thrust rotor i still gives
    failures/rotor[i]/prop-damage    0..1  fraction of rotor i's thrust lost at any speed
    failures/rotors/effectiveness    0..1  fraction of thrust all rotors still give
  Navigation sensor faults (systems/navigation-sensors.xml): GNSS outage,
  satellites tracked, gyro bias steps (failures/gnss/..., failures/imu/...).
-->
<fdm_config name="QballX4" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>AFCS Lab</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>1.0</version>
    <description>Quanser Qball-X4 quadrotor, book chapter 5</description>
    <reference refID="ch5" author="Book chapter 5" title="Fault tolerant flight control techniques with application to a quadrotor UAV testbed" date="2012"/>
  </fileheader>

  <!-- No aerodynamic coefficients use these: they are reference values only.
       Span and chord are the tip-to-tip rotor spacing 2L. -->
  <metrics>
    <wingarea unit="M2"> 0.16 </wingarea>
    <wingspan unit="M"> 0.4 </wingspan>
    <chord unit="M"> 0.4 </chord>
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 0.03 </ixx>
    <iyy unit="KG*M2"> 0.03 </iyy>
    <izz unit="KG*M2"> 0.04 </izz>
    <ixy unit="KG*M2"> 0 </ixy>
    <ixz unit="KG*M2"> 0 </ixz>
    <iyz unit="KG*M2"> 0 </iyz>
    <emptywt unit="KG"> 1.4 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>

  <!-- The cage rests on its lower ring. The 4 points sit 0.25 m below the
       centre of mass, at 0.15 m radius (a sphere of about 0.3 m radius round a
       0.2 m arm: the cage encloses 10-inch propellers at L = 0.2 m).
       Stiffness gives about 2 mm of static deflection per point; damping is
       about 0.7 of critical for a quarter of the mass. -->
  <ground_reactions>
    <contact type="STRUCTURE" name="cage-back">
      <location unit="M"> <x> 0.15 </x> <y> 0 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1700 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 35 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="cage-front">
      <location unit="M"> <x> -0.15 </x> <y> 0 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1700 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 35 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="cage-left">
      <location unit="M"> <x> 0 </x> <y> -0.15 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1700 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 35 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="cage-right">
      <location unit="M"> <x> 0 </x> <y> 0.15 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1700 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 35 </damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion/>

  <system file="QballX4-failures"/>
  <system file="QballX4-motors"/>
  <system file="QballX4-drag"/>
  <system file="QballX4-stabiliser"/>
  <system file="navigation-sensors"/>

  <!-- No aerodynamic coefficients: drag is in external_reactions. The empty
       body axes only make the axis system explicit. -->
  <aerodynamics>
    <axis name="X"/> <axis name="Y"/> <axis name="Z"/>
    <axis name="ROLL"/> <axis name="PITCH"/> <axis name="YAW"/>
  </aerodynamics>

  <external_reactions>
    <!-- Rotor thrusts: N in the systems, lbf here (a function's value is read
         in lbf whatever the unit attribute says). -->
    <force name="rotor1" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[1]/thrust-N</property> <value>0.2248089431</value> </product>
      </function>
      <location unit="M"> <x> 0.2 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </force>
    <force name="rotor2" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[2]/thrust-N</property> <value>0.2248089431</value> </product>
      </function>
      <location unit="M"> <x> -0.2 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </force>
    <force name="rotor3" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[3]/thrust-N</property> <value>0.2248089431</value> </product>
      </function>
      <location unit="M"> <x> 0 </x> <y> -0.2 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </force>
    <force name="rotor4" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[4]/thrust-N</property> <value>0.2248089431</value> </product>
      </function>
      <location unit="M"> <x> 0 </x> <y> 0.2 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </force>

    <!-- Reaction torques, N m -> lbf ft. Rotors 1 and 2 spin clockwise seen
         from above, so they push the body anticlockwise: -z in JSBSim body
         axes (z down). Rotors 3 and 4 the other way. -->
    <moment name="rotor1-torque" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[1]/torque-Nm</property> <value>0.7375621493</value> </product>
      </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </moment>
    <moment name="rotor2-torque" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[2]/torque-Nm</property> <value>0.7375621493</value> </product>
      </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
    </moment>
    <moment name="rotor3-torque" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[3]/torque-Nm</property> <value>0.7375621493</value> </product>
      </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </moment>
    <moment name="rotor4-torque" frame="BODY">
      <function>
        <product> <property>propulsion/rotor[4]/torque-Nm</property> <value>0.7375621493</value> </product>
      </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </moment>

    <!-- Linear drag (eq. 1), computed in systems/QballX4-drag.xml in N and N m
         along the body axes. -->
    <force name="drag-x" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-x-N</property> <value>0.2248089431</value> </product> </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
    <force name="drag-y" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-y-N</property> <value>0.2248089431</value> </product> </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 1 </y> <z> 0 </z> </direction>
    </force>
    <force name="drag-z" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-z-N</property> <value>0.2248089431</value> </product> </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
    <moment name="drag-l" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-l-Nm</property> <value>0.7375621493</value> </product> </function>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </moment>
    <moment name="drag-m" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-m-Nm</property> <value>0.7375621493</value> </product> </function>
      <direction> <x> 0 </x> <y> 1 </y> <z> 0 </z> </direction>
    </moment>
    <moment name="drag-n" frame="BODY">
      <function> <product> <property>aero/qballx4/drag-n-Nm</property> <value>0.7375621493</value> </product> </function>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </moment>
  </external_reactions>

</fdm_config>

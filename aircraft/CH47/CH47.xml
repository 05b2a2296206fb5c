<?xml version="1.0"?>
<!--
  Boeing CH-47B Chinook tandem-rotor helicopter of book ch. 6 (safe
  transport of an underslung container after a cable failure).
  What it is
    Rigid body, 6 DoF, two three-bladed rotors (front anticlockwise, rear
    clockwise from above) as function-based external forces at the hubs
    (systems/CH47-rotors.xml: blade-element closed forms, dynamic inflow,
    rotor-on-rotor interference), fuselage flat-plate aerodynamics
    (eq. 24-25), tandem control mixing (systems/CH47-controls.xml).
  Sources
    Book ch. 6, Appendix A (eqs 3, 9-25) and Appendix B (every number
    here): m = 14968.6 kg; Ix 50386.3, Iy 273536, Iz 257685, Ixz 19838.3
    kg m2; hubs l_f 6.425 m ahead of and h_f 2.093 m above the CG, l_r 5.450 m
    behind and h_r 3.527 m above; f_1 = 0; shafts tilted forward 9 deg (front)
    and 4 deg (rear); rotor R 9.144 m, Omega 23.562 rad/s, sigma 0.08459,
    C_l_alpha 5.75, Lock number 12.8, twist -9.14 deg, C_d0 0.0098,
    C_dt 38.66; fuselage C_FE 3.5 m2, C_L_alpha 32.5 m2, C_L_beta 6.57 m3,
    C_M_alpha 142 m3, C_N_beta 51.5 m3, C_Y_beta 43.4 m2.
  Frame: structural, origin at the CG, x aft, z up (inches).
  Choices the chapter leaves open: in the systems files' headers and
  docs/vehicles/CH47.md. Ground contacts (four wheels, 2.0 m below the CG)
  are assumed, for resting on the ground only.
  Cargo hooks: front (hook1, 2.281 m ahead of the CG), rear (hook2, 1.783 m
  behind) 1.309 m below it, centre (hook3, 0.198 m ahead, 1.509 m below);
  the coupled run writes their sling forces.
  Failure channels: none on the helicopter itself (the cable and hook
  failures belong to the sling system of the coupled run).
  Navigation sensor faults (systems/navigation-sensors.xml): GNSS outage,
  satellites tracked, gyro bias steps (failures/gnss/..., failures/imu/...).
-->
<fdm_config name="CH47" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">
  <fileheader>
    <author>AFCS Lab</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>1.0</version>
    <description>CH-47B Chinook, book ch. 6 Appendix A and B</description>
  </fileheader>
  <metrics>
    <!-- reference values JSBSim requires; the aerodynamics use the rotor data -->
    <wingarea unit="M2"> 262.68 </wingarea>
    <wingspan unit="M"> 18.288 </wingspan>
    <chord unit="M"> 0.81 </chord>
    <location name="AERORP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> -330 </x> <y> -20 </y> <z> 20 </z> </location>
    <location name="VRP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="KG*M2"> 50386.3 </ixx>
    <iyy unit="KG*M2"> 273536 </iyy>
    <izz unit="KG*M2"> 257685 </izz>
    <!-- JSBSim's ixz is -integral(x z dm); the appendix's Ixz = 19838.3 -->
    <ixz unit="KG*M2"> -19838.3 </ixz>
    <emptywt unit="KG"> 14968.6 </emptywt>
    <location name="CG" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="BOGEY" name="front left">
      <location unit="M"> <x> -3.5 </x> <y> -1.6 </y> <z> -2.0 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 400000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
    </contact>
    <contact type="BOGEY" name="front right">
      <location unit="M"> <x> -3.5 </x> <y> 1.6 </y> <z> -2.0 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 400000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
    </contact>
    <contact type="BOGEY" name="rear left">
      <location unit="M"> <x> 3.5 </x> <y> -1.6 </y> <z> -2.0 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 400000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
    </contact>
    <contact type="BOGEY" name="rear right">
      <location unit="M"> <x> 3.5 </x> <y> 1.6 </y> <z> -2.0 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 400000 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 40000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
    </contact>
  </ground_reactions>
  <propulsion/>
  <system file="CH47-pilot"/>
  <system file="CH47-afcs"/>
  <system file="CH47-controls"/>
  <system file="CH47-rotors"/>
  <system file="navigation-sensors"/>
  <external_reactions>
    <force name="front-x" frame="BODY">
      <function> <property>propulsion/ch47/front/X-lbs</property> </function>
      <location unit="IN"> <x> -252.953 </x> <y> 0 </y> <z> 82.402 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
    <force name="front-y" frame="BODY">
      <function> <property>propulsion/ch47/front/Y-lbs</property> </function>
      <location unit="IN"> <x> -252.953 </x> <y> 0 </y> <z> 82.402 </z> </location>
      <direction> <x> 0 </x> <y> 1 </y> <z> 0 </z> </direction>
    </force>
    <force name="front-z" frame="BODY">
      <function> <property>propulsion/ch47/front/Z-lbs</property> </function>
      <location unit="IN"> <x> -252.953 </x> <y> 0 </y> <z> 82.402 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
    <force name="rear-x" frame="BODY">
      <function> <property>propulsion/ch47/rear/X-lbs</property> </function>
      <location unit="IN"> <x> 214.567 </x> <y> 0 </y> <z> 138.858 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
    <force name="rear-y" frame="BODY">
      <function> <property>propulsion/ch47/rear/Y-lbs</property> </function>
      <location unit="IN"> <x> 214.567 </x> <y> 0 </y> <z> 138.858 </z> </location>
      <direction> <x> 0 </x> <y> 1 </y> <z> 0 </z> </direction>
    </force>
    <force name="rear-z" frame="BODY">
      <function> <property>propulsion/ch47/rear/Z-lbs</property> </function>
      <location unit="IN"> <x> 214.567 </x> <y> 0 </y> <z> 138.858 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
    <moment name="front-torque" frame="BODY">
      <function> <property>propulsion/ch47/front/torque-lbsft</property> </function>
      <direction> <x> -0.15643447 </x> <y> 0 </y> <z> 0.98768834 </z> </direction>
    </moment>
    <moment name="rear-torque" frame="BODY">
      <function> <property>propulsion/ch47/rear/torque-lbsft</property> </function>
      <direction> <x> 0.06975647 </x> <y> 0 </y> <z> -0.99756405 </z> </direction>
    </moment>
    <!-- cargo hooks (Appendix B: fs and hs from the CG): the sling forces of the coupled run, local NED frame -->
    <force name="hook1" frame="LOCAL">
      <location unit="M"> <x> -2.28092 </x> <y> 0 </y> <z> -1.309 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
    <force name="hook2" frame="LOCAL">
      <location unit="M"> <x> 1.78308 </x> <y> 0 </y> <z> -1.309 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
    <force name="hook3" frame="LOCAL">
      <location unit="M"> <x> -0.19812 </x> <y> 0 </y> <z> -1.509 </z> </location>
      <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
    </force>
  </external_reactions>
  <aerodynamics>
    <function name="aero/ch47/u-mps"> <product> <property>velocities/u-aero-fps</property> <value>0.3048</value> </product> </function>
    <function name="aero/ch47/v-mps"> <product> <property>velocities/v-aero-fps</property> <value>0.3048</value> </product> </function>
    <function name="aero/ch47/w-mps"> <product> <property>velocities/w-aero-fps</property> <value>0.3048</value> </product> </function>
    <function name="aero/ch47/qbar-Pa">
      <description>0.5 rho V^2, SI</description>
      <product> <value>0.5</value> <property>propulsion/ch47/rho-kgm3</property>
        <sum> <product> <property>aero/ch47/u-mps</property> <property>aero/ch47/u-mps</property> </product>
          <product> <property>aero/ch47/v-mps</property> <property>aero/ch47/v-mps</property> </product>
          <product> <property>aero/ch47/w-mps</property> <property>aero/ch47/w-mps</property> </product> </sum>
      </product>
    </function>
    <!-- eq. (25); below 0.1 m/s the speed in the denominators is held at 0.1 m/s (the angles go to zero with the speed) -->
    <function name="aero/ch47/uw-mps"> <pow> <max> <value>0.01</value> <sum> <product> <property>aero/ch47/u-mps</property> <property>aero/ch47/u-mps</property> </product> <product> <property>aero/ch47/w-mps</property> <property>aero/ch47/w-mps</property> </product> </sum> </max> <value>0.5</value> </pow> </function>
    <function name="aero/ch47/uv-mps"> <pow> <max> <value>0.01</value> <sum> <product> <property>aero/ch47/u-mps</property> <property>aero/ch47/u-mps</property> </product> <product> <property>aero/ch47/v-mps</property> <property>aero/ch47/v-mps</property> </product> </sum> </max> <value>0.5</value> </pow> </function>
    <function name="aero/ch47/sin-alpha"> <quotient> <property>aero/ch47/w-mps</property> <property>aero/ch47/uw-mps</property> </quotient> </function>
    <function name="aero/ch47/cos-alpha"> <quotient> <property>aero/ch47/u-mps</property> <property>aero/ch47/uw-mps</property> </quotient> </function>
    <function name="aero/ch47/sin-beta"> <quotient> <property>aero/ch47/v-mps</property> <property>aero/ch47/uv-mps</property> </quotient> </function>
    <function name="aero/ch47/cos-beta"> <quotient> <property>aero/ch47/u-mps</property> <property>aero/ch47/uv-mps</property> </quotient> </function>
    <axis name="X" frame="BODY">
      <function name="aero/ch47/x">
        <description>X_B = -C_FE q cos(alpha) cos(beta), C_FE = 3.5 m2 (eq. 24)</description>
        <product> <value>-0.7868313008</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/cos-alpha</property> <property>aero/ch47/cos-beta</property> </product>
      </function>
    </axis>
    <axis name="Y" frame="BODY">
      <function name="aero/ch47/y">
        <description>Y_B = -C_Ybeta q sin(beta), 43.4 m2</description>
        <product> <value>-9.756708131</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/sin-beta</property> </product>
      </function>
    </axis>
    <axis name="Z" frame="BODY">
      <function name="aero/ch47/z">
        <description>Z_B = -C_Lalpha q sin(alpha), 32.5 m2</description>
        <product> <value>-7.306290651</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/sin-alpha</property> </product>
      </function>
    </axis>
    <axis name="ROLL" frame="BODY">
      <function name="aero/ch47/roll">
        <description>L_B = -C_Lbeta q sin(beta) |cos(beta)| (1 - |sin(alpha)|), 6.57 m3</description>
        <product> <value>-4.845783321</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/sin-beta</property> <abs> <property>aero/ch47/cos-beta</property> </abs> <difference> <value>1</value> <abs> <property>aero/ch47/sin-alpha</property> </abs> </difference> </product>
      </function>
    </axis>
    <axis name="PITCH" frame="BODY">
      <function name="aero/ch47/pitch">
        <description>M_B = C_Malpha q sin(alpha) cos(alpha), 142 m3</description>
        <product> <value>104.7338252</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/sin-alpha</property> <property>aero/ch47/cos-alpha</property> </product>
      </function>
    </axis>
    <axis name="YAW" frame="BODY">
      <function name="aero/ch47/yaw">
        <description>N_B = -C_Nbeta q sin(beta) cos(beta) (0.94 sin(alpha) + 0.342 cos(alpha)), 51.5 m3</description>
        <product> <value>-37.98445069</value> <property>aero/ch47/qbar-Pa</property> <property>aero/ch47/sin-beta</property> <property>aero/ch47/cos-beta</property> <sum> <product> <value>0.94</value> <property>aero/ch47/sin-alpha</property> </product> <product> <value>0.342</value> <property>aero/ch47/cos-alpha</property> </product> </sum> </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>

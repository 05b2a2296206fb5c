<?xml version="1.0"?>
<!--
  Aerosonde small UAV (13.5 kg, 2.9 m span), the fixed-wing example of
  Beard and McLain, "Small Unmanned Aircraft: Theory and Practice"
  (Princeton University Press, 2012), appendix E, table E.2.
  What it is
    A conventional tractor UAV with elevator, ailerons and rudder, modelled
    with the book's stability-derivative aerodynamics, its blended post-stall
    lift curve and its propeller thrust law, all as JSBSim functions so that
    the CasADi back end compiles the same physics.
  Sources (all table E.2 of the book above)
    m = 13.5 kg; Jx = 0.8244, Jy = 1.135, Jz = 1.759, Jxz = 0.1204 kg m2;
    S = 0.55 m2, b = 2.8956 m, c = 0.18994 m; S_prop = 0.2027 m2,
    C_prop = 1, k_motor = 80 m/s; e = 0.9; lift blending M = 50,
    alpha0 = 0.4712 rad; every aerodynamic coefficient below.
  Model choices (ours, documented in docs/vehicles/Aerosonde.md)
    * Lift and drag act along JSBSim's wind axes, side force too. The book
      writes lift and drag in the stability frame and side force on the body
      y axis; the two agree at zero sideslip.
    * Surface deflections: command -1..1 maps to +-25 deg. The source gives
      no limits; 25 deg is our assumption. Positive deflection follows the
      book's signs (positive elevator gives a nose-down moment, C_m_de < 0;
      the book's C_L_de = -0.36 is kept as published).
    * The book's thrust law F = 0.5 rho S_prop C_prop ((k_motor dt)^2 - V^2)
      gives a large static thrust (790 N); it is kept as published. The
      propeller torque (k_T_P = 0 in the source) is zero.
    * No landing gear: three structure contacts (nose, tail, belly 0.15 m
      below the CG; our assumption, for resting on the ground only) keep
      JSBSim's ground model content; flight starts in the air.
  Failure channels: none yet (the QFT issue adds actuator models).
  Navigation sensor faults (systems/navigation-sensors.xml): GNSS outage,
  satellites tracked, gyro bias steps (failures/gnss/..., failures/imu/...).
-->
<fdm_config name="Aerosonde" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">
  <fileheader>
    <author>AFCS Lab</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>1.0</version>
    <description>Aerosonde UAV, Beard and McLain (2012) table E.2</description>
  </fileheader>
  <metrics>
    <wingarea unit="M2"> 0.55 </wingarea>
    <wingspan unit="M"> 2.8956 </wingspan>
    <chord unit="M"> 0.18994 </chord>
    <location name="AERORP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="VRP" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="KG*M2"> 0.8244 </ixx>
    <iyy unit="KG*M2"> 1.135 </iyy>
    <izz unit="KG*M2"> 1.759 </izz>
    <!-- JSBSim's ixz is the tensor entry, -integral(x z dm); the source's
         J_xz = integral(x z dm) = 0.1204 kg m2. -->
    <ixz unit="KG*M2"> -0.1204 </ixz>
    <emptywt unit="KG"> 13.5 </emptywt>
    <location name="CG" unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="STRUCTURE" name="nose">
      <location unit="M"> <x> -0.6 </x> <y> 0 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 200 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="tail-left">
      <location unit="M"> <x> 0.8 </x> <y> -0.3 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 200 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="tail-right">
      <location unit="M"> <x> 0.8 </x> <y> 0.3 </y> <z> -0.15 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 5000 </spring_coeff> <damping_coeff unit="N/M/SEC"> 200 </damping_coeff>
    </contact>
  </ground_reactions>
  <propulsion/>
  <system file="Aerosonde-controls"/>
  <system file="navigation-sensors"/>
  <aerodynamics>
    <!-- Lift blending sigma(alpha) and the two lift laws (Beard and McLain
         eqs 4.9-4.10): linear below stall, flat plate 2 sign(a) sin^2 a cos a above. -->
    <function name="aero/aerosonde/sigma">
      <quotient>
        <sum>
          <value>1</value>
          <exp> <product> <value>-50</value> <difference> <property>aero/alpha-rad</property> <value>0.4712</value> </difference> </product> </exp>
          <exp> <product> <value>50</value> <sum> <property>aero/alpha-rad</property> <value>0.4712</value> </sum> </product> </exp>
        </sum>
        <product>
          <sum> <value>1</value> <exp> <product> <value>-50</value> <difference> <property>aero/alpha-rad</property> <value>0.4712</value> </difference> </product> </exp> </sum>
          <sum> <value>1</value> <exp> <product> <value>50</value> <sum> <property>aero/alpha-rad</property> <value>0.4712</value> </sum> </product> </exp> </sum>
        </product>
      </quotient>
    </function>
    <function name="aero/aerosonde/cl-linear">
      <sum> <value>0.28</value> <product> <value>3.45</value> <property>aero/alpha-rad</property> </product> </sum>
    </function>
    <function name="aero/aerosonde/cl-alpha">
      <sum>
        <product> <difference> <value>1</value> <property>aero/aerosonde/sigma</property> </difference> <property>aero/aerosonde/cl-linear</property> </product>
        <product>
          <property>aero/aerosonde/sigma</property> <value>2</value>
          <sign> <property>aero/alpha-rad</property> </sign>
          <pow> <sin> <property>aero/alpha-rad</property> </sin> <value>2</value> </pow>
          <cos> <property>aero/alpha-rad</property> </cos>
        </product>
      </sum>
    </function>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <description>Lift: CL(alpha) + CL_q c/(2V) q + CL_de de (CL_q = 0 in the source)</description>
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/aerosonde/cl-alpha</property>
            <product> <value>-0.36</value> <property>fcs/elevator-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>Drag: CD_p + CL_lin^2/(pi e AR), AR = b^2/S; CD_q = CD_de = 0 in the source</description>
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <value>0.0437</value>
            <quotient>
              <pow> <property>aero/aerosonde/cl-linear</property> <value>2</value> </pow>
              <product> <value>3.141592653589793</value> <value>0.9</value>
                <quotient> <pow> <property>metrics/bw-ft</property> <value>2</value> </pow> <property>metrics/Sw-sqft</property> </quotient>
              </product>
            </quotient>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <description>Side force: CY_beta beta + CY_dr dr (CY_0 = CY_p = CY_r = CY_da = 0)</description>
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <product> <value>-0.98</value> <property>aero/beta-rad</property> </product>
            <product> <value>-0.17</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <value>-0.12</value> <property>aero/beta-rad</property> </product>
            <product> <value>-0.26</value> <property>aero/bi2vel</property> <property>velocities/p-aero-rad_sec</property> </product>
            <product> <value>0.14</value> <property>aero/bi2vel</property> <property>velocities/r-aero-rad_sec</property> </product>
            <product> <value>0.08</value> <property>fcs/aileron-pos-rad</property> </product>
            <product> <value>0.105</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <sum>
            <value>-0.02338</value>
            <product> <value>-0.38</value> <property>aero/alpha-rad</property> </product>
            <product> <value>-3.6</value> <property>aero/ci2vel</property> <property>velocities/q-aero-rad_sec</property> </product>
            <product> <value>-0.5</value> <property>fcs/elevator-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <value>0.25</value> <property>aero/beta-rad</property> </product>
            <product> <value>0.022</value> <property>aero/bi2vel</property> <property>velocities/p-aero-rad_sec</property> </product>
            <product> <value>-0.35</value> <property>aero/bi2vel</property> <property>velocities/r-aero-rad_sec</property> </product>
            <product> <value>0.06</value> <property>fcs/aileron-pos-rad</property> </product>
            <product> <value>-0.032</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
  <external_reactions>
    <!-- Propeller thrust along the body x axis through the CG, N -> lbf. -->
    <force name="propeller" frame="BODY">
      <function>
        <product> <property>propulsion/aerosonde/thrust-N</property> <value>0.2248089431</value> </product>
      </function>
      <location unit="M"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>
</fdm_config>

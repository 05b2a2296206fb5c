<?xml version="1.0"?>
<!--
  F/A-18-class fighter with an incremental aeroelastic system: the flexible
  aircraft of book ch. 4, section 6 (the F/A-18 Active Aeroelastic Wing
  linear model), for gust-load alleviation by trailing-edge flaps.
  What it is
    The rigid airframe of the basic (unmodified) F-18 in clean cruise,
    written as stability-derivative aerodynamics in JSBSim functions, two
    engines as external forces, and the systems files
    FA18AAW-controls (actuators, thrust) and FA18AAW-aeroelastic (five
    elastic modes driven by the gust, the flaps and the rigid-body state,
    the incremental loads they feed back, the accelerometers at the wing
    folds and the CG). The incremental loads enter the LIFT and PITCH axes.
  Sources
    Geometry and mass: NASA TP-1999-206573 (flight-determined subsonic
    lateral-directional derivatives of the F-18 HARV), Table 3, basic
    airplane: S = 400 ft2, c = 11.52 ft, span 37.42 ft (also NASA
    TM-107601), 31,980 lb, CG at FS 454.33 in, WL 105.24 in (21.9 % MAC),
    Ixx = 22,040, Iyy = 124,554, Izz = 139,382, Ixz = -2,039 slug ft2.
    Aerodynamics: the public polynomial model of the F/A-18 HARV fitted to
    the flight-derived data of NASA CR-194838 (Napolitano and Spagnuolo,
    1993), as published by Chakraborty, Seiler and Balas (Control
    Engineering Practice, 2011), evaluated at alpha = 3 deg, per rad, rates
    normalised by c/2V and b/2V: CL(3 deg) = 0.262, CL_alpha = 5.12,
    CL_dstab = 0.587, Cm(3 deg) = -0.0637, Cm_q = -3.72, Cm_dstab = -0.920;
    CY_beta = -0.721, CY_dr = 0.222, CY_da = -0.174; Cl_beta = -0.078,
    Cl_p = -0.342, Cl_r = 0.236, Cl_da = 0.139, Cl_dr = 0.013; Cn_beta = 0.089,
    Cn_p = 0.075, Cn_r = -0.439, Cn_da = 0.013, Cn_dr = -0.078.
    Engines: two F404-GE-400 at 10,700 lbf military thrust each (sea level,
    static; the engine's published rating).
  Model choices (ours, documented in docs/vehicles/FA18AAW.md)
    * Cm_alpha = -0.256 per rad (a 5 % static margin, -0.05 CL_alpha): the
      fit's low-alpha slope is positive, an artefact of a fit aimed at high
      alpha; the flight control system of the real aircraft is not modelled.
    * Drag CD = 0.021 + CL^2 / (pi 0.8 AR), AR = 3.5 (the source's aspect
      ratio; CD0 and e are assumptions). The fit's drag is for high alpha.
    * Trailing-edge flaps: CL_dtef = 0.9, Cm_dtef = -0.15 per rad (both
      flaps together), Cl = 0.0675 per rad of (left - right) / 2: thin-airfoil
      estimates, no public data found.
    * Thrust = 10,700 lbf x throttle x (rho / rho_SL) per engine, on the body
      x axis through the CG (a density lapse, our assumption).
    * Aerodynamic moments are taken about the CG (AERORP = CG).
    * The derivatives hold near the design point (Mach 0.6, 15,000 ft): no
      Mach dependence, no stall.
    * Four structure contacts (assumed geometry) only keep JSBSim's ground
      model content; flight starts in the air.
  Failure channels: JSBSim's actuator malfunctions on every surface
    (fcs/<surface>/malfunction/...).
  Navigation sensor faults (systems/navigation-sensors.xml): GNSS outage,
  satellites tracked, gyro bias steps (failures/gnss/..., failures/imu/...).
-->
<fdm_config name="FA18AAW" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">
  <fileheader>
    <author>AFCS Lab</author>
    <filecreationdate>2026-12-13</filecreationdate>
    <version>1.0</version>
    <description>F/A-18-class fighter with five elastic modes (book ch. 4, section 6)</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2"> 400 </wingarea>
    <wingspan unit="FT"> 37.42 </wingspan>
    <chord unit="FT"> 11.52 </chord>
    <location name="AERORP" unit="IN"> <x> 454.33 </x> <y> 0 </y> <z> 105.24 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 200 </x> <y> 0 </y> <z> 140 </z> </location>
    <location name="VRP" unit="IN"> <x> 454.33 </x> <y> 0 </y> <z> 105.24 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 22040 </ixx>
    <iyy unit="SLUG*FT2"> 124554 </iyy>
    <izz unit="SLUG*FT2"> 139382 </izz>
    <!-- The source's Ixz = integral(x z dm) = -2,039; JSBSim's ixz is the
         tensor entry, -integral(x z dm). -->
    <ixz unit="SLUG*FT2"> 2039 </ixz>
    <emptywt unit="LBS"> 31980 </emptywt>
    <location name="CG" unit="IN"> <x> 454.33 </x> <y> 0 </y> <z> 105.24 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="STRUCTURE" name="nose">
      <location unit="IN"> <x> 150 </x> <y> 0 </y> <z> 40 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 100000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 20000 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="left-main">
      <location unit="IN"> <x> 480 </x> <y> -60 </y> <z> 40 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 100000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 20000 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="right-main">
      <location unit="IN"> <x> 480 </x> <y> 60 </y> <z> 40 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 100000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 20000 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="tail">
      <location unit="IN"> <x> 650 </x> <y> 0 </y> <z> 60 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 100000 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 20000 </damping_coeff>
    </contact>
  </ground_reactions>
  <propulsion/>
  <system file="FA18AAW-controls"/>
  <system file="FA18AAW-aeroelastic"/>
  <system file="navigation-sensors"/>
  <aerodynamics>
    <function name="aero/fa18/cl-rigid">
      <description>CL(3 deg) + CL_alpha (alpha - 3 deg) + CL_q c/2V q (0 in the fit) + CL_dstab dstab + CL_dtef dtef</description>
      <sum>
        <value>0.262</value>
        <product> <value>5.12</value> <difference> <property>aero/alpha-rad</property> <value>0.05235987755982989</value> </difference> </product>
        <product> <value>0.587</value> <property>fcs/stabilator-pos-rad</property> </product>
        <product> <value>0.9</value> <property>fcs/tef-sym-pos-rad</property> </product>
      </sum>
    </function>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <description>Lift: the rigid (quasi-static flexible) coefficient plus the aeroelastic increment (eq. 35)</description>
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum> <property>aero/fa18/cl-rigid</property> <property>aeroelastic/delta-cl</property> </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>Drag: CD0 + CL^2/(pi e AR), CD0 = 0.021, e = 0.8, AR = 3.5 (assumptions but AR)</description>
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <value>0.021</value>
            <quotient> <pow> <property>aero/fa18/cl-rigid</property> <value>2</value> </pow> <value>8.79645943005142</value> </quotient>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <product> <value>-0.721</value> <property>aero/beta-rad</property> </product>
            <product> <value>0.222</value> <property>fcs/rudder-pos-rad</property> </product>
            <product> <value>-0.174</value> <property>fcs/aileron-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <value>-0.078</value> <property>aero/beta-rad</property> </product>
            <product> <value>-0.342</value> <property>aero/bi2vel</property> <property>velocities/p-aero-rad_sec</property> </product>
            <product> <value>0.236</value> <property>aero/bi2vel</property> <property>velocities/r-aero-rad_sec</property> </product>
            <product> <value>0.139</value> <property>fcs/aileron-pos-rad</property> </product>
            <product> <value>0.013</value> <property>fcs/rudder-pos-rad</property> </product>
            <product> <value>0.0675</value> <property>fcs/tef-diff-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <sum>
            <value>-0.0637</value>
            <product> <value>-0.256</value> <difference> <property>aero/alpha-rad</property> <value>0.05235987755982989</value> </difference> </product>
            <product> <value>-3.72</value> <property>aero/ci2vel</property> <property>velocities/q-aero-rad_sec</property> </product>
            <product> <value>-0.92</value> <property>fcs/stabilator-pos-rad</property> </product>
            <product> <value>-0.15</value> <property>fcs/tef-sym-pos-rad</property> </product>
            <property>aeroelastic/delta-cm</property>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property>
          <sum>
            <product> <value>0.089</value> <property>aero/beta-rad</property> </product>
            <product> <value>0.075</value> <property>aero/bi2vel</property> <property>velocities/p-aero-rad_sec</property> </product>
            <product> <value>-0.439</value> <property>aero/bi2vel</property> <property>velocities/r-aero-rad_sec</property> </product>
            <product> <value>0.013</value> <property>fcs/aileron-pos-rad</property> </product>
            <product> <value>-0.078</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
  <external_reactions>
    <force name="engines" frame="BODY">
      <function> <property>propulsion/fa18/thrust-lbs</property> </function>
      <location unit="IN"> <x> 454.33 </x> <y> 0 </y> <z> 105.24 </z> </location>
      <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
    </force>
  </external_reactions>
</fdm_config>

<?xml version="1.0"?>
<!--
  Boeing 747-100/200 for the GARTEUR RECOVER benchmark (book ch. 7, Flight
  1862). Not JSBSim's bundled 747: authored from public data, every physical
  effect in a function, table or system that the CasADi back end compiles.

  What it is
    Rigid airframe, 6 DoF, with a stability-derivative build-up that keeps
    each control surface separate: four ailerons, four flight-spoiler groups,
    four elevator segments, the stabiliser, upper and lower rudder, flaps and
    gear; Mach and flap dependence; stall rounding to CL_max. Four JT9D-7J
    engines as thrust at the pylons (B747RECOVER-engines.xml), four hydraulic
    systems (-hydraulics.xml), surface actuators (-controls.xml).

  Sources
    * Heffley and Jewell, Aircraft Handling Qualities Data, NASA CR-2144
      (1972), section IX: reference geometry, the ten flight conditions FC1-10,
      the printed derivatives of FC1 (landing, flaps 30, gear down) and FC2
      (power approach, flaps 20), and the dimensional derivatives of FC3-10,
      read here as non-dimensional ones by inverting its appendix A relations
      (those at FC9 equal Etkin and Reid, Dynamics of Flight, 3rd ed., 1996,
      tables 6.1 and 6.6). Transcriptions were cross-checked between public
      copies; the table descriptions name the condition each number is from.
    * Roskam, Airplane Flight Dynamics and Automatic Flight Controls, part I,
      appendix B (747 cruise-low, M 0.65, 20,000 ft).
    * Hanke and Nordwall, The Simulation of a Jumbo Jet Transport Aircraft,
      vol. II, Boeing D6-30643 / NASA CR-114494 (1970): engine arms (lateral
      39.6 and 69.4 ft; below the CG 8.3 and 3.1 ft, revised data), thrust line
      2.5 deg up, engines toed in 2 deg.
    * Boeing D6-58236 (747 airplane characteristics) and FAA TCDS A20WE:
      engine stations 477 and 838 in, LEMAC 1168 in aft of the nose, MAC
      327.8 in.
  Frame: structural inches, x aft from the nose, y right, z up; CG and the
  aerodynamic reference at 25 % MAC (x = 1250 in), as CR-2144's data.

  Axes of the data
    Lift and drag are wind-axis coefficients. The lateral-directional
    derivatives of every source (CR-2144, Roskam, Etkin and Reid) are
    stability-axis ones: the rolling and yawing moments are summed about the
    stability axes, with the stability-axis rates p cos(alpha) + r sin(alpha)
    and r cos(alpha) - p sin(alpha), and rotated to the body axes by alpha;
    the wind-axis side force is set so that the body side force is the data's
    CY. Checked against CR-2144's body-axis table IX-8 (tests).
  Clean drag: CD0 + K CL^2 + compressibility drag (Lock's law above Korn's
    critical Mach), fitted to CR-2144's FC6 and FC10 trimmed drag
    (systems/B747RECOVER-aero-data.xml).

  Mass (docs/vehicles/B747RECOVER.md derives these)
    Operating empty 360,000 lb (public figures 358,000-385,000 lb for the
    -100/-200) including four pods and pylons of 12,500 lb (assumed; the
    JT9D-3 alone weighs 8,608 lb). Payload and fuel are point masses whose
    weights are parameters: inertia/payload-lbs (split fore/aft by
    inertia/payload-fore-fraction, which sets the CG) and inertia/fuel-lbs
    (four wing points). The airframe inertia is chosen so that 124,032 lb of
    payload and 80,000 lb of fuel give CR-2144's FC1/FC2 inertias at
    564,032 lb and 152,604 lb of fuel its FC3-10 inertias at 636,636 lb
    (Ixx, Iyy exact, Izz 1 % high).

  Failure channels (systems/B747RECOVER-failures.xml): hydraulic systems,
  engine separation, stuck ailerons and elevators, rudder and stabiliser
  runaways, loss of the fin, right-wing leading-edge damage.
  Navigation sensor faults (systems/navigation-sensors.xml): GNSS outage,
  satellites tracked, gyro bias steps (failures/gnss/..., failures/imu/...).
-->
<fdm_config name="B747RECOVER" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">
  <fileheader>
    <author>AFCS Lab</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>1.0</version>
    <description>Boeing 747-100/200, GARTEUR RECOVER benchmark aircraft, from public data</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2"> 5500 </wingarea>
    <wingspan unit="FT"> 195.68 </wingspan>
    <chord unit="FT"> 27.31 </chord>
    <location name="AERORP" unit="IN"> <x> 1250 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 260 </x> <y> -24 </y> <z> 120 </z> </location>
    <location name="VRP" unit="IN"> <x> 1250 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 4.62e6 </ixx>
    <iyy unit="SLUG*FT2"> 22.8e6 </iyy>
    <izz unit="SLUG*FT2"> 26.6e6 </izz>
    <!-- JSBSim's ixz is -integral(x z dm); CR-2144's body-axis Ixz is +0.870e6 -->
    <ixz unit="SLUG*FT2"> -0.829e6 </ixz>
    <emptywt unit="LBS"> 310000 </emptywt>
    <location name="CG" unit="IN"> <x> 1250 </x> <y> 0 </y> <z> 0 </z> </location>
    <!-- 0-3: engine pods and pylons 1-4 (weights written by B747RECOVER-engines.xml) -->
    <pointmass name="engine 1">
      <weight unit="LBS"> 12500 </weight>
      <location unit="IN"> <x> 1435 </x> <y> -838 </y> <z> -37.2 </z> </location>
    </pointmass>
    <pointmass name="engine 2">
      <weight unit="LBS"> 12500 </weight>
      <location unit="IN"> <x> 1104 </x> <y> -477 </y> <z> -99.6 </z> </location>
    </pointmass>
    <pointmass name="engine 3">
      <weight unit="LBS"> 12500 </weight>
      <location unit="IN"> <x> 1104 </x> <y> 477 </y> <z> -99.6 </z> </location>
    </pointmass>
    <pointmass name="engine 4">
      <weight unit="LBS"> 12500 </weight>
      <location unit="IN"> <x> 1435 </x> <y> 838 </y> <z> -37.2 </z> </location>
    </pointmass>
    <!-- 4-7: fuel, a quarter each (weights written by B747RECOVER-mass.xml) -->
    <pointmass name="fuel left fore">
      <weight unit="LBS"> 20000 </weight>
      <location unit="IN"> <x> 1024.4 </x> <y> -505.2 </y> <z> 0 </z> </location>
    </pointmass>
    <pointmass name="fuel left aft">
      <weight unit="LBS"> 20000 </weight>
      <location unit="IN"> <x> 1475.6 </x> <y> -505.2 </y> <z> 0 </z> </location>
    </pointmass>
    <pointmass name="fuel right fore">
      <weight unit="LBS"> 20000 </weight>
      <location unit="IN"> <x> 1024.4 </x> <y> 505.2 </y> <z> 0 </z> </location>
    </pointmass>
    <pointmass name="fuel right aft">
      <weight unit="LBS"> 20000 </weight>
      <location unit="IN"> <x> 1475.6 </x> <y> 505.2 </y> <z> 0 </z> </location>
    </pointmass>
    <!-- 8-9: payload fore and aft (weights written by B747RECOVER-mass.xml) -->
    <pointmass name="payload fore">
      <weight unit="LBS"> 62016 </weight>
      <location unit="IN"> <x> 698 </x> <y> 0 </y> <z> 60 </z> </location>
    </pointmass>
    <pointmass name="payload aft">
      <weight unit="LBS"> 62016 </weight>
      <location unit="IN"> <x> 1802 </x> <y> 0 </y> <z> 60 </z> </location>
    </pointmass>
  </mass_balance>
  <ground_reactions>
    <!-- For resting and ground handling only: the benchmark ends at the
         threshold (no model of the damaged aircraft in ground effect). Wheel
         base 84 ft, main track 36 ft (747-100 dimensions); CG 13.3 ft above the
         ground; stiffness and damping assumed. -->
    <contact type="BOGEY" name="nose">
      <location unit="IN"> <x> 258 </x> <y> 0 </y> <z> -160 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 60000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 20000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> NONE </brake_group> <retractable>1</retractable>
    </contact>
    <contact type="BOGEY" name="main left">
      <location unit="IN"> <x> 1266 </x> <y> -216 </y> <z> -160 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 400000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 80000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> LEFT </brake_group> <retractable>1</retractable>
    </contact>
    <contact type="BOGEY" name="main right">
      <location unit="IN"> <x> 1266 </x> <y> 216 </y> <z> -160 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 400000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 80000 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> RIGHT </brake_group> <retractable>1</retractable>
    </contact>
  </ground_reactions>
  <propulsion/>
  <system file="B747RECOVER-failures"/>
  <system file="B747RECOVER-mass"/>
  <system file="B747RECOVER-hydraulics"/>
  <system file="B747RECOVER-controls"/>
  <system file="B747RECOVER-engines"/>
  <system file="B747RECOVER-aero-data"/>
  <system file="navigation-sensors"/>
  <external_reactions>
    <!-- thrust at the pylons: inclined 2.5 deg up, toed in 2 deg (CR-114494) -->
    <force name="engine1" frame="BODY">
      <function> <property>propulsion/engine[1]/thrust-lbs</property> </function>
      <location unit="IN"> <x> 1435 </x> <y> -838 </y> <z> -37.2 </z> </location>
      <direction> <x> 0.99844 </x> <y> 0.03487 </y> <z> -0.04360 </z> </direction>
    </force>
    <force name="engine2" frame="BODY">
      <function> <property>propulsion/engine[2]/thrust-lbs</property> </function>
      <location unit="IN"> <x> 1104 </x> <y> -477 </y> <z> -99.6 </z> </location>
      <direction> <x> 0.99844 </x> <y> 0.03487 </y> <z> -0.04360 </z> </direction>
    </force>
    <force name="engine3" frame="BODY">
      <function> <property>propulsion/engine[3]/thrust-lbs</property> </function>
      <location unit="IN"> <x> 1104 </x> <y> 477 </y> <z> -99.6 </z> </location>
      <direction> <x> 0.99844 </x> <y> -0.03487 </y> <z> -0.04360 </z> </direction>
    </force>
    <force name="engine4" frame="BODY">
      <function> <property>propulsion/engine[4]/thrust-lbs</property> </function>
      <location unit="IN"> <x> 1435 </x> <y> 838 </y> <z> -37.2 </z> </location>
      <direction> <x> 0.99844 </x> <y> -0.03487 </y> <z> -0.04360 </z> </direction>
    </force>
  </external_reactions>
  <aerodynamics>
    <function name="aero/b747/CL0-clean">
      <description>clean CL at zero alpha: CL_trim - CLa alpha_trim at FC5, FC6, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    0.13
          0.5    0.13
          0.65   0.2
          0.8    0.26
          0.9    0.28
        </tableData> </table>
     
    </function>
    <function name="aero/b747/CLa-clean">
      <description>CL_alpha per rad, FC5 (M0.5), FC6 (M0.65), FC9 (M0.8), FC10 (M0.9)</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    4.65
          0.5    4.65
          0.65   4.49
          0.8    4.88
          0.9    5.54
        </tableData> </table>
     
    </function>
    <function name="aero/b747/CLq">
      <description>CL_q per c/2V: FC2 (M0.25), FC5, FC6, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    5.4
          0.5    5.1
          0.65   5
          0.8    5.9
          0.9    6.9
        </tableData> </table>
     
    </function>
    <function name="aero/b747/CLde">
      <description>CL per rad of mean elevator: FC2, Roskam cruise-low, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    0.338
          0.65   0.32
          0.8    0.364
          0.9    0.299
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Cma-clean">
      <description>Cm_alpha per rad: FC5, FC6, FC9, FC10 (FC9 equals Etkin and Reid table 6.1)</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    -1.15
          0.5    -1.15
          0.65   -0.98
          0.8    -1.02
          0.9    -1.62
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Cmad">
      <description>Cm_alphadot per c/2V: FC2, FC5, FC6, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    -3.2
          0.5    -3.2
          0.65   -3.9
          0.8    -6.4
          0.9    -8.8
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Cmq-clean">
      <description>Cm_q per c/2V: FC2, FC5, FC6, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    -20.8
          0.5    -20.7
          0.65   -20.2
          0.8    -23.9
          0.9    -25.2
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Cmde">
      <description>Cm per rad of mean elevator: FC2, Roskam cruise-low, FC9, FC10</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    -1.34
          0.65   -1.3
          0.8    -1.444
          0.9    -1.2
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Clb-clean">
      <description>Cl_beta per rad, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   -0.175
          0.65   -0.17
          0.8    -0.28
          0.9    -0.095
        </tableData> </table>
    </function>
    <function name="aero/b747/Cnb-clean">
      <description>Cn_beta per rad, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   0.144
          0.65   0.165
          0.8    0.195
          0.9    0.21
        </tableData> </table>
    </function>
    <function name="aero/b747/CYb-clean">
      <description>CY_b per rad, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   -0.861
          0.65   -0.876
          0.8    -0.878
          0.9    -0.848
        </tableData> </table>
    </function>
    <function name="aero/b747/Clp-clean">
      <description>Cl_p per b/2V, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   -0.318
          0.65   -0.32
          0.8    -0.33
          0.9    -0.3
        </tableData> </table>
    </function>
    <function name="aero/b747/Cnp-clean">
      <description>Cn_p per b/2V, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   -0.032
          0.65   -0.037
          0.8    -0.04
          0.9    0.023
        </tableData> </table>
    </function>
    <function name="aero/b747/Clr-clean">
      <description>Cl_r per b/2V, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   0.12
          0.65   0.137
          0.8    0.304
          0.9    0.195
        </tableData> </table>
    </function>
    <function name="aero/b747/Cnr-clean">
      <description>Cn_r per b/2V, stability axes, CR-2144 table IX-8 inverted at FC3 (SL, M 0.45), FC6 (20,000 ft, M 0.65), FC9 and FC10 (40,000 ft, M 0.8, 0.9); clamped below M 0.45</description>
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.45   -0.2045
          0.65   -0.224
          0.8    -0.274
          0.9    -0.278
        </tableData> </table>
    </function>
    <function name="aero/b747/Cndr">
      <description>Cn per rad of both rudders: FC2, Roskam cruise-low, Etkin and Reid table 6.6</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    -0.109
          0.65   -0.1
          0.8    -0.1257
          0.9    -0.1257
        </tableData> </table>
     
    </function>
    <function name="aero/b747/CYdr">
      <description>CY per rad of both rudders: FC2, Roskam cruise-low, Etkin and Reid table 6.6</description>
      
        <table> <independentVar>velocities/mach</independentVar>
        <tableData>
          0.2    0.175
          0.65   0.12
          0.8    0.1146
          0.9    0.1146
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCL0-flap">
      <description>flap lift at zero alpha: FC2 and FC1 CL - CLa alpha less the clean 0.13</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     0.41
          30     0.79
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCLa-flap">
      <description>FC2 5.70 and FC1 5.67 less the clean 4.65</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     1.05
          30     1.02
        </tableData> </table>
     
    </function>
    <function name="aero/b747/CLmax">
      <description>maximum lift: FC2 at 1.4 Vs and FC1 at 1.2 Vs (CR-2144 Fig. IX-1, Etkin and Reid app. E); clean 1.35 assumed</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      1.35
          20     2.18
          30     2.53
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCD0-flap">
      <description>flap drag at zero lift: FC2 and FC1 trim CD less K CL^2 (K from CD_alpha), less 0.020 gear at FC1, less the clean CD0 0.0156</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     0.0223
          30     0.0521
        </tableData> </table>
     
    </function>
    <function name="aero/b747/K-induced">
      <description>induced drag factor K = CD_alpha / (2 CL CL_alpha): FC5, FC2, FC1</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0.059
          20     0.052
          30     0.0566
        </tableData> </table>
     
    </function>
    <function name="aero/b747/Cm0">
      <description>Cm at zero alpha, elevator and stabiliser: FC2 trims with stabiliser -2.1 deg (CR-2144); clean and flaps 30 assumed (cruise trims near -1 deg)</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0.035
          20     0.0264
          30     -0.024
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCma-flap">
      <description>FC2 -1.26 and FC1 -1.45 less the clean -1.15</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.11
          30     -0.3
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCmq-flap">
      <description>FC1 -21.4 less FC2 -20.8</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     0
          30     -0.6
        </tableData> </table>
     
    </function>
    <function name="aero/b747/dCYb-flap">
      <description>CY_b flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.099
          30     -0.219
        </tableData> </table>
    </function>
    <function name="aero/b747/dClb-flap">
      <description>Cl_b flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.046
          30     -0.106
        </tableData> </table>
    </function>
    <function name="aero/b747/dCnb-flap">
      <description>Cn_b flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     0.006
          30     0.04
        </tableData> </table>
    </function>
    <function name="aero/b747/dClp-flap">
      <description>Cl_p flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.132
          30     -0.184
        </tableData> </table>
    </function>
    <function name="aero/b747/dCnp-flap">
      <description>Cn_p flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.089
          30     -0.19
        </tableData> </table>
    </function>
    <function name="aero/b747/dClr-flap">
      <description>Cl_r flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.019
          30     0.075
        </tableData> </table>
    </function>
    <function name="aero/b747/dCnr-flap">
      <description>Cn_r flap increment, stability axes: CR-2144 tables IX-1 (FC1, flaps 30) and IX-2 (FC2, flaps 20) less the clean value of FC3</description>
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0
          20     -0.0955
          30     -0.1555
        </tableData> </table>
    </function>
    <function name="aero/b747/Clda-outboard">
      <description>Cl per rad of (left - right) outboard aileron: FC2 0.0461 and FC1 0.053 less the inboard share</description>
      
        <table> <independentVar>fcs/flap-pos-deg</independentVar>
        <tableData>
          0      0.031
          20     0.031
          30     0.038
        </tableData> </table>
     
    </function>
    <function name="aero/b747/elevator-mean-rad">
      <description>mean of the four elevator segments (equal effectiveness assumed)</description>
      <product> <value>0.25</value> <sum> <property>fcs/elevator-left-inboard-pos-rad</property> <property>fcs/elevator-left-outboard-pos-rad</property> <property>fcs/elevator-right-inboard-pos-rad</property> <property>fcs/elevator-right-outboard-pos-rad</property> </sum> </product>
    </function>
    <function name="aero/b747/rudder-mean-rad">
      <description>mean of upper and lower rudder (equal effectiveness assumed)</description>
      <product> <value>0.5</value> <sum> <property>fcs/rudder-upper-pos-rad</property> <property>fcs/rudder-lower-pos-rad</property> </sum> </product>
    </function>
    <function name="aero/b747/CL0">
      <sum> <property>aero/b747/CL0-clean</property> <property>aero/b747/dCL0-flap</property> </sum>
    </function>
    <function name="aero/b747/CLa">
      <sum> <property>aero/b747/CLa-clean</property> <property>aero/b747/dCLa-flap</property> </sum>
    </function>
    <function name="aero/b747/alpha-knee-rad">
      <description>start of the stall rounding: CL_max is reached 0.06 rad later</description>
      <quotient> <difference> <property>aero/b747/CLmax</property> <sum> <property>aero/b747/CL0</property> <product> <value>0.03</value> <property>aero/b747/CLa</property> </product> </sum> </difference> <property>aero/b747/CLa</property> </quotient>
    </function>
    <function name="aero/b747/alpha-over-knee-rad">
      <difference> <property>aero/alpha-rad</property> <property>aero/b747/alpha-knee-rad</property> </difference>
    </function>
    <function name="aero/b747/stall-loss-rad">
      <description>lift lost, as alpha: quadratic rounding to CL_max over 0.06 rad, then CL falls at half the lift slope to 0.25 rad past the knee, then stays flat (shape assumed)</description>
      <table> <independentVar>aero/b747/alpha-over-knee-rad</independentVar>
        <tableData>
          -1     0
           0     0
           0.01  0.000833
           0.02  0.003333
           0.03  0.0075
           0.04  0.013333
           0.05  0.020833
           0.06  0.03
           0.25  0.315
           1.00  1.065
        </tableData> </table>
    </function>
    <function name="aero/b747/CL-wing">
      <sum> <property>aero/b747/CL0</property> <product> <property>aero/b747/CLa</property> <difference> <property>aero/alpha-rad</property> <property>aero/b747/stall-loss-rad</property> </difference> </product> </sum>
    </function>
    <function name="aero/b747/CL-static">
      <description>lift coefficient of the surfaces' positions; the induced drag follows it</description>
      <sum> <property>aero/b747/CL-wing</property> <product> <property>aero/b747/CLde</property> <property>aero/b747/elevator-mean-rad</property> </product> <product> <property>aero/b747/CLih</property> <property>fcs/stabilizer-pos-rad</property> </product> <product> <property>aero/b747/CL-spoiler</property> <sum> <sum> <property>fcs/spoiler-left-outboard-pos-rad</property> <property>fcs/spoiler-left-inboard-pos-rad</property> </sum> <sum> <property>fcs/spoiler-right-outboard-pos-rad</property> <property>fcs/spoiler-right-inboard-pos-rad</property> </sum> </sum> </product> <product> <property>aero/b747/damage-CL</property> <property>failures/wing-right/leading-edge-damage</property> </product> </sum>
    </function>
    <function name="aero/b747/CL">
      <description>total lift coefficient</description>
      <sum> <property>aero/b747/CL-static</property> <product> <property>aero/b747/CLq</property> <property>velocities/q-aero-rad_sec</property> <property>aero/ci2vel</property> </product> <product> <property>aero/b747/CLad</property> <property>aero/alphadot-rad_sec</property> <property>aero/ci2vel</property> </product> </sum>
    </function>
    <function name="aero/b747/CD-wave">
      <description>compressibility drag: Lock's fourth-power law above the critical Mach of Korn's equation, which falls 0.2 per unit of lift coefficient (systems/B747RECOVER-aero-data.xml)</description>
      <product> <property>aero/b747/wave-drag-factor</property>
        <pow>
          <max> <value>0</value>
            <difference> <property>velocities/mach</property>
              <difference> <property>aero/b747/Mcrit-CL0</property> <product> <property>aero/b747/Mcrit-per-CL</property> <property>aero/b747/CL-static</property> </product> </difference>
            </difference>
          </max>
          <value>4</value>
        </pow>
      </product>
    </function>
    <function name="aero/b747/CD">
      <description>total drag coefficient</description>
      <sum> <property>aero/b747/CD0-clean</property> <property>aero/b747/CD-wave</property> <property>aero/b747/dCD0-flap</property> <product> <property>aero/b747/CD-gear</property> <property>gear/gear-pos-norm</property> </product> <product> <property>aero/b747/K-induced</property> <property>aero/b747/CL-static</property> <property>aero/b747/CL-static</property> </product> <product> <property>aero/b747/CD-beta2</property> <property>aero/beta-rad</property> <property>aero/beta-rad</property> </product> <product> <property>aero/b747/CD-spoiler</property> <sum> <sum> <property>fcs/spoiler-left-outboard-pos-rad</property> <property>fcs/spoiler-left-inboard-pos-rad</property> </sum> <sum> <property>fcs/spoiler-right-outboard-pos-rad</property> <property>fcs/spoiler-right-inboard-pos-rad</property> </sum> </sum> </product> <product> <property>aero/b747/damage-CD</property> <property>failures/wing-right/leading-edge-damage</property> </product> </sum>
    </function>
    <function name="aero/b747/CYb">
      <description>CY_beta with flap increments; the fin carries -0.60 of it (assumption)</description>
      <sum> <property>aero/b747/CYb-clean</property> <property>aero/b747/dCYb-flap</property> <product> <value>0.6</value> <property>failures/vertical-tail/lost</property> </product> </sum>
    </function>
    <function name="aero/b747/Cnb">
      <description>Cn_beta; the fin carries 0.25 of it, the wing-body alone is unstable (assumption)</description>
      <sum> <property>aero/b747/Cnb-clean</property> <property>aero/b747/dCnb-flap</property> <product> <value>-0.25</value> <property>failures/vertical-tail/lost</property> </product> </sum>
    </function>
    <function name="aero/b747/Clb">
      <description>Cl_beta; the fin carries -0.04 of it (assumption)</description>
      <sum> <property>aero/b747/Clb-clean</property> <property>aero/b747/dClb-flap</property> <product> <value>0.04</value> <property>failures/vertical-tail/lost</property> </product> </sum>
    </function>
    <function name="aero/b747/Clp">
      <sum> <property>aero/b747/Clp-clean</property> <property>aero/b747/dClp-flap</property> </sum>
    </function>
    <function name="aero/b747/Cnp">
      <sum> <property>aero/b747/Cnp-clean</property> <property>aero/b747/dCnp-flap</property> </sum>
    </function>
    <function name="aero/b747/Cnr-total">
      <description>Cn_r; the fin carries -0.20 of it (assumption)</description>
      <sum> <property>aero/b747/Cnr-clean</property> <property>aero/b747/dCnr-flap</property> <product> <value>0.2</value> <property>failures/vertical-tail/lost</property> </product> </sum>
    </function>
    <function name="aero/b747/Clr">
      <sum> <property>aero/b747/Clr-clean</property> <property>aero/b747/dClr-flap</property> </sum>
    </function>
    <function name="aero/b747/rudder-effective-rad">
      <description>rudder deflection that acts: none of a lost fin's</description>
      <product> <property>aero/b747/rudder-mean-rad</property> <difference> <value>1</value> <property>failures/vertical-tail/lost</property> </difference> </product>
    </function>
    <function name="aero/b747/p-stab-hat">
      <description>roll rate about the stability x axis, per b/2V: p cos(alpha) + r sin(alpha)</description>
      <product> <property>aero/bi2vel</property> <sum> <product> <property>velocities/p-aero-rad_sec</property> <cos> <property>aero/alpha-rad</property> </cos> </product> <product> <property>velocities/r-aero-rad_sec</property> <sin> <property>aero/alpha-rad</property> </sin> </product> </sum> </product>
    </function>
    <function name="aero/b747/r-stab-hat">
      <description>yaw rate about the stability z axis, per b/2V: r cos(alpha) - p sin(alpha)</description>
      <product> <property>aero/bi2vel</property> <difference> <product> <property>velocities/r-aero-rad_sec</property> <cos> <property>aero/alpha-rad</property> </cos> </product> <product> <property>velocities/p-aero-rad_sec</property> <sin> <property>aero/alpha-rad</property> </sin> </product> </difference> </product>
    </function>
    <function name="aero/b747/Cl-stab">
      <description>rolling moment coefficient about the stability x axis: every lateral derivative is a stability-axis one (CR-2144's, Roskam's, Etkin and Reid's)</description>
      <sum> <product> <property>aero/b747/Clb</property> <property>aero/beta-rad</property> </product> <product> <property>aero/b747/Clp</property> <property>aero/b747/p-stab-hat</property> </product> <product> <property>aero/b747/Clr</property> <property>aero/b747/r-stab-hat</property> </product> <product> <property>aero/b747/Clda-inboard</property> <difference> <property>fcs/aileron-left-inboard-pos-rad</property> <property>fcs/aileron-right-inboard-pos-rad</property> </difference> </product> <product> <property>aero/b747/Clda-outboard</property> <difference> <property>fcs/aileron-left-outboard-pos-rad</property> <property>fcs/aileron-right-outboard-pos-rad</property> </difference> </product> <product> <property>aero/b747/Cl-spoiler</property> <difference> <sum> <property>fcs/spoiler-right-outboard-pos-rad</property> <property>fcs/spoiler-right-inboard-pos-rad</property> </sum> <sum> <property>fcs/spoiler-left-outboard-pos-rad</property> <property>fcs/spoiler-left-inboard-pos-rad</property> </sum> </difference> </product> <product> <property>aero/b747/Cldr</property> <property>aero/b747/rudder-effective-rad</property> </product> <product> <property>aero/b747/damage-Cl</property> <property>failures/wing-right/leading-edge-damage</property> </product> </sum>
    </function>
    <function name="aero/b747/Cn-stab">
      <description>yawing moment coefficient about the stability z axis</description>
      <sum> <product> <property>aero/b747/Cnb</property> <property>aero/beta-rad</property> </product> <product> <property>aero/b747/Cnp</property> <property>aero/b747/p-stab-hat</property> </product> <product> <property>aero/b747/Cnr-total</property> <property>aero/b747/r-stab-hat</property> </product> <product> <property>aero/b747/Cnda-ratio</property> <sum> <product> <property>aero/b747/Clda-inboard</property> <difference> <property>fcs/aileron-left-inboard-pos-rad</property> <property>fcs/aileron-right-inboard-pos-rad</property> </difference> </product> <product> <property>aero/b747/Clda-outboard</property> <difference> <property>fcs/aileron-left-outboard-pos-rad</property> <property>fcs/aileron-right-outboard-pos-rad</property> </difference> </product> </sum> </product> <product> <property>aero/b747/Cn-spoiler</property> <difference> <sum> <property>fcs/spoiler-right-outboard-pos-rad</property> <property>fcs/spoiler-right-inboard-pos-rad</property> </sum> <sum> <property>fcs/spoiler-left-outboard-pos-rad</property> <property>fcs/spoiler-left-inboard-pos-rad</property> </sum> </difference> </product> <product> <property>aero/b747/Cndr</property> <property>aero/b747/rudder-effective-rad</property> </product> <product> <property>aero/b747/damage-Cn</property> <property>failures/wing-right/leading-edge-damage</property> </product> </sum>
    </function>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <description>drag</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>aero/b747/CD</property> </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <description>wind-axis side force S such that the body-axis side force S cos(beta) - D sin(beta) is the stability-axis CY of the data</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <quotient>
            <sum> <product> <property>aero/b747/CYb</property> <property>aero/beta-rad</property> </product> <product> <property>aero/b747/CYdr</property> <property>aero/b747/rudder-effective-rad</property> </product> <product> <property>aero/b747/CD</property> <sin> <property>aero/beta-rad</property> </sin> </product> </sum>
            <cos> <property>aero/beta-rad</property> </cos>
          </quotient>
        </product>
      </function>
    </axis>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <description>lift</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>aero/b747/CL</property> </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <description>rolling moment about the body x axis: the stability-axis moments rotated by alpha</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property> <difference> <product> <property>aero/b747/Cl-stab</property> <cos> <property>aero/alpha-rad</property> </cos> </product> <product> <property>aero/b747/Cn-stab</property> <sin> <property>aero/alpha-rad</property> </sin> </product> </difference> </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <description>pitching moment</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property> <sum> <property>aero/b747/Cm0</property> <product> <sum> <property>aero/b747/Cma-clean</property> <property>aero/b747/dCma-flap</property> </sum> <property>aero/alpha-rad</property> </product> <product> <property>aero/b747/Cmde</property> <property>aero/b747/elevator-mean-rad</property> </product> <product> <property>aero/b747/Cmih</property> <property>fcs/stabilizer-pos-rad</property> </product> <product> <sum> <property>aero/b747/Cmq-clean</property> <property>aero/b747/dCmq-flap</property> </sum> <product> <property>velocities/q-aero-rad_sec</property> <property>aero/ci2vel</property> </product> </product> <product> <property>aero/b747/Cmad</property> <property>aero/alphadot-rad_sec</property> <property>aero/ci2vel</property> </product> <product> <property>aero/b747/damage-Cm</property> <property>failures/wing-right/leading-edge-damage</property> </product> </sum> </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <description>yawing moment about the body z axis: the stability-axis moments rotated by alpha</description>
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property> <sum> <product> <property>aero/b747/Cl-stab</property> <sin> <property>aero/alpha-rad</property> </sin> </product> <product> <property>aero/b747/Cn-stab</property> <cos> <property>aero/alpha-rad</property> </cos> </product> </sum> </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>

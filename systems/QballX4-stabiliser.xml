<?xml version="1.0"?>
<!--
  Qball-X4 on-board stabiliser: altitude hold and attitude hold, written in
  JSBSim XML so that a plain `jsbsim` script run can fly the vehicle.

  role="flight-control" marks it as an on-board law: the CasADi back end
  leaves it out of a bare-airframe model (afcs.model.load(..., bare=True)).
  Engage with ap/qballx4/engage = 1; it then drives the four PWM commands
  (systems/QballX4-motors.xml selects it as the command source). Its
  channels run only while engaged (execute=), so a run that flies a law of
  its own does not pay for them: they were 3 of the 13 us of a JSBSim step
  when they ran always. The CasADi back end leaves them out likewise (the
  compiled model is the vehicle as loaded, disengaged). Inputs:
    ap/qballx4/altitude-setpoint-m   height of the centre of mass above ground
    ap/qballx4/phi-setpoint-rad, theta-setpoint-rad, psi-setpoint-rad
  The altitude setpoint is rate limited to 0.5 m/s, which makes a step a
  climb and keeps the rotors out of saturation at take-off; the altitude
  integral holds while the reference moves (no wind-up in the climb).

  Structure: PID on each of altitude, roll, pitch, yaw producing a vertical
  acceleration and three angular accelerations; these are scaled by the mass
  and inertias from the model and mixed into rotor thrusts by inverting eq. (8)
  of ch. 5 with the arm length and torque ratio read from the model, then
  divided by K for the PWM (eq. 9). Gains: attitude w_n = 6 rad/s, zeta 0.8
  with integral 20 s^-3 (closed-loop poles with the 15 rad/s motor lag:
  -4.6 +/- 8.1j, -5.2, -0.67); altitude 6 s^-2, 4 s^-1, 3 s^-3 (poles -9.7,
  -2.5, -1.7, -1.1), its derivative acting on the reference rate minus the
  climb rate.
  The roll and pitch integrators trim out a rotor fault's moment; the
  altitude integrator trims out a thrust loss. Disengaged, the channels do
  not run: the integrators keep their values and take up from them when the
  stabiliser is engaged again (a hold on "not engaged" could never act
  inside a channel that runs only while engaged).
-->
<system name="QballX4-stabiliser" role="flight-control">
  <property value="0">ap/qballx4/altitude-setpoint-m</property>
  <property value="0">ap/qballx4/phi-setpoint-rad</property>
  <property value="0">ap/qballx4/theta-setpoint-rad</property>
  <property value="0">ap/qballx4/psi-setpoint-rad</property>
  <property value="6">ap/qballx4/altitude-kp</property>
  <property value="4">ap/qballx4/altitude-kd</property>
  <property value="3">ap/qballx4/altitude-ki</property>
  <property value="36">ap/qballx4/attitude-kp</property>
  <property value="9.6">ap/qballx4/attitude-kd</property>
  <property value="20">ap/qballx4/attitude-ki</property>
  <property value="16">ap/qballx4/yaw-kp</property>
  <property value="6">ap/qballx4/yaw-kd</property>
  <property value="4">ap/qballx4/yaw-ki</property>

  <channel name="stabiliser state" execute="ap/qballx4/engage">
    <actuator name="altitude-reference">
      <input>ap/qballx4/altitude-setpoint-m</input>
      <rate_limit>0.5</rate_limit>
      <output>ap/qballx4/altitude-reference-m</output>
    </actuator>
  </channel>

  <channel name="altitude hold" execute="ap/qballx4/engage">
    <fcs_function name="altitude-error">
      <function>
        <difference>
          <property>ap/qballx4/altitude-reference-m</property>
          <product> <property>position/h-agl-ft</property> <value>0.3048</value> </product>
        </difference>
      </function>
      <output>ap/qballx4/altitude-error-m</output>
    </fcs_function>
    <!-- Conditional integration (anti-windup): the integral holds while the
         rate-limited reference is still moving, so a climb does not wind it up. -->
    <fcs_function name="altitude-error-for-integral">
      <function>
        <ifthen>
          <lt>
            <abs> <difference> <property>ap/qballx4/altitude-setpoint-m</property> <property>ap/qballx4/altitude-reference-m</property> </difference> </abs>
            <value>0.001</value>
          </lt>
          <property>ap/qballx4/altitude-error-m</property>
          <value>0</value>
        </ifthen>
      </function>
      <output>ap/qballx4/altitude-error-for-integral-m</output>
    </fcs_function>
    <integrator name="altitude-error-integral">
      <input>ap/qballx4/altitude-error-for-integral-m</input>
      <c1>1</c1>
      <clipto> <min>-2</min> <max>2</max> </clipto>
      <output>ap/qballx4/altitude-error-integral-m_sec</output>
    </integrator>
    <!-- Rate of the rate-limited reference (0.5 m/s while it moves). -->
    <fcs_function name="altitude-reference-rate">
      <function>
        <max> <value>-0.5</value> <min> <value>0.5</value>
          <quotient>
            <difference> <property>ap/qballx4/altitude-setpoint-m</property> <property>ap/qballx4/altitude-reference-m</property> </difference>
            <max> <property>simulation/dt</property> <value>1e-6</value> </max>
          </quotient>
        </min> </max>
      </function>
      <output>ap/qballx4/altitude-reference-rate-mps</output>
    </fcs_function>
    <!-- Total thrust = m (g + a) / (cos phi cos theta), N. -->
    <fcs_function name="thrust-total">
      <function>
        <quotient>
          <product>
            <property>inertia/mass-slugs</property> <value>14.59390294</value>
            <sum>
              <product> <property>accelerations/gravity-ft_sec2</property> <value>0.3048</value> </product>
              <product> <property>ap/qballx4/altitude-kp</property> <property>ap/qballx4/altitude-error-m</property> </product>
              <product> <property>ap/qballx4/altitude-kd</property>
                <difference> <property>ap/qballx4/altitude-reference-rate-mps</property> <product> <value>0.3048</value> <property>velocities/h-dot-fps</property> </product> </difference>
              </product>
              <product> <property>ap/qballx4/altitude-ki</property> <property>ap/qballx4/altitude-error-integral-m_sec</property> </product>
            </sum>
          </product>
          <max> <value>0.5</value> <product> <cos><property>attitude/phi-rad</property></cos> <cos><property>attitude/theta-rad</property></cos> </product> </max>
        </quotient>
      </function>
      <output>ap/qballx4/thrust-total-N</output>
    </fcs_function>
  </channel>

  <channel name="attitude hold" execute="ap/qballx4/engage">
    <fcs_function name="phi-error">
      <function> <difference> <property>ap/qballx4/phi-setpoint-rad</property> <property>attitude/phi-rad</property> </difference> </function>
      <output>ap/qballx4/phi-error-rad</output>
    </fcs_function>
    <fcs_function name="theta-error">
      <function> <difference> <property>ap/qballx4/theta-setpoint-rad</property> <property>attitude/theta-rad</property> </difference> </function>
      <output>ap/qballx4/theta-error-rad</output>
    </fcs_function>
    <fcs_function name="psi-error">
      <function>
        <atan2>
          <sin> <difference> <property>ap/qballx4/psi-setpoint-rad</property> <property>attitude/psi-rad</property> </difference> </sin>
          <cos> <difference> <property>ap/qballx4/psi-setpoint-rad</property> <property>attitude/psi-rad</property> </difference> </cos>
        </atan2>
      </function>
      <output>ap/qballx4/psi-error-rad</output>
    </fcs_function>
    <integrator name="phi-error-integral">
      <input>ap/qballx4/phi-error-rad</input> <c1>1</c1>
      <clipto> <min>-0.5</min> <max>0.5</max> </clipto>
      <output>ap/qballx4/phi-error-integral-rad_sec</output>
    </integrator>
    <integrator name="theta-error-integral">
      <input>ap/qballx4/theta-error-rad</input> <c1>1</c1>
      <clipto> <min>-0.5</min> <max>0.5</max> </clipto>
      <output>ap/qballx4/theta-error-integral-rad_sec</output>
    </integrator>
    <integrator name="psi-error-integral">
      <input>ap/qballx4/psi-error-rad</input> <c1>1</c1>
      <clipto> <min>-1</min> <max>1</max> </clipto>
      <output>ap/qballx4/psi-error-integral-rad_sec</output>
    </integrator>
    <!-- Body moments, N m: J (kp e - kd rate + ki int e). -->
    <fcs_function name="roll-moment">
      <function>
        <product> <property>inertia/ixx-slugs_ft2</property> <value>1.355817948</value>
          <sum>
            <product> <property>ap/qballx4/attitude-kp</property> <property>ap/qballx4/phi-error-rad</property> </product>
            <product> <value>-1</value> <property>ap/qballx4/attitude-kd</property> <property>velocities/p-rad_sec</property> </product>
            <product> <property>ap/qballx4/attitude-ki</property> <property>ap/qballx4/phi-error-integral-rad_sec</property> </product>
          </sum>
        </product>
      </function>
      <output>ap/qballx4/roll-moment-Nm</output>
    </fcs_function>
    <fcs_function name="pitch-moment">
      <function>
        <product> <property>inertia/iyy-slugs_ft2</property> <value>1.355817948</value>
          <sum>
            <product> <property>ap/qballx4/attitude-kp</property> <property>ap/qballx4/theta-error-rad</property> </product>
            <product> <value>-1</value> <property>ap/qballx4/attitude-kd</property> <property>velocities/q-rad_sec</property> </product>
            <product> <property>ap/qballx4/attitude-ki</property> <property>ap/qballx4/theta-error-integral-rad_sec</property> </product>
          </sum>
        </product>
      </function>
      <output>ap/qballx4/pitch-moment-Nm</output>
    </fcs_function>
    <fcs_function name="yaw-moment">
      <function>
        <product> <property>inertia/izz-slugs_ft2</property> <value>1.355817948</value>
          <sum>
            <product> <property>ap/qballx4/yaw-kp</property> <property>ap/qballx4/psi-error-rad</property> </product>
            <product> <value>-1</value> <property>ap/qballx4/yaw-kd</property> <property>velocities/r-rad_sec</property> </product>
            <product> <property>ap/qballx4/yaw-ki</property> <property>ap/qballx4/psi-error-integral-rad_sec</property> </product>
          </sum>
        </product>
      </function>
      <output>ap/qballx4/yaw-moment-Nm</output>
    </fcs_function>
  </channel>

  <!-- Inverse of eq. (8) in JSBSim body axes (roll L(T3-T4), pitch L(T2-T1),
       yaw c(T3+T4-T1-T2), c = K_psi/K), the arm L read from the front
       rotor's location (-location-x-in of rotor2, in inches: 2L = -0.0508 x it),
       then u_i = T_i / K. -->
  <channel name="mixer" execute="ap/qballx4/engage">
    <fcs_function name="mixer-collective">
      <function> <quotient> <property>ap/qballx4/thrust-total-N</property> <value>4</value> </quotient> </function>
      <output>ap/qballx4/mixer/collective-N</output>
    </fcs_function>
    <fcs_function name="mixer-roll">
      <function> <quotient> <property>ap/qballx4/roll-moment-Nm</property> <product> <value>-0.0508</value> <property>external_reactions/rotor2/location-x-in</property> </product> </quotient> </function>
      <output>ap/qballx4/mixer/roll-N</output>
    </fcs_function>
    <fcs_function name="mixer-pitch">
      <function> <quotient> <property>ap/qballx4/pitch-moment-Nm</property> <product> <value>-0.0508</value> <property>external_reactions/rotor2/location-x-in</property> </product> </quotient> </function>
      <output>ap/qballx4/mixer/pitch-N</output>
    </fcs_function>
    <fcs_function name="mixer-yaw">
      <function>
        <quotient> <property>ap/qballx4/yaw-moment-Nm</property>
          <product> <value>4</value> <quotient> <property>propulsion/qballx4/yaw-torque-gain-Nm</property> <property>propulsion/qballx4/motor-gain-N</property> </quotient> </product>
        </quotient>
      </function>
      <output>ap/qballx4/mixer/yaw-N</output>
    </fcs_function>
    <fcs_function name="rotor1-pwm">
      <function> <quotient> <difference> <property>ap/qballx4/mixer/collective-N</property> <property>ap/qballx4/mixer/pitch-N</property> <property>ap/qballx4/mixer/yaw-N</property> </difference> <property>propulsion/qballx4/motor-gain-N</property> </quotient> </function>
      <output>ap/qballx4/rotor[1]/pwm-cmd</output>
    </fcs_function>
    <fcs_function name="rotor2-pwm">
      <function> <quotient> <difference> <sum> <property>ap/qballx4/mixer/collective-N</property> <property>ap/qballx4/mixer/pitch-N</property> </sum> <property>ap/qballx4/mixer/yaw-N</property> </difference> <property>propulsion/qballx4/motor-gain-N</property> </quotient> </function>
      <output>ap/qballx4/rotor[2]/pwm-cmd</output>
    </fcs_function>
    <fcs_function name="rotor3-pwm">
      <function> <quotient> <sum> <property>ap/qballx4/mixer/collective-N</property> <property>ap/qballx4/mixer/roll-N</property> <property>ap/qballx4/mixer/yaw-N</property> </sum> <property>propulsion/qballx4/motor-gain-N</property> </quotient> </function>
      <output>ap/qballx4/rotor[3]/pwm-cmd</output>
    </fcs_function>
    <fcs_function name="rotor4-pwm">
      <function> <quotient> <sum> <difference> <property>ap/qballx4/mixer/collective-N</property> <property>ap/qballx4/mixer/roll-N</property> </difference> <property>ap/qballx4/mixer/yaw-N</property> </sum> <property>propulsion/qballx4/motor-gain-N</property> </quotient> </function>
      <output>ap/qballx4/rotor[4]/pwm-cmd</output>
    </fcs_function>
  </channel>
</system>

<?xml version="1.0"?>
<!--
  Qball-X4 electronic speed controllers, motors and propellers (book ch. 5
  section 2.2, eq. (7); yaw torques eq. (8)).

  Inputs    fcs/rotor[i]/pwm-cmd      PWM command of rotor i (book's u_i)
  Outputs   fcs/rotor[i]/pwm          command after source selection and limits
            propulsion/rotor[i]/thrust-N   thrust T_i, N
            propulsion/rotor[i]/torque-Nm  reaction torque tau_i, N m

  Parameters (sources)
    motor-gain-N = 120 N and motor-bandwidth-rad_sec = 15 rad/s: K and w of
      eq. (7) for the Qball-X4 (shared/reference/FACTS.md, Concordia papers).
    yaw-torque-gain-Nm = 4 N m: K_psi (same source). The book writes
      tau_i = K_psi T_i, which is dimensionally consistent only if K_psi
      multiplies the PWM input: tau_i = K_psi u_i = (K_psi / K) T_i, a
      torque-to-thrust ratio of 0.033 m. Quanser's later QBall 2 data give the
      same ratio (K_y / K = 0.4 N m / 12 N).
    pwm-max = 0.0667: the PWM at which a healthy rotor gives its maximal thrust
      T_max = 8 N (book section 4.6), so u_max = T_max / K.

  Failure channels used: see systems/QballX4-failures.xml.

-->
<system name="QballX4-motors">
  <property value="120">propulsion/qballx4/motor-gain-N</property>
  <property value="15">propulsion/qballx4/motor-bandwidth-rad_sec</property>
  <property value="4">propulsion/qballx4/yaw-torque-gain-Nm</property>
  <property value="0.06666666666666667">propulsion/qballx4/pwm-max</property>
  <property value="0">fcs/rotor[1]/pwm-cmd</property>
  <property value="0">fcs/rotor[2]/pwm-cmd</property>
  <property value="0">fcs/rotor[3]/pwm-cmd</property>
  <property value="0">fcs/rotor[4]/pwm-cmd</property>
  <property value="0">ap/qballx4/rotor[1]/pwm-cmd</property>
  <property value="0">ap/qballx4/rotor[2]/pwm-cmd</property>
  <property value="0">ap/qballx4/rotor[3]/pwm-cmd</property>
  <property value="0">ap/qballx4/rotor[4]/pwm-cmd</property>
  <property value="0">ap/qballx4/engage</property>

  <channel name="rotor 1">
    <!-- Command source: the on-board stabiliser when engaged, else the
         external command (a script, Python, a pilot). Clipped to the PWM range. -->
    <switch name="rotor1-pwm-source">
      <default value="fcs/rotor[1]/pwm-cmd"/>
      <test logic="AND" value="ap/qballx4/rotor[1]/pwm-cmd">
        ap/qballx4/engage GE 0.5
      </test>
      <clipto> <min> 0 </min> <max> propulsion/qballx4/pwm-max </max> </clipto>
      <output>fcs/rotor[1]/pwm</output>
    </switch>
    <!-- Eq. (7): T = K w/(s+w) u. An actuator's lag, unlike a lag_filter,
         starts in steady state with its input on the first run (and again
         after a run with the trim status set), so a hover can start trimmed.
         Its discrete coefficients use the dt in force when the model loads. -->
    <actuator name="rotor1-pwm-lagged">
      <input>fcs/rotor[1]/pwm</input>
      <lag>propulsion/qballx4/motor-bandwidth-rad_sec</lag>
      <output>propulsion/rotor[1]/pwm-lagged</output>
    </actuator>
    <fcs_function name="rotor1-thrust">
      <!-- A damaged propeller gives (1 - damage) of the thrust at any speed, so
           the law must spin it faster, up to the motor's top speed (pwm-max),
           where it gives (1 - damage) T_max (section 4.2). -->
      <function>
        <product>
          <property>propulsion/qballx4/motor-gain-N</property>
          <property>propulsion/rotor[1]/pwm-lagged</property>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[1]/effectiveness</property> </min> </max>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotors/effectiveness</property> </min> </max>
          <difference>
            <value>1</value>
            <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[1]/prop-damage</property> </min> </max>
          </difference>
        </product>
      </function>
      <output>propulsion/rotor[1]/thrust-N</output>
    </fcs_function>
    <!-- Eq. (8): tau_i = K_psi u_i = (K_psi / K) T_i. -->
    <fcs_function name="rotor1-torque">
      <function>
        <product>
          <property>propulsion/rotor[1]/thrust-N</property>
          <quotient>
            <property>propulsion/qballx4/yaw-torque-gain-Nm</property>
            <property>propulsion/qballx4/motor-gain-N</property>
          </quotient>
        </product>
      </function>
      <output>propulsion/rotor[1]/torque-Nm</output>
    </fcs_function>
  </channel>
  <channel name="rotor 2">
    <!-- Command source: the on-board stabiliser when engaged, else the
         external command (a script, Python, a pilot). Clipped to the PWM range. -->
    <switch name="rotor2-pwm-source">
      <default value="fcs/rotor[2]/pwm-cmd"/>
      <test logic="AND" value="ap/qballx4/rotor[2]/pwm-cmd">
        ap/qballx4/engage GE 0.5
      </test>
      <clipto> <min> 0 </min> <max> propulsion/qballx4/pwm-max </max> </clipto>
      <output>fcs/rotor[2]/pwm</output>
    </switch>
    <!-- Eq. (7): T = K w/(s+w) u. An actuator's lag, unlike a lag_filter,
         starts in steady state with its input on the first run (and again
         after a run with the trim status set), so a hover can start trimmed.
         Its discrete coefficients use the dt in force when the model loads. -->
    <actuator name="rotor2-pwm-lagged">
      <input>fcs/rotor[2]/pwm</input>
      <lag>propulsion/qballx4/motor-bandwidth-rad_sec</lag>
      <output>propulsion/rotor[2]/pwm-lagged</output>
    </actuator>
    <fcs_function name="rotor2-thrust">
      <!-- A damaged propeller gives (1 - damage) of the thrust at any speed, so
           the law must spin it faster, up to the motor's top speed (pwm-max),
           where it gives (1 - damage) T_max (section 4.2). -->
      <function>
        <product>
          <property>propulsion/qballx4/motor-gain-N</property>
          <property>propulsion/rotor[2]/pwm-lagged</property>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[2]/effectiveness</property> </min> </max>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotors/effectiveness</property> </min> </max>
          <difference>
            <value>1</value>
            <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[2]/prop-damage</property> </min> </max>
          </difference>
        </product>
      </function>
      <output>propulsion/rotor[2]/thrust-N</output>
    </fcs_function>
    <!-- Eq. (8): tau_i = K_psi u_i = (K_psi / K) T_i. -->
    <fcs_function name="rotor2-torque">
      <function>
        <product>
          <property>propulsion/rotor[2]/thrust-N</property>
          <quotient>
            <property>propulsion/qballx4/yaw-torque-gain-Nm</property>
            <property>propulsion/qballx4/motor-gain-N</property>
          </quotient>
        </product>
      </function>
      <output>propulsion/rotor[2]/torque-Nm</output>
    </fcs_function>
  </channel>
  <channel name="rotor 3">
    <!-- Command source: the on-board stabiliser when engaged, else the
         external command (a script, Python, a pilot). Clipped to the PWM range. -->
    <switch name="rotor3-pwm-source">
      <default value="fcs/rotor[3]/pwm-cmd"/>
      <test logic="AND" value="ap/qballx4/rotor[3]/pwm-cmd">
        ap/qballx4/engage GE 0.5
      </test>
      <clipto> <min> 0 </min> <max> propulsion/qballx4/pwm-max </max> </clipto>
      <output>fcs/rotor[3]/pwm</output>
    </switch>
    <!-- Eq. (7): T = K w/(s+w) u. An actuator's lag, unlike a lag_filter,
         starts in steady state with its input on the first run (and again
         after a run with the trim status set), so a hover can start trimmed.
         Its discrete coefficients use the dt in force when the model loads. -->
    <actuator name="rotor3-pwm-lagged">
      <input>fcs/rotor[3]/pwm</input>
      <lag>propulsion/qballx4/motor-bandwidth-rad_sec</lag>
      <output>propulsion/rotor[3]/pwm-lagged</output>
    </actuator>
    <fcs_function name="rotor3-thrust">
      <!-- A damaged propeller gives (1 - damage) of the thrust at any speed, so
           the law must spin it faster, up to the motor's top speed (pwm-max),
           where it gives (1 - damage) T_max (section 4.2). -->
      <function>
        <product>
          <property>propulsion/qballx4/motor-gain-N</property>
          <property>propulsion/rotor[3]/pwm-lagged</property>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[3]/effectiveness</property> </min> </max>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotors/effectiveness</property> </min> </max>
          <difference>
            <value>1</value>
            <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[3]/prop-damage</property> </min> </max>
          </difference>
        </product>
      </function>
      <output>propulsion/rotor[3]/thrust-N</output>
    </fcs_function>
    <!-- Eq. (8): tau_i = K_psi u_i = (K_psi / K) T_i. -->
    <fcs_function name="rotor3-torque">
      <function>
        <product>
          <property>propulsion/rotor[3]/thrust-N</property>
          <quotient>
            <property>propulsion/qballx4/yaw-torque-gain-Nm</property>
            <property>propulsion/qballx4/motor-gain-N</property>
          </quotient>
        </product>
      </function>
      <output>propulsion/rotor[3]/torque-Nm</output>
    </fcs_function>
  </channel>
  <channel name="rotor 4">
    <!-- Command source: the on-board stabiliser when engaged, else the
         external command (a script, Python, a pilot). Clipped to the PWM range. -->
    <switch name="rotor4-pwm-source">
      <default value="fcs/rotor[4]/pwm-cmd"/>
      <test logic="AND" value="ap/qballx4/rotor[4]/pwm-cmd">
        ap/qballx4/engage GE 0.5
      </test>
      <clipto> <min> 0 </min> <max> propulsion/qballx4/pwm-max </max> </clipto>
      <output>fcs/rotor[4]/pwm</output>
    </switch>
    <!-- Eq. (7): T = K w/(s+w) u. An actuator's lag, unlike a lag_filter,
         starts in steady state with its input on the first run (and again
         after a run with the trim status set), so a hover can start trimmed.
         Its discrete coefficients use the dt in force when the model loads. -->
    <actuator name="rotor4-pwm-lagged">
      <input>fcs/rotor[4]/pwm</input>
      <lag>propulsion/qballx4/motor-bandwidth-rad_sec</lag>
      <output>propulsion/rotor[4]/pwm-lagged</output>
    </actuator>
    <fcs_function name="rotor4-thrust">
      <!-- A damaged propeller gives (1 - damage) of the thrust at any speed, so
           the law must spin it faster, up to the motor's top speed (pwm-max),
           where it gives (1 - damage) T_max (section 4.2). -->
      <function>
        <product>
          <property>propulsion/qballx4/motor-gain-N</property>
          <property>propulsion/rotor[4]/pwm-lagged</property>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[4]/effectiveness</property> </min> </max>
          <max> <value>0</value> <min> <value>1</value> <property>failures/rotors/effectiveness</property> </min> </max>
          <difference>
            <value>1</value>
            <max> <value>0</value> <min> <value>1</value> <property>failures/rotor[4]/prop-damage</property> </min> </max>
          </difference>
        </product>
      </function>
      <output>propulsion/rotor[4]/thrust-N</output>
    </fcs_function>
    <!-- Eq. (8): tau_i = K_psi u_i = (K_psi / K) T_i. -->
    <fcs_function name="rotor4-torque">
      <function>
        <product>
          <property>propulsion/rotor[4]/thrust-N</property>
          <quotient>
            <property>propulsion/qballx4/yaw-torque-gain-Nm</property>
            <property>propulsion/qballx4/motor-gain-N</property>
          </quotient>
        </product>
      </function>
      <output>propulsion/rotor[4]/torque-Nm</output>
    </fcs_function>
  </channel>
</system>

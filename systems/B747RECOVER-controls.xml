<?xml version="1.0"?>
<!--
  Primary flight controls of the B747RECOVER model: pilot (or autopilot)
  commands to surface commands, and the surface actuators.

  Inputs (JSBSim's pilot command names where they exist)
    fcs/elevator-cmd-norm   column, -1 (pull) .. 1 (push)
    fcs/aileron-cmd-norm    wheel, -1 (roll left) .. 1 (roll right)
    fcs/rudder-cmd-norm     pedals, -1 .. 1, positive: rudder trailing edge
                            left (nose left), the sign of the published C_n_dr < 0
    fcs/yaw-damper-cmd-rad  series yaw-damper command added to both rudders
    fcs/speedbrake-cmd-norm flight spoilers, 0 .. 1
    fcs/stabilizer-cmd-deg  stabiliser trim, -12 (nose up) .. +3 (nose down)
    fcs/flap-cmd-deg        trailing-edge flaps, detents 0 1 5 10 20 25 30
    fcs/gear-cmd-norm       0 up, 1 down
    fcs/ftc/engaged         1: every surface takes its own command
                            fcs/ftc/<surface>-cmd-rad (and the stabiliser
                            fcs/ftc/stabilizer-cmd-rad) instead of the pilot's
                            mixing: the fault-tolerant laws' control allocation.
                            The outboard-aileron lockout and the rudder ratio
                            changer still apply, as they are mechanical.
  Surface positions, rad, trailing edge down positive (spoilers: up):
    fcs/<surface>-pos-rad for the surfaces of B747RECOVER-hydraulics.xml.

  Travel and rates
    * inboard ailerons +-20 deg; outboard ailerons 25 deg up, 15 deg down,
      locked out with the flaps up (747-100/-200 training notes, chapter 27:
      lockout on flap position only); flight spoilers 20 deg in flight, rising
      on the up-aileron wing beyond 10 % of wheel (same notes; the 747-400
      manual gives roll spoilers rising from 8-15 deg of wheel).
    * stabiliser +3 to -12 deg, 1 unit = 1 deg (747-400 maintenance manual
      27-41); trim rate 0.5 deg/s on two motors (the manual's single-motor
      full-travel time of 40-70 s is 0.21-0.38 deg/s, half the normal rate).
    * elevators 25 deg up, 15 deg down; rudders +-25 deg at low speed, cut by
      the ratio changer as 25 deg x (165 kt / VE)^2 above 165 KEAS (constant
      hinge moment). Each rudder's blow-down limit is the same law with the
      hinge moment scaled by the share of its hydraulic systems left
      (B747RECOVER-hydraulics.xml): on one of two systems a rudder reaches
      half the travel at high speed. Assumptions: no public -100/-200 source
      was found (the 747-400 manual confirms ratio changers that cut travel
      with speed; Flight 1862 lost rudder authority with systems 3 and 4).
    * rates: 40 deg/s for ailerons, spoilers, elevators and rudders
      (assumption; the 747-400 manual asks full aileron travel in under 1 s),
      actuator lag 15 1/s (assumption), float rate 5 deg/s (assumption).
    * flaps 0.5 deg/s, gear 10 s (assumptions).
  The actuators stop at the travel limits (their clipto), also under a
  hardover malfunction.
  Failures acting here: failures/<surface>/stuck (the actuators' fail_stuck),
  failures/rudder-*/runaway and failures/stabilizer/runaway.
-->
<system name="B747RECOVER-controls">
  <property value="0">fcs/yaw-damper-cmd-rad</property>
  <property value="0">fcs/stabilizer-cmd-deg</property>
  <property value="0">fcs/flap-cmd-deg</property>
  <property value="0">fcs/gear-cmd-norm</property>
  <!-- surface travel, rad (the actuators clip at these; the FTC laws read them as bounds) -->
  <property value="-0.3490659">fcs/b747/aileron-inboard-min-rad</property>
  <property value="0.3490659">fcs/b747/aileron-inboard-max-rad</property>
  <property value="-0.4363323">fcs/b747/aileron-outboard-min-rad</property>
  <property value="0.2617994">fcs/b747/aileron-outboard-max-rad</property>
  <property value="0">fcs/b747/spoiler-min-rad</property>
  <property value="0.3490659">fcs/b747/spoiler-max-rad</property>
  <property value="-0.4363323">fcs/b747/elevator-min-rad</property>
  <property value="0.2617994">fcs/b747/elevator-max-rad</property>
  <property value="-0.4363323">fcs/b747/rudder-min-rad</property>
  <property value="0.4363323">fcs/b747/rudder-max-rad</property>
  <property value="92.2">fcs/b747/rudder-corner-qbar-psf</property>
  <!-- fault-tolerant control path: with fcs/ftc/engaged = 1 each surface takes its own
       command below instead of the pilot's mixing (wheel, column, pedals, trim) -->
  <property value="0">fcs/ftc/engaged</property>
  <property value="0">fcs/ftc/aileron-left-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/aileron-right-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/aileron-left-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/aileron-right-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/spoiler-left-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/spoiler-left-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/spoiler-right-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/spoiler-right-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/elevator-left-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/elevator-left-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/elevator-right-inboard-cmd-rad</property>
  <property value="0">fcs/ftc/elevator-right-outboard-cmd-rad</property>
  <property value="0">fcs/ftc/rudder-upper-cmd-rad</property>
  <property value="0">fcs/ftc/rudder-lower-cmd-rad</property>
  <property value="0">fcs/ftc/stabilizer-cmd-rad</property>
  <!-- a pilot flying through the fault-tolerant laws (afcs fly -p control=andi or indi): the stick,
       pedals and thrust lever as the laws read them; the laws move the surfaces, these only command
       the laws (roll and flight-path rate with attitude hold, sideslip, thrust) -->
  <property value="0">fcs/ftc/pilot-engaged</property>
  <property value="0">fcs/ftc/pilot-roll-norm</property>
  <property value="0">fcs/ftc/pilot-pitch-norm</property>
  <property value="0">fcs/ftc/pilot-yaw-norm</property>
  <property value="0">fcs/ftc/pilot-thrust-norm</property>
  <property value="0.0523599">fcs/b747/stabilizer-max-rad</property>
  <property value="-0.2094395">fcs/b747/stabilizer-min-rad</property>
  <property value="0.6981317">fcs/b747/aileron-rate-rad_sec</property>
  <property value="0.6981317">fcs/b747/spoiler-rate-rad_sec</property>
  <property value="0.6981317">fcs/b747/elevator-rate-rad_sec</property>
  <property value="0.6981317">fcs/b747/rudder-rate-rad_sec</property>
  <property value="0.0087266">fcs/b747/stabilizer-rate-rad_sec</property>
  <property value="0.0872665">fcs/b747/float-rate-rad_sec</property>
  <property value="15">fcs/b747/actuator-lag-per-s</property>

  <channel name="commands">
    <fcs_function name="fcs/b747/outboard-aileron-enable">
      <!-- locked out with the flaps up, free from 1 deg of flap -->
      <function> <property>fcs/flap-pos-deg</property> </function>
      <clipto> <min>0</min> <max>1</max> </clipto>
    </fcs_function>
    <fcs_function name="fcs/aileron-left-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <property>fcs/aileron-cmd-norm</property> <property>fcs/b747/aileron-inboard-max-rad</property> </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/aileron-left-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/aileron-right-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <value>-1</value> <property>fcs/aileron-cmd-norm</property> <property>fcs/b747/aileron-inboard-max-rad</property> </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/aileron-right-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/aileron-left-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <property>fcs/b747/outboard-aileron-enable</property>
          <table> <independentVar>fcs/aileron-cmd-norm</independentVar>
            <tableData>
            -1 -0.4363323
            0 0
            1 0.2617994
          </tableData> </table>
        </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/b747/outboard-aileron-enable</property> <property>fcs/ftc/aileron-left-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/aileron-right-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <property>fcs/b747/outboard-aileron-enable</property>
          <table> <independentVar>fcs/aileron-cmd-norm</independentVar>
            <tableData>
            -1 0.2617994
            0 0
            1 -0.4363323
          </tableData> </table>
        </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/b747/outboard-aileron-enable</property> <property>fcs/ftc/aileron-right-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/b747/spoiler-left-roll-norm">
      <function> <table> <independentVar>fcs/aileron-cmd-norm</independentVar>
        <tableData>
            -1 1
            -0.1 0
            1 0
          </tableData> </table> </function>
    </fcs_function>
    <fcs_function name="fcs/b747/spoiler-right-roll-norm">
      <function> <table> <independentVar>fcs/aileron-cmd-norm</independentVar>
        <tableData>
            -1 0
            0.1 0
            1 1
          </tableData> </table> </function>
    </fcs_function>
    <fcs_function name="fcs/spoiler-left-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <property>fcs/b747/spoiler-max-rad</property>
        <min> <value>1</value> <sum> <property>fcs/b747/spoiler-left-roll-norm</property> <property>fcs/speedbrake-cmd-norm</property> </sum> </min>
      </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/spoiler-left-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/spoiler-left-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/spoiler-left-outboard-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/spoiler-left-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/spoiler-right-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <product> <property>fcs/b747/spoiler-max-rad</property>
        <min> <value>1</value> <sum> <property>fcs/b747/spoiler-right-roll-norm</property> <property>fcs/speedbrake-cmd-norm</property> </sum> </min>
      </product> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/spoiler-right-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/spoiler-right-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/spoiler-right-outboard-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/spoiler-right-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/b747/elevator-cmd-rad">
      <function> <table> <independentVar>fcs/elevator-cmd-norm</independentVar>
        <tableData>
            -1 -0.4363323
            0 0
            1 0.2617994
          </tableData> </table> </function>
    </fcs_function>
    <fcs_function name="fcs/elevator-left-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/elevator-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/elevator-left-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/elevator-left-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/elevator-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/elevator-left-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/elevator-right-inboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/elevator-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/elevator-right-inboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/elevator-right-outboard-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/elevator-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/elevator-right-outboard-cmd-rad</property> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/b747/rudder-limit-rad">
      <!-- ratio changer: full travel to 165 KEAS, then constant hinge moment -->
      <function>
        <product> <property>fcs/b747/rudder-max-rad</property>
          <min> <value>1</value>
            <quotient> <property>fcs/b747/rudder-corner-qbar-psf</property> <max> <value>1</value> <property>aero/qbar-psf</property> </max> </quotient>
          </min>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="fcs/b747/rudder-cmd-rad">
      <function>
        <max> <product> <value>-1</value> <property>fcs/b747/rudder-limit-rad</property> </product>
          <min> <property>fcs/b747/rudder-limit-rad</property>
            <sum> <product> <property>fcs/rudder-cmd-norm</property> <property>fcs/b747/rudder-limit-rad</property> </product>
              <property>fcs/yaw-damper-cmd-rad</property> </sum>
          </min>
        </max>
      </function>
    </fcs_function>
    <fcs_function name="fcs/rudder-upper-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/rudder-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <max> <product> <value>-1</value> <property>fcs/b747/rudder-limit-rad</property> </product> <min> <property>fcs/b747/rudder-limit-rad</property> <property>fcs/ftc/rudder-upper-cmd-rad</property> </min> </max> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/rudder-lower-cmd-rad">
      <function>
        <sum>
          <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference>
            <property>fcs/b747/rudder-cmd-rad</property> </product>
          <product> <property>fcs/ftc/engaged</property> <max> <product> <value>-1</value> <property>fcs/b747/rudder-limit-rad</property> </product> <min> <property>fcs/b747/rudder-limit-rad</property> <property>fcs/ftc/rudder-lower-cmd-rad</property> </min> </max> </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/stabilizer-cmd-rad">
      <function>
        <max> <property>fcs/b747/stabilizer-min-rad</property>
          <min> <property>fcs/b747/stabilizer-max-rad</property>
            <sum> <product> <difference> <value>1</value> <property>fcs/ftc/engaged</property> </difference> <value>0.017453292519943295</value> <property>fcs/stabilizer-cmd-deg</property> </product> <product> <property>fcs/ftc/engaged</property> <property>fcs/ftc/stabilizer-cmd-rad</property> </product> </sum>
          </min>
        </max>
      </function>
    </fcs_function>
  </channel>

  <channel name="stuck surfaces">
    <!-- before the actuators, so that a surface sticks in the pass the failure comes -->

    <fcs_function name="aileron-left-inboard-stuck">
      <function> <property>failures/aileron-left-inboard/stuck</property> </function>
      <output>fcs/aileron-left-inboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="aileron-right-inboard-stuck">
      <function> <property>failures/aileron-right-inboard/stuck</property> </function>
      <output>fcs/aileron-right-inboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="aileron-left-outboard-stuck">
      <function> <property>failures/aileron-left-outboard/stuck</property> </function>
      <output>fcs/aileron-left-outboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="aileron-right-outboard-stuck">
      <function> <property>failures/aileron-right-outboard/stuck</property> </function>
      <output>fcs/aileron-right-outboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="elevator-left-inboard-stuck">
      <function> <property>failures/elevator-left-inboard/stuck</property> </function>
      <output>fcs/elevator-left-inboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="elevator-left-outboard-stuck">
      <function> <property>failures/elevator-left-outboard/stuck</property> </function>
      <output>fcs/elevator-left-outboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="elevator-right-inboard-stuck">
      <function> <property>failures/elevator-right-inboard/stuck</property> </function>
      <output>fcs/elevator-right-inboard/malfunction/fail_stuck</output>
    </fcs_function>
    <fcs_function name="elevator-right-outboard-stuck">
      <function> <property>failures/elevator-right-outboard/stuck</property> </function>
      <output>fcs/elevator-right-outboard/malfunction/fail_stuck</output>
    </fcs_function>
  </channel>

  <channel name="actuators">
    <switch name="fcs/aileron-left-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/aileron-left-inboard-cmd-rad"> hydraulics/aileron-left-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/aileron-left-inboard">
      <input>fcs/aileron-left-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/aileron-left-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/aileron-inboard-min-rad</min> <max>fcs/b747/aileron-inboard-max-rad</max> </clipto>
      <output>fcs/aileron-left-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/aileron-right-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/aileron-right-inboard-cmd-rad"> hydraulics/aileron-right-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/aileron-right-inboard">
      <input>fcs/aileron-right-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/aileron-right-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/aileron-inboard-min-rad</min> <max>fcs/b747/aileron-inboard-max-rad</max> </clipto>
      <output>fcs/aileron-right-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/aileron-left-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/aileron-left-outboard-cmd-rad"> hydraulics/aileron-left-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/aileron-left-outboard">
      <input>fcs/aileron-left-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/aileron-left-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/aileron-outboard-min-rad</min> <max>fcs/b747/aileron-outboard-max-rad</max> </clipto>
      <output>fcs/aileron-left-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/aileron-right-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/aileron-right-outboard-cmd-rad"> hydraulics/aileron-right-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/aileron-right-outboard">
      <input>fcs/aileron-right-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/aileron-right-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/aileron-outboard-min-rad</min> <max>fcs/b747/aileron-outboard-max-rad</max> </clipto>
      <output>fcs/aileron-right-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/spoiler-left-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/spoiler-left-outboard-cmd-rad"> hydraulics/spoiler-left-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/spoiler-left-outboard">
      <input>fcs/spoiler-left-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/spoiler-left-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/spoiler-min-rad</min> <max>fcs/b747/spoiler-max-rad</max> </clipto>
      <output>fcs/spoiler-left-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/spoiler-left-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/spoiler-left-inboard-cmd-rad"> hydraulics/spoiler-left-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/spoiler-left-inboard">
      <input>fcs/spoiler-left-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/spoiler-left-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/spoiler-min-rad</min> <max>fcs/b747/spoiler-max-rad</max> </clipto>
      <output>fcs/spoiler-left-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/spoiler-right-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/spoiler-right-inboard-cmd-rad"> hydraulics/spoiler-right-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/spoiler-right-inboard">
      <input>fcs/spoiler-right-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/spoiler-right-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/spoiler-min-rad</min> <max>fcs/b747/spoiler-max-rad</max> </clipto>
      <output>fcs/spoiler-right-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/spoiler-right-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/spoiler-right-outboard-cmd-rad"> hydraulics/spoiler-right-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/spoiler-right-outboard">
      <input>fcs/spoiler-right-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/spoiler-right-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/spoiler-min-rad</min> <max>fcs/b747/spoiler-max-rad</max> </clipto>
      <output>fcs/spoiler-right-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/elevator-left-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/elevator-left-inboard-cmd-rad"> hydraulics/elevator-left-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/elevator-left-inboard">
      <input>fcs/elevator-left-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/elevator-left-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/elevator-min-rad</min> <max>fcs/b747/elevator-max-rad</max> </clipto>
      <output>fcs/elevator-left-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/elevator-left-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/elevator-left-outboard-cmd-rad"> hydraulics/elevator-left-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/elevator-left-outboard">
      <input>fcs/elevator-left-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/elevator-left-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/elevator-min-rad</min> <max>fcs/b747/elevator-max-rad</max> </clipto>
      <output>fcs/elevator-left-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/elevator-right-inboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/elevator-right-inboard-cmd-rad"> hydraulics/elevator-right-inboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/elevator-right-inboard">
      <input>fcs/elevator-right-inboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/elevator-right-inboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/elevator-min-rad</min> <max>fcs/b747/elevator-max-rad</max> </clipto>
      <output>fcs/elevator-right-inboard-pos-rad</output>
    </actuator>
    <switch name="fcs/elevator-right-outboard-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/elevator-right-outboard-cmd-rad"> hydraulics/elevator-right-outboard/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/elevator-right-outboard">
      <input>fcs/elevator-right-outboard-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/elevator-right-outboard/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/elevator-min-rad</min> <max>fcs/b747/elevator-max-rad</max> </clipto>
      <output>fcs/elevator-right-outboard-pos-rad</output>
    </actuator>
    <switch name="fcs/rudder-upper-runaway-rad">
      <!-- a runaway drives the surface to its blow-down limit at its maximum rate -->
      <default value="fcs/rudder-upper-cmd-rad"/>
      <test value="hydraulics/rudder-upper/blowdown-rad"> failures/rudder-upper/runaway GT 0.5 </test>
      <test value="-hydraulics/rudder-upper/blowdown-rad"> failures/rudder-upper/runaway LT -0.5 </test>
    </switch>
    <fcs_function name="fcs/rudder-upper-demand-rad">
      <!-- the actuator cannot push the rudder beyond its blow-down limit -->
      <function>
        <max> <product> <value>-1</value> <property>hydraulics/rudder-upper/blowdown-rad</property> </product>
          <min> <property>hydraulics/rudder-upper/blowdown-rad</property> <property>fcs/rudder-upper-runaway-rad</property> </min>
        </max>
      </function>
    </fcs_function>
    <switch name="fcs/rudder-upper-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/rudder-upper-demand-rad"> hydraulics/rudder-upper/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/rudder-upper">
      <input>fcs/rudder-upper-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/rudder-upper/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/rudder-min-rad</min> <max>fcs/b747/rudder-max-rad</max> </clipto>
      <output>fcs/rudder-upper-pos-rad</output>
    </actuator>
    <switch name="fcs/rudder-lower-runaway-rad">
      <!-- a runaway drives the surface to its blow-down limit at its maximum rate -->
      <default value="fcs/rudder-lower-cmd-rad"/>
      <test value="hydraulics/rudder-lower/blowdown-rad"> failures/rudder-lower/runaway GT 0.5 </test>
      <test value="-hydraulics/rudder-lower/blowdown-rad"> failures/rudder-lower/runaway LT -0.5 </test>
    </switch>
    <fcs_function name="fcs/rudder-lower-demand-rad">
      <!-- the actuator cannot push the rudder beyond its blow-down limit -->
      <function>
        <max> <product> <value>-1</value> <property>hydraulics/rudder-lower/blowdown-rad</property> </product>
          <min> <property>hydraulics/rudder-lower/blowdown-rad</property> <property>fcs/rudder-lower-runaway-rad</property> </min>
        </max>
      </function>
    </fcs_function>
    <switch name="fcs/rudder-lower-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/rudder-lower-demand-rad"> hydraulics/rudder-lower/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/rudder-lower">
      <input>fcs/rudder-lower-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/rudder-lower/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/rudder-min-rad</min> <max>fcs/b747/rudder-max-rad</max> </clipto>
      <output>fcs/rudder-lower-pos-rad</output>
    </actuator>
    <switch name="fcs/stabilizer-demand-rad">
      <!-- a runaway drives the surface to its limit at its maximum rate -->
      <default value="fcs/stabilizer-cmd-rad"/>
      <test value="fcs/b747/stabilizer-max-rad"> failures/stabilizer/runaway GT 0.5 </test>
      <test value="fcs/b747/stabilizer-min-rad"> failures/stabilizer/runaway LT -0.5 </test>
    </switch>
    <switch name="fcs/stabilizer-input-rad">
      <!-- no hydraulic power: the surface floats to its faired position -->
      <default value="0"/>
      <test value="fcs/stabilizer-demand-rad"> hydraulics/stabilizer/power-norm GT 0 </test>
    </switch>
    <actuator name="fcs/stabilizer">
      <input>fcs/stabilizer-input-rad</input>
      <lag>fcs/b747/actuator-lag-per-s</lag>
      <rate_limit>hydraulics/stabilizer/rate-rad_sec</rate_limit>
      <clipto> <min>fcs/b747/stabilizer-min-rad</min> <max>fcs/b747/stabilizer-max-rad</max> </clipto>
      <output>fcs/stabilizer-pos-rad</output>
    </actuator>
    <actuator name="fcs/flaps">
      <input>fcs/flap-cmd-deg</input>
      <lag>2</lag>
      <rate_limit>0.5</rate_limit>
      <clipto> <min>0</min> <max>30</max> </clipto>
      <output>fcs/flap-pos-deg</output>
    </actuator>
    <actuator name="fcs/gear">
      <input>fcs/gear-cmd-norm</input>
      <lag>2</lag>
      <rate_limit>0.1</rate_limit>
      <clipto> <min>0</min> <max>1</max> </clipto>
      <output>gear/gear-pos-norm</output>
    </actuator>
  </channel>

</system>

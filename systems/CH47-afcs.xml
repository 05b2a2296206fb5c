<?xml version="1.0"?>
<!--
  CH-47 longitudinal AFCS (book ch. 6, sections 2 and 3.2, Fig. 7), in series
  with the pilot's longitudinal stick: the pitch ILCA extensible links (SCAS)
  and the DASH actuator, fcs/ch47/afcs/ilca-cm and fcs/ch47/afcs/dash-cm;
  systems/CH47-controls.xml adds them to the stick for the rotors.

  Structure (the chapter's Fig. 7 paths; its gains are not given, ours are
  chosen as stated):
    ILCA = clip( K [ -k_q (washout(q) - r sin(phi)) (1) (2)
                     + k_ff washout(q) ... the compensated rate fed forward (3)
                     + washout( CPT - lag(CPT) ) ] , +-SCAS authority )   (4) (5)
      CPT = k_d stick + k_h rate-limited(stick): the direct and the rate-limited
      high-gain paths; lag 0.1 s (the chapter's time constant); washouts 2 s.
    DASH: a position actuator, 5 s for its full travel (its authority is 50 %
      of the longitudinal range, +-6.5 cm). Its normal position is a schedule
      with airspeed that gives the stick a positive gradient (section 2): our
      bare airframe needs the stick forward with speed up to 40 kt and then
      back again (the LCT schedule starts there); above 40 kt the DASH takes
      the difference between the trimmed total and a stick that keeps moving
      forward at 0.05 cm/kt (the 20-40 kt gradient, rounded), so the stick
      reads airspeed. The table is our trims at 300 m, 40-150 kt
      (tests/vehicles/test_ch47.py re-trims and checks the gradient). On it the
      DASH adds pitch-attitude hold (6) and, above 40 kt, airspeed hold (7),
      against the references taken when the pilot hands the pitch axis over
      (fcs/ch47/afcs/hold-engage). It moves at 20 % of its rate while it is
      more than 1 cm from its demand (the transition mode: engaged in flight,
      it is out of step with the stick) and holds still in the DCPT mode (the
      stick faster than about 25 cm/s, or the pitch attitude beyond 20 deg).
    Computers: fcs/ch47/afcs-computers = 2 (full gain and authority: each
      computer half), 1 (3/4 gain, half authority), 0 (off: the links rigid).
    Gains (ours, with the reason): k_q 8 cm per rad/s, about half the PID
      pilot's pitch damping, within the 10 % SCAS authority; k_ff 2; CPT
      augmentation k_d 0.2, k_h 0.4, rate limit 20 cm/s; airspeed hold 0.5 cm
      of DASH per m/s, attitude hold 10 cm per rad.
  Engage: fcs/ch47/afcs-engage (0 off, 1 on: SCAS and the DASH schedule);
  fcs/ch47/afcs/hold-engage (0/1) adds the attitude and airspeed holds, whose
  references are held while it is off.
-->
<system name="CH47-afcs" role="flight-control">
  <property value="0" min="0" max="1">fcs/ch47/afcs-engage</property>
  <property value="2" min="0" max="2">fcs/ch47/afcs-computers</property>
  <property value="8">fcs/ch47/afcs/k-q</property>
  <property value="2">fcs/ch47/afcs/k-ff</property>
  <property value="0.2">fcs/ch47/afcs/k-cpt-direct</property>
  <property value="0.4">fcs/ch47/afcs/k-cpt-high</property>
  <property value="2.6">fcs/ch47/afcs/scas-authority-cm</property>
  <property value="6.5">fcs/ch47/afcs/dash-authority-cm</property>
  <property value="2.6">fcs/ch47/afcs/dash-full-rate-cm_sec</property>
  <property value="0.5">fcs/ch47/afcs/k-dash-speed</property>
  <property value="10">fcs/ch47/afcs/k-dash-theta</property>
  <property value="0" min="0" max="1">fcs/ch47/afcs/hold-engage</property>
  <property value="0">fcs/ch47/afcs/speed-ref-fps</property>
  <property value="0">fcs/ch47/afcs/theta-ref-rad</property>

  <channel name="computers">
    <fcs_function name="fcs/ch47/afcs/gain">
      <description>2 computers: full gain; 1: 3/4 gain; 0: none (times the engage switch)</description>
      <function> <product> <property>fcs/ch47/afcs-engage</property>
        <table> <independentVar>fcs/ch47/afcs-computers</independentVar>
          <tableData>
            0 0
            1 0.75
            2 1
          </tableData> </table> </product> </function>
    </fcs_function>
    <fcs_function name="fcs/ch47/afcs/authority">
      <description>share of the extensible links' travel: each computer drives half</description>
      <function> <product> <property>fcs/ch47/afcs-engage</property> <value>0.5</value> <min> <value>2</value> <property>fcs/ch47/afcs-computers</property> </min> </product> </function>
    </fcs_function>
  </channel>

  <channel name="ILCA">
    <washout_filter name="fcs/ch47/afcs/q-washout">
      <input>velocities/q-rad_sec</input>
      <c1>0.5</c1>
    </washout_filter>
    <fcs_function name="fcs/ch47/afcs/q-compensated">
      <description>(2): the pitch rate a coordinated turn makes, r sin(phi), taken out</description>
      <function> <difference> <property>fcs/ch47/afcs/q-washout</property>
        <product> <property>velocities/r-rad_sec</property> <sin> <property>attitude/phi-rad</property> </sin> </product> </difference> </function>
    </fcs_function>
    <actuator name="fcs/ch47/afcs/stick-rate-limited">
      <description>(4): the high-gain path's rate limiter</description>
      <input>fcs/ch47/longitudinal-cm</input>
      <lag>50</lag>
      <rate_limit>20</rate_limit>
    </actuator>
    <fcs_function name="fcs/ch47/afcs/cpt">
      <function> <sum>
        <product> <property>fcs/ch47/afcs/k-cpt-direct</property> <property>fcs/ch47/longitudinal-cm</property> </product>
        <product> <property>fcs/ch47/afcs/k-cpt-high</property> <property>fcs/ch47/afcs/stick-rate-limited</property> </product>
      </sum> </function>
    </fcs_function>
    <lag_filter name="fcs/ch47/afcs/cpt-lag">
      <input>fcs/ch47/afcs/cpt</input>
      <c1>10</c1>
    </lag_filter>
    <fcs_function name="fcs/ch47/afcs/cpt-fast">
      <function> <difference> <property>fcs/ch47/afcs/cpt</property> <property>fcs/ch47/afcs/cpt-lag</property> </difference> </function>
    </fcs_function>
    <washout_filter name="fcs/ch47/afcs/cpt-washout">
      <description>(5): only while the stick moves</description>
      <input>fcs/ch47/afcs/cpt-fast</input>
      <c1>0.5</c1>
    </washout_filter>
    <fcs_function name="fcs/ch47/afcs/ilca-demand-cm">
      <function>
        <max> <product> <value>-1</value> <property>fcs/ch47/afcs/scas-authority-cm</property> <property>fcs/ch47/afcs/authority</property> </product>
          <min> <product> <property>fcs/ch47/afcs/scas-authority-cm</property> <property>fcs/ch47/afcs/authority</property> </product>
            <product> <property>fcs/ch47/afcs/gain</property>
              <sum>
                <product> <value>-1</value> <property>fcs/ch47/afcs/k-q</property> <property>fcs/ch47/afcs/q-compensated</property> </product>
                <product> <value>-1</value> <property>fcs/ch47/afcs/k-ff</property> <property>fcs/ch47/afcs/q-washout</property> </product>
                <property>fcs/ch47/afcs/cpt-washout</property>
              </sum>
            </product>
          </min>
        </max>
      </function>
    </fcs_function>
    <actuator name="fcs/ch47/afcs/ilca-cm">
      <description>extensible links as a first-order lag of 0.1 s</description>
      <input>fcs/ch47/afcs/ilca-demand-cm</input>
      <lag>10</lag>
    </actuator>
  </channel>

  <channel name="DASH">
    <fcs_function name="fcs/ch47/afcs/dash-schedule-cm">
      <description>normal position for a positive stick gradient (header); true airspeed in ft/s</description>
      <function> <product> <property>fcs/ch47/afcs-engage</property>
        <table> <independentVar>velocities/vt-fps</independentVar>
          <tableData>
             67.51  0.00
             84.39  0.60
            101.27  1.31
            118.15  2.03
            135.02  2.74
            151.90  3.42
            168.78  4.10
            185.66  4.76
            202.54  5.41
            219.42  6.06
            236.29  6.71
            253.17  7.36
          </tableData> </table> </product> </function>
    </fcs_function>
    <fcs_function name="fcs/ch47/afcs/dash-hold-cm">
      <description>(6)-(7): pitch-attitude hold, and above 40 kt (67.5 ft/s) airspeed hold on top of it</description>
      <function>
        <product> <property>fcs/ch47/afcs/gain</property> <property>fcs/ch47/afcs/hold-engage</property>
          <sum>
            <product> <property>fcs/ch47/afcs/k-dash-theta</property>
              <difference> <property>fcs/ch47/afcs/theta-ref-rad</property> <property>attitude/theta-rad</property> </difference> </product>
            <ifthen> <gt> <property>velocities/vt-fps</property> <value>67.51</value> </gt>
              <product> <property>fcs/ch47/afcs/k-dash-speed</property> <value>0.3048</value>
                <difference> <property>velocities/vt-fps</property> <property>fcs/ch47/afcs/speed-ref-fps</property> </difference> </product>
              <value>0</value> </ifthen>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="fcs/ch47/afcs/dash-demand-cm">
      <function>
        <max> <product> <value>-1</value> <property>fcs/ch47/afcs/dash-authority-cm</property> <property>fcs/ch47/afcs/authority</property> </product>
          <min> <product> <property>fcs/ch47/afcs/dash-authority-cm</property> <property>fcs/ch47/afcs/authority</property> </product>
            <sum> <property>fcs/ch47/afcs/dash-schedule-cm</property> <property>fcs/ch47/afcs/dash-hold-cm</property> </sum> </min> </max>
      </function>
    </fcs_function>
    <fcs_function name="fcs/ch47/afcs/dash-rate-cm_sec">
      <description>transition mode: 20 % of the rate while out of step by 1 cm or more; DCPT: still</description>
      <function>
        <product> <property>fcs/ch47/afcs/dash-full-rate-cm_sec</property>
          <ifthen> <or> <gt> <abs> <property>attitude/theta-rad</property> </abs> <value>0.349</value> </gt>
                        <gt> <abs> <difference> <property>fcs/ch47/longitudinal-cm</property> <property>fcs/ch47/afcs/stick-rate-limited</property> </difference> </abs> <value>0.5</value> </gt> </or>
            <value>0</value>
            <ifthen> <gt> <abs> <difference> <property>fcs/ch47/afcs/dash-demand-cm</property> <property>fcs/ch47/afcs/dash-cm</property> </difference> </abs> <value>1</value> </gt>
              <value>0.2</value> <value>1</value> </ifthen>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <actuator name="fcs/ch47/afcs/dash-cm">
      <input>fcs/ch47/afcs/dash-demand-cm</input>
      <lag>20</lag>
      <rate_limit>fcs/ch47/afcs/dash-rate-cm_sec</rate_limit>
    </actuator>
  </channel>
</system>

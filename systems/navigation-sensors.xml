<?xml version="1.0"?>
<!--
  Navigation sensors' outputs and failure channels, shared by every vehicle
  that navigates (afcs.nav.onboard.Navigator; book ch. 1).

  The IMU's rate outputs are formed here, so that a gyro fault acts in
  JSBSim itself: a plain script run that sets the failure logs the faulted
  rate. The Navigator reads these outputs and adds the IMU grade's own
  errors (afcs.nav.imu) on top. The GNSS channels are read by the
  Navigator's receiver model: JSBSim has no receiver, so it only passes
  the limit on.

  Failure channels (afcs reads min, max and unit; JSBSim ignores them):

    failures/gnss/outage                1: no GNSS measurement at all (jamming,
                                        an antenna failure): no fix, no
                                        pseudorange.
    failures/gnss/satellites            0-32: the receiver tracks at most this
                                        many satellites, the highest in view
                                        (terrain or a canyon masks the low
                                        ones). Below four the loosely coupled
                                        receiver computes no fix; the tightly
                                        coupled filter uses what is tracked.
    failures/imu/gyro-bias-x-rad_sec    A gyro bias step (rad/s) added to the
    failures/imu/gyro-bias-y-rad_sec    rate about body axis x, y or z
    failures/imu/gyro-bias-z-rad_sec    (forward, right, down). The range
                                        covers a consumer MEMS gyro's offset
                                        tolerance (5 deg/s, 0.087 rad/s,
                                        MPU-9250 sheet) several times over.

  Outputs:

    sensors/imu/gyro-x-rad_sec (-y-, -z-)  the body's rate relative to the
                                        inertial frame plus the fault, rad/s
    sensors/gnss/tracking-limit         satellites the receiver may track:
                                        0 in an outage, else the limit above
-->
<system name="navigation-sensors">
  <property value="0" min="0" max="1" unit="1">failures/gnss/outage</property>
  <property value="32" min="0" max="32" unit="1">failures/gnss/satellites</property>
  <property value="0" min="-0.5" max="0.5" unit="rad/s">failures/imu/gyro-bias-x-rad_sec</property>
  <property value="0" min="-0.5" max="0.5" unit="rad/s">failures/imu/gyro-bias-y-rad_sec</property>
  <property value="0" min="-0.5" max="0.5" unit="rad/s">failures/imu/gyro-bias-z-rad_sec</property>

  <channel name="navigation sensors">
    <fcs_function name="sensors/imu/gyro-x-rad_sec">
      <function>
        <sum> <property>velocities/pi-rad_sec</property> <property>failures/imu/gyro-bias-x-rad_sec</property> </sum>
      </function>
    </fcs_function>
    <fcs_function name="sensors/imu/gyro-y-rad_sec">
      <function>
        <sum> <property>velocities/qi-rad_sec</property> <property>failures/imu/gyro-bias-y-rad_sec</property> </sum>
      </function>
    </fcs_function>
    <fcs_function name="sensors/imu/gyro-z-rad_sec">
      <function>
        <sum> <property>velocities/ri-rad_sec</property> <property>failures/imu/gyro-bias-z-rad_sec</property> </sum>
      </function>
    </fcs_function>
    <fcs_function name="sensors/gnss/tracking-limit">
      <function>
        <product>
          <difference> <value>1</value> <property>failures/gnss/outage</property> </difference>
          <property>failures/gnss/satellites</property>
        </product>
      </function>
    </fcs_function>
  </channel>
</system>

<?xml version="1.0"?>
<!--
  Stream a plain JSBSim CLI run to FlightGear: FGNetFDM version 24 over UDP,
  60 packets per second of simulation time, to a FlightGear on this machine.
  The commands (an XML comment cannot hold their double dashes) are in
  docs/streaming.md: jsbsim with logdirectivefile set to this file and
  realtime, and fgfs with fdm=null and native-fdm=socket,in,60,,5550,udp.
  Change name (the host) and port to reach another machine. FlightGear
  2020.3 and later expect version 25 and drop these packets: stream those
  runs through afcs run with its fg-version option set to 25.
-->
<output name="127.0.0.1" type="FLIGHTGEAR" port="5550" protocol="UDP" rate="60"/>

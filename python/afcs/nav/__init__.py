"""GNSS-aided inertial navigation (book ch. 1).

The local-level frame is the chapter's l-frame, east-north-up (ENU); the
body frame is JSBSim's, forward-right-down. Modules:

- :mod:`~afcs.nav.frames`: the i, e, l and b frames, geodetic and Cartesian
  coordinates, the Earth and transport rates, normal gravity (eqs 12-16).
- :mod:`~afcs.nav.rotations`: direction cosines, quaternions and their
  discrete updates (eqs 60-63).
- :mod:`~afcs.nav.strapdown`: the strapdown mechanisation in the l-frame
  (eqs 52-59), with coning and sculling corrections.
- :mod:`~afcs.nav.alignment`: static alignment, levelling and gyrocompassing
  (eqs 64-69), and the errors it leaves.
- :mod:`~afcs.nav.imu`: IMU error models (eqs 87-88, 112, 118-119) and grade
  presets.
- :mod:`~afcs.nav.errors`: the 15-state error model (eqs 77, 89-101) and the
  Schuler analysis of section 3.7.
- :mod:`~afcs.nav.gnss`: a receiver's position and velocity fixes.
- :mod:`~afcs.nav.ekf`: the loosely coupled 15-state EKF (eqs 141-150).
- :mod:`~afcs.nav.ukf`: its unscented variant (section 5.4).
- :mod:`~afcs.nav.constellation`, :mod:`~afcs.nav.ranging`: the nominal GPS
  constellation, pseudoranges, rates and the receiver clock.
- :mod:`~afcs.nav.tight`: the tightly coupled EKF on pseudoranges.
- :mod:`~afcs.nav.onboard`: the chain on a Simulation's truth, and laws flying
  on its solution.
- :mod:`~afcs.nav.truth`, :mod:`~afcs.nav.trials`, :mod:`~afcs.nav.compare`:
  exact reference flights, loose-against-tight trials, and the comparison
  with pyins.
"""

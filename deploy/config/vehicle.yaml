# taut-vehicle config: every key is required; units are in the key names.
rate_hz: 20  # VehicleState publishing rate, sim time [Hz]; a number in [1, 200]
step_s: 0.01  # integration step, sim time [s] (at least 50 Hz); a number in [0.001, 0.02]
command_timeout_s: 0.5  # without an ActuatorCommand for this long: propeller off, rudder neutral [s]; a number in [0.05, 60]
depth_m: 5  # depth the vehicle holds [m]; a number in [0, 100]
# initial state
start:
  x_m: 0  # north [m]; a number in [-1000000, 1000000]
  y_m: 0  # east [m]; a number in [-1000000, 1000000]
  heading_deg: 0  # heading, clockwise from north [deg]; a number in [-360, 360]
  speed_mps: 0  # initial surge speed through water [m/s]; a number in [0, 2.5]
# ocean current
current:
  model: constant  # constant (the paper's Assumption 2) or first-order Gauss-Markov speed and direction; one of: constant, gauss_markov
  speed_mps: 0  # mean current speed [m/s]; a number in [0, 3]
  direction_deg: 0  # mean direction the water flows toward, clockwise from north [deg]; a number in [-360, 360]
  speed_sigma_mps: 0.05  # gauss_markov: speed deviation [m/s]; a number in [0, 1]
  direction_sigma_deg: 5  # gauss_markov: direction deviation [deg]; a number in [0, 90]
  time_constant_s: 60  # gauss_markov: time constant [s]; a number in [0.1, 100000]
  seed: 1  # gauss_markov: random seed; an integer in [0, 2147483647]
# navigation estimate errors
navigation:
  position_noise_m: 0  # standard deviation per axis of the white position noise [m]; a number in [0, 50]
  drift_north_mps: 0  # north velocity bias, integrated into the position error [m/s]; a number in [-1, 1]
  drift_east_mps: 0  # east velocity bias, integrated into the position error [m/s]; a number in [-1, 1]
  seed: 1  # random seed of the noise; an integer in [0, 4294967295]
# the mission judged from the truth at every step, carried in VehicleState
judge:
  scenario: ""  # scenario file with the true obstacles to judge collisions and clearance against (empty: the goal only); a string
  collision_distance_m: 1  # the true position this close to a true obstacle is a collision [m]; a number in [0, 1000]
# continuing a flight after a restart
checkpoint:
  file: ""  # the true state is saved here 4 times a second (wall time); a restarted simulator continues the flight from it, coasting up to 2 s of the gap (empty: off; `taut run` sets it in the run folder and removes an old one first); a string
  max_age_s: 60  # a checkpoint older than this (sim time), or from the future, is not resumed from: the simulator starts at `start` [s]; a number in [0, 1000000]
# moving obstacles reported as contacts (simulated AIS)
contacts:
  report: false  # report every moving obstacle of judge.scenario on taut/contacts (true positions); true or false
  period_s: 1  # between reports, sim time; each is forgotten after 10 periods [s]; a number in [0.1, 60]

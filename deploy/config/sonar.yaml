# taut-sonar config: every key is required; units are in the key names.
rate_hz: 15  # ping rate, sim time [Hz]; a number in [0.1, 100]
rate_limit: warn  # a single-ping sonar cannot ping faster than c / (2 range_max_m) (7.5 Hz at 100 m): warn (ping at rate_hz anyway, as the paper's 15 Hz does) or enforce (ping at the limit); one of: warn, enforce
scenario: "deploy/scenarios/fig6a.yaml"  # scenario file with the true obstacles (relative: to the working directory, else beside this file, else in share/taut, the installed deploy/); a string
max_state_age_s: 0.5  # no ping when the newest VehicleState is older than this [s]; a number in [0.01, 10]
# sonar geometry, physics and noise
sonar:
  beams: 256  # number of beams N; an integer in [8, 2048]
  bins: 500  # range bins per beam M; an integer in [16, 4096]
  fov_horizontal_deg: 90  # horizontal field of view [deg]; a number in [1, 180]
  fov_vertical_deg: 20  # vertical field of view [deg]; a number in [1, 90]
  range_min_m: 1  # near edge of bin 0 [m]; a number in [0, 50]
  range_max_m: 100  # far edge of the last bin [m]; a number in [1, 500]
  sound_speed_mps: 1500  # sound speed [m/s]; a number in [1400, 1600]
  echo_at_max_range: 140  # mean amplitude of a normal-incidence echo at range_max_m [0..255]; a number in [1, 255]
  spreading_exponent: 1  # amplitude falls as r^-n; a number in [0, 4]
  absorption_db_per_m: 0.035  # one-way absorption [dB/m]; a number in [0, 1]
  incidence_exponent: 1  # amplitude falls as cos(incidence)^m; a number in [0, 4]
  noise_sigma: 8  # additive Rayleigh noise sigma [amplitude]; a number in [0, 100]
  range_jitter_m: 0.1  # standard deviation of the echo range [m]; a number in [0, 5]
  dropout_rate: 0.02  # probability a beam returns noise only; a number in [0, 1]
  false_return_rate: 0.005  # probability a beam carries a spurious echo; a number in [0, 1]
  echo_bins: 2  # range bins an echo spans; an integer in [1, 16]
  seed: 1  # random seed; an integer in [0, 4294967295]

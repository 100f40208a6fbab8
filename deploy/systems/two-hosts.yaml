# One system on two machines (see docs/machines.md): A runs the vehicle simulator,
# the sonar emulator and the discovery server; B the modeller, planner and autopilot.
#   taut launch deploy/systems/two-hosts.yaml --machine a --epoch E   (on A, address 10.0.0.1)
#   taut launch deploy/systems/two-hosts.yaml --machine b --epoch E   (on B)
name: taut-two-hosts
domain: 5
qos_file: ""
warp: 1
participant_profile: taut.participant.lan.udp
security: ""
discovery:
  mode: server
  server_machine: a
  server_address: 10.0.0.1
  server_port: 11811
restart:
  backoff_initial_s: 0.5
  backoff_max_s: 8
  stable_after_s: 30
  max_restarts: 5
machines:
  - name: a
    components:
      - {name: vehicle, program: taut-vehicle, config: ../config/vehicle.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: sonar, program: taut-sonar, config: ../config/sonar.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
  - name: b
    components:
      - {name: modeller, program: taut-modeller, config: ../config/modeller.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: planner, program: taut-planner, config: ../config/planner.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: autopilot, program: taut-autopilot, config: ../config/autopilot.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}

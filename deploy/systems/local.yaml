# Every Taut component on this machine, with the configs in deploy/config/.
#   taut launch deploy/systems/local.yaml
name: taut-local
domain: 0
qos_file: ""
warp: 1
participant_profile: taut.participant
security: ""
discovery:
  mode: simple
  server_machine: ""
  server_address: 127.0.0.1
  server_port: 11811
restart:
  backoff_initial_s: 0.5
  backoff_max_s: 8
  stable_after_s: 30
  max_restarts: 5
machines:
  - name: local
    components:
      - {name: vehicle, program: taut-vehicle, config: ../config/vehicle.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: sonar, program: taut-sonar, config: ../config/sonar.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: modeller, program: taut-modeller, config: ../config/modeller.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: planner, program: taut-planner, config: ../config/planner.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}
      - {name: autopilot, program: taut-autopilot, config: ../config/autopilot.yaml, args: "", restart: on-failure, nice: 0, rt_priority: 0}

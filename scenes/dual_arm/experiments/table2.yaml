# Seed 001, Table II on the bundled dual-arm scene: each task planned in the full joint space
# and with the PMDs of every task's basis (computed here from the virtual demonstrator).
# A few runs by default; the paper's protocol is --runs 100 --time-limit 100.
name: table2
scene: ../scene.yaml
runs: 5
time_limit: 10
seed: 1
threads: 1
queries: 100
select: 10
planners:
  - {name: RRTConnect}
bases:
  assembly: demonstrate
  pouring: demonstrate
  box: demonstrate
  free: demonstrate
demonstrations: {operators: 3, executions: 10, seed: 1}
tasks: [assembly, pouring, box]

# A short benchmark for tests: two tasks, their own bases, two runs.
name: smoke
scene: ../scene.yaml
runs: 2
time_limit: 5
seed: 7
threads: 1
queries: 20
select: 3
bases:
  pouring: demonstrate
  box: demonstrate
demonstrations: {operators: 1, executions: 4, seed: 1}
tasks: [pouring, box]

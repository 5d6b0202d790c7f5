# The quadruped standing under `quadruped_balance` (MIT Cheetah 3 balance QP) pushed for 0.1 s at
# the body in four directions: the largest survived push by bisection to 2 N, printed as an
# impulse beside the LIPM capturability bound M omega d of its support polygon (issue 13).
#
#   walk-sim compare sim/scenarios/experiments/quadruped_balance.experiments.yaml --out results/qbal
seeds: [1]
strategies:
  - name: quadruped_balance
    set: {log.rate: 10}
experiments:
  - name: push_left
    scenario: ../quadruped_push_balance.yaml
    search: {key: 'disturbances[0].magnitude', low: 0, high: 800, tolerance: 2, report: impulse}
    bound: capturability
  - name: push_right
    scenario: ../quadruped_push_balance.yaml
    set: {"disturbances[0].direction": [0, -1, 0]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 800, tolerance: 2, report: impulse}
    bound: capturability
  - name: push_forward
    scenario: ../quadruped_push_balance.yaml
    set: {"disturbances[0].direction": [1, 0, 0]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 800, tolerance: 2, report: impulse}
    bound: capturability
  - name: push_backward
    scenario: ../quadruped_push_balance.yaml
    set: {"disturbances[0].direction": [-1, 0, 0]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 800, tolerance: 2, report: impulse}
    bound: capturability

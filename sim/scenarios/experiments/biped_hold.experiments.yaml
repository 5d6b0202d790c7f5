# The biped under the joint-space `hold` controller at two gain settings: quiet standing for
# 10 s, and the largest pelvis push (0.1 s, at t = 1 s) it survives forward, backward and to the
# left, found by bisection and printed as an impulse beside the LIPM capturability bound
# M omega d. The runnable example of `walk-sim compare` (format: walk/runner/experiments.hpp):
#
#   walk-sim compare sim/scenarios/experiments/biped_hold.experiments.yaml --out results/hold
#
# The balance strategies (controller.type: balance with a stabilizer) are added as columns
# beside these two.
seeds: [1, 2]
strategies:
  - name: hold_stiff
    set: {controller: {type: hold, config: {kp: 3000, kd: 300}}}
  - name: hold_soft
    set: {controller: {type: hold, config: {kp: 1000, kd: 100}}}
experiments:
  - name: quiet_standing
    scenario: ../biped_push_hold.yaml
    set: {duration: 10, disturbances: []}
    metric: max_com_displacement
    pass: {survived: true, max_com_displacement: {max: 0.05}}
  - name: push_forward
    scenario: ../biped_push_hold.yaml
    search:
      key: disturbances[0].magnitude
      low: 0
      high: 600
      tolerance: 5
      report: impulse
    bound: capturability
  - name: push_backward
    scenario: ../biped_push_hold.yaml
    set:
      disturbances[0].direction: [-1, 0, 0]
    search:
      key: disturbances[0].magnitude
      low: 0
      high: 600
      tolerance: 5
      report: impulse
    bound: capturability
  - name: push_left
    scenario: ../biped_push_hold.yaml
    set:
      disturbances[0].direction: [0, 1, 0]
    search:
      key: disturbances[0].magnitude
      low: 0
      high: 600
      tolerance: 5
      report: impulse
    bound: capturability

# On sim2d the ball lies to the keeper's left, in front of the penalty area: the keeper moves
# along its line toward that side (it cuts the shooting angle) and stays in front of its goal.
# It has not seen the ball before: it finds it first (Find), then holds (Hold).
scenario: shipped goalkeeper moves toward a ball on its left on sim2d
run: {role: ../../roles/goalkeeper.yaml}
physics: sim2d
world:
  number: 1
  self: [-4.2, 0.0, 0.0]
  ball: [-2.5, 2.2]
duration: 7
expect:
  - {eventually: {within: 7, blackboard: {key: self_y, is: "> 0.25"}}}
  - {always: {blackboard: {key: self_x, is: "< -3.5"}}}
  - {eventually: {within: 3, active: "*/Hold/GoalkeeperPosition"}}
  - {always: {not_active: "*/Clearing/*"}}

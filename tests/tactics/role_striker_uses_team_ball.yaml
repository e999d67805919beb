# The striker does not see the ball itself, but a teammate reports it: it plays on the team
# ball (chases it) instead of searching. Without the report it searches
# (role_striker_searches_lost_ball).
scenario: shipped striker uses the team ball when it does not see the ball
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [-1.0, 0.0, 0.0]
  team_ball: [0.5, -1.0]
duration: 1
expect:
  - {always: {not_active: "*/BallSearch/*"}}
  - {always: {active: "*/TacticalApproach/ApproachBall"}}
  - {always: {after: 0.1, motion: walk}}
  - {at_end: {blackboard: {key: ball_seen, is: false}}}

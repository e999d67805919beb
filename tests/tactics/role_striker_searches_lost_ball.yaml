# The ball is seen, then lost. The striker keeps playing on its last sighting for a while
# (ball.known_age), then searches: head scan and turn in place (ScanForBall), no chasing.
scenario: shipped striker searches when the ball is lost
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [0.0, 0.0, 0.0]
  ball: [1.5, 1.0]
script:
  - {at: 0.5, set: {ball_seen: false}}
duration: 8
expect:
  - {never: {within: 1.5, active: "*/BallSearch/*"}}
  - {eventually: {after: 0.5, within: 7, active: "*/BallSearch/ScanForBall"}}
  - {at_end: {active: "*/BallSearch/ScanForBall"}}
  - {at_end: {not_active: "*/TacticalApproach/*"}}
  - {at_end: {motion: walk}}

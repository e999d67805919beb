# Game state Set: the striker stands and watches the ball; when the game starts it plays.
scenario: shipped striker stands still in Set, plays when Playing starts
run: {role: ../../roles/striker.yaml}
world:
  number: 3
  self: [-1.0, 0.0, 0.0]
  ball: [0.0, 0.0]
  game_state: set
script:
  - {at: 1.0, set: {game_state: playing}}
duration: 2
expect:
  - {always: {within: 0.95, active: "*/Waiting/LookAtBall"}}
  - {never: {within: 0.95, motion: walk}}
  - {never: {within: 0.95, motion: kick}}
  - {eventually: {after: 1.0, within: 1.5, active: "*/TacticalApproach/ApproachBall"}}
  - {eventually: {after: 1.0, within: 1.5, motion: walk}}

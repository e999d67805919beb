# The ball lies at the field player's feet: after the initial state it goes through the
# approach states to atBall and kicks toward the opponent goal.
scenario: field player kicks a ball at its feet
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [1.0, 0.0, 0.0]
  ball: [1.2, 0.0]
mocks:
  - {skill: IsPenalized, kind: condition, result: "penalized and 'success' or 'failure'"}
  - {skill: HasFallen, kind: condition, result: "fallen and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: BallLost, kind: condition, result: "ball_age > 1 and 'success' or 'failure'"}
  - {skill: BallCloserThan, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: Stand, result: [RUNNING], motion: stand}
  - {skill: LookAround, result: [RUNNING]}
  - {skill: WalkToBall, result: "ball_distance < 0.25 and 'success' or 'running'", motion: {walk_to: ball}}
  - {skill: Kick, result: [RUNNING, RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: GetUp, result: [RUNNING, RUNNING, RUNNING, SUCCESS]}
duration: 4
expect:
  - {eventually: {within: 3.0, state: {machine: FieldPlayer, is: atBall}}}
  - {eventually: {within: 4.0, state: {machine: FieldPlayer, is: kick}}}
  - {eventually: {within: 4.0, kick: {direction: goal, tolerance_deg: 5}}}
  - {mock: Kick, called: ">= 1"}

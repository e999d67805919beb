# The ball goes out of sight while the field player walks to it: after a second without it
# (BallLost) the machine returns to its initial state and the robot stands.
scenario: field player returns to initial when the ball is lost
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.5, 0.0]
script:
  - {at: 3.0, set: {ball_seen: false}}
mocks:
  - {skill: IsPenalized, kind: condition, result: "penalized and 'success' or 'failure'"}
  - {skill: HasFallen, kind: condition, result: "fallen and 'success' or 'failure'"}
  - {skill: BallSeen, kind: condition, result: "ball_seen and 'success' or 'failure'"}
  - {skill: BallLost, kind: condition, result: "ball_age > 1 and 'success' or 'failure'"}
  - {skill: BallCloserThan, kind: condition, result: "ball_seen and ball_distance < distance and 'success' or 'failure'"}
  - {skill: Stand, result: [RUNNING], motion: stand}
  - {skill: LookAround, result: [RUNNING]}
  - {skill: WalkToBall, result: [RUNNING], motion: {walk_to: ball}}
  - {skill: Kick, result: [RUNNING, RUNNING, SUCCESS], motion: {kick: goal}}
  - {skill: GetUp, result: [RUNNING, RUNNING, RUNNING, SUCCESS]}
duration: 5
expect:
  - {at: 2.9, state: {machine: FieldPlayer, is: seeBall_far2}}
  - {eventually: {after: 3.0, within: 4.5, state: {machine: FieldPlayer, is: initial}}}
  - {at_end: {motion: stand}}

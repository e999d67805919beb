# A penalized field player stands: the penalized state, never a walk or a kick.
scenario: penalized robot does not move (field player)
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [0.0, -3.0, 1.57]
  ball: [0.5, 0.0]
  penalized: true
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
  - {never: {motion: walk}}
  - {never: {motion: kick}}
  - {always: {after: 0.1, state: {machine: FieldPlayer, is: penalized}}}
  - {mock: WalkToBall, called: 0}

# On sim2d a penalized robot stands off the field: it never commands a walk, and nothing
# scores.
scenario: penalized robot does not move (sim2d)
run: {behavior: ../../trees/nao2012_field_player.xml}
physics: sim2d
world:
  number: 2
  self: [0.0, -3.0, 1.57]
  ball: [0.0, 0.0]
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
  - {skill: Kick, result: [SUCCESS], motion: {kick: goal}}
  - {skill: GetUp, result: [SUCCESS]}
duration: 5
expect:
  - {never: {motion: walk}}
  - {always: {after: 0.1, state: {machine: FieldPlayer, is: penalized}}}
  - {at_end: {blackboard: {key: penalized, is: true}}}

# The field player falls at 2.5 s: the common transition forces the fallen state, GetUp runs,
# and then the machine starts over in its initial state.
scenario: fallen field player gets up and starts over
run: {behavior: ../../trees/nao2012_field_player.xml}
rate: 10
world:
  self: [0.0, 0.0, 0.0]
  ball: [3.5, 0.0]
script:
  - {at: 2.5, set: {fallen: true}}
  - {at: 2.6, set: {fallen: false}}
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
duration: 4
expect:
  - {at: 2.5, state: {machine: FieldPlayer, is: fallen}}
  - {mock: GetUp, called: 4}
  - {eventually: {after: 3.0, state: {machine: FieldPlayer, is: initial}}}

# The 2012 NAO field player (trees/nao2012_field_player.xml): after the initial 2 s it sees a
# ball 2.5 m away and walks to it (seeBall_far2: closer than 3 m but not 2 m).
scenario: field player walks to a far ball
run: {behavior: ../../trees/nao2012_field_player.xml}
world:
  self: [0.0, 0.0, 0.0]
  ball: [2.5, 0.0]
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
  - {at: 1.0, state: {machine: FieldPlayer, is: initial}}
  - {eventually: {after: 2.0, within: 2.5, state: {machine: FieldPlayer, is: seeBall_far2}}}
  - {at_end: {motion: walk_to}}
  - {mock: WalkToBall, called: ">= 30", with: {speed: 0.8}}
  - {never: {state: {machine: FieldPlayer, is: kick}}}

# The Tribots attacker on sim2d physics, every skill real: the ball lies on the right wing
# just inside the opponent half, behind the robot, which does not see it. It patrols (turns,
# searching), sees the ball and approaches it; on reaching it the wing attack starts with the
# dribble along the right touchline, past x = 2 m it turns to the middle, kicks and scores.
# (Measured with seed 1: ApproachBall at 1.2 s, WingAttack at 4.4 s, TurnToMiddle at 17.3 s,
# Kick at 24.7 s, the goal at 26.0 s; the windows leave room for changes in the skills.)
scenario: attacker wing attack on sim2d
run: {role: ../../roles/attacker.yaml}
physics: sim2d
seed: 1
world:
  number: 3
  self: [1.0, -2.0, 3.14]
  ball: [1.3, -2.4]
duration: 32
expect:
  - {always: {within: 1.0, intention: {arbitrator: AttackerStrategy, is: Patrol}}}
  - {always: {within: 1.0, active: "*/Patrol/SearchBall/ScanForBall"}}
  - {eventually: {within: 3, intention: {arbitrator: AttackerStrategy, is: ApproachBall}}}
  - {never: {within: 3, intention: {arbitrator: AttackerStrategy, is: WingAttack}}}
  - {eventually: {within: 9, intention: {arbitrator: AttackerStrategy, is: WingAttack}}}
  - {eventually: {within: 9, active: "*/WingAttack/DribbleAlongTouchline/*/RightTouchline"}}
  - {never: {within: 8, active: "*/TurnToMiddle"}}
  - {eventually: {within: 22, active: "*/WingAttack/TurnToMiddle/*"}}
  - {eventually: {within: 32, active: "*/WingAttack/Kick/*"}}
  - {eventually: {within: 32, goal: scored}}
  - {never: {goal: conceded}}

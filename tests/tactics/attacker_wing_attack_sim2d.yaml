# The Tribots attacker on sim2d physics, every skill real: the ball lies on the right wing
# behind the robot, which does not see it. It patrols (turns searching), sees the ball and
# approaches it, and on reaching it starts the wing attack along the touchline; past x = 2 m it
# turns to the middle and kicks at the goal.
scenario: attacker wing attack on sim2d
run: {role: ../../roles/attacker.yaml}
physics: sim2d
seed: 1
world:
  number: 3
  self: [-0.5, -1.8, 1.57]
  ball: [-0.8, -2.4]
duration: 30
expect:
  - {always: {within: 0.5, intention: {arbitrator: AttackerStrategy, is: Patrol}}}
  - {eventually: {within: 5, intention: {arbitrator: AttackerStrategy, is: ApproachBall}}}
  - {eventually: {within: 15, intention: {arbitrator: AttackerStrategy, is: WingAttack}}}
  - {eventually: {within: 15, active: "*/DribbleAlongTouchline/RightTouchline"}}
  - {eventually: {within: 30, active: "*/TurnToMiddle"}}
  - {eventually: {within: 30, active: "*/WingAttack/Kick/*"}}
  - {eventually: {within: 30, goal: scored}}

<?xml version="1.0" encoding="UTF-8"?>
<!--
  Test data: the paper's attacker with the paper's skill names, for the arbitrator unit tests
  (tests/unit/bdi/attacker_test.cpp) and the scenario runner's tests, where those skills are
  scripted stand-ins. The shipped version that plays on sim2d with real skills is
  trees/attacker_strategy.xml.

  The attacker of the Brainstormers Tribots ("Cognitive Concepts in Autonomous Soccer Playing
  Robots"), as a Libero arbitrator (docs/arbitrators.md):

    AttackerStrategy (highest priority first)
      1. WingAttack (sequence)       invoke: the robot has the ball
           DribbleAlongTouchline     not interruptible; committed while the skill runs (it
                                     succeeds when it reaches its point in the opponent half)
           TurnToMiddle              interruptible: left as soon as Kick may start
           Kick                      invoke: in a good passing position; committed while the
                                     kick runs (until kicked)
      2. ApproachBall                invoke: the ball position is known
      3. Patrol                      invoke: always

  WingAttack writes neither invoke nor commit for its stages' arbitrator: it uses invoke=HasBall
  and the sequence's own commitment (eq. 11). Skills and conditions assumed from the ball and
  locomotion plugins: HasBall, BallSeen, GoodPassingPosition (conditions), DribbleAlongTouchline,
  TurnToMiddle, Kick, ApproachBall, Patrol (actions, RUNNING until done).
-->
<root BTCPP_format="4" main_tree_to_execute="AttackerStrategy">
  <Arbitrator ID="AttackerStrategy" policy="priority">
    <Option name="WingAttack">
      <Invoke><HasBall/></Invoke>
      <Arbitrator policy="sequence">
        <Option name="DribbleAlongTouchline" invoke="true">
          <DribbleAlongTouchline/>
        </Option>
        <Option name="TurnToMiddle" invoke="true" interruptible="true">
          <TurnToMiddle/>
        </Option>
        <Option name="Kick">
          <Invoke><GoodPassingPosition/></Invoke>
          <Kick/>
        </Option>
      </Arbitrator>
    </Option>
    <Option name="ApproachBall">
      <Invoke><BallSeen/></Invoke>
      <ApproachBall/>
    </Option>
    <Option name="Patrol" invoke="true">
      <Patrol/>
    </Option>
  </Arbitrator>
</root>

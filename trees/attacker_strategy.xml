<?xml version="1.0" encoding="UTF-8"?>
<!--
  The attacker of the Brainstormers Tribots ("Cognitive Concepts in Autonomous Soccer Playing
  Robots"), as a Libero arbitrator (docs/arbitrators.md), bound to the real skills of the
  motion, ball, conditions and positioning plugins (docs/skills.md, docs/positioning.md):

    AttackerStrategy (highest priority first)
      1. WingAttack (sequence)       invoke: the robot has the ball (HasBall)
           DribbleAlongTouchline     not interruptible; committed until the ball reaches the
                                     point x = 2 m in the opponent half (or is lost)
           TurnToMiddle              interruptible: left as soon as Kick may start
           Kick                      invoke: in a good passing position (has the ball, in
                                     shooting range); committed while the kick runs (until kicked)
      2. ApproachBall                invoke: the ball position is known (and, in a team, this
                                     robot leads the attack: teammates do not all chase it)
      3. Patrol                      invoke: always

  WingAttack writes neither invoke nor commit for its stages' arbitrator: it uses invoke=HasBall
  and the sequence's own commitment (eq. 11). The stages are compositions of Dribble, AlignToKick
  and Kick; no skill of their own. "Has the ball" is lost on every touch of a dribble (the ball
  rolls ahead of the robot), so the dribbling stages commit on the ball staying close
  (ball_distance < 1 m) instead of on HasBall.

  Attacker (the role's root) puts the game controller's overrides (trees/common.xml) in front.
-->
<root BTCPP_format="4" main_tree_to_execute="AttackerStrategy">
  <include path="common.xml"/>

  <Arbitrator ID="AttackerStrategy" policy="priority">
    <Option name="WingAttack">
      <Invoke><HasBall/></Invoke>
      <Arbitrator policy="sequence">
        <Option name="DribbleAlongTouchline" invoke="true"
                commit="ball_known and ball_distance &lt; 1.0 and ball_x &lt; 2.0">
          <SubTree ID="DribbleAlongTouchline"/>
        </Option>
        <Option name="TurnToMiddle" invoke="true" interruptible="true"
                commit="ball_known and ball_distance &lt; 1.0">
          <SubTree ID="TurnToMiddle"/>
        </Option>
        <Option name="Kick">
          <Invoke><SubTree ID="GoodPassingPosition"/></Invoke>
          <SubTree ID="KickAtGoal"/>
        </Option>
      </Arbitrator>
    </Option>
    <Option name="ApproachBall">
      <Invoke>
        <Sequence name="BallPositionKnown">
          <BallKnown/>
          <LeadsAttack/>
        </Sequence>
      </Invoke>
      <ApproachBall target="4.5;0"/>
    </Option>
    <Option name="Patrol" invoke="true">
      <SubTree ID="Patrol"/>
    </Option>
  </Arbitrator>

  <!-- Along the touchline on the ball's side (chosen when the dribble starts) toward the
       opponent corner; the stage's commitment ends it at x = 2 m, short of this target. -->
  <BehaviorTree ID="DribbleAlongTouchline">
    <Fallback name="DribbleAlongTouchline">
      <Dribble name="LeftTouchline" target="3.5;2.2" _skipIf="ball_y &lt; 0"/>
      <Dribble name="RightTouchline" target="3.5;-2.2"/>
    </Fallback>
  </BehaviorTree>

  <!-- Dribbling toward the goal centre turns the robot and the ball to the middle. -->
  <BehaviorTree ID="TurnToMiddle">
    <Dribble name="TurnToMiddle" target="4.5;0"/>
  </BehaviorTree>

  <BehaviorTree ID="GoodPassingPosition">
    <Sequence name="GoodPassingPosition">
      <HasBall/>
      <InShootingRange/>
    </Sequence>
  </BehaviorTree>

  <!-- Adjust (rotation and lateral steps only), then the kick lock of Kick. -->
  <BehaviorTree ID="KickAtGoal">
    <Sequence name="KickAtGoal">
      <AlignToKick target="4.5;0"/>
      <Kick target="4.5;0"/>
    </Sequence>
  </BehaviorTree>

  <!-- Without the ball: look for it; knowing it (a teammate leads): take the best open
       position by grid utility, watching the ball. -->
  <BehaviorTree ID="Patrol">
    <ReactiveFallback name="Patrol">
      <ReactiveSequence name="SearchBall">
        <Inverter>
          <BallKnown/>
        </Inverter>
        <ScanForBall/>
      </ReactiveSequence>
      <Parallel name="SupportPosition" success_count="-1" failure_count="1">
        <UtilityPosition/>
        <LookAtBall/>
      </Parallel>
    </ReactiveFallback>
  </BehaviorTree>

  <BehaviorTree ID="Attacker">
    <ReactiveFallback name="Attacker">
      <SubTree ID="GameControl"/>
      <SubTree ID="AttackerStrategy"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>

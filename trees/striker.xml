<?xml version="1.0" encoding="UTF-8"?>
<!--
  The striker of Inha-United (soccer-notes.md): four high-level states, checked in order on
  every tick.
    BallSearch        the ball is unknown to the robot and to the team
    CooperativePlay   a teammate leads the attack: take the best open position by grid utility
    PrecisionAttack   in shooting range: approach, adjust (lateral and rotation only), kick;
                      the kick lock of the Kick skill keeps a started kick going
    TacticalApproach  otherwise: chase the ball and dribble it toward the opponent goal
  The shooting range is the parameter striker.shoot_distance, which the Finishing tuner
  raises when the team is desperate (roles/tactics.yaml).
-->
<root BTCPP_format="4" main_tree_to_execute="Striker">
  <include path="common.xml"/>

  <BehaviorTree ID="Striker">
    <ReactiveFallback name="Striker">
      <SubTree ID="GameControl"/>
      <SubTree ID="BallSearch"/>
      <ReactiveSequence name="CooperativePlay">
        <Inverter>
          <LeadsAttack/>
        </Inverter>
        <Parallel success_count="-1" failure_count="1">
          <UtilityPosition/>
          <LookAtBall/>
        </Parallel>
      </ReactiveSequence>
      <ReactiveSequence name="PrecisionAttack">
        <InShootingRange/>
        <SubTree ID="Shoot"/>
      </ReactiveSequence>
      <!-- Far from the goal: chase the ball and play it forward at once (a quick shot). -->
      <Sequence name="TacticalApproach">
        <ApproachBall target="4.5;0"/>
        <Kick target="4.5;0"/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>

  <BehaviorTree ID="Shoot">
    <Sequence name="Shoot">
      <ApproachBall target="4.5;0"/>
      <AlignToKick target="4.5;0"/>
      <Kick target="4.5;0"/>
    </Sequence>
  </BehaviorTree>
</root>

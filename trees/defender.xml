<?xml version="1.0" encoding="UTF-8"?>
<!--
  The defender of Inha-United: it leads when it is the player with the smallest time to the
  ball (LeadsAttack).
    BallSearch        the ball is unknown to the robot and to the team
    OffTheBall        not leading: stand between goal and ball in the own half, else hold the
                      defensive line defender.line_x (moved up by the LineDefense tuner)
    Clearing          leading and an opponent has the ball: kick it away from the own goal
    PassOrKick        leading: pass to the best free teammate if the pass is worth it
                      (SelectPassTarget), else kick forward
-->
<root BTCPP_format="4" main_tree_to_execute="Defender">
  <include path="common.xml"/>

  <BehaviorTree ID="Defender">
    <ReactiveFallback name="Defender">
      <SubTree ID="GameControl"/>
      <SubTree ID="BallSearch"/>
      <ReactiveSequence name="OffTheBall">
        <Inverter>
          <LeadsAttack/>
        </Inverter>
        <Parallel success_count="-1" failure_count="1">
          <DefenderPosition/>
          <LookAtBall/>
        </Parallel>
      </ReactiveSequence>
      <ReactiveSequence name="Clearing">
        <OpponentHasBall/>
        <Sequence>
          <ApproachBall target="4.5;0"/>
          <ClearBall/>
        </Sequence>
      </ReactiveSequence>
      <Sequence name="PassOrKick">
        <ApproachBall target="4.5;0"/>
        <Fallback>
          <Sequence name="Pass">
            <SelectPassTarget target="{pass_target}"/>
            <AlignToKick target="{pass_target}"/>
            <Kick target="{pass_target}" strength="0.6"/>
          </Sequence>
          <Sequence name="KickForward">
            <AlignToKick target="4.5;0"/>
            <Kick target="4.5;0"/>
          </Sequence>
        </Fallback>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>

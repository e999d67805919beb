<?xml version="1.0" encoding="UTF-8"?>
<!--
  The goalkeeper of Inha-United.
    Find      the ball is lost: turn head and body to cover the whole area
    Clearing  the ball is within 2 m in front of the own goal: kick it away from the goal
    Hold      default: keep moving to the point that minimises the shooting angle, from the
              Kalman-filtered ball prediction (GoalkeeperPosition)
-->
<root BTCPP_format="4" main_tree_to_execute="Goalkeeper">
  <include path="common.xml"/>

  <BehaviorTree ID="Goalkeeper">
    <ReactiveFallback name="Goalkeeper">
      <SubTree ID="GameControl"/>
      <ReactiveSequence name="Find">
        <Inverter>
          <BallKnown/>
        </Inverter>
        <ScanForBall/>
      </ReactiveSequence>
      <ReactiveSequence name="Clearing">
        <Condition if="ball_x &lt; -2.5 and ball_y &lt; 1.5 and ball_y &gt; -1.5"/>
        <Sequence>
          <ApproachBall target="4.5;0"/>
          <ClearBall/>
        </Sequence>
      </ReactiveSequence>
      <!-- Hold: keep cutting the angle while the head follows the ball. -->
      <Parallel name="Hold" success_count="-1" failure_count="1">
        <GoalkeeperPosition/>
        <LookAtBall/>
      </Parallel>
    </ReactiveFallback>
  </BehaviorTree>
</root>

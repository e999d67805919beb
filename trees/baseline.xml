<?xml version="1.0" encoding="UTF-8"?>
<!-- The baseline to measure strategies against: everyone chases the ball and kicks it toward
     the opponent goal. -->
<root BTCPP_format="4" main_tree_to_execute="Baseline">
  <include path="common.xml"/>

  <BehaviorTree ID="Baseline">
    <ReactiveFallback name="Baseline">
      <SubTree ID="GameControl"/>
      <SubTree ID="BallSearch"/>
      <Sequence name="Chase">
        <ApproachBall target="4.5;0"/>
        <Kick target="4.5;0"/>
      </Sequence>
    </ReactiveFallback>
  </BehaviorTree>
</root>

<?xml version="1.0" encoding="UTF-8"?>
<!-- Built-in nodes around mocked skills, for scenario tests: a pass is tried up to three
     times, then the robot shoots; the result is written to the blackboard. -->
<root BTCPP_format="4" main_tree_to_execute="PassPlay">
  <BehaviorTree ID="PassPlay">
    <Sequence name="Play">
      <Fallback name="Deliver">
        <RetryUntilSuccessful num_attempts="3">
          <Pass name="Pass" receiver="2" target="{pass_target}"/>
        </RetryUntilSuccessful>
        <Shoot name="Shoot"/>
      </Fallback>
      <SetBlackboard output_key="{play_done}" value="yes"/>
    </Sequence>
  </BehaviorTree>
</root>

<?xml version="1.0" encoding="UTF-8"?>
<!-- A small striker for scenario tests: shoot when the ball is in range, else go to a seen
     ball, else search. Its skills are mocked in the scenarios (tests/tactics/striker_*.yaml). -->
<root BTCPP_format="4" main_tree_to_execute="StrikerMini">
  <BehaviorTree ID="StrikerMini">
    <ReactiveFallback name="Play">
      <Sequence name="PrecisionAttack">
        <BallInRange distance="0.4"/>
        <Kick name="Shoot" strength="0.8"/>
      </Sequence>
      <ReactiveSequence name="Chase">
        <BallSeen/>
        <ApproachBall/>
      </ReactiveSequence>
      <SearchBall name="BallSearch"/>
    </ReactiveFallback>
  </BehaviorTree>
</root>

<?xml version="1.0" encoding="UTF-8"?>
<!--
  What every player does before it plays: the overrides of the 2012 NAO project and of the
  GameController. GameControl is RUNNING while it is in charge (penalized, fallen, not playing)
  and FAILURE while the robot should play, so a role's tree puts it first in a
  ReactiveFallback and plays in the following branches:

    <ReactiveFallback>
      <SubTree ID="GameControl"/>
      ... the role's own play ...
    </ReactiveFallback>

  ReactiveFallback re-checks it on every tick: a robot that falls or is penalized drops what
  it was doing at once (the running skill is halted).
-->
<root BTCPP_format="4">
  <BehaviorTree ID="GameControl">
    <ReactiveFallback name="GameControl">
      <!-- Penalized: no motion at all until the penalty ends. -->
      <KeepRunningUntilFailure name="Penalized">
        <Penalized/>
      </KeepRunningUntilFailure>
      <!-- Fallen: get up (CheckAndStandUp is RUNNING until the robot stands). -->
      <ReactiveSequence name="Fallen">
        <Fallen/>
        <CheckAndStandUp/>
      </ReactiveSequence>
      <!-- Ready: walk to the kick-off position, then wait there. -->
      <ReactiveSequence name="Ready">
        <GameStateIs state="ready"/>
        <KeepRunningUntilFailure>
          <WalkToKickoff/>
        </KeepRunningUntilFailure>
      </ReactiveSequence>
      <!-- Initial, set, finished: stand and look at the ball. -->
      <ReactiveSequence name="Waiting">
        <Inverter>
          <GameStateIs state="playing"/>
        </Inverter>
        <LookAtBall/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>

  <!-- Ball search when neither this robot nor its team knows where the ball is. -->
  <BehaviorTree ID="BallSearch">
    <ReactiveSequence name="BallSearch">
      <Inverter>
        <BallKnown/>
      </Inverter>
      <ScanForBall/>
    </ReactiveSequence>
  </BehaviorTree>
</root>

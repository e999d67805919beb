<?xml version="1.0" encoding="UTF-8"?>
<!--
  The striker of trees/striker.xml written as CABSL-style state machines (docs/state-machines.md),
  three options deep so that each decision lives where B-Human would put it:

    StrikerFsm    game control. Penalized, fallen, ready and "not playing" are common
                  transitions, in the order of common.xml's GameControl: they override every
                  state (the running action is halted) before the play is looked at.
    StrikerPlay   who plays the ball. The ball unknown to robot and team (search) and "a
                  teammate leads the attack" (support) are common transitions, so they are
                  re-checked every cycle as the tree's ReactiveFallback does.
    Attack        how the ball is played. Far from the goal: chase it and kick at once (the
                  tree's TacticalApproach, a quick shot); in shooting range: approach, adjust,
                  kick (PrecisionAttack). The kick state has no way out but the end of the kick
                  (the Kick skill's lock): a started kick is never dropped for a better idea,
                  only for the overrides of the two options above.

  Same skills and parameters as the tree (striker.shoot_distance, the Finishing tuner...).
-->
<root BTCPP_format="4" main_tree_to_execute="StrikerFsm">
  <StateMachine ID="StrikerFsm" description="striker: game control over the play">
    <CommonTransition>
      <Goto state="penalized"><Penalized/></Goto>
      <Goto state="fallen"><Fallen/></Goto>
      <Goto state="ready"><GameStateIs state="ready"/></Goto>
      <Goto state="waiting"><Inverter><GameStateIs state="playing"/></Inverter></Goto>
    </CommonTransition>

    <InitialState name="play">
      <Action><SubTree ID="StrikerPlay"/></Action>
    </InitialState>

    <!-- The overrides stay while their common transition keeps firing (which skips the
         state's own transition); once it stops, they go back to play. -->
    <State name="penalized">
      <Transition><Goto state="play"/></Transition>
    </State>
    <State name="fallen">
      <Transition><Goto state="play"/></Transition>
      <Action><CheckAndStandUp/></Action>
    </State>
    <State name="ready">
      <Transition><Goto state="play"/></Transition>
      <Action><WalkToKickoff/></Action>
    </State>
    <State name="waiting">
      <Transition><Goto state="play"/></Transition>
      <Action><LookAtBall/></Action>
    </State>
  </StateMachine>

  <StateMachine ID="StrikerPlay" description="striker: search, support or attack">
    <!-- One LeadsAttack node, evaluated every cycle the ball is known, keeps its hysteresis. -->
    <CommonTransition>
      <Goto state="search"><Inverter><BallKnown/></Inverter></Goto>
      <Goto state="support"><Inverter><LeadsAttack/></Inverter></Goto>
    </CommonTransition>

    <!-- Reached only when the ball is known and this robot leads: attack. -->
    <InitialState name="search">
      <Transition><Goto state="attack"/></Transition>
      <Action><ScanForBall/></Action>
    </InitialState>
    <State name="support">
      <Transition><Goto state="attack"/></Transition>
      <Action><UtilityPosition/><LookAtBall/></Action>
    </State>
    <State name="attack">
      <Action><SubTree ID="Attack"/></Action>
    </State>
  </StateMachine>

  <StateMachine ID="Attack" description="striker: chase and quick shot, or approach, align, kick">
    <InitialState name="chase">
      <Transition>
        <Goto state="approach"><InShootingRange/></Goto>
        <Goto state="kick" if="action_done"/>
      </Transition>
      <Action><ApproachBall target="4.5;0"/></Action>
    </InitialState>
    <State name="approach">
      <Transition>
        <Goto state="chase"><Inverter><InShootingRange/></Inverter></Goto>
        <Goto state="align" if="action_done"/>
      </Transition>
      <Action><ApproachBall target="4.5;0"/></Action>
    </State>
    <!-- Adjust: lateral velocity and rotation only; lost alignment sends it back to approach. -->
    <State name="align">
      <Transition>
        <Goto state="chase"><Inverter><InShootingRange/></Inverter></Goto>
        <Goto state="kick" if="action_done"/>
        <Goto state="approach" if="action_aborted"/>
      </Transition>
      <Action><AlignToKick target="4.5;0"/></Action>
    </State>
    <!-- Kick lock: only the kick's own end leaves this state. -->
    <State name="kick">
      <Transition>
        <Goto state="chase" if="action_done"/>
        <Goto state="chase" if="action_aborted"/>
      </Transition>
      <Action><Kick target="4.5;0"/></Action>
    </State>
  </StateMachine>
</root>

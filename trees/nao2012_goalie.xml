<?xml version="1.0" encoding="UTF-8"?>
<!-- The goalie of the 2012 NAO soccer project as a CABSL-style state machine
     (reference/soccer-notes.md): Initial -> badPos <-> goodPos (adjust / stay), with penalized
     and fallen as common transitions. The two tolerances give hysteresis: GoToGoalPosition
     succeeds within its own (small) tolerance, goodPos is left only beyond `tolerance`.
     Skills used: Stand, LookAround, GoToGoalPosition, TrackBall, GetUp; conditions IsPenalized,
     HasFallen, AwayFromGoalPosition(tolerance). -->
<root BTCPP_format="4" main_tree_to_execute="Goalie">
  <StateMachine ID="Goalie" description="2012 NAO goalie">
    <Argument name="tolerance" type="double" default="0.3"/>

    <CommonTransition>
      <Goto state="penalized"><IsPenalized/></Goto>
      <Goto state="fallen"><HasFallen/></Goto>
    </CommonTransition>

    <InitialState name="initial">
      <Transition><Goto state="badPos" if="state_time >= 2"/></Transition>
      <Action><Stand/><LookAround/></Action>
    </InitialState>

    <!-- Adjust: walk back into the goal position. -->
    <State name="badPos">
      <Transition><Goto state="goodPos" if="action_done"/></Transition>
      <Action><GoToGoalPosition/></Action>
    </State>

    <!-- Stay: face the ball until pushed out of position. -->
    <State name="goodPos">
      <Transition><Goto state="badPos"><AwayFromGoalPosition tolerance="{tolerance}"/></Goto></Transition>
      <Action><TrackBall/></Action>
    </State>

    <State name="penalized">
      <Transition><Goto state="initial"/></Transition>
      <Action><Stand/></Action>
    </State>
    <State name="fallen">
      <Transition><Goto state="initial" if="action_done"/></Transition>
      <Action><GetUp/></Action>
    </State>
  </StateMachine>
</root>

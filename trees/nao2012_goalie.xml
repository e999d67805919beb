<?xml version="1.0" encoding="UTF-8"?>
<!-- The goalie of the 2012 NAO soccer project as a CABSL-style state machine
     (reference/soccer-notes.md): Initial -> badPos <-> goodPos (adjust / stay), with penalized
     and fallen as common transitions. The two tolerances give hysteresis: WalkToPose succeeds
     within walk.position_tolerance (0.1 m), goodPos is left only beyond `tolerance`.
     Skills (docs/skills.md): Stand, ScanForBall, WalkToPose, Stop, LookAtBall,
     CheckAndStandUp; conditions Penalized, Fallen. Composed where the plugins have no such
     skill:
       look around          ScanForBall then Stand (the head sweeps, the body stays)
       go to goal position  WalkToPose to the argument `position`
       track the ball       Stop and LookAtBall (the body stays, the head follows the ball)
       away from position   a Lua condition on self_x, self_y (docs/world.md) -->
<root BTCPP_format="4" main_tree_to_execute="Goalie">
  <StateMachine ID="Goalie" description="2012 NAO goalie">
    <Argument name="tolerance" type="double" default="0.3"/>
    <Argument name="position" type="pose2" default="-4.2;0;0"/>

    <CommonTransition>
      <Goto state="penalized"><Penalized/></Goto>
      <Goto state="fallen"><Fallen/></Goto>
    </CommonTransition>

    <InitialState name="initial">
      <Transition><Goto state="badPos" if="state_time >= 2"/></Transition>
      <Action><ScanForBall/><Stand/></Action>
    </InitialState>

    <!-- Adjust: walk back into the goal position. -->
    <State name="badPos">
      <Transition><Goto state="goodPos" if="action_done"/></Transition>
      <Action><LookAtBall/><WalkToPose target="{position}"/></Action>
    </State>

    <!-- Stay: face the ball until pushed out of position. -->
    <State name="goodPos">
      <Transition>
        <Goto state="badPos"
              if="(self_x - position['x'])^2 + (self_y - position['y'])^2 > tolerance^2"/>
      </Transition>
      <Action><Stop/><LookAtBall/></Action>
    </State>

    <State name="penalized">
      <Transition><Goto state="initial"/></Transition>
      <Action><Stand/></Action>
    </State>
    <State name="fallen">
      <Transition><Goto state="initial" if="action_done"/></Transition>
      <Action><CheckAndStandUp/></Action>
    </State>
  </StateMachine>
</root>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The field player of the 2012 NAO soccer project as a CABSL-style state machine
     (reference/soccer-notes.md): Initial -> (wait, localize) seeBall_far1 -> ... -> seeBall_far4
     -> atBall -> kick -> Initial. Penalized and fallen override every state through the common
     transition: the running action is stopped and the machine is forced into that state.
     Skills (docs/skills.md): Stand, ScanForBall, LookAtBall, ApproachBall, Kick,
     CheckAndStandUp; conditions Penalized, Fallen, BallSeen, BallKnown, BallNear(distance).
     Composed where the plugins have no such skill:
       look around    ScanForBall then Stand: the head sweeps, Stand (the later body command)
                      keeps the body still
       ball lost      Inverter(BallKnown): neither the robot nor the team saw it for
                      ball.known_age seconds
     The approach bands share ApproachBall (behind the ball, facing the goal): it has no speed
     port, its speed is the parameter ball.approach_speed. -->
<root BTCPP_format="4" main_tree_to_execute="FieldPlayer">
  <StateMachine ID="FieldPlayer" description="2012 NAO field player">
    <CommonTransition>
      <Goto state="penalized"><Penalized/></Goto>
      <Goto state="fallen"><Fallen/></Goto>
    </CommonTransition>

    <!-- Stand still and look around for 2 s (localizing), then until the ball is seen. The
         self-goto comes first: while it matches, no later goto is looked at. -->
    <InitialState name="initial">
      <Transition>
        <Goto state="initial" if="state_time &lt; 2"/>
        <Goto state="seeBall_far1"><BallSeen/></Goto>
      </Transition>
      <Action><ScanForBall/><Stand/></Action>
    </InitialState>

    <!-- Approach in four bands of distance; the head follows the ball. -->
    <State name="seeBall_far1">
      <Transition>
        <Goto state="initial"><Inverter><BallKnown/></Inverter></Goto>
        <Goto state="seeBall_far2"><BallNear distance="3.0"/></Goto>
      </Transition>
      <Action><LookAtBall/><ApproachBall/></Action>
    </State>
    <State name="seeBall_far2">
      <Transition>
        <Goto state="initial"><Inverter><BallKnown/></Inverter></Goto>
        <Goto state="seeBall_far3"><BallNear distance="2.0"/></Goto>
      </Transition>
      <Action><LookAtBall/><ApproachBall/></Action>
    </State>
    <State name="seeBall_far3">
      <Transition>
        <Goto state="initial"><Inverter><BallKnown/></Inverter></Goto>
        <Goto state="seeBall_far4"><BallNear distance="1.0"/></Goto>
      </Transition>
      <Action><LookAtBall/><ApproachBall/></Action>
    </State>
    <State name="seeBall_far4">
      <Transition>
        <Goto state="initial"><Inverter><BallKnown/></Inverter></Goto>
        <Goto state="atBall"><BallNear distance="0.3"/></Goto>
      </Transition>
      <Action><LookAtBall/><ApproachBall/></Action>
    </State>

    <!-- Final alignment: ApproachBall succeeds when the ball is in reach and the robot faces
         the goal. -->
    <State name="atBall">
      <Transition>
        <Goto state="initial"><Inverter><BallKnown/></Inverter></Goto>
        <Goto state="kick" if="action_done"/>
      </Transition>
      <Action><LookAtBall/><ApproachBall/></Action>
    </State>

    <!-- The kick fails at once when the ball is not in reach: back to the final alignment. -->
    <State name="kick">
      <Transition>
        <Goto state="initial" if="action_done"/>
        <Goto state="atBall" if="action_aborted"/>
      </Transition>
      <Action><Kick/></Action>
    </State>

    <!-- Overrides. While the common transition keeps firing these states stay; once it stops,
         their own transition returns to initial. -->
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

<?xml version="1.0" encoding="UTF-8"?>
<!-- The field player of the 2012 NAO soccer project as a CABSL-style state machine
     (reference/soccer-notes.md): Initial -> (wait, localize) seeBall_far1 -> ... -> seeBall_far4
     -> atBall -> kick -> Initial. Penalized and fallen override every state through the common
     transition: the running action is stopped and the machine is forced into that state.
     Skills used (provided by the skill plugins): Stand, LookAround, WalkToBall(speed), Kick, GetUp;
     conditions IsPenalized, HasFallen, BallSeen, BallLost, BallCloserThan(distance). -->
<root BTCPP_format="4" main_tree_to_execute="FieldPlayer">
  <StateMachine ID="FieldPlayer" description="2012 NAO field player">
    <CommonTransition>
      <Goto state="penalized"><IsPenalized/></Goto>
      <Goto state="fallen"><HasFallen/></Goto>
    </CommonTransition>

    <!-- Stand still and look around for 2 s (localizing), then until the ball is seen. The
         self-goto comes first: while it matches, no later goto is looked at. -->
    <InitialState name="initial">
      <Transition>
        <Goto state="initial" if="state_time &lt; 2"/>
        <Goto state="seeBall_far1"><BallSeen/></Goto>
      </Transition>
      <Action><Stand/><LookAround/></Action>
    </InitialState>

    <!-- Approach in four bands of distance, slower as the ball gets closer. -->
    <State name="seeBall_far1">
      <Transition>
        <Goto state="initial"><BallLost/></Goto>
        <Goto state="seeBall_far2"><BallCloserThan distance="3.0"/></Goto>
      </Transition>
      <Action><WalkToBall speed="1.0"/></Action>
    </State>
    <State name="seeBall_far2">
      <Transition>
        <Goto state="initial"><BallLost/></Goto>
        <Goto state="seeBall_far3"><BallCloserThan distance="2.0"/></Goto>
      </Transition>
      <Action><WalkToBall speed="0.8"/></Action>
    </State>
    <State name="seeBall_far3">
      <Transition>
        <Goto state="initial"><BallLost/></Goto>
        <Goto state="seeBall_far4"><BallCloserThan distance="1.0"/></Goto>
      </Transition>
      <Action><WalkToBall speed="0.5"/></Action>
    </State>
    <State name="seeBall_far4">
      <Transition>
        <Goto state="initial"><BallLost/></Goto>
        <Goto state="atBall"><BallCloserThan distance="0.3"/></Goto>
      </Transition>
      <Action><WalkToBall speed="0.3"/></Action>
    </State>

    <!-- Final alignment: the walk succeeds when the robot stands at the ball. -->
    <State name="atBall">
      <Transition>
        <Goto state="initial"><BallLost/></Goto>
        <Goto state="kick" if="action_done"/>
      </Transition>
      <Action><WalkToBall speed="0.1"/></Action>
    </State>

    <State name="kick">
      <Transition><Goto state="initial" if="action_done"/></Transition>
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
      <Action><GetUp/></Action>
    </State>
  </StateMachine>
</root>

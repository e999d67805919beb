# Every pass fails: after three attempts the Fallback shoots instead, and the play succeeds.
scenario: after three failed passes the robot shoots
run: {behavior: trees/pass_play.xml}
mocks:
  - {skill: Pass, result: [FAILURE]}
  - {skill: Shoot, result: [RUNNING, SUCCESS]}
ticks: 3
expect:
  - {at_tick: 0, active: "*/Deliver/Shoot"}
  - {at_tick: 1, status: success}
  - {mock: Pass, called: 3}
  - {mock: Shoot, called: 2}

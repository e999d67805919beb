# Every pass fails (one attempt per tick): after three attempts the Fallback shoots instead, and the play succeeds.
scenario: after three failed passes the robot shoots
run: {behavior: trees/pass_play.xml}
mocks:
  - {skill: Pass, result: [FAILURE]}
  - {skill: Shoot, result: [RUNNING, SUCCESS]}
ticks: 4
expect:
  - {at_tick: 2, active: "*/Deliver/Shoot"}
  - {at_tick: 3, status: success}
  - {mock: Pass, called: 3}
  - {mock: Shoot, called: 2}

# The pass fails twice and works the third time: RetryUntilSuccessful hides the failures,
# the tree succeeds and never shoots.
scenario: pass is retried until it succeeds
run: {behavior: trees/pass_play.xml}
script:
  - {tick: 0, set: {pass_target: [1.0, 2.0]}}
mocks:
  - {skill: Pass, result: "calls < 2 and 'failure' or 'success'"}
  - {skill: Shoot, result: [SUCCESS]}
ticks: 3
expect:
  - {mock: Pass, called: 3, with: {receiver: 2, target: "1;2"}}
  - {mock: Shoot, called: 0}
  - {eventually: {status: success}}
  - {at_end: {blackboard: {key: play_done, is: "yes"}}}

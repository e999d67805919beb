# The keeper has never seen the ball and nobody reports it: it searches (Find/ScanForBall)
# rather than holding a position for a ball it does not know.
scenario: shipped goalkeeper searches when it does not know the ball
run: {role: ../../roles/goalkeeper.yaml}
world:
  number: 1
  self: [-4.2, 0.0, 0.0]
duration: 1
expect:
  - {always: {active: "*/Find/ScanForBall"}}
  - {always: {motion: walk}}
  - {always: {not_active: "*/Hold/*"}}

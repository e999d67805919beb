# A teammate is at the ball in our half, so the defender does not lead: it positions itself
# (OffTheBall/DefenderPosition) instead of going for the ball, and never kicks.
scenario: shipped defender positions off the ball when a teammate leads
run: {role: ../../roles/defender.yaml}
world:
  number: 2
  self: [-3.0, -1.0, 0.0]
  ball: [-1.0, 1.5]
  teammates: [[-1.2, 1.5, 0.0]]
duration: 2
expect:
  - {always: {active: "*/OffTheBall/*/DefenderPosition"}}
  - {always: {motion: walk_to}}
  - {never: {motion: kick}}
  - {always: {not_active: "*/Clearing/*"}}

# Team tactics: when the team is desperate (behind late, roles/tactics.yaml) the Finishing
# tuner raises the shooting distance, so the striker shoots from 3.5 m.
scenario: shipped striker shoots from further out when the team is desperate
run: {role: ../../roles/striker.yaml, tactics: ../../roles/tactics.yaml}
flags: {isDesperate: true}
world:
  number: 3
  self: [0.5, 0.0, 0.0]
  ball: [1.0, 0.0]
duration: 1
expect:
  - {eventually: {within: 0.2, active: "*/PrecisionAttack/*"}}
  - {always: {after: 0.2, not_active: "*/TacticalApproach/*"}}

# A teammate stands right at the ball: it leads the attack (LeadsAttack fails for this robot),
# so StrikerPlay's common transition keeps the state-machine striker in support, positioning by
# utility and looking at the ball. When the teammate is moved far away, it takes over.
scenario: striker_fsm supports while a teammate leads the attack
run: {role: ../../roles/striker_fsm.yaml}
world:
  number: 3
  self: [-1.0, 1.0, 0.0]
  ball: [1.0, 0.0]
  teammates: [[0.8, 0.0, 0.0]]
script:
  - {at: 1.0, set: {teammates: [[-4.0, 0.0, 0.0]]}}
duration: 2
expect:
  - {always: {within: 0.9, state: {machine: StrikerPlay, is: support}}}
  - {always: {within: 0.9, active: "*/UtilityPosition"}}
  - {never: {within: 0.9, active: "*/Attack/*"}}
  - {eventually: {after: 1.0, within: 1.2, state: {machine: StrikerPlay, is: attack}}}

# The shipped team (libero.yaml) with its strikers played by the state-machine striker
# (striker_fsm.yaml, trees/striker_fsm.xml); goalkeeper, defenders and tactics are the same.
team: LiberoFsm
roles:
  goalkeeper: goalkeeper.yaml
  defender: defender.yaml
  striker: striker_fsm.yaml
tactics: tactics.yaml
assignment: fixed
robots:
  - {number: 1, role: goalkeeper}
  - {number: 2, role: defender}
  - {number: 3, role: striker}
  - {number: 4, role: striker}
  - {number: 5, role: defender}
  - {number: 6, role: striker}
  - {number: 7, role: defender}

# The shipped team: a goalkeeper, two defenders and two strikers at kick-off. The field player
# with the smallest time to the ball strikes (dynamic striker, Bembelbots); the goalkeeper keeps
# its role so a swap never empties the goal. Within the team the player with the smallest time to
# the ball leads (LeadsAttack); the others position by utility.
team: Libero
roles:
  goalkeeper: goalkeeper.yaml
  defender: defender.yaml
  striker: striker.yaml
tactics: tactics.yaml
assignment: {rule: dynamic_striker, keep: goalkeeper}
robots:
  - {number: 1, role: goalkeeper}
  - {number: 2, role: defender}
  - {number: 3, role: striker}
  - {number: 4, role: striker}
  - {number: 5, role: defender}
  - {number: 6, role: striker}
  - {number: 7, role: defender}

# The shipped team (libero.yaml) with the strikers replaced by the Tribots attacker
# (attacker.yaml): a goalkeeper, three defenders and three attackers.
team: Libero Attacker
roles:
  goalkeeper: goalkeeper.yaml
  defender: defender.yaml
  attacker: attacker.yaml
tactics: tactics.yaml
assignment: fixed
robots:
  - {number: 1, role: goalkeeper}
  - {number: 2, role: defender}
  - {number: 3, role: attacker}
  - {number: 4, role: attacker}
  - {number: 5, role: defender}
  - {number: 6, role: attacker}
  - {number: 7, role: defender}

# The baseline: everyone chases the ball and kicks toward the goal.
team: Baseline
roles:
  player: baseline_player.yaml
assignment: fixed
robots:
  - {number: 1, role: player}
  - {number: 2, role: player}
  - {number: 3, role: player}
  - {number: 4, role: player}
  - {number: 5, role: player}
  - {number: 6, role: player}
  - {number: 7, role: player}

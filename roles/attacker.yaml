# The Tribots attacker (trees/attacker_strategy.xml): a wing attack when it has the ball
# (dribble along the touchline, turn to the middle, kick), else approach the ball if it leads
# the attack, else patrol (search the ball, take an open position).
role: Attacker
behavior: ../trees/attacker_strategy.xml
main: Attacker

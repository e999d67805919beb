# Team tactics (docs/parameters.md): the director turns the game state into flags, the tuners
# turn flags into parameter setpoints. After Inha-United's Director–Tuner–Engine: when the team
# is behind late in the match it pushes its line up, shoots from further out and presses.
params:
  defender.line_x: {type: double, default: -2.0, min: -4.5, max: 4.5, unit: m,
                    description: "field x of the defender's line (own goal at -4.5)"}
  striker.shoot_distance: {type: double, default: 2.5, min: 0.5, max: 9.0, unit: m,
                           description: "the striker shoots when the goal is at most this far"}
  walk.max_speed: {type: double, default: 0.35, min: 0.05, max: 0.5, unit: m/s,
                   description: "walking speed limit"}

director:
  flags:
    # Behind with less than three minutes left. hold: once set (or cleared), the flag keeps its
    # state 2 s, so an equaliser and a quick goal do not make the team chatter.
    isDesperate: {when: "score_diff < 0 and time_left < 180", hold: 2.0}
    # Ahead in the last two minutes.
    isProtectingLead: {when: "score_diff > 0 and time_left < 120", hold: 2.0}
    # The ball is in the opponent half with at most one opponent seen; it stays a counter until
    # the ball is back in our half (hysteresis: no flicker around the centre line).
    isCounterOpportunity: {on: "ball_x > 0.5 and opponents_seen <= 1", off: "ball_x < 0"}

tuners:
  - name: LineDefense
    description: the defensive line moves deep into the opponent half
    when: isDesperate
    priority: 10
    set: {defender.line_x: 1.5}
  - name: Finishing
    description: shoot from further out (a lower shooting threshold)
    when: isDesperate
    priority: 10
    set: {striker.shoot_distance: 4.0}
  - name: Pressing
    description: everybody walks as fast as allowed
    when: isDesperate
    priority: 5
    set: {walk.max_speed: {max: 0.5}}
  - name: CounterAttack
    description: move up fast while the opponents are out of position
    when: isCounterOpportunity
    priority: 5
    set:
      walk.max_speed: {max: 0.45}
      defender.line_x: {max: 0.0}
      striker.shoot_distance: {max: 3.0}
  - name: ProtectLead
    description: keep the line back when ahead late
    when: isProtectingLead
    priority: 10
    set: {defender.line_x: {min: -3.5}, walk.max_speed: {blend: 0.2, weight: 0.5}}

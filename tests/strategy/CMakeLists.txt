# Strategy regression: full matches of the shipped team against the baseline.
# Margin: over seeds 1-20 the shipped team wins by +3.55 goals a match on average, sd 3.36
# (docs/roles.md). The mean of five matches has a standard error of 3.36 / sqrt(5) = 1.5, so a
# team as good as the shipped one stays above 3.55 - 2 * 1.5 = 0.55 a match in about 98 % of
# five-seed samples: the test asks for a goal difference of at least 3 over the five seeds
# (0.6 a match). Five seeds cannot tell much more: a team only level with the baseline (mean 0,
# same sd) would still pass about a third of the time, so the test catches clear regressions
# (a team that loses or draws on these seeds), and the 20-seed figure is the real measure.
add_test(NAME strategy_wins_on_average
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 3 1 2 3 4 5)
set_tests_properties(strategy_wins_on_average PROPERTIES LABELS strategy TIMEOUT 300)
# The Tribots attacker (roles/libero_attacker.yaml: the shipped team with attackers for strikers)
# must outscore the baseline over five short matches (90 s halves, about 3 s each). Measured:
# seeds 1-5 give +7 (0, +1, +2, +1, +3), seeds 1-10 +4 (the shipped team: +1 on the same ten);
# requiring more than +2 leaves room for skill changes without letting a losing attacker pass.
add_test(NAME strategy_attacker_beats_baseline
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 3 1 2 3 4 5)
set_tests_properties(strategy_attacker_beats_baseline PROPERTIES LABELS strategy TIMEOUT 300
  ENVIRONMENT "MATCH_ARGS=--half 90 --home ${PROJECT_SOURCE_DIR}/roles/libero_attacker.yaml")

# The state-machine striker (roles/libero_fsm.yaml: the shipped team with trees/striker_fsm.xml
# as its strikers) plays: it must win three matches of 150 s halves on aggregate (measured: 8
# goals, 4 conceded, on seeds 1-3).
add_test(NAME strategy_fsm_striker_scores
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 1 2 3)
set_tests_properties(strategy_fsm_striker_scores PROPERTIES LABELS strategy TIMEOUT 120
  ENVIRONMENT "MATCH_ARGS=--half 150 --home ${PROJECT_SOURCE_DIR}/roles/libero_fsm.yaml")

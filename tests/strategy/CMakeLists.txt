# Strategy regression: full matches of the shipped team against the baseline.
add_test(NAME strategy_wins_on_average
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 2 3 4 5)
set_tests_properties(strategy_wins_on_average PROPERTIES LABELS strategy TIMEOUT 300)
# The Tribots attacker (roles/libero_attacker.yaml: the shipped team with attackers for strikers)
# must outscore the baseline over five short matches (90 s halves, about 3 s each). Measured:
# seeds 1-5 give +7 (0, +1, +2, +1, +3), seeds 1-10 +4 (the shipped team: +1 on the same ten);
# requiring more than +2 leaves room for skill changes without letting a losing attacker pass.
add_test(NAME strategy_attacker_beats_baseline
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 2 3 4 5)
set_tests_properties(strategy_attacker_beats_baseline PROPERTIES LABELS strategy TIMEOUT 300
  ENVIRONMENT "MATCH_ARGS=--no-watch --half 90 --home ${PROJECT_SOURCE_DIR}/roles/libero_attacker.yaml;MIN_GOAL_DIFFERENCE=2")

# The state-machine striker (roles/libero_fsm.yaml: the shipped team with trees/striker_fsm.xml
# as its strikers) plays: it must win three matches of 150 s halves on aggregate (measured: 8
# goals, 4 conceded, on seeds 1-3).
add_test(NAME strategy_fsm_striker_scores
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 2 3)
set_tests_properties(strategy_fsm_striker_scores PROPERTIES LABELS strategy TIMEOUT 120
  ENVIRONMENT "MATCH_ARGS=--no-watch --half 150 --home ${PROJECT_SOURCE_DIR}/roles/libero_fsm.yaml")

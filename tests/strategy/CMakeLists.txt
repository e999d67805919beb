# Strategy regression: full matches of the shipped team against the baseline.
add_test(NAME strategy_wins_on_average
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 2 3 4 5)
set_tests_properties(strategy_wins_on_average PROPERTIES LABELS strategy TIMEOUT 300)

# The state-machine striker (roles/libero_fsm.yaml: the shipped team with trees/striker_fsm.xml
# as its strikers) plays: three matches of 150 s halves must bring at least 4 goals (measured: 8
# goals, 4 conceded, on seeds 1-3) and no more conceded than scored.
add_test(NAME strategy_fsm_striker_scores
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scores_against_baseline.sh $<TARGET_FILE:libero>
          ${PROJECT_SOURCE_DIR}/roles/libero_fsm.yaml 150 4 1 2 3)
set_tests_properties(strategy_fsm_striker_scores PROPERTIES LABELS strategy TIMEOUT 120)

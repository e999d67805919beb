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
# The same check for the two other formalisms playing the striker's part, full matches too:
# the Tribots attacker arbitrator (roles/libero_attacker.yaml) and the state-machine striker
# (roles/libero_fsm.yaml). Measured over seeds 1-10 (goal difference, sum): attacker +26 (seeds
# 1-5: +20), state machine +22 (seeds 1-5: +12, no loss in ten). The same margin as above, 3 over
# five seeds, fails a team that no longer beats the baseline.
foreach(team attacker fsm)
  add_test(NAME strategy_${team}_beats_baseline
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 3 1 2 3 4 5)
  set_tests_properties(strategy_${team}_beats_baseline PROPERTIES LABELS strategy TIMEOUT 300
    ENVIRONMENT "MATCH_ARGS=--home ${PROJECT_SOURCE_DIR}/roles/libero_${team}.yaml")
endforeach()

# Strategy regression: full matches of the shipped team against the baseline.
add_test(NAME strategy_wins_on_average
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wins_on_average.sh $<TARGET_FILE:libero> 1 2 3 4 5)
set_tests_properties(strategy_wins_on_average PROPERTIES LABELS strategy TIMEOUT 300)

# World for `libero params --explain` (tests/CMakeLists.txt, docs/parameters.md): one goal
# behind with 150 s left, the ball in our half, three opponents seen.
initial: {score_diff: -1, time_left: 150, ball_x: -1.0, opponents_seen: 3}

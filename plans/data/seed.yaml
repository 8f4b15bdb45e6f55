# Seed trajectory plan: hand-designed, the role of the paper's Fig. 2 plan.
# Plan frame: obstacle at (0, 0), +x towards the opponent goal, metres; angles in degrees.
# accel: fraction of the maximum dash acceleration; body_dir: desired body direction;
# ball_dir: desired ball direction relative to the body (Table I ranges: [-90, 90] deg).
# Designed by the rules in plans/seed_design.py (python -m plans.seed_design):
# pass on the side the dribbler is on, aiming 3 m beside the obstacle (straight when far or
# already wide, swerve when near, straighten once past); ball up to 45 deg on the side away from
# the obstacle when it is near; full dash except 0.85 just in front of the obstacle.
format: 1
kind: plan
metadata:
  source: hand-designed seed (plans/seed_design.py)
  clearance_m: 3.0
nodes:
- {x: -12.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -0.1}
- {x: -12.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -0.1}
- {x: -12.0, y: -2.0, accel: 1.0, body_dir: -4.8, ball_dir: -0.2}
- {x: -12.0, y: 2.0, accel: 1.0, body_dir: 4.8, ball_dir: 0.2}
- {x: -12.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 0.1}
- {x: -12.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 0.1}
- {x: -9.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -0.6}
- {x: -9.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -1.6}
- {x: -9.0, y: -2.0, accel: 1.0, body_dir: -6.3, ball_dir: -2.0}
- {x: -9.0, y: 2.0, accel: 1.0, body_dir: 6.3, ball_dir: 2.0}
- {x: -9.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 1.6}
- {x: -9.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 0.6}
- {x: -6.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -3.0}
- {x: -6.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -9.6}
- {x: -6.0, y: -2.0, accel: 1.0, body_dir: -9.5, ball_dir: -13.5}
- {x: -6.0, y: 2.0, accel: 1.0, body_dir: 9.5, ball_dir: 13.5}
- {x: -6.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 9.6}
- {x: -6.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 3.0}
- {x: -4.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -6.1}
- {x: -4.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -18.9}
- {x: -4.0, y: -2.0, accel: 0.98, body_dir: -14.0, ball_dir: -27.8}
- {x: -4.0, y: 2.0, accel: 0.98, body_dir: 14.0, ball_dir: 27.8}
- {x: -4.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 18.9}
- {x: -4.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 6.1}
- {x: -2.5, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -8.6}
- {x: -2.5, y: -4.0, accel: 0.99, body_dir: 0.0, ball_dir: -25.9}
- {x: -2.5, y: -2.0, accel: 0.95, body_dir: -18.4, ball_dir: -37.1}
- {x: -2.5, y: 2.0, accel: 0.95, body_dir: 18.4, ball_dir: 37.1}
- {x: -2.5, y: 4.0, accel: 0.99, body_dir: 0.0, ball_dir: 25.9}
- {x: -2.5, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 8.6}
- {x: -1.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -10.3}
- {x: -1.0, y: -4.0, accel: 0.98, body_dir: 0.0, ball_dir: -30.5}
- {x: -1.0, y: -2.0, accel: 0.91, body_dir: -18.4, ball_dir: -42.3}
- {x: -1.0, y: 2.0, accel: 0.91, body_dir: 18.4, ball_dir: 42.3}
- {x: -1.0, y: 4.0, accel: 0.98, body_dir: 0.0, ball_dir: 30.5}
- {x: -1.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 10.3}
- {x: 0.5, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -10.6}
- {x: 0.5, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -31.2}
- {x: 0.5, y: -2.0, accel: 1.0, body_dir: -15.6, ball_dir: -43.0}
- {x: 0.5, y: 2.0, accel: 1.0, body_dir: 15.6, ball_dir: 43.0}
- {x: 0.5, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 31.2}
- {x: 0.5, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 10.6}
- {x: 2.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -9.3}
- {x: 2.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -27.8}
- {x: 2.0, y: -2.0, accel: 1.0, body_dir: -9.5, ball_dir: -39.4}
- {x: 2.0, y: 2.0, accel: 1.0, body_dir: 9.5, ball_dir: 39.4}
- {x: 2.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 27.8}
- {x: 2.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 9.3}
- {x: 4.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -6.1}
- {x: 4.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -18.9}
- {x: 4.0, y: -2.0, accel: 1.0, body_dir: -4.9, ball_dir: -20.6}
- {x: 4.0, y: 2.0, accel: 1.0, body_dir: 4.9, ball_dir: 20.6}
- {x: 4.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 18.9}
- {x: 4.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 6.1}
- {x: 7.0, y: -7.0, accel: 1.0, body_dir: 0.0, ball_dir: -1.9}
- {x: 7.0, y: -4.0, accel: 1.0, body_dir: 0.0, ball_dir: -6.1}
- {x: 7.0, y: -2.0, accel: 1.0, body_dir: -1.8, ball_dir: -4.5}
- {x: 7.0, y: 2.0, accel: 1.0, body_dir: 1.8, ball_dir: 4.5}
- {x: 7.0, y: 4.0, accel: 1.0, body_dir: 0.0, ball_dir: 6.1}
- {x: 7.0, y: 7.0, accel: 1.0, body_dir: 0.0, ball_dir: 1.9}
- {x: -12.0, y: 0.0, accel: 1.0, body_dir: 14.0, ball_dir: 0.2}
- {x: -9.0, y: 0.0, accel: 1.0, body_dir: 18.4, ball_dir: 2.2}
- {x: -6.0, y: 0.0, accel: 1.0, body_dir: 26.6, ball_dir: 14.8}
- {x: -4.0, y: 0.0, accel: 0.97, body_dir: 36.9, ball_dir: 31.4}
- {x: -2.5, y: 0.0, accel: 0.93, body_dir: 45.0, ball_dir: 41.1}
- {x: -1.2, y: 0.0, accel: 0.87, body_dir: 45.0, ball_dir: 44.9}
- {x: 1.5, y: 0.0, accel: 1.0, body_dir: 27.3, ball_dir: -40.9}
- {x: 4.0, y: 0.0, accel: 1.0, body_dir: 11.9, ball_dir: -12.9}
- {x: 7.0, y: 0.0, accel: 1.0, body_dir: 4.4, ball_dir: -1.6}

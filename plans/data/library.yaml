# Plan library: 35 cells evolved from the seed plan by python -m offline.build_plans
# (parameters in metadata; fitness history in library.history.csv)
format: 1
kind: library
metadata:
  generator: offline.build_plans
  version: 0.1.0
  ga:
    population_size: 20
    generations: 12
    selection: roulette
    parent_selection_probability: 0.6
    crossover_probability: 0.8
    crossover_weight_range: [0.8, 1.2]
    mutation_coefficient: 4.0
    initial_mutation_coefficient: 10.0
    mutation_rate: 1.0
    grn_sigma: 0.5
    tournament_size: 3
    rank_pressure: 1.5
    keep_seed: true
    seed_rotations: [-60.0, -45.0, -30.0, -15.0, 15.0, 30.0, 45.0, 60.0]
    straight_headings: [-60.0, -30.0, 0.0, 30.0, 60.0]
  fitness: mixed
  fitness_parameters:
    alpha_user: 0.66
    beta_user: 0.33
    rho: 2.0
    alpha_sign: -1
    w_paper: 0.5
    w_rollout: 0.5
    rollout:
      defender: chaser
      n_starts: 24
      noise: true
      obstacle_spread: cell
  grid: [7, 5]
  x_range: [-45.0, 45.0]
  y_range: [-28.0, 28.0]
  seed: 0
  validation_top: 5
  validation_duels: 240
  seed_plan_sha256: 5ea15e86647fde03fe644386618724eadf5ed7d02525c1ad5e0a5e84f4d96098
  cell_order: cell i = ix * NY + iy (x-major)
  history: library.history.csv
cells:
- obstacle: [-45.0, -28.0]
  metadata:
    cell: 0
    best_fitness: 0.6613787199397236
    seed_fitness: 0.451286335248684
    kept: GA rank 1
    validation_score: 0.6024043798257223
    seed_validation_score: 0.5559221905027383
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.970514, body_dir: 52.2562, ball_dir: 3.0661}
  - {x: -12.0, y: -4.0, accel: 0.972837, body_dir: 54.5174, ball_dir: 3.7652}
  - {x: -12.0, y: -2.0, accel: 0.979818, body_dir: 53.1285, ball_dir: -0.1814}
  - {x: -12.0, y: 2.0, accel: 0.999324, body_dir: 56.879, ball_dir: 3.8539}
  - {x: -12.0, y: 4.0, accel: 0.977563, body_dir: 51.4132, ball_dir: 4.4849}
  - {x: -12.0, y: 7.0, accel: 0.998753, body_dir: 50.6501, ball_dir: 8.3202}
  - {x: -9.0, y: -7.0, accel: 0.973486, body_dir: 54.6514, ball_dir: -7.2108}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 58.5273, ball_dir: -5.5251}
  - {x: -9.0, y: -2.0, accel: 0.986239, body_dir: 54.516, ball_dir: -2.7713}
  - {x: -9.0, y: 2.0, accel: 0.989723, body_dir: 51.3802, ball_dir: 5.895}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 47.7003, ball_dir: 2.7916}
  - {x: -9.0, y: 7.0, accel: 0.989176, body_dir: 58.7533, ball_dir: -2.0522}
  - {x: -6.0, y: -7.0, accel: 0.978209, body_dir: 50.9587, ball_dir: -1.4323}
  - {x: -6.0, y: -4.0, accel: 0.981793, body_dir: 51.9146, ball_dir: -4.3366}
  - {x: -6.0, y: -2.0, accel: 0.994264, body_dir: 49.9615, ball_dir: -4.1393}
  - {x: -6.0, y: 2.0, accel: 0.99771, body_dir: 60.6899, ball_dir: 4.5449}
  - {x: -6.0, y: 4.0, accel: 0.973268, body_dir: 45.8464, ball_dir: 4.5862}
  - {x: -6.0, y: 7.0, accel: 0.970524, body_dir: 54.1604, ball_dir: 4.4043}
  - {x: -4.0, y: -7.0, accel: 0.98354, body_dir: 54.3866, ball_dir: 4.8245}
  - {x: -4.0, y: -4.0, accel: 0.993468, body_dir: 52.7701, ball_dir: -13.4301}
  - {x: -4.0, y: -2.0, accel: 0.940158, body_dir: 51.6528, ball_dir: -9.4169}
  - {x: -4.0, y: 2.0, accel: 0.975399, body_dir: 57.9893, ball_dir: 10.2482}
  - {x: -4.0, y: 4.0, accel: 0.990573, body_dir: 51.4851, ball_dir: 9.5794}
  - {x: -4.0, y: 7.0, accel: 0.999266, body_dir: 55.2039, ball_dir: -0.5918}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 50.5614, ball_dir: -1.8747}
  - {x: -2.5, y: -4.0, accel: 0.969775, body_dir: 52.9317, ball_dir: -2.6559}
  - {x: -2.5, y: -2.0, accel: 0.976519, body_dir: 48.7001, ball_dir: -10.8646}
  - {x: -2.5, y: 2.0, accel: 0.942415, body_dir: 52.4911, ball_dir: 13.5985}
  - {x: -2.5, y: 4.0, accel: 0.973792, body_dir: 62.0049, ball_dir: 9.1868}
  - {x: -2.5, y: 7.0, accel: 0.996518, body_dir: 49.6811, ball_dir: -1.4954}
  - {x: -1.0, y: -7.0, accel: 0.989174, body_dir: 52.2713, ball_dir: -5.567}
  - {x: -1.0, y: -4.0, accel: 0.99688, body_dir: 53.9503, ball_dir: -8.4581}
  - {x: -1.0, y: -2.0, accel: 0.912472, body_dir: 49.9145, ball_dir: -8.0605}
  - {x: -1.0, y: 2.0, accel: 0.894751, body_dir: 62.4148, ball_dir: 7.7142}
  - {x: -1.0, y: 4.0, accel: 0.976018, body_dir: 51.9266, ball_dir: 1.3144}
  - {x: -1.0, y: 7.0, accel: 0.995622, body_dir: 54.3692, ball_dir: 1.9654}
  - {x: 0.5, y: -7.0, accel: 0.978203, body_dir: 55.1597, ball_dir: -0.0729}
  - {x: 0.5, y: -4.0, accel: 0.98401, body_dir: 53.505, ball_dir: -11.8191}
  - {x: 0.5, y: -2.0, accel: 0.994658, body_dir: 48.3978, ball_dir: -12.0601}
  - {x: 0.5, y: 2.0, accel: 0.990807, body_dir: 59.0467, ball_dir: 7.1011}
  - {x: 0.5, y: 4.0, accel: 0.993808, body_dir: 54.5559, ball_dir: 15.2153}
  - {x: 0.5, y: 7.0, accel: 0.996113, body_dir: 50.3697, ball_dir: 0.8587}
  - {x: 2.0, y: -7.0, accel: 0.990777, body_dir: 53.2633, ball_dir: 0.9329}
  - {x: 2.0, y: -4.0, accel: 0.988908, body_dir: 50.2739, ball_dir: -1.6109}
  - {x: 2.0, y: -2.0, accel: 0.961063, body_dir: 46.8423, ball_dir: -4.2434}
  - {x: 2.0, y: 2.0, accel: 0.992031, body_dir: 54.8732, ball_dir: 3.1559}
  - {x: 2.0, y: 4.0, accel: 0.993531, body_dir: 54.8749, ball_dir: 8.0889}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 52.5125, ball_dir: 5.2005}
  - {x: 4.0, y: -7.0, accel: 0.966216, body_dir: 50.6651, ball_dir: -2.6987}
  - {x: 4.0, y: -4.0, accel: 0.982264, body_dir: 56.1644, ball_dir: -0.1428}
  - {x: 4.0, y: -2.0, accel: 0.985606, body_dir: 53.721, ball_dir: 1.7638}
  - {x: 4.0, y: 2.0, accel: 0.991989, body_dir: 62.0088, ball_dir: 5.3309}
  - {x: 4.0, y: 4.0, accel: 0.997012, body_dir: 54.5467, ball_dir: -0.8027}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 51.8294, ball_dir: -0.396}
  - {x: 7.0, y: -7.0, accel: 0.998396, body_dir: 54.9198, ball_dir: -1.4929}
  - {x: 7.0, y: -4.0, accel: 0.983588, body_dir: 50.6332, ball_dir: -4.3874}
  - {x: 7.0, y: -2.0, accel: 0.99022, body_dir: 50.9635, ball_dir: -0.1867}
  - {x: 7.0, y: 2.0, accel: 0.974454, body_dir: 50.338, ball_dir: 1.4886}
  - {x: 7.0, y: 4.0, accel: 0.989267, body_dir: 53.5192, ball_dir: 6.3032}
  - {x: 7.0, y: 7.0, accel: 0.991872, body_dir: 48.8163, ball_dir: -2.6491}
  - {x: -12.0, y: 0.0, accel: 0.978867, body_dir: 54.0446, ball_dir: 0.1311}
  - {x: -9.0, y: 0.0, accel: 0.989018, body_dir: 58.3576, ball_dir: 0.1213}
  - {x: -6.0, y: 0.0, accel: 0.998422, body_dir: 58.4281, ball_dir: 5.5297}
  - {x: -4.0, y: 0.0, accel: 0.960749, body_dir: 67.9936, ball_dir: 1.7257}
  - {x: -2.5, y: 0.0, accel: 0.920352, body_dir: 59.214, ball_dir: 15.3579}
  - {x: -1.2, y: 0.0, accel: 0.880894, body_dir: 63.9709, ball_dir: 11.4334}
  - {x: 1.5, y: 0.0, accel: 0.990794, body_dir: 57.48, ball_dir: -8.3444}
  - {x: 4.0, y: 0.0, accel: 0.989661, body_dir: 53.9386, ball_dir: -7.9087}
  - {x: 7.0, y: 0.0, accel: 0.991459, body_dir: 56.4367, ball_dir: 0.1488}
- obstacle: [-45.0, -14.0]
  metadata:
    cell: 1
    best_fitness: 0.6677147357766058
    seed_fitness: 0.49469216018936024
    kept: GA rank 5
    validation_score: 0.7271786519334796
    seed_validation_score: 0.6001634972520796
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.997164, body_dir: 39.7672, ball_dir: 5.1642}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 34.8925, ball_dir: -3.9846}
  - {x: -12.0, y: -2.0, accel: 0.958825, body_dir: 38.6566, ball_dir: -4.8735}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 45.6232, ball_dir: -5.468}
  - {x: -12.0, y: 4.0, accel: 0.954727, body_dir: 34.9661, ball_dir: -0.1461}
  - {x: -12.0, y: 7.0, accel: 0.982472, body_dir: 44.4778, ball_dir: 3.1837}
  - {x: -9.0, y: -7.0, accel: 0.972845, body_dir: 36.2583, ball_dir: -4.7504}
  - {x: -9.0, y: -4.0, accel: 0.970859, body_dir: 39.8553, ball_dir: -5.8949}
  - {x: -9.0, y: -2.0, accel: 0.967724, body_dir: 47.3849, ball_dir: 2.2114}
  - {x: -9.0, y: 2.0, accel: 0.984617, body_dir: 46.7228, ball_dir: 1.6832}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 44.6934, ball_dir: -1.5682}
  - {x: -9.0, y: 7.0, accel: 0.935929, body_dir: 43.1126, ball_dir: 6.2463}
  - {x: -6.0, y: -7.0, accel: 0.94329, body_dir: 33.8108, ball_dir: 0.1626}
  - {x: -6.0, y: -4.0, accel: 0.97624, body_dir: 35.6561, ball_dir: -2.1122}
  - {x: -6.0, y: -2.0, accel: 0.976342, body_dir: 27.8931, ball_dir: -17.8526}
  - {x: -6.0, y: 2.0, accel: 0.97344, body_dir: 52.796, ball_dir: 14.9934}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 40.938, ball_dir: 9.007}
  - {x: -6.0, y: 7.0, accel: 0.952929, body_dir: 35.7381, ball_dir: 2.6191}
  - {x: -4.0, y: -7.0, accel: 0.963412, body_dir: 44.2922, ball_dir: -11.0118}
  - {x: -4.0, y: -4.0, accel: 0.968883, body_dir: 36.8839, ball_dir: -11.1318}
  - {x: -4.0, y: -2.0, accel: 0.944754, body_dir: 31.6369, ball_dir: -31.873}
  - {x: -4.0, y: 2.0, accel: 0.948967, body_dir: 66.5534, ball_dir: 31.8943}
  - {x: -4.0, y: 4.0, accel: 0.962805, body_dir: 38.2221, ball_dir: 11.2797}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 38.7049, ball_dir: 3.1383}
  - {x: -2.5, y: -7.0, accel: 0.966583, body_dir: 40.1605, ball_dir: -0.57}
  - {x: -2.5, y: -4.0, accel: 0.966661, body_dir: 35.2015, ball_dir: -20.3758}
  - {x: -2.5, y: -2.0, accel: 0.945848, body_dir: 17.4661, ball_dir: -36.1533}
  - {x: -2.5, y: 2.0, accel: 0.969982, body_dir: 55.9805, ball_dir: 31.7353}
  - {x: -2.5, y: 4.0, accel: 0.970434, body_dir: 38.7338, ball_dir: 20.9037}
  - {x: -2.5, y: 7.0, accel: 0.982353, body_dir: 46.143, ball_dir: 1.1846}
  - {x: -1.0, y: -7.0, accel: 0.968573, body_dir: 44.8226, ball_dir: -10.2971}
  - {x: -1.0, y: -4.0, accel: 0.927989, body_dir: 35.5588, ball_dir: -29.633}
  - {x: -1.0, y: -2.0, accel: 0.931141, body_dir: 23.5966, ball_dir: -33.0954}
  - {x: -1.0, y: 2.0, accel: 0.910583, body_dir: 51.5702, ball_dir: 44.621}
  - {x: -1.0, y: 4.0, accel: 0.985727, body_dir: 43.2015, ball_dir: 28.4997}
  - {x: -1.0, y: 7.0, accel: 0.947411, body_dir: 39.3378, ball_dir: 3.8254}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 36.4398, ball_dir: -6.1083}
  - {x: 0.5, y: -4.0, accel: 0.972718, body_dir: 42.6266, ball_dir: -33.5532}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 19.7588, ball_dir: -30.1501}
  - {x: 0.5, y: 2.0, accel: 0.963463, body_dir: 53.4591, ball_dir: 40.9959}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 47.4362, ball_dir: 29.4113}
  - {x: 0.5, y: 7.0, accel: 0.997276, body_dir: 37.6396, ball_dir: 1.0963}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 38.4364, ball_dir: -9.1787}
  - {x: 2.0, y: -4.0, accel: 0.982811, body_dir: 42.5625, ball_dir: -35.3893}
  - {x: 2.0, y: -2.0, accel: 0.983071, body_dir: 34.5329, ball_dir: -30.5729}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 56.0744, ball_dir: 40.9364}
  - {x: 2.0, y: 4.0, accel: 0.964765, body_dir: 40.0054, ball_dir: 25.9329}
  - {x: 2.0, y: 7.0, accel: 0.9933, body_dir: 45.0114, ball_dir: 7.6325}
  - {x: 4.0, y: -7.0, accel: 0.953658, body_dir: 43.8774, ball_dir: -11.5617}
  - {x: 4.0, y: -4.0, accel: 0.982732, body_dir: 33.8096, ball_dir: -14.0374}
  - {x: 4.0, y: -2.0, accel: 0.999369, body_dir: 38.367, ball_dir: -17.583}
  - {x: 4.0, y: 2.0, accel: 0.981358, body_dir: 36.3612, ball_dir: 20.744}
  - {x: 4.0, y: 4.0, accel: 0.978791, body_dir: 42.535, ball_dir: 16.1986}
  - {x: 4.0, y: 7.0, accel: 0.994304, body_dir: 32.1754, ball_dir: 4.9373}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 40.1278, ball_dir: 7.7611}
  - {x: 7.0, y: -4.0, accel: 0.980313, body_dir: 45.0935, ball_dir: -1.6858}
  - {x: 7.0, y: -2.0, accel: 0.992663, body_dir: 40.5184, ball_dir: -6.6738}
  - {x: 7.0, y: 2.0, accel: 0.986389, body_dir: 43.8169, ball_dir: 2.6366}
  - {x: 7.0, y: 4.0, accel: 0.986522, body_dir: 35.7257, ball_dir: -5.3741}
  - {x: 7.0, y: 7.0, accel: 0.977158, body_dir: 39.0309, ball_dir: -0.2578}
  - {x: -12.0, y: 0.0, accel: 0.99296, body_dir: 60.5645, ball_dir: 0.0917}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 59.7888, ball_dir: 1.2476}
  - {x: -6.0, y: 0.0, accel: 0.994439, body_dir: 66.9625, ball_dir: 16.0278}
  - {x: -4.0, y: 0.0, accel: 0.986446, body_dir: 66.0355, ball_dir: 37.1756}
  - {x: -2.5, y: 0.0, accel: 0.926764, body_dir: 80.0111, ball_dir: 40.0552}
  - {x: -1.2, y: 0.0, accel: 0.895785, body_dir: 74.7853, ball_dir: 30.8327}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 69.0669, ball_dir: -30.9521}
  - {x: 4.0, y: 0.0, accel: 0.95735, body_dir: 54.6938, ball_dir: -9.995}
  - {x: 7.0, y: 0.0, accel: 0.997031, body_dir: 46.4456, ball_dir: -3.1227}
- obstacle: [-45.0, 0.0]
  metadata:
    cell: 2
    best_fitness: 0.6688601683017069
    seed_fitness: 0.49288530312899226
    kept: GA rank 2
    validation_score: 0.7073666269442719
    seed_validation_score: 0.6321867344966754
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.98168, body_dir: 28.706, ball_dir: 6.976}
  - {x: -12.0, y: -4.0, accel: 0.948971, body_dir: 25.2125, ball_dir: 2.8709}
  - {x: -12.0, y: -2.0, accel: 0.978785, body_dir: 25.9333, ball_dir: 0.3933}
  - {x: -12.0, y: 2.0, accel: 0.995426, body_dir: 32.4995, ball_dir: 2.1315}
  - {x: -12.0, y: 4.0, accel: 0.992512, body_dir: 33.3887, ball_dir: -2.8462}
  - {x: -12.0, y: 7.0, accel: 0.999677, body_dir: 32.9413, ball_dir: -3.2753}
  - {x: -9.0, y: -7.0, accel: 0.995547, body_dir: 29.7969, ball_dir: 5.7854}
  - {x: -9.0, y: -4.0, accel: 0.964833, body_dir: 27.6875, ball_dir: -3.09}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 24.9242, ball_dir: -4.9492}
  - {x: -9.0, y: 2.0, accel: 0.966196, body_dir: 33.1757, ball_dir: -2.8954}
  - {x: -9.0, y: 4.0, accel: 0.994255, body_dir: 27.509, ball_dir: 2.9815}
  - {x: -9.0, y: 7.0, accel: 0.984015, body_dir: 27.4923, ball_dir: 3.0848}
  - {x: -6.0, y: -7.0, accel: 0.971378, body_dir: 35.1402, ball_dir: -2.6797}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 40.4836, ball_dir: -15.4972}
  - {x: -6.0, y: -2.0, accel: 0.983024, body_dir: 20.7989, ball_dir: -13.788}
  - {x: -6.0, y: 2.0, accel: 0.962365, body_dir: 37.5641, ball_dir: 16.4854}
  - {x: -6.0, y: 4.0, accel: 0.98514, body_dir: 32.4584, ball_dir: 13.2587}
  - {x: -6.0, y: 7.0, accel: 0.99222, body_dir: 38.7072, ball_dir: 0.1387}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 26.2264, ball_dir: -7.4417}
  - {x: -4.0, y: -4.0, accel: 0.989992, body_dir: 28.0682, ball_dir: -20.2398}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 14.8486, ball_dir: -25.3302}
  - {x: -4.0, y: 2.0, accel: 0.976341, body_dir: 40.5749, ball_dir: 24.4916}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 32.8116, ball_dir: 22.3753}
  - {x: -4.0, y: 7.0, accel: 0.964978, body_dir: 25.5213, ball_dir: 3.0128}
  - {x: -2.5, y: -7.0, accel: 0.992522, body_dir: 26.9015, ball_dir: -9.6675}
  - {x: -2.5, y: -4.0, accel: 0.959374, body_dir: 39.8172, ball_dir: -28.314}
  - {x: -2.5, y: -2.0, accel: 0.939396, body_dir: 8.0203, ball_dir: -34.3197}
  - {x: -2.5, y: 2.0, accel: 0.937042, body_dir: 38.0766, ball_dir: 35.6782}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 32.6773, ball_dir: 24.1268}
  - {x: -2.5, y: 7.0, accel: 0.970835, body_dir: 32.6056, ball_dir: 12.3116}
  - {x: -1.0, y: -7.0, accel: 0.95734, body_dir: 31.279, ball_dir: -6.8156}
  - {x: -1.0, y: -4.0, accel: 0.935632, body_dir: 26.6079, ball_dir: -33.2979}
  - {x: -1.0, y: -2.0, accel: 0.908705, body_dir: 14.4698, ball_dir: -42.4751}
  - {x: -1.0, y: 2.0, accel: 0.921171, body_dir: 49.796, ball_dir: 44.5208}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 33.9017, ball_dir: 31.6767}
  - {x: -1.0, y: 7.0, accel: 0.98536, body_dir: 25.4123, ball_dir: -0.85}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 37.8679, ball_dir: -15.3155}
  - {x: 0.5, y: -4.0, accel: 0.955918, body_dir: 33.1741, ball_dir: -26.5021}
  - {x: 0.5, y: -2.0, accel: 0.997663, body_dir: 10.5603, ball_dir: -38.3086}
  - {x: 0.5, y: 2.0, accel: 0.955563, body_dir: 40.2188, ball_dir: 36.0946}
  - {x: 0.5, y: 4.0, accel: 0.942734, body_dir: 28.7446, ball_dir: 30.237}
  - {x: 0.5, y: 7.0, accel: 0.98647, body_dir: 26.2837, ball_dir: 19.4296}
  - {x: 2.0, y: -7.0, accel: 0.934502, body_dir: 31.0887, ball_dir: -10.2865}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 35.7308, ball_dir: -29.246}
  - {x: 2.0, y: -2.0, accel: 0.989597, body_dir: 11.2051, ball_dir: -34.88}
  - {x: 2.0, y: 2.0, accel: 0.987563, body_dir: 40.3564, ball_dir: 39.8946}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 26.6708, ball_dir: 26.3971}
  - {x: 2.0, y: 7.0, accel: 0.953929, body_dir: 21.4531, ball_dir: 11.4843}
  - {x: 4.0, y: -7.0, accel: 0.994581, body_dir: 27.2218, ball_dir: -6.1566}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 32.1909, ball_dir: -24.1997}
  - {x: 4.0, y: -2.0, accel: 0.96935, body_dir: 18.8451, ball_dir: -22.3376}
  - {x: 4.0, y: 2.0, accel: 0.968538, body_dir: 34.2205, ball_dir: 19.4292}
  - {x: 4.0, y: 4.0, accel: 0.977612, body_dir: 34.2819, ball_dir: 10.5537}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 27.7332, ball_dir: 12.2206}
  - {x: 7.0, y: -7.0, accel: 0.989053, body_dir: 24.8581, ball_dir: 2.6592}
  - {x: 7.0, y: -4.0, accel: 0.97106, body_dir: 32.6255, ball_dir: -9.3052}
  - {x: 7.0, y: -2.0, accel: 0.985626, body_dir: 32.2721, ball_dir: -4.9654}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 26.6793, ball_dir: 3.3462}
  - {x: 7.0, y: 4.0, accel: 0.974143, body_dir: 22.2037, ball_dir: 11.9578}
  - {x: 7.0, y: 7.0, accel: 0.992637, body_dir: 26.5588, ball_dir: 0.6585}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 43.3716, ball_dir: 2.0525}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 45.7977, ball_dir: -5.1892}
  - {x: -6.0, y: 0.0, accel: 0.965332, body_dir: 60.5292, ball_dir: 5.2811}
  - {x: -4.0, y: 0.0, accel: 0.9943, body_dir: 71.5192, ball_dir: 38.8766}
  - {x: -2.5, y: 0.0, accel: 0.943625, body_dir: 77.6814, ball_dir: 40.4418}
  - {x: -1.2, y: 0.0, accel: 0.909944, body_dir: 74.3739, ball_dir: 29.8215}
  - {x: 1.5, y: 0.0, accel: 0.987919, body_dir: 44.6515, ball_dir: -45.4551}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 46.0058, ball_dir: -8.7149}
  - {x: 7.0, y: 0.0, accel: 0.964838, body_dir: 32.4562, ball_dir: -0.835}
- obstacle: [-45.0, 14.0]
  metadata:
    cell: 3
    best_fitness: 0.6725084140635017
    seed_fitness: 0.40014753762360067
    kept: GA rank 4
    validation_score: 0.6503281884531594
    seed_validation_score: 0.5919426652085097
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.985137, body_dir: -57.432, ball_dir: -4.6136}
  - {x: -12.0, y: -4.0, accel: 0.989984, body_dir: -60.0564, ball_dir: 0.6326}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: -53.8841, ball_dir: -3.4156}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -54.5315, ball_dir: 0.0124}
  - {x: -12.0, y: 4.0, accel: 0.992025, body_dir: -58.872, ball_dir: 3.6937}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -60.9861, ball_dir: -4.1164}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -60.3921, ball_dir: -3.9162}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -63.9132, ball_dir: 2.2182}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -60.3619, ball_dir: 4.9569}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -60.187, ball_dir: -6.8673}
  - {x: -9.0, y: 4.0, accel: 0.993908, body_dir: -66.7163, ball_dir: -2.0641}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -59.0848, ball_dir: 5.3835}
  - {x: -6.0, y: -7.0, accel: 0.990401, body_dir: -56.9646, ball_dir: -0.8233}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -56.8186, ball_dir: -0.6378}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -63.4089, ball_dir: -6.7992}
  - {x: -6.0, y: 2.0, accel: 0.990772, body_dir: -56.4471, ball_dir: 3.0508}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -56.6898, ball_dir: 2.5364}
  - {x: -6.0, y: 7.0, accel: 0.988321, body_dir: -63.6267, ball_dir: 0.2954}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -60.3156, ball_dir: -0.2861}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -56.6863, ball_dir: -2.5829}
  - {x: -4.0, y: -2.0, accel: 0.996241, body_dir: -59.2975, ball_dir: 2.0898}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: -57.3223, ball_dir: -0.9087}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: -54.4619, ball_dir: -1.7855}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: -58.2532, ball_dir: 5.7654}
  - {x: -2.5, y: -7.0, accel: 0.973667, body_dir: -63.3458, ball_dir: 1.2433}
  - {x: -2.5, y: -4.0, accel: 0.998481, body_dir: -65.5888, ball_dir: -0.8378}
  - {x: -2.5, y: -2.0, accel: 0.943365, body_dir: -63.3022, ball_dir: 1.4564}
  - {x: -2.5, y: 2.0, accel: 0.948044, body_dir: -59.0364, ball_dir: -0.4126}
  - {x: -2.5, y: 4.0, accel: 0.98935, body_dir: -60.1126, ball_dir: -1.4227}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -58.078, ball_dir: 4.9831}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -65.0033, ball_dir: -1.8219}
  - {x: -1.0, y: -4.0, accel: 0.981216, body_dir: -60.0466, ball_dir: 0.8826}
  - {x: -1.0, y: -2.0, accel: 0.946965, body_dir: -54.3131, ball_dir: -0.2147}
  - {x: -1.0, y: 2.0, accel: 0.881619, body_dir: -53.7043, ball_dir: 2.4547}
  - {x: -1.0, y: 4.0, accel: 0.980221, body_dir: -60.0586, ball_dir: -1.9808}
  - {x: -1.0, y: 7.0, accel: 0.985834, body_dir: -61.038, ball_dir: 0.0482}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -61.6202, ball_dir: -2.2818}
  - {x: 0.5, y: -4.0, accel: 0.995885, body_dir: -57.9935, ball_dir: 3.5528}
  - {x: 0.5, y: -2.0, accel: 0.984138, body_dir: -60.5069, ball_dir: -0.2166}
  - {x: 0.5, y: 2.0, accel: 0.993054, body_dir: -61.2145, ball_dir: 0.7924}
  - {x: 0.5, y: 4.0, accel: 0.963468, body_dir: -58.7664, ball_dir: -0.1509}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -64.6358, ball_dir: -0.3727}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -58.3338, ball_dir: 7.1311}
  - {x: 2.0, y: -4.0, accel: 0.991646, body_dir: -56.6538, ball_dir: -3.5579}
  - {x: 2.0, y: -2.0, accel: 0.984143, body_dir: -58.4061, ball_dir: -1.7258}
  - {x: 2.0, y: 2.0, accel: 0.995873, body_dir: -56.8649, ball_dir: -0.3537}
  - {x: 2.0, y: 4.0, accel: 0.979007, body_dir: -63.3474, ball_dir: -0.8427}
  - {x: 2.0, y: 7.0, accel: 0.992646, body_dir: -60.6448, ball_dir: 6.2698}
  - {x: 4.0, y: -7.0, accel: 0.995974, body_dir: -56.4407, ball_dir: 1.4455}
  - {x: 4.0, y: -4.0, accel: 0.997306, body_dir: -59.1444, ball_dir: -3.1477}
  - {x: 4.0, y: -2.0, accel: 0.979519, body_dir: -63.564, ball_dir: -1.3735}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -58.3606, ball_dir: 3.3385}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -58.5547, ball_dir: 4.5718}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -56.0497, ball_dir: -5.3768}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -57.889, ball_dir: -2.9825}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -62.5205, ball_dir: -1.6345}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -56.4291, ball_dir: 0.1655}
  - {x: 7.0, y: 2.0, accel: 0.976201, body_dir: -61.6198, ball_dir: 1.7725}
  - {x: 7.0, y: 4.0, accel: 0.994815, body_dir: -62.9824, ball_dir: 2.1406}
  - {x: 7.0, y: 7.0, accel: 0.994186, body_dir: -60.9233, ball_dir: -3.7906}
  - {x: -12.0, y: 0.0, accel: 0.967377, body_dir: -62.8957, ball_dir: -0.9424}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -57.6408, ball_dir: -4.1061}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: -63.6664, ball_dir: -4.0106}
  - {x: -4.0, y: 0.0, accel: 0.976205, body_dir: -58.9908, ball_dir: 0.7426}
  - {x: -2.5, y: 0.0, accel: 0.921525, body_dir: -63.3127, ball_dir: 4.5505}
  - {x: -1.2, y: 0.0, accel: 0.875921, body_dir: -62.8187, ball_dir: 4.6806}
  - {x: 1.5, y: 0.0, accel: 0.98981, body_dir: -63.3998, ball_dir: 5.5811}
  - {x: 4.0, y: 0.0, accel: 0.998089, body_dir: -61.6443, ball_dir: 7.1728}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -62.4234, ball_dir: -4.5045}
- obstacle: [-45.0, 28.0]
  metadata:
    cell: 4
    best_fitness: 0.5970995408253226
    seed_fitness: 0.45936385319009576
    kept: GA rank 3
    validation_score: 0.5460817840218517
    seed_validation_score: 0.4770261311761122
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.98254, body_dir: 24.7243, ball_dir: -9.6801}
  - {x: -12.0, y: -4.0, accel: 0.985428, body_dir: 21.8216, ball_dir: 6.0068}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 12.818, ball_dir: -0.8479}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 15.8415, ball_dir: 1.8573}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 22.6348, ball_dir: 2.1594}
  - {x: -12.0, y: 7.0, accel: 0.966049, body_dir: 19.0099, ball_dir: 4.2754}
  - {x: -9.0, y: -7.0, accel: 0.983828, body_dir: 18.8598, ball_dir: -5.9213}
  - {x: -9.0, y: -4.0, accel: 0.996553, body_dir: 12.932, ball_dir: -1.2877}
  - {x: -9.0, y: -2.0, accel: 0.980178, body_dir: 11.116, ball_dir: 4.5985}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 17.6821, ball_dir: -5.7263}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 18.4685, ball_dir: 0.2405}
  - {x: -9.0, y: 7.0, accel: 0.984713, body_dir: 25.0592, ball_dir: -6.3635}
  - {x: -6.0, y: -7.0, accel: 0.959725, body_dir: 19.2402, ball_dir: -0.3369}
  - {x: -6.0, y: -4.0, accel: 0.990821, body_dir: 15.8569, ball_dir: 0.2216}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 11.2292, ball_dir: -13.3501}
  - {x: -6.0, y: 2.0, accel: 0.973867, body_dir: 15.7061, ball_dir: 10.8823}
  - {x: -6.0, y: 4.0, accel: 0.955504, body_dir: 20.0459, ball_dir: 6.0889}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 15.6787, ball_dir: -1.1537}
  - {x: -4.0, y: -7.0, accel: 0.99975, body_dir: 13.1459, ball_dir: -0.7983}
  - {x: -4.0, y: -4.0, accel: 0.999804, body_dir: 15.7743, ball_dir: -7.4245}
  - {x: -4.0, y: -2.0, accel: 0.953123, body_dir: 5.7254, ball_dir: -14.7552}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 28.4834, ball_dir: 16.0181}
  - {x: -4.0, y: 4.0, accel: 0.992167, body_dir: 21.7644, ball_dir: 12.0916}
  - {x: -4.0, y: 7.0, accel: 0.991589, body_dir: 21.1418, ball_dir: 9.925}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 13.9249, ball_dir: -0.1391}
  - {x: -2.5, y: -4.0, accel: 0.982578, body_dir: 15.0251, ball_dir: -21.3342}
  - {x: -2.5, y: -2.0, accel: 0.938359, body_dir: 2.1156, ball_dir: -38.4936}
  - {x: -2.5, y: 2.0, accel: 0.996179, body_dir: 31.4418, ball_dir: 31.4384}
  - {x: -2.5, y: 4.0, accel: 0.973363, body_dir: 17.6756, ball_dir: 22.7096}
  - {x: -2.5, y: 7.0, accel: 0.973814, body_dir: 19.8942, ball_dir: 15.9473}
  - {x: -1.0, y: -7.0, accel: 0.975293, body_dir: 12.4466, ball_dir: -6.988}
  - {x: -1.0, y: -4.0, accel: 0.934732, body_dir: 25.1859, ball_dir: -22.2658}
  - {x: -1.0, y: -2.0, accel: 0.913407, body_dir: -2.6293, ball_dir: -37.587}
  - {x: -1.0, y: 2.0, accel: 0.894264, body_dir: 29.4655, ball_dir: 32.03}
  - {x: -1.0, y: 4.0, accel: 0.977862, body_dir: 14.003, ball_dir: 12.4762}
  - {x: -1.0, y: 7.0, accel: 0.96739, body_dir: 8.3897, ball_dir: 1.8495}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 11.2352, ball_dir: -10.7298}
  - {x: 0.5, y: -4.0, accel: 0.952661, body_dir: 28.3259, ball_dir: -22.5521}
  - {x: 0.5, y: -2.0, accel: 0.999744, body_dir: 4.6292, ball_dir: -35.8497}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 28.8382, ball_dir: 37.3123}
  - {x: 0.5, y: 4.0, accel: 0.994536, body_dir: 18.7877, ball_dir: 23.0991}
  - {x: 0.5, y: 7.0, accel: 0.9345, body_dir: 7.8345, ball_dir: 11.0191}
  - {x: 2.0, y: -7.0, accel: 0.970914, body_dir: 26.1464, ball_dir: -8.4375}
  - {x: 2.0, y: -4.0, accel: 0.997632, body_dir: 20.208, ball_dir: -20.4838}
  - {x: 2.0, y: -2.0, accel: 0.991689, body_dir: 6.7763, ball_dir: -26.1815}
  - {x: 2.0, y: 2.0, accel: 0.970728, body_dir: 29.3748, ball_dir: 33.1819}
  - {x: 2.0, y: 4.0, accel: 0.962304, body_dir: 16.0105, ball_dir: 22.1667}
  - {x: 2.0, y: 7.0, accel: 0.976702, body_dir: 18.9243, ball_dir: 11.2526}
  - {x: 4.0, y: -7.0, accel: 0.973572, body_dir: 16.4264, ball_dir: -9.6623}
  - {x: 4.0, y: -4.0, accel: 0.98051, body_dir: 22.6332, ball_dir: -10.0468}
  - {x: 4.0, y: -2.0, accel: 0.990473, body_dir: 14.3056, ball_dir: -17.6793}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 27.6552, ball_dir: 18.3946}
  - {x: 4.0, y: 4.0, accel: 0.993736, body_dir: 18.6422, ball_dir: 18.4005}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 12.2084, ball_dir: -1.0163}
  - {x: 7.0, y: -7.0, accel: 0.955754, body_dir: 19.3223, ball_dir: -3.8571}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 28.032, ball_dir: -8.3324}
  - {x: 7.0, y: -2.0, accel: 0.960276, body_dir: 16.3914, ball_dir: 3.1336}
  - {x: 7.0, y: 2.0, accel: 0.97439, body_dir: 22.1815, ball_dir: 8.4737}
  - {x: 7.0, y: 4.0, accel: 0.991623, body_dir: 13.9327, ball_dir: -8.2351}
  - {x: 7.0, y: 7.0, accel: 0.976653, body_dir: 19.0075, ball_dir: 6.5633}
  - {x: -12.0, y: 0.0, accel: 0.993315, body_dir: 26.3929, ball_dir: 0.5547}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 28.4617, ball_dir: 10.282}
  - {x: -6.0, y: 0.0, accel: 0.962862, body_dir: 38.8684, ball_dir: 15.4012}
  - {x: -4.0, y: 0.0, accel: 0.933763, body_dir: 43.1753, ball_dir: 27.6981}
  - {x: -2.5, y: 0.0, accel: 0.97702, body_dir: 49.437, ball_dir: 28.7963}
  - {x: -1.2, y: 0.0, accel: 0.836026, body_dir: 52.4688, ball_dir: 35.2364}
  - {x: 1.5, y: 0.0, accel: 0.980064, body_dir: 33.1212, ball_dir: -28.3025}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 21.6852, ball_dir: -14.6206}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 26.7864, ball_dir: -12.3542}
- obstacle: [-30.0, -28.0]
  metadata:
    cell: 5
    best_fitness: 0.6700377088992706
    seed_fitness: 0.5913581510535015
    kept: GA rank 3
    validation_score: 0.8006191155563014
    seed_validation_score: 0.601492851556268
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 46.0228, ball_dir: -10.9532}
  - {x: -12.0, y: -4.0, accel: 0.961763, body_dir: 39.6882, ball_dir: -6.0361}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 39.0474, ball_dir: 3.8051}
  - {x: -12.0, y: 2.0, accel: 0.959803, body_dir: 57.7168, ball_dir: 6.5232}
  - {x: -12.0, y: 4.0, accel: 0.986166, body_dir: 54.4142, ball_dir: -11.3944}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 40.8399, ball_dir: -9.1357}
  - {x: -9.0, y: -7.0, accel: 0.989868, body_dir: 35.4426, ball_dir: -1.4541}
  - {x: -9.0, y: -4.0, accel: 0.955779, body_dir: 54.2379, ball_dir: -0.6532}
  - {x: -9.0, y: -2.0, accel: 0.97742, body_dir: 44.7042, ball_dir: 0.2181}
  - {x: -9.0, y: 2.0, accel: 0.987891, body_dir: 45.4394, ball_dir: -7.9728}
  - {x: -9.0, y: 4.0, accel: 0.981943, body_dir: 53.6722, ball_dir: -2.835}
  - {x: -9.0, y: 7.0, accel: 0.973251, body_dir: 50.1801, ball_dir: 2.5193}
  - {x: -6.0, y: -7.0, accel: 0.986107, body_dir: 48.1522, ball_dir: 0.0009}
  - {x: -6.0, y: -4.0, accel: 0.955884, body_dir: 48.178, ball_dir: -8.7793}
  - {x: -6.0, y: -2.0, accel: 0.951635, body_dir: 40.7704, ball_dir: -3.7036}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 51.0191, ball_dir: 17.4985}
  - {x: -6.0, y: 4.0, accel: 0.995494, body_dir: 44.6639, ball_dir: 9.9639}
  - {x: -6.0, y: 7.0, accel: 0.992667, body_dir: 48.3658, ball_dir: -2.8323}
  - {x: -4.0, y: -7.0, accel: 0.982075, body_dir: 51.9894, ball_dir: -5.5209}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 48.355, ball_dir: -11.0288}
  - {x: -4.0, y: -2.0, accel: 0.946126, body_dir: 32.7892, ball_dir: -23.7358}
  - {x: -4.0, y: 2.0, accel: 0.95671, body_dir: 58.2812, ball_dir: 8.3056}
  - {x: -4.0, y: 4.0, accel: 0.945264, body_dir: 47.4684, ball_dir: 16.7664}
  - {x: -4.0, y: 7.0, accel: 0.953006, body_dir: 51.0239, ball_dir: 8.4861}
  - {x: -2.5, y: -7.0, accel: 0.997285, body_dir: 39.4162, ball_dir: -9.7523}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 48.9745, ball_dir: -10.8719}
  - {x: -2.5, y: -2.0, accel: 0.961383, body_dir: 28.1779, ball_dir: -24.7548}
  - {x: -2.5, y: 2.0, accel: 0.965936, body_dir: 58.6499, ball_dir: 14.0522}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 47.402, ball_dir: 12.652}
  - {x: -2.5, y: 7.0, accel: 0.998858, body_dir: 48.6857, ball_dir: 11.5663}
  - {x: -1.0, y: -7.0, accel: 0.984036, body_dir: 42.2555, ball_dir: -2.1911}
  - {x: -1.0, y: -4.0, accel: 0.991582, body_dir: 45.2543, ball_dir: -6.1153}
  - {x: -1.0, y: -2.0, accel: 0.858307, body_dir: 24.8344, ball_dir: -19.0985}
  - {x: -1.0, y: 2.0, accel: 0.930972, body_dir: 58.1928, ball_dir: 25.3129}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 48.0924, ball_dir: 18.1441}
  - {x: -1.0, y: 7.0, accel: 0.989478, body_dir: 55.9291, ball_dir: 2.6226}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 44.8618, ball_dir: -11.0034}
  - {x: 0.5, y: -4.0, accel: 0.964832, body_dir: 36.4691, ball_dir: -23.6826}
  - {x: 0.5, y: -2.0, accel: 0.98857, body_dir: 33.9589, ball_dir: -33.5275}
  - {x: 0.5, y: 2.0, accel: 0.978333, body_dir: 44.997, ball_dir: 32.5576}
  - {x: 0.5, y: 4.0, accel: 0.959694, body_dir: 45.5527, ball_dir: 20.0992}
  - {x: 0.5, y: 7.0, accel: 0.985972, body_dir: 41.8407, ball_dir: 3.8121}
  - {x: 2.0, y: -7.0, accel: 0.967858, body_dir: 51.4247, ball_dir: -1.2387}
  - {x: 2.0, y: -4.0, accel: 0.991735, body_dir: 41.0034, ball_dir: -27.6322}
  - {x: 2.0, y: -2.0, accel: 0.988043, body_dir: 30.6231, ball_dir: -28.9247}
  - {x: 2.0, y: 2.0, accel: 0.985375, body_dir: 53.8662, ball_dir: 25.0739}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 47.5133, ball_dir: 18.9027}
  - {x: 2.0, y: 7.0, accel: 0.983357, body_dir: 49.0757, ball_dir: 0.4916}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 46.5885, ball_dir: 7.0672}
  - {x: 4.0, y: -4.0, accel: 0.998169, body_dir: 43.1148, ball_dir: -10.3792}
  - {x: 4.0, y: -2.0, accel: 0.997896, body_dir: 42.7702, ball_dir: -19.4327}
  - {x: 4.0, y: 2.0, accel: 0.986773, body_dir: 50.2174, ball_dir: 17.022}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 46.3353, ball_dir: 6.6024}
  - {x: 4.0, y: 7.0, accel: 0.994524, body_dir: 42.0477, ball_dir: 5.2111}
  - {x: 7.0, y: -7.0, accel: 0.97948, body_dir: 51.2435, ball_dir: -2.0998}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 41.6309, ball_dir: -9.7401}
  - {x: 7.0, y: -2.0, accel: 0.965792, body_dir: 46.3938, ball_dir: -2.4955}
  - {x: 7.0, y: 2.0, accel: 0.982515, body_dir: 44.7126, ball_dir: 0.1207}
  - {x: 7.0, y: 4.0, accel: 0.993677, body_dir: 49.8867, ball_dir: 7.0851}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 54.212, ball_dir: 0.3341}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 60.6025, ball_dir: -8.7184}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 53.2874, ball_dir: 5.0662}
  - {x: -6.0, y: 0.0, accel: 0.972737, body_dir: 60.977, ball_dir: 17.2418}
  - {x: -4.0, y: 0.0, accel: 0.924071, body_dir: 75.4273, ball_dir: 16.9606}
  - {x: -2.5, y: 0.0, accel: 0.940071, body_dir: 65.1312, ball_dir: 21.4814}
  - {x: -1.2, y: 0.0, accel: 0.849565, body_dir: 78.7436, ball_dir: 29.1162}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 54.5372, ball_dir: -26.0157}
  - {x: 4.0, y: 0.0, accel: 0.98379, body_dir: 60.8507, ball_dir: -6.7265}
  - {x: 7.0, y: 0.0, accel: 0.97735, body_dir: 41.2276, ball_dir: -7.2431}
- obstacle: [-30.0, -14.0]
  metadata:
    cell: 6
    best_fitness: 0.6974638875296564
    seed_fitness: 0.5330175206132796
    kept: GA rank 3
    validation_score: 0.8053726229594848
    seed_validation_score: 0.748949431392529
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.949435, body_dir: 39.5862, ball_dir: -0.8578}
  - {x: -12.0, y: -4.0, accel: 0.986532, body_dir: 40.1681, ball_dir: 6.0915}
  - {x: -12.0, y: -2.0, accel: 0.988717, body_dir: 32.8136, ball_dir: -0.5382}
  - {x: -12.0, y: 2.0, accel: 0.989659, body_dir: 37.5949, ball_dir: -1.4187}
  - {x: -12.0, y: 4.0, accel: 0.968717, body_dir: 27.5086, ball_dir: -9.5416}
  - {x: -12.0, y: 7.0, accel: 0.99142, body_dir: 31.2822, ball_dir: 4.5926}
  - {x: -9.0, y: -7.0, accel: 0.974798, body_dir: 28.5831, ball_dir: -1.039}
  - {x: -9.0, y: -4.0, accel: 0.996468, body_dir: 35.9273, ball_dir: 0.8499}
  - {x: -9.0, y: -2.0, accel: 0.986778, body_dir: 27.8678, ball_dir: 0.6493}
  - {x: -9.0, y: 2.0, accel: 0.987877, body_dir: 36.8866, ball_dir: 2.7504}
  - {x: -9.0, y: 4.0, accel: 0.99958, body_dir: 35.9863, ball_dir: 7.9862}
  - {x: -9.0, y: 7.0, accel: 0.97431, body_dir: 31.0287, ball_dir: 5.0097}
  - {x: -6.0, y: -7.0, accel: 0.980978, body_dir: 31.3977, ball_dir: -1.5757}
  - {x: -6.0, y: -4.0, accel: 0.983729, body_dir: 27.0292, ball_dir: -15.7943}
  - {x: -6.0, y: -2.0, accel: 0.984382, body_dir: 23.1131, ball_dir: -12.0044}
  - {x: -6.0, y: 2.0, accel: 0.987707, body_dir: 40.3252, ball_dir: 12.0419}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 35.6116, ball_dir: 14.2515}
  - {x: -6.0, y: 7.0, accel: 0.990509, body_dir: 32.034, ball_dir: 4.312}
  - {x: -4.0, y: -7.0, accel: 0.992305, body_dir: 30.8515, ball_dir: -14.1658}
  - {x: -4.0, y: -4.0, accel: 0.986076, body_dir: 29.2103, ball_dir: -20.5495}
  - {x: -4.0, y: -2.0, accel: 0.920542, body_dir: 24.5915, ball_dir: -28.2251}
  - {x: -4.0, y: 2.0, accel: 0.961032, body_dir: 47.1572, ball_dir: 25.8625}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 29.3578, ball_dir: 15.7412}
  - {x: -4.0, y: 7.0, accel: 0.994073, body_dir: 32.5597, ball_dir: 6.5569}
  - {x: -2.5, y: -7.0, accel: 0.947135, body_dir: 32.425, ball_dir: -7.0546}
  - {x: -2.5, y: -4.0, accel: 0.985139, body_dir: 24.5536, ball_dir: -20.7128}
  - {x: -2.5, y: -2.0, accel: 0.949723, body_dir: 14.0594, ball_dir: -28.1795}
  - {x: -2.5, y: 2.0, accel: 0.96351, body_dir: 50.5031, ball_dir: 33.9759}
  - {x: -2.5, y: 4.0, accel: 0.96879, body_dir: 33.5929, ball_dir: 23.1788}
  - {x: -2.5, y: 7.0, accel: 0.992128, body_dir: 40.9812, ball_dir: 11.5021}
  - {x: -1.0, y: -7.0, accel: 0.964509, body_dir: 28.3328, ball_dir: -9.4438}
  - {x: -1.0, y: -4.0, accel: 0.936305, body_dir: 33.1535, ball_dir: -32.13}
  - {x: -1.0, y: -2.0, accel: 0.907108, body_dir: 7.2027, ball_dir: -37.7768}
  - {x: -1.0, y: 2.0, accel: 0.89676, body_dir: 52.4108, ball_dir: 43.811}
  - {x: -1.0, y: 4.0, accel: 0.986815, body_dir: 33.2137, ball_dir: 33.5643}
  - {x: -1.0, y: 7.0, accel: 0.939244, body_dir: 27.2663, ball_dir: 10.7028}
  - {x: 0.5, y: -7.0, accel: 0.984062, body_dir: 30.835, ball_dir: -11.4496}
  - {x: 0.5, y: -4.0, accel: 0.961146, body_dir: 27.6946, ball_dir: -26.8558}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 14.5131, ball_dir: -41.471}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 47.6468, ball_dir: 43.1077}
  - {x: 0.5, y: 4.0, accel: 0.994924, body_dir: 30.3463, ball_dir: 33.1324}
  - {x: 0.5, y: 7.0, accel: 0.984148, body_dir: 31.4135, ball_dir: 16.7383}
  - {x: 2.0, y: -7.0, accel: 0.979408, body_dir: 33.5052, ball_dir: -10.9196}
  - {x: 2.0, y: -4.0, accel: 0.996073, body_dir: 36.719, ball_dir: -17.5992}
  - {x: 2.0, y: -2.0, accel: 0.998409, body_dir: 15.5533, ball_dir: -38.4968}
  - {x: 2.0, y: 2.0, accel: 0.993161, body_dir: 43.3541, ball_dir: 46.0827}
  - {x: 2.0, y: 4.0, accel: 0.986328, body_dir: 34.5549, ball_dir: 24.6036}
  - {x: 2.0, y: 7.0, accel: 0.99202, body_dir: 30.9481, ball_dir: 12.3827}
  - {x: 4.0, y: -7.0, accel: 0.993564, body_dir: 35.7855, ball_dir: -7.1516}
  - {x: 4.0, y: -4.0, accel: 0.980035, body_dir: 37.5276, ball_dir: -16.2436}
  - {x: 4.0, y: -2.0, accel: 0.986224, body_dir: 16.4486, ball_dir: -14.1626}
  - {x: 4.0, y: 2.0, accel: 0.997297, body_dir: 36.2233, ball_dir: 26.284}
  - {x: 4.0, y: 4.0, accel: 0.987915, body_dir: 33.9023, ball_dir: 18.0117}
  - {x: 4.0, y: 7.0, accel: 0.97496, body_dir: 29.1677, ball_dir: 12.9768}
  - {x: 7.0, y: -7.0, accel: 0.976469, body_dir: 35.0651, ball_dir: 2.1542}
  - {x: 7.0, y: -4.0, accel: 0.974965, body_dir: 28.1149, ball_dir: -4.48}
  - {x: 7.0, y: -2.0, accel: 0.977199, body_dir: 28.5321, ball_dir: -8.4423}
  - {x: 7.0, y: 2.0, accel: 0.990268, body_dir: 36.5791, ball_dir: 5.9532}
  - {x: 7.0, y: 4.0, accel: 0.978055, body_dir: 30.9793, ball_dir: 7.1361}
  - {x: 7.0, y: 7.0, accel: 0.954547, body_dir: 32.581, ball_dir: -0.1283}
  - {x: -12.0, y: 0.0, accel: 0.998268, body_dir: 43.058, ball_dir: -3.1128}
  - {x: -9.0, y: 0.0, accel: 0.981018, body_dir: 55.7958, ball_dir: 2.2842}
  - {x: -6.0, y: 0.0, accel: 0.985581, body_dir: 54.7807, ball_dir: 12.6556}
  - {x: -4.0, y: 0.0, accel: 0.981125, body_dir: 70.9395, ball_dir: 27.6468}
  - {x: -2.5, y: 0.0, accel: 0.948355, body_dir: 76.8782, ball_dir: 38.441}
  - {x: -1.2, y: 0.0, accel: 0.894101, body_dir: 73.6066, ball_dir: 41.8355}
  - {x: 1.5, y: 0.0, accel: 0.98356, body_dir: 57.1497, ball_dir: -47.9535}
  - {x: 4.0, y: 0.0, accel: 0.996445, body_dir: 45.7009, ball_dir: -13.9316}
  - {x: 7.0, y: 0.0, accel: 0.995185, body_dir: 27.1807, ball_dir: 1.9706}
- obstacle: [-30.0, 0.0]
  metadata:
    cell: 7
    best_fitness: 0.6905542574534052
    seed_fitness: 0.5041238872922925
    kept: GA rank 3
    validation_score: 0.8325317034727654
    seed_validation_score: 0.7347595282663573
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.99317, body_dir: 16.3405, ball_dir: -0.6863}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 20.7834, ball_dir: -0.0618}
  - {x: -12.0, y: -2.0, accel: 0.938199, body_dir: 18.8796, ball_dir: 5.3507}
  - {x: -12.0, y: 2.0, accel: 0.940821, body_dir: 30.752, ball_dir: 5.6384}
  - {x: -12.0, y: 4.0, accel: 0.920147, body_dir: 30.5008, ball_dir: 4.2441}
  - {x: -12.0, y: 7.0, accel: 0.981781, body_dir: 28.6597, ball_dir: 8.4168}
  - {x: -9.0, y: -7.0, accel: 0.970996, body_dir: 26.6678, ball_dir: 6.2345}
  - {x: -9.0, y: -4.0, accel: 0.974298, body_dir: 36.7374, ball_dir: 2.1297}
  - {x: -9.0, y: -2.0, accel: 0.996566, body_dir: 28.5613, ball_dir: -16.3878}
  - {x: -9.0, y: 2.0, accel: 0.954743, body_dir: 29.7989, ball_dir: -0.9764}
  - {x: -9.0, y: 4.0, accel: 0.958125, body_dir: 30.3249, ball_dir: 3.874}
  - {x: -9.0, y: 7.0, accel: 0.968326, body_dir: 21.2729, ball_dir: 4.947}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 26.2911, ball_dir: -5.0467}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 17.8471, ball_dir: -6.9109}
  - {x: -6.0, y: -2.0, accel: 0.995183, body_dir: 9.6546, ball_dir: 4.0788}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 26.3554, ball_dir: 8.0313}
  - {x: -6.0, y: 4.0, accel: 0.990491, body_dir: 22.6935, ball_dir: 7.6406}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 28.0801, ball_dir: -5.6111}
  - {x: -4.0, y: -7.0, accel: 0.983449, body_dir: 27.1685, ball_dir: 3.5044}
  - {x: -4.0, y: -4.0, accel: 0.936408, body_dir: 38.4098, ball_dir: -11.7241}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 34.6009, ball_dir: -11.5521}
  - {x: -4.0, y: 2.0, accel: 0.964436, body_dir: 28.6023, ball_dir: 8.4608}
  - {x: -4.0, y: 4.0, accel: 0.992531, body_dir: 27.3378, ball_dir: 1.786}
  - {x: -4.0, y: 7.0, accel: 0.974123, body_dir: 25.4249, ball_dir: 0.5009}
  - {x: -2.5, y: -7.0, accel: 0.976156, body_dir: 22.6266, ball_dir: 6.0574}
  - {x: -2.5, y: -4.0, accel: 0.981637, body_dir: 32.0388, ball_dir: 3.3408}
  - {x: -2.5, y: -2.0, accel: 0.925411, body_dir: 22.0682, ball_dir: -12.0972}
  - {x: -2.5, y: 2.0, accel: 0.984762, body_dir: 34.981, ball_dir: 10.0742}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 24.0435, ball_dir: 11.5484}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 46.8139, ball_dir: 2.9098}
  - {x: -1.0, y: -7.0, accel: 0.948568, body_dir: 31.6086, ball_dir: -12.1418}
  - {x: -1.0, y: -4.0, accel: 0.965909, body_dir: 28.2764, ball_dir: -16.0211}
  - {x: -1.0, y: -2.0, accel: 0.902511, body_dir: 12.7221, ball_dir: -22.2022}
  - {x: -1.0, y: 2.0, accel: 0.93368, body_dir: 20.1917, ball_dir: 11.5603}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 27.0169, ball_dir: 20.5469}
  - {x: -1.0, y: 7.0, accel: 0.975351, body_dir: 29.7596, ball_dir: 16.1428}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 31.7075, ball_dir: 0.094}
  - {x: 0.5, y: -4.0, accel: 0.95613, body_dir: 23.3836, ball_dir: -6.3223}
  - {x: 0.5, y: -2.0, accel: 0.926245, body_dir: 13.7435, ball_dir: -24.8611}
  - {x: 0.5, y: 2.0, accel: 0.973584, body_dir: 30.1324, ball_dir: 11.159}
  - {x: 0.5, y: 4.0, accel: 0.980017, body_dir: 24.5843, ball_dir: 13.7396}
  - {x: 0.5, y: 7.0, accel: 0.99419, body_dir: 28.937, ball_dir: 5.7962}
  - {x: 2.0, y: -7.0, accel: 0.999203, body_dir: 18.878, ball_dir: 8.5448}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 27.7945, ball_dir: -4.9025}
  - {x: 2.0, y: -2.0, accel: 0.963591, body_dir: 18.0069, ball_dir: -7.7084}
  - {x: 2.0, y: 2.0, accel: 0.977808, body_dir: 18.8817, ball_dir: 8.388}
  - {x: 2.0, y: 4.0, accel: 0.975956, body_dir: 26.5738, ball_dir: -3.2486}
  - {x: 2.0, y: 7.0, accel: 0.963306, body_dir: 24.7861, ball_dir: -4.6799}
  - {x: 4.0, y: -7.0, accel: 0.972359, body_dir: 24.3795, ball_dir: -1.056}
  - {x: 4.0, y: -4.0, accel: 0.994139, body_dir: 21.2574, ball_dir: -3.1259}
  - {x: 4.0, y: -2.0, accel: 0.971465, body_dir: 32.1199, ball_dir: 0.7611}
  - {x: 4.0, y: 2.0, accel: 0.915406, body_dir: 32.3189, ball_dir: 1.2368}
  - {x: 4.0, y: 4.0, accel: 0.941839, body_dir: 34.0701, ball_dir: 10.8711}
  - {x: 4.0, y: 7.0, accel: 0.959937, body_dir: 31.7795, ball_dir: 0.9182}
  - {x: 7.0, y: -7.0, accel: 0.9531, body_dir: 32.3619, ball_dir: -3.8336}
  - {x: 7.0, y: -4.0, accel: 0.992691, body_dir: 36.985, ball_dir: -5.4889}
  - {x: 7.0, y: -2.0, accel: 0.937271, body_dir: 26.3423, ball_dir: -2.92}
  - {x: 7.0, y: 2.0, accel: 0.960462, body_dir: 25.6153, ball_dir: -3.9146}
  - {x: 7.0, y: 4.0, accel: 0.970962, body_dir: 18.0876, ball_dir: -2.441}
  - {x: 7.0, y: 7.0, accel: 0.983642, body_dir: 33.9255, ball_dir: 0.0643}
  - {x: -12.0, y: 0.0, accel: 0.983828, body_dir: 27.4586, ball_dir: -8.2931}
  - {x: -9.0, y: 0.0, accel: 0.992253, body_dir: 43.4967, ball_dir: -8.4886}
  - {x: -6.0, y: 0.0, accel: 0.959636, body_dir: 42.5451, ball_dir: 8.7239}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: 29.9693, ball_dir: 14.485}
  - {x: -2.5, y: 0.0, accel: 0.890849, body_dir: 46.833, ball_dir: 3.9389}
  - {x: -1.2, y: 0.0, accel: 0.839436, body_dir: 34.1402, ball_dir: 5.6468}
  - {x: 1.5, y: 0.0, accel: 0.973457, body_dir: 35.3992, ball_dir: -8.7266}
  - {x: 4.0, y: 0.0, accel: 0.978751, body_dir: 38.7737, ball_dir: -21.3701}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 21.7318, ball_dir: -0.0774}
- obstacle: [-30.0, 14.0]
  metadata:
    cell: 8
    best_fitness: 0.6704305691196067
    seed_fitness: 0.6425174270151267
    kept: GA rank 3
    validation_score: 0.864980842891574
    seed_validation_score: 0.6411242107210603
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.993915, body_dir: -49.7006, ball_dir: 6.6237}
  - {x: -12.0, y: -4.0, accel: 0.976168, body_dir: -51.2038, ball_dir: 2.8604}
  - {x: -12.0, y: -2.0, accel: 0.981317, body_dir: -56.3773, ball_dir: 2.5168}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -51.1919, ball_dir: -0.7907}
  - {x: -12.0, y: 4.0, accel: 0.979447, body_dir: -52.4798, ball_dir: 5.3732}
  - {x: -12.0, y: 7.0, accel: 0.992753, body_dir: -56.4855, ball_dir: 1.191}
  - {x: -9.0, y: -7.0, accel: 0.994587, body_dir: -45.7856, ball_dir: -8.7426}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -49.7987, ball_dir: 2.5851}
  - {x: -9.0, y: -2.0, accel: 0.976081, body_dir: -61.6203, ball_dir: 2.2817}
  - {x: -9.0, y: 2.0, accel: 0.993195, body_dir: -52.9604, ball_dir: -3.0988}
  - {x: -9.0, y: 4.0, accel: 0.983575, body_dir: -51.9091, ball_dir: 0.4802}
  - {x: -9.0, y: 7.0, accel: 0.990465, body_dir: -53.0002, ball_dir: -0.974}
  - {x: -6.0, y: -7.0, accel: 0.997578, body_dir: -53.6401, ball_dir: 2.7742}
  - {x: -6.0, y: -4.0, accel: 0.989953, body_dir: -52.9466, ball_dir: -10.6942}
  - {x: -6.0, y: -2.0, accel: 0.950099, body_dir: -61.6897, ball_dir: -8.3222}
  - {x: -6.0, y: 2.0, accel: 0.986265, body_dir: -50.4372, ball_dir: 1.4723}
  - {x: -6.0, y: 4.0, accel: 0.988736, body_dir: -60.5606, ball_dir: 5.0584}
  - {x: -6.0, y: 7.0, accel: 0.99713, body_dir: -55.6597, ball_dir: -0.9699}
  - {x: -4.0, y: -7.0, accel: 0.987602, body_dir: -52.0742, ball_dir: -6.6587}
  - {x: -4.0, y: -4.0, accel: 0.992378, body_dir: -50.5682, ball_dir: -5.1386}
  - {x: -4.0, y: -2.0, accel: 0.960183, body_dir: -60.2397, ball_dir: -16.2007}
  - {x: -4.0, y: 2.0, accel: 0.9621, body_dir: -54.1966, ball_dir: 13.3995}
  - {x: -4.0, y: 4.0, accel: 0.960068, body_dir: -60.5607, ball_dir: 5.1408}
  - {x: -4.0, y: 7.0, accel: 0.985686, body_dir: -51.8413, ball_dir: 4.9098}
  - {x: -2.5, y: -7.0, accel: 0.965057, body_dir: -53.8957, ball_dir: -1.1998}
  - {x: -2.5, y: -4.0, accel: 0.989994, body_dir: -58.9089, ball_dir: -17.5899}
  - {x: -2.5, y: -2.0, accel: 0.98082, body_dir: -63.7514, ball_dir: -21.0513}
  - {x: -2.5, y: 2.0, accel: 0.921819, body_dir: -39.6731, ball_dir: 16.1261}
  - {x: -2.5, y: 4.0, accel: 0.981585, body_dir: -52.3279, ball_dir: 8.2374}
  - {x: -2.5, y: 7.0, accel: 0.990278, body_dir: -57.3693, ball_dir: -1.778}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -60.6877, ball_dir: -3.3001}
  - {x: -1.0, y: -4.0, accel: 0.979385, body_dir: -54.4668, ball_dir: -13.1401}
  - {x: -1.0, y: -2.0, accel: 0.894106, body_dir: -61.7444, ball_dir: -19.8875}
  - {x: -1.0, y: 2.0, accel: 0.850741, body_dir: -44.4225, ball_dir: 18.5141}
  - {x: -1.0, y: 4.0, accel: 0.966349, body_dir: -51.528, ball_dir: 16.0776}
  - {x: -1.0, y: 7.0, accel: 0.982905, body_dir: -51.9594, ball_dir: 3.8}
  - {x: 0.5, y: -7.0, accel: 0.965368, body_dir: -49.1024, ball_dir: 1.6901}
  - {x: 0.5, y: -4.0, accel: 0.993745, body_dir: -58.0772, ball_dir: -8.4592}
  - {x: 0.5, y: -2.0, accel: 0.994244, body_dir: -56.9649, ball_dir: -19.8866}
  - {x: 0.5, y: 2.0, accel: 0.982433, body_dir: -49.1244, ball_dir: 23.5712}
  - {x: 0.5, y: 4.0, accel: 0.985591, body_dir: -49.0681, ball_dir: 15.3545}
  - {x: 0.5, y: 7.0, accel: 0.98857, body_dir: -54.6254, ball_dir: 4.1675}
  - {x: 2.0, y: -7.0, accel: 0.965606, body_dir: -58.5535, ball_dir: -6.7657}
  - {x: 2.0, y: -4.0, accel: 0.960787, body_dir: -52.9822, ball_dir: -12.8414}
  - {x: 2.0, y: -2.0, accel: 0.998711, body_dir: -54.7639, ball_dir: -17.9374}
  - {x: 2.0, y: 2.0, accel: 0.993168, body_dir: -50.303, ball_dir: 16.2768}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -58.1494, ball_dir: 5.7551}
  - {x: 2.0, y: 7.0, accel: 0.995182, body_dir: -51.5323, ball_dir: 2.9103}
  - {x: 4.0, y: -7.0, accel: 0.955612, body_dir: -56.2851, ball_dir: -2.6712}
  - {x: 4.0, y: -4.0, accel: 0.982862, body_dir: -51.5718, ball_dir: -5.5876}
  - {x: 4.0, y: -2.0, accel: 0.984303, body_dir: -53.1103, ball_dir: -11.2385}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -55.6741, ball_dir: 8.5892}
  - {x: 4.0, y: 4.0, accel: 0.978442, body_dir: -51.6818, ball_dir: 6.9057}
  - {x: 4.0, y: 7.0, accel: 0.970196, body_dir: -52.5966, ball_dir: 6.065}
  - {x: 7.0, y: -7.0, accel: 0.995076, body_dir: -55.9538, ball_dir: -2.3916}
  - {x: 7.0, y: -4.0, accel: 0.990919, body_dir: -50.9384, ball_dir: 0.8388}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -52.8267, ball_dir: -3.5536}
  - {x: 7.0, y: 2.0, accel: 0.984292, body_dir: -56.6705, ball_dir: 3.4024}
  - {x: 7.0, y: 4.0, accel: 0.985331, body_dir: -57.3415, ball_dir: 6.9913}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: -51.7801, ball_dir: -1.8482}
  - {x: -12.0, y: 0.0, accel: 0.981468, body_dir: -49.3859, ball_dir: -3.1794}
  - {x: -9.0, y: 0.0, accel: 0.992221, body_dir: -45.6213, ball_dir: 1.7809}
  - {x: -6.0, y: 0.0, accel: 0.996458, body_dir: -42.0701, ball_dir: 1.0733}
  - {x: -4.0, y: 0.0, accel: 0.940279, body_dir: -39.2496, ball_dir: 16.6618}
  - {x: -2.5, y: 0.0, accel: 0.941439, body_dir: -32.9908, ball_dir: 18.1242}
  - {x: -1.2, y: 0.0, accel: 0.858629, body_dir: -30.623, ball_dir: 20.4511}
  - {x: 1.5, y: 0.0, accel: 0.981868, body_dir: -38.9099, ball_dir: -21.2083}
  - {x: 4.0, y: 0.0, accel: 0.981594, body_dir: -53.0643, ball_dir: -3.3204}
  - {x: 7.0, y: 0.0, accel: 0.970393, body_dir: -45.9459, ball_dir: -4.2936}
- obstacle: [-30.0, 28.0]
  metadata:
    cell: 9
    best_fitness: 0.6704546289801724
    seed_fitness: 0.3677868142016279
    kept: GA rank 1
    validation_score: 0.8027826576217743
    seed_validation_score: 0.5172444847139838
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.99121, body_dir: -54.474, ball_dir: 0.88}
  - {x: -12.0, y: -4.0, accel: 0.988744, body_dir: -50.9934, ball_dir: -2.1387}
  - {x: -12.0, y: -2.0, accel: 0.992982, body_dir: -50.2507, ball_dir: -5.1976}
  - {x: -12.0, y: 2.0, accel: 0.99983, body_dir: -51.5942, ball_dir: -3.3606}
  - {x: -12.0, y: 4.0, accel: 0.978337, body_dir: -51.7762, ball_dir: 3.3228}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -50.1693, ball_dir: -2.8978}
  - {x: -9.0, y: -7.0, accel: 0.992951, body_dir: -48.7343, ball_dir: -3.2263}
  - {x: -9.0, y: -4.0, accel: 0.983094, body_dir: -57.0704, ball_dir: 1.8045}
  - {x: -9.0, y: -2.0, accel: 0.988241, body_dir: -54.4173, ball_dir: 2.1845}
  - {x: -9.0, y: 2.0, accel: 0.971021, body_dir: -51.4373, ball_dir: 1.5603}
  - {x: -9.0, y: 4.0, accel: 0.9932, body_dir: -49.5992, ball_dir: 4.3422}
  - {x: -9.0, y: 7.0, accel: 0.988727, body_dir: -47.0622, ball_dir: 1.3703}
  - {x: -6.0, y: -7.0, accel: 0.986117, body_dir: -54.8913, ball_dir: 0.7907}
  - {x: -6.0, y: -4.0, accel: 0.996342, body_dir: -50.6197, ball_dir: -3.0789}
  - {x: -6.0, y: -2.0, accel: 0.986519, body_dir: -56.967, ball_dir: -1.2556}
  - {x: -6.0, y: 2.0, accel: 0.990602, body_dir: -48.6802, ball_dir: 1.449}
  - {x: -6.0, y: 4.0, accel: 0.991697, body_dir: -56.424, ball_dir: -1.6262}
  - {x: -6.0, y: 7.0, accel: 0.981304, body_dir: -45.5061, ball_dir: -1.2131}
  - {x: -4.0, y: -7.0, accel: 0.995654, body_dir: -57.1096, ball_dir: -2.5443}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -52.1453, ball_dir: 0.5472}
  - {x: -4.0, y: -2.0, accel: 0.950486, body_dir: -50.2778, ball_dir: -3.2305}
  - {x: -4.0, y: 2.0, accel: 0.952537, body_dir: -52.4995, ball_dir: -0.6297}
  - {x: -4.0, y: 4.0, accel: 0.973512, body_dir: -57.3336, ball_dir: -4.7679}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: -53.4275, ball_dir: -1.581}
  - {x: -2.5, y: -7.0, accel: 0.978796, body_dir: -47.5036, ball_dir: -1.1}
  - {x: -2.5, y: -4.0, accel: 0.974656, body_dir: -49.6151, ball_dir: 0.457}
  - {x: -2.5, y: -2.0, accel: 0.926625, body_dir: -55.1762, ball_dir: 3.3448}
  - {x: -2.5, y: 2.0, accel: 0.958087, body_dir: -53.2049, ball_dir: -0.7629}
  - {x: -2.5, y: 4.0, accel: 0.996046, body_dir: -53.9052, ball_dir: -2.833}
  - {x: -2.5, y: 7.0, accel: 0.998454, body_dir: -52.4638, ball_dir: 3.2328}
  - {x: -1.0, y: -7.0, accel: 0.993965, body_dir: -50.4986, ball_dir: 2.7117}
  - {x: -1.0, y: -4.0, accel: 0.994524, body_dir: -48.6431, ball_dir: -0.0477}
  - {x: -1.0, y: -2.0, accel: 0.896731, body_dir: -56.7743, ball_dir: -2.5947}
  - {x: -1.0, y: 2.0, accel: 0.944938, body_dir: -50.3244, ball_dir: 2.7782}
  - {x: -1.0, y: 4.0, accel: 0.983072, body_dir: -49.8943, ball_dir: 1.1188}
  - {x: -1.0, y: 7.0, accel: 0.990055, body_dir: -49.5465, ball_dir: 1.1494}
  - {x: 0.5, y: -7.0, accel: 0.990705, body_dir: -50.4465, ball_dir: -4.3837}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -46.5621, ball_dir: -4.7324}
  - {x: 0.5, y: -2.0, accel: 0.999556, body_dir: -51.8086, ball_dir: 0.0347}
  - {x: 0.5, y: 2.0, accel: 0.99359, body_dir: -55.2691, ball_dir: -0.4373}
  - {x: 0.5, y: 4.0, accel: 0.985307, body_dir: -53.0565, ball_dir: -1.386}
  - {x: 0.5, y: 7.0, accel: 0.960785, body_dir: -53.2046, ball_dir: -2.8339}
  - {x: 2.0, y: -7.0, accel: 0.988288, body_dir: -54.3105, ball_dir: -0.4369}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -53.5738, ball_dir: 3.1669}
  - {x: 2.0, y: -2.0, accel: 0.982171, body_dir: -52.0628, ball_dir: 1.8855}
  - {x: 2.0, y: 2.0, accel: 0.99683, body_dir: -51.4503, ball_dir: 2.4865}
  - {x: 2.0, y: 4.0, accel: 0.974951, body_dir: -47.3472, ball_dir: 1.0328}
  - {x: 2.0, y: 7.0, accel: 0.982792, body_dir: -53.0032, ball_dir: 0.0419}
  - {x: 4.0, y: -7.0, accel: 0.986328, body_dir: -54.2154, ball_dir: -1.4232}
  - {x: 4.0, y: -4.0, accel: 0.997141, body_dir: -44.1785, ball_dir: 0.7201}
  - {x: 4.0, y: -2.0, accel: 0.990195, body_dir: -54.3191, ball_dir: -5.3585}
  - {x: 4.0, y: 2.0, accel: 0.997511, body_dir: -53.6909, ball_dir: 5.1704}
  - {x: 4.0, y: 4.0, accel: 0.974058, body_dir: -52.6025, ball_dir: -0.8799}
  - {x: 4.0, y: 7.0, accel: 0.980136, body_dir: -50.5117, ball_dir: -2.81}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -45.9872, ball_dir: 2.8965}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -51.0266, ball_dir: -0.9524}
  - {x: 7.0, y: -2.0, accel: 0.996637, body_dir: -47.0833, ball_dir: 4.0422}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -52.7077, ball_dir: -2.5304}
  - {x: 7.0, y: 4.0, accel: 0.976353, body_dir: -54.1083, ball_dir: 1.6657}
  - {x: 7.0, y: 7.0, accel: 0.999081, body_dir: -47.4703, ball_dir: -2.8585}
  - {x: -12.0, y: 0.0, accel: 0.999516, body_dir: -52.5958, ball_dir: -0.8963}
  - {x: -9.0, y: 0.0, accel: 0.978427, body_dir: -51.07, ball_dir: -0.6192}
  - {x: -6.0, y: 0.0, accel: 0.994793, body_dir: -46.7398, ball_dir: -2.1191}
  - {x: -4.0, y: 0.0, accel: 0.95456, body_dir: -53.6507, ball_dir: 2.1588}
  - {x: -2.5, y: 0.0, accel: 0.930727, body_dir: -53.753, ball_dir: 1.1153}
  - {x: -1.2, y: 0.0, accel: 0.879068, body_dir: -53.7563, ball_dir: 1.1686}
  - {x: 1.5, y: 0.0, accel: 0.979181, body_dir: -50.2769, ball_dir: 3.177}
  - {x: 4.0, y: 0.0, accel: 0.988824, body_dir: -49.7547, ball_dir: -3.4434}
  - {x: 7.0, y: 0.0, accel: 0.995371, body_dir: -56.78, ball_dir: -3.1283}
- obstacle: [-15.0, -28.0]
  metadata:
    cell: 10
    best_fitness: 0.7117316711545596
    seed_fitness: 0.5340352485877167
    kept: GA rank 2
    validation_score: 0.8810198908892325
    seed_validation_score: 0.7478689007326587
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.978412, body_dir: 38.9193, ball_dir: 4.6935}
  - {x: -12.0, y: -4.0, accel: 0.921603, body_dir: 39.2645, ball_dir: -3.0178}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 23.5697, ball_dir: 3.5908}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 33.983, ball_dir: 0.0411}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 44.7681, ball_dir: 8.1027}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 23.8715, ball_dir: 12.6214}
  - {x: -9.0, y: -7.0, accel: 0.979958, body_dir: 31.3619, ball_dir: 1.6653}
  - {x: -9.0, y: -4.0, accel: 0.976454, body_dir: 36.6886, ball_dir: -5.2489}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 25.1874, ball_dir: -3.2034}
  - {x: -9.0, y: 2.0, accel: 0.960308, body_dir: 40.4633, ball_dir: 0.7515}
  - {x: -9.0, y: 4.0, accel: 0.990329, body_dir: 37.0442, ball_dir: 0.2226}
  - {x: -9.0, y: 7.0, accel: 0.984768, body_dir: 36.0613, ball_dir: -3.4103}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 32.7383, ball_dir: -10.3019}
  - {x: -6.0, y: -4.0, accel: 0.984757, body_dir: 21.1965, ball_dir: -2.343}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 20.0287, ball_dir: -2.0386}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 41.3509, ball_dir: 10.1677}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 35.1059, ball_dir: 7.5573}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 29.0544, ball_dir: 6.3089}
  - {x: -4.0, y: -7.0, accel: 0.972979, body_dir: 28.4764, ball_dir: -2.3473}
  - {x: -4.0, y: -4.0, accel: 0.988979, body_dir: 26.3819, ball_dir: -21.5657}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 28.6932, ball_dir: -33.7808}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 54.1956, ball_dir: 23.0938}
  - {x: -4.0, y: 4.0, accel: 0.991901, body_dir: 27.2186, ball_dir: 21.221}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 30.2342, ball_dir: 2.6372}
  - {x: -2.5, y: -7.0, accel: 0.976376, body_dir: 34.6686, ball_dir: -11.5225}
  - {x: -2.5, y: -4.0, accel: 0.979547, body_dir: 33.8022, ball_dir: -25.6216}
  - {x: -2.5, y: -2.0, accel: 0.948598, body_dir: 11.8172, ball_dir: -39.2699}
  - {x: -2.5, y: 2.0, accel: 0.966468, body_dir: 46.9426, ball_dir: 33.5933}
  - {x: -2.5, y: 4.0, accel: 0.983142, body_dir: 18.8908, ball_dir: 27.0749}
  - {x: -2.5, y: 7.0, accel: 0.998573, body_dir: 34.6402, ball_dir: 5.302}
  - {x: -1.0, y: -7.0, accel: 0.954424, body_dir: 42.6449, ball_dir: -13.4902}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 33.0119, ball_dir: -32.592}
  - {x: -1.0, y: -2.0, accel: 0.870725, body_dir: 2.5915, ball_dir: -44.788}
  - {x: -1.0, y: 2.0, accel: 0.896669, body_dir: 45.5557, ball_dir: 27.4918}
  - {x: -1.0, y: 4.0, accel: 0.92838, body_dir: 36.1481, ball_dir: 39.1348}
  - {x: -1.0, y: 7.0, accel: 0.937667, body_dir: 26.8357, ball_dir: 9.0676}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 30.2783, ball_dir: -14.5991}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 33.4271, ball_dir: -21.1953}
  - {x: 0.5, y: -2.0, accel: 0.997974, body_dir: 19.3484, ball_dir: -40.8443}
  - {x: 0.5, y: 2.0, accel: 0.971935, body_dir: 54.8608, ball_dir: 41.1677}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 30.2636, ball_dir: 38.1357}
  - {x: 0.5, y: 7.0, accel: 0.949629, body_dir: 24.1549, ball_dir: 8.0275}
  - {x: 2.0, y: -7.0, accel: 0.993857, body_dir: 36.6884, ball_dir: -15.4776}
  - {x: 2.0, y: -4.0, accel: 0.987444, body_dir: 30.2286, ball_dir: -25.7401}
  - {x: 2.0, y: -2.0, accel: 0.972063, body_dir: 25.863, ball_dir: -38.9623}
  - {x: 2.0, y: 2.0, accel: 0.988726, body_dir: 39.7703, ball_dir: 43.4693}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 28.9991, ball_dir: 24.2641}
  - {x: 2.0, y: 7.0, accel: 0.978737, body_dir: 16.5729, ball_dir: -0.0017}
  - {x: 4.0, y: -7.0, accel: 0.974205, body_dir: 36.2178, ball_dir: -6.3004}
  - {x: 4.0, y: -4.0, accel: 0.987153, body_dir: 38.924, ball_dir: -17.7028}
  - {x: 4.0, y: -2.0, accel: 0.986942, body_dir: 26.2454, ball_dir: -30.3915}
  - {x: 4.0, y: 2.0, accel: 0.993223, body_dir: 34.8483, ball_dir: 17.2864}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 36.4428, ball_dir: 20.1138}
  - {x: 4.0, y: 7.0, accel: 0.996925, body_dir: 26.2871, ball_dir: 4.3291}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 25.726, ball_dir: 3.3038}
  - {x: 7.0, y: -4.0, accel: 0.993849, body_dir: 33.91, ball_dir: -4.7822}
  - {x: 7.0, y: -2.0, accel: 0.996711, body_dir: 23.798, ball_dir: -7.877}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 23.4063, ball_dir: 5.9562}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 27.4205, ball_dir: 8.9156}
  - {x: 7.0, y: 7.0, accel: 0.986221, body_dir: 25.1985, ball_dir: 2.5423}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 46.6087, ball_dir: 10.0009}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 54.7813, ball_dir: 8.1438}
  - {x: -6.0, y: 0.0, accel: 0.987254, body_dir: 55.8063, ball_dir: 15.5304}
  - {x: -4.0, y: 0.0, accel: 0.96399, body_dir: 70.8418, ball_dir: 34.0564}
  - {x: -2.5, y: 0.0, accel: 0.905115, body_dir: 79.0787, ball_dir: 32.6858}
  - {x: -1.2, y: 0.0, accel: 0.924064, body_dir: 73.8984, ball_dir: 51.3913}
  - {x: 1.5, y: 0.0, accel: 0.97602, body_dir: 58.2505, ball_dir: -42.3673}
  - {x: 4.0, y: 0.0, accel: 0.950302, body_dir: 41.8238, ball_dir: -10.0471}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 33.1564, ball_dir: 7.7847}
- obstacle: [-15.0, -14.0]
  metadata:
    cell: 11
    best_fitness: 0.734893951607863
    seed_fitness: 0.5820384064067727
    kept: GA rank 4
    validation_score: 0.8659110729663472
    seed_validation_score: 0.8119753936178682
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.972699, body_dir: 5.625, ball_dir: 1.169}
  - {x: -12.0, y: -4.0, accel: 0.944258, body_dir: 16.9526, ball_dir: -11.8126}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 2.2815, ball_dir: -5.2667}
  - {x: -12.0, y: 2.0, accel: 0.997681, body_dir: 9.4231, ball_dir: 12.1712}
  - {x: -12.0, y: 4.0, accel: 0.984118, body_dir: 6.2371, ball_dir: 2.5128}
  - {x: -12.0, y: 7.0, accel: 0.944776, body_dir: 18.3935, ball_dir: 0.1573}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 1.4816, ball_dir: -0.2922}
  - {x: -9.0, y: -4.0, accel: 0.978144, body_dir: 3.5976, ball_dir: 4.5399}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 3.6373, ball_dir: -8.8234}
  - {x: -9.0, y: 2.0, accel: 0.96776, body_dir: 17.4961, ball_dir: -5.4374}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 12.8951, ball_dir: 8.4331}
  - {x: -9.0, y: 7.0, accel: 0.98002, body_dir: 6.172, ball_dir: 6.0973}
  - {x: -6.0, y: -7.0, accel: 0.950072, body_dir: 5.7531, ball_dir: -5.9783}
  - {x: -6.0, y: -4.0, accel: 0.968379, body_dir: 6.6607, ball_dir: -6.1983}
  - {x: -6.0, y: -2.0, accel: 0.993251, body_dir: -0.7542, ball_dir: -15.1386}
  - {x: -6.0, y: 2.0, accel: 0.98687, body_dir: 22.4627, ball_dir: 20.439}
  - {x: -6.0, y: 4.0, accel: 0.971408, body_dir: 11.7764, ball_dir: 18.7485}
  - {x: -6.0, y: 7.0, accel: 0.998979, body_dir: 8.7842, ball_dir: -6.707}
  - {x: -4.0, y: -7.0, accel: 0.942259, body_dir: -0.0517, ball_dir: -11.8936}
  - {x: -4.0, y: -4.0, accel: 0.987363, body_dir: 17.3489, ball_dir: -31.9976}
  - {x: -4.0, y: -2.0, accel: 0.965722, body_dir: -4.0467, ball_dir: -25.1607}
  - {x: -4.0, y: 2.0, accel: 0.989217, body_dir: 27.0739, ball_dir: 32.0975}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 10.8018, ball_dir: 10.8892}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 12.5914, ball_dir: 7.0245}
  - {x: -2.5, y: -7.0, accel: 0.966725, body_dir: -3.0756, ball_dir: 0.6614}
  - {x: -2.5, y: -4.0, accel: 0.998065, body_dir: 0.9126, ball_dir: -23.7813}
  - {x: -2.5, y: -2.0, accel: 0.945125, body_dir: -20.8857, ball_dir: -37.9293}
  - {x: -2.5, y: 2.0, accel: 0.975307, body_dir: 24.7863, ball_dir: 24.2506}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 8.9419, ball_dir: 26.8446}
  - {x: -2.5, y: 7.0, accel: 0.999702, body_dir: 12.2439, ball_dir: 10.1511}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 16.6953, ball_dir: -22.9227}
  - {x: -1.0, y: -4.0, accel: 0.969505, body_dir: 7.5298, ball_dir: -27.3763}
  - {x: -1.0, y: -2.0, accel: 0.902727, body_dir: -19.9211, ball_dir: -51.0739}
  - {x: -1.0, y: 2.0, accel: 0.940187, body_dir: 24.7865, ball_dir: 42.9098}
  - {x: -1.0, y: 4.0, accel: 0.984779, body_dir: 12.0289, ball_dir: 34.9633}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 6.0999, ball_dir: 7.368}
  - {x: 0.5, y: -7.0, accel: 0.970324, body_dir: 12.9052, ball_dir: -12.8823}
  - {x: 0.5, y: -4.0, accel: 0.987081, body_dir: 11.7617, ball_dir: -32.1302}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: -9.2606, ball_dir: -52.4402}
  - {x: 0.5, y: 2.0, accel: 0.989912, body_dir: 21.718, ball_dir: 44.7422}
  - {x: 0.5, y: 4.0, accel: 0.968373, body_dir: 17.6732, ball_dir: 31.2089}
  - {x: 0.5, y: 7.0, accel: 0.973797, body_dir: 15.7399, ball_dir: 11.2816}
  - {x: 2.0, y: -7.0, accel: 0.99884, body_dir: 11.2239, ball_dir: -5.2254}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 2.1658, ball_dir: -24.7002}
  - {x: 2.0, y: -2.0, accel: 0.994002, body_dir: -8.7338, ball_dir: -39.3306}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 12.878, ball_dir: 45.3518}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 11.1904, ball_dir: 22.1698}
  - {x: 2.0, y: 7.0, accel: 0.956565, body_dir: 0.0301, ball_dir: 3.5449}
  - {x: 4.0, y: -7.0, accel: 0.968595, body_dir: -2.2774, ball_dir: -6.5065}
  - {x: 4.0, y: -4.0, accel: 0.953022, body_dir: 16.3717, ball_dir: -29.2975}
  - {x: 4.0, y: -2.0, accel: 0.942516, body_dir: -0.1167, ball_dir: -16.0164}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 16.4626, ball_dir: 25.6645}
  - {x: 4.0, y: 4.0, accel: 0.996819, body_dir: 19.7462, ball_dir: 22.1762}
  - {x: 4.0, y: 7.0, accel: 0.995615, body_dir: 8.2757, ball_dir: 6.1104}
  - {x: 7.0, y: -7.0, accel: 0.987204, body_dir: 9.8062, ball_dir: -4.1036}
  - {x: 7.0, y: -4.0, accel: 0.965128, body_dir: 1.7154, ball_dir: -6.5225}
  - {x: 7.0, y: -2.0, accel: 0.984345, body_dir: 16.3937, ball_dir: -0.6443}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 8.0989, ball_dir: 3.438}
  - {x: 7.0, y: 4.0, accel: 0.966628, body_dir: 17.3673, ball_dir: 22.0217}
  - {x: 7.0, y: 7.0, accel: 0.98039, body_dir: 11.8913, ball_dir: 4.0275}
  - {x: -12.0, y: 0.0, accel: 0.950927, body_dir: 23.0724, ball_dir: 8.3822}
  - {x: -9.0, y: 0.0, accel: 0.976847, body_dir: 29.1272, ball_dir: -0.5742}
  - {x: -6.0, y: 0.0, accel: 0.978144, body_dir: 31.1447, ball_dir: 14.19}
  - {x: -4.0, y: 0.0, accel: 0.912037, body_dir: 55.3617, ball_dir: 26.1387}
  - {x: -2.5, y: 0.0, accel: 0.995015, body_dir: 52.8451, ball_dir: 49.8168}
  - {x: -1.2, y: 0.0, accel: 0.885755, body_dir: 42.1487, ball_dir: 57.0969}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 38.7932, ball_dir: -44.7187}
  - {x: 4.0, y: 0.0, accel: 0.982961, body_dir: 27.4198, ball_dir: -3.5778}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 9.5197, ball_dir: 5.7725}
- obstacle: [-15.0, 0.0]
  metadata:
    cell: 12
    best_fitness: 0.7195823423941479
    seed_fitness: 0.6404721590210322
    kept: GA rank 4
    validation_score: 0.9128821190614808
    seed_validation_score: 0.7891475599578268
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.929087, body_dir: 6.1117, ball_dir: 4.1723}
  - {x: -12.0, y: -4.0, accel: 0.968242, body_dir: 11.6068, ball_dir: -0.1475}
  - {x: -12.0, y: -2.0, accel: 0.996681, body_dir: 13.1205, ball_dir: -4.5244}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 14.5728, ball_dir: -2.6809}
  - {x: -12.0, y: 4.0, accel: 0.986471, body_dir: 10.2065, ball_dir: 2.8683}
  - {x: -12.0, y: 7.0, accel: 0.978101, body_dir: 19.9162, ball_dir: 0.9732}
  - {x: -9.0, y: -7.0, accel: 0.975958, body_dir: 19.9397, ball_dir: -0.5665}
  - {x: -9.0, y: -4.0, accel: 0.987005, body_dir: 15.1042, ball_dir: 1.3111}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 5.8635, ball_dir: -10.9523}
  - {x: -9.0, y: 2.0, accel: 0.991496, body_dir: 20.0157, ball_dir: 2.2979}
  - {x: -9.0, y: 4.0, accel: 0.955677, body_dir: 14.7695, ball_dir: -0.0634}
  - {x: -9.0, y: 7.0, accel: 0.962705, body_dir: 15.5014, ball_dir: 6.2066}
  - {x: -6.0, y: -7.0, accel: 0.946412, body_dir: 9.5662, ball_dir: 1.9495}
  - {x: -6.0, y: -4.0, accel: 0.985371, body_dir: 10.637, ball_dir: -4.0449}
  - {x: -6.0, y: -2.0, accel: 0.973547, body_dir: 7.3687, ball_dir: -13.7893}
  - {x: -6.0, y: 2.0, accel: 0.991316, body_dir: 21.7279, ball_dir: 15.3771}
  - {x: -6.0, y: 4.0, accel: 0.974616, body_dir: 4.8229, ball_dir: 12.6534}
  - {x: -6.0, y: 7.0, accel: 0.98583, body_dir: 11.9039, ball_dir: -3.0792}
  - {x: -4.0, y: -7.0, accel: 0.993665, body_dir: 9.6877, ball_dir: -10.4403}
  - {x: -4.0, y: -4.0, accel: 0.964761, body_dir: 7.3733, ball_dir: -12.1884}
  - {x: -4.0, y: -2.0, accel: 0.971759, body_dir: 7.2158, ball_dir: -23.8132}
  - {x: -4.0, y: 2.0, accel: 0.955169, body_dir: 18.7023, ball_dir: 27.2789}
  - {x: -4.0, y: 4.0, accel: 0.977698, body_dir: 9.1631, ball_dir: 12.8063}
  - {x: -4.0, y: 7.0, accel: 0.993816, body_dir: 10.4292, ball_dir: 10.3925}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 11.4587, ball_dir: -15.1726}
  - {x: -2.5, y: -4.0, accel: 0.961252, body_dir: 13.7709, ball_dir: -23.0814}
  - {x: -2.5, y: -2.0, accel: 0.941311, body_dir: -3.5428, ball_dir: -29.5739}
  - {x: -2.5, y: 2.0, accel: 0.958312, body_dir: 30.4984, ball_dir: 31.966}
  - {x: -2.5, y: 4.0, accel: 0.972811, body_dir: 11.7151, ball_dir: 35.1721}
  - {x: -2.5, y: 7.0, accel: 0.983168, body_dir: 10.2628, ball_dir: 19.9933}
  - {x: -1.0, y: -7.0, accel: 0.965214, body_dir: 13.8537, ball_dir: 3.4634}
  - {x: -1.0, y: -4.0, accel: 0.930871, body_dir: 13.3123, ball_dir: -28.6298}
  - {x: -1.0, y: -2.0, accel: 0.868969, body_dir: -3.8005, ball_dir: -41.7965}
  - {x: -1.0, y: 2.0, accel: 0.881441, body_dir: 26.2192, ball_dir: 36.9054}
  - {x: -1.0, y: 4.0, accel: 0.953175, body_dir: 13.6168, ball_dir: 24.5011}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 8.2157, ball_dir: 12.981}
  - {x: 0.5, y: -7.0, accel: 0.977006, body_dir: 15.967, ball_dir: -11.5542}
  - {x: 0.5, y: -4.0, accel: 0.98762, body_dir: 13.445, ball_dir: -17.6996}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 3.76, ball_dir: -35.215}
  - {x: 0.5, y: 2.0, accel: 0.994379, body_dir: 31.8391, ball_dir: 46.3595}
  - {x: 0.5, y: 4.0, accel: 0.993848, body_dir: 12.6319, ball_dir: 29.6341}
  - {x: 0.5, y: 7.0, accel: 0.996499, body_dir: 12.6103, ball_dir: 9.4754}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 5.7491, ball_dir: -4.6956}
  - {x: 2.0, y: -4.0, accel: 0.984307, body_dir: 13.1037, ball_dir: -27.6633}
  - {x: 2.0, y: -2.0, accel: 0.984447, body_dir: 9.3902, ball_dir: -34.4386}
  - {x: 2.0, y: 2.0, accel: 0.976127, body_dir: 18.7418, ball_dir: 33.8873}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 17.1879, ball_dir: 13.5578}
  - {x: 2.0, y: 7.0, accel: 0.961867, body_dir: 10.9543, ball_dir: 4.0088}
  - {x: 4.0, y: -7.0, accel: 0.98551, body_dir: 12.605, ball_dir: -13.4779}
  - {x: 4.0, y: -4.0, accel: 0.980741, body_dir: 12.4255, ball_dir: -10.4071}
  - {x: 4.0, y: -2.0, accel: 0.989399, body_dir: 14.3949, ball_dir: -14.3309}
  - {x: 4.0, y: 2.0, accel: 0.999517, body_dir: 15.9386, ball_dir: 14.3824}
  - {x: 4.0, y: 4.0, accel: 0.973361, body_dir: 4.8725, ball_dir: 17.1957}
  - {x: 4.0, y: 7.0, accel: 0.98938, body_dir: 6.8694, ball_dir: 1.3159}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 7.6014, ball_dir: -9.1625}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 22.334, ball_dir: -4.2848}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 14.743, ball_dir: -7.2871}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 10.1712, ball_dir: 8.6477}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 17.4019, ball_dir: 11.8976}
  - {x: 7.0, y: 7.0, accel: 0.971141, body_dir: 15.5278, ball_dir: 1.9353}
  - {x: -12.0, y: 0.0, accel: 0.975689, body_dir: 25.9077, ball_dir: -0.9552}
  - {x: -9.0, y: 0.0, accel: 0.991191, body_dir: 34.8232, ball_dir: -1.8172}
  - {x: -6.0, y: 0.0, accel: 0.963046, body_dir: 34.2571, ball_dir: 9.8492}
  - {x: -4.0, y: 0.0, accel: 0.970406, body_dir: 42.2212, ball_dir: 30.7579}
  - {x: -2.5, y: 0.0, accel: 0.901965, body_dir: 54.3309, ball_dir: 34.0476}
  - {x: -1.2, y: 0.0, accel: 0.822867, body_dir: 48.8577, ball_dir: 40.7383}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 40.2025, ball_dir: -36.1327}
  - {x: 4.0, y: 0.0, accel: 0.991474, body_dir: 16.275, ball_dir: -14.6396}
  - {x: 7.0, y: 0.0, accel: 0.954414, body_dir: 18.8103, ball_dir: 2.0373}
- obstacle: [-15.0, 14.0]
  metadata:
    cell: 13
    best_fitness: 0.6949570346850378
    seed_fitness: 0.5098029047557966
    kept: GA rank 5
    validation_score: 0.889790524021889
    seed_validation_score: 0.6829546940154415
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.986825, body_dir: -32.1654, ball_dir: 1.834}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -29.4449, ball_dir: -2.9407}
  - {x: -12.0, y: -2.0, accel: 0.982694, body_dir: -30.1884, ball_dir: -1.6963}
  - {x: -12.0, y: 2.0, accel: 0.970552, body_dir: -30.6922, ball_dir: -6.1514}
  - {x: -12.0, y: 4.0, accel: 0.997418, body_dir: -30.1803, ball_dir: -2.8667}
  - {x: -12.0, y: 7.0, accel: 0.970238, body_dir: -32.3177, ball_dir: 0.7347}
  - {x: -9.0, y: -7.0, accel: 0.977746, body_dir: -33.1573, ball_dir: -1.268}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -28.3884, ball_dir: 4.6666}
  - {x: -9.0, y: -2.0, accel: 0.991047, body_dir: -26.7947, ball_dir: -1.3555}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -24.5019, ball_dir: 4.4334}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: -27.897, ball_dir: 2.9048}
  - {x: -9.0, y: 7.0, accel: 0.997728, body_dir: -28.8076, ball_dir: -2.8219}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -29.0644, ball_dir: 0.3367}
  - {x: -6.0, y: -4.0, accel: 0.975786, body_dir: -33.5938, ball_dir: 0.2248}
  - {x: -6.0, y: -2.0, accel: 0.984856, body_dir: -29.2877, ball_dir: -2.739}
  - {x: -6.0, y: 2.0, accel: 0.987166, body_dir: -27.8813, ball_dir: 0.4437}
  - {x: -6.0, y: 4.0, accel: 0.969595, body_dir: -33.3029, ball_dir: 6.8418}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: -23.8447, ball_dir: 2.7312}
  - {x: -4.0, y: -7.0, accel: 0.993555, body_dir: -26.1033, ball_dir: 3.8882}
  - {x: -4.0, y: -4.0, accel: 0.984771, body_dir: -29.3079, ball_dir: -3.5306}
  - {x: -4.0, y: -2.0, accel: 0.97641, body_dir: -30.994, ball_dir: 2.5463}
  - {x: -4.0, y: 2.0, accel: 0.957827, body_dir: -32.8649, ball_dir: 5.2223}
  - {x: -4.0, y: 4.0, accel: 0.986615, body_dir: -32.6344, ball_dir: -2.6616}
  - {x: -4.0, y: 7.0, accel: 0.994555, body_dir: -30.1042, ball_dir: 1.5267}
  - {x: -2.5, y: -7.0, accel: 0.971859, body_dir: -28.1673, ball_dir: -0.7369}
  - {x: -2.5, y: -4.0, accel: 0.968744, body_dir: -28.8504, ball_dir: 2.3514}
  - {x: -2.5, y: -2.0, accel: 0.980045, body_dir: -34.7514, ball_dir: 3.7056}
  - {x: -2.5, y: 2.0, accel: 0.959367, body_dir: -28.1154, ball_dir: -2.451}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: -33.0476, ball_dir: 4.455}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -31.1548, ball_dir: -0.3991}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -33.7705, ball_dir: -1.8392}
  - {x: -1.0, y: -4.0, accel: 0.977677, body_dir: -35.3626, ball_dir: -5.8442}
  - {x: -1.0, y: -2.0, accel: 0.944455, body_dir: -29.7714, ball_dir: 2.6334}
  - {x: -1.0, y: 2.0, accel: 0.897773, body_dir: -23.8254, ball_dir: -0.8704}
  - {x: -1.0, y: 4.0, accel: 0.977, body_dir: -28.0977, ball_dir: 0.9227}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -31.0896, ball_dir: -3.0826}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -35.2121, ball_dir: -6.3988}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -27.9125, ball_dir: -0.1748}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: -30.9717, ball_dir: 2.3128}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: -26.8094, ball_dir: 4.345}
  - {x: 0.5, y: 4.0, accel: 0.972741, body_dir: -31.4353, ball_dir: -0.3923}
  - {x: 0.5, y: 7.0, accel: 0.98927, body_dir: -28.1742, ball_dir: -2.4935}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -28.7863, ball_dir: 2.5867}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -29.1861, ball_dir: 3.6903}
  - {x: 2.0, y: -2.0, accel: 0.967096, body_dir: -32.9979, ball_dir: 2.5466}
  - {x: 2.0, y: 2.0, accel: 0.994782, body_dir: -29.72, ball_dir: -4.3448}
  - {x: 2.0, y: 4.0, accel: 0.983972, body_dir: -27.9534, ball_dir: -2.4436}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: -30.8897, ball_dir: 1.2868}
  - {x: 4.0, y: -7.0, accel: 0.962264, body_dir: -25.9267, ball_dir: -3.5099}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: -25.2214, ball_dir: 1.1147}
  - {x: 4.0, y: -2.0, accel: 0.993319, body_dir: -27.979, ball_dir: 1.4352}
  - {x: 4.0, y: 2.0, accel: 0.98662, body_dir: -27.5646, ball_dir: -5.0446}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -30.3875, ball_dir: 0.81}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -31.3348, ball_dir: -0.552}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -30.1239, ball_dir: 2.2323}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -28.6723, ball_dir: 3.6504}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -26.9127, ball_dir: -3.678}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -34.513, ball_dir: -3.0817}
  - {x: 7.0, y: 4.0, accel: 0.990399, body_dir: -28.4259, ball_dir: 6.9689}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: -35.3991, ball_dir: -2.8912}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -25.916, ball_dir: -1.8711}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -26.5394, ball_dir: -4.3114}
  - {x: -6.0, y: 0.0, accel: 0.980829, body_dir: -26.2588, ball_dir: 4.7813}
  - {x: -4.0, y: 0.0, accel: 0.977537, body_dir: -26.2412, ball_dir: -0.676}
  - {x: -2.5, y: 0.0, accel: 0.908093, body_dir: -30.3706, ball_dir: 1.1036}
  - {x: -1.2, y: 0.0, accel: 0.842606, body_dir: -31.2236, ball_dir: -0.3846}
  - {x: 1.5, y: 0.0, accel: 0.99857, body_dir: -34.0315, ball_dir: 3.1236}
  - {x: 4.0, y: 0.0, accel: 0.995445, body_dir: -34.0026, ball_dir: 1.6459}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -28.1213, ball_dir: -2.0637}
- obstacle: [-15.0, 28.0]
  metadata:
    cell: 14
    best_fitness: 0.699521153903476
    seed_fitness: 0.42326374228418623
    kept: GA rank 1
    validation_score: 0.9362906325629023
    seed_validation_score: 0.5013338660530955
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.995679, body_dir: -51.1355, ball_dir: 0.0799}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -56.6782, ball_dir: -2.5438}
  - {x: -12.0, y: -2.0, accel: 0.996377, body_dir: -51.4932, ball_dir: 0.7993}
  - {x: -12.0, y: 2.0, accel: 0.99171, body_dir: -59.3193, ball_dir: 7.2308}
  - {x: -12.0, y: 4.0, accel: 0.979457, body_dir: -43.034, ball_dir: 2.2366}
  - {x: -12.0, y: 7.0, accel: 0.996357, body_dir: -57.0559, ball_dir: 0.4422}
  - {x: -9.0, y: -7.0, accel: 0.984589, body_dir: -51.2418, ball_dir: 3.0405}
  - {x: -9.0, y: -4.0, accel: 0.961927, body_dir: -51.7701, ball_dir: 8.605}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -51.7463, ball_dir: -3.6486}
  - {x: -9.0, y: 2.0, accel: 0.981425, body_dir: -53.6658, ball_dir: 1.1313}
  - {x: -9.0, y: 4.0, accel: 0.990858, body_dir: -47.649, ball_dir: 2.5249}
  - {x: -9.0, y: 7.0, accel: 0.985743, body_dir: -51.8187, ball_dir: 0.068}
  - {x: -6.0, y: -7.0, accel: 0.991603, body_dir: -54.7569, ball_dir: -3.1885}
  - {x: -6.0, y: -4.0, accel: 0.992282, body_dir: -59.2862, ball_dir: -4.8951}
  - {x: -6.0, y: -2.0, accel: 0.960692, body_dir: -61.1538, ball_dir: -14.0133}
  - {x: -6.0, y: 2.0, accel: 0.994283, body_dir: -54.4823, ball_dir: 1.6163}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -55.0213, ball_dir: 6.7642}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: -50.78, ball_dir: 0.5307}
  - {x: -4.0, y: -7.0, accel: 0.983761, body_dir: -56.9873, ball_dir: -0.6619}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -56.4557, ball_dir: -5.1074}
  - {x: -4.0, y: -2.0, accel: 0.985546, body_dir: -56.4578, ball_dir: -20.721}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: -51.6231, ball_dir: 13.77}
  - {x: -4.0, y: 4.0, accel: 0.966836, body_dir: -59.632, ball_dir: 9.165}
  - {x: -4.0, y: 7.0, accel: 0.970593, body_dir: -52.6538, ball_dir: 7.0805}
  - {x: -2.5, y: -7.0, accel: 0.953651, body_dir: -48.4498, ball_dir: -0.6336}
  - {x: -2.5, y: -4.0, accel: 0.981603, body_dir: -61.6486, ball_dir: -16.0724}
  - {x: -2.5, y: -2.0, accel: 0.942299, body_dir: -60.4754, ball_dir: -19.1472}
  - {x: -2.5, y: 2.0, accel: 0.978338, body_dir: -45.5841, ball_dir: 26.5604}
  - {x: -2.5, y: 4.0, accel: 0.977219, body_dir: -48.3114, ball_dir: 9.3275}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -46.9682, ball_dir: 2.8808}
  - {x: -1.0, y: -7.0, accel: 0.943175, body_dir: -53.6733, ball_dir: -6.4833}
  - {x: -1.0, y: -4.0, accel: 0.976367, body_dir: -52.4837, ball_dir: -16.4862}
  - {x: -1.0, y: -2.0, accel: 0.906401, body_dir: -61.565, ball_dir: -18.2696}
  - {x: -1.0, y: 2.0, accel: 0.903311, body_dir: -39.1802, ball_dir: 27.4453}
  - {x: -1.0, y: 4.0, accel: 0.963661, body_dir: -50.1118, ball_dir: 15.0615}
  - {x: -1.0, y: 7.0, accel: 0.974318, body_dir: -56.8624, ball_dir: 5.4449}
  - {x: 0.5, y: -7.0, accel: 0.999173, body_dir: -52.2665, ball_dir: -9.8123}
  - {x: 0.5, y: -4.0, accel: 0.979906, body_dir: -53.9485, ball_dir: -21.9973}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: -58.2254, ball_dir: -22.4285}
  - {x: 0.5, y: 2.0, accel: 0.995761, body_dir: -51.4296, ball_dir: 19.5793}
  - {x: 0.5, y: 4.0, accel: 0.985031, body_dir: -53.2299, ball_dir: 21.2385}
  - {x: 0.5, y: 7.0, accel: 0.996603, body_dir: -45.1347, ball_dir: 1.2507}
  - {x: 2.0, y: -7.0, accel: 0.964781, body_dir: -49.1361, ball_dir: -2.5038}
  - {x: 2.0, y: -4.0, accel: 0.951528, body_dir: -53.2105, ball_dir: -15.8561}
  - {x: 2.0, y: -2.0, accel: 0.987394, body_dir: -59.5585, ball_dir: -23.9124}
  - {x: 2.0, y: 2.0, accel: 0.980752, body_dir: -47.6232, ball_dir: 21.0647}
  - {x: 2.0, y: 4.0, accel: 0.998336, body_dir: -55.6446, ball_dir: 20.2292}
  - {x: 2.0, y: 7.0, accel: 0.995912, body_dir: -61.3118, ball_dir: 10.4383}
  - {x: 4.0, y: -7.0, accel: 0.974768, body_dir: -56.6495, ball_dir: -1.5868}
  - {x: 4.0, y: -4.0, accel: 0.972405, body_dir: -57.4182, ball_dir: -7.4719}
  - {x: 4.0, y: -2.0, accel: 0.990465, body_dir: -61.5647, ball_dir: -10.4038}
  - {x: 4.0, y: 2.0, accel: 0.991215, body_dir: -52.5448, ball_dir: 12.4669}
  - {x: 4.0, y: 4.0, accel: 0.979879, body_dir: -60.0454, ball_dir: 14.1949}
  - {x: 4.0, y: 7.0, accel: 0.997389, body_dir: -58.1017, ball_dir: 5.145}
  - {x: 7.0, y: -7.0, accel: 0.961707, body_dir: -52.8808, ball_dir: 7.5152}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -57.3543, ball_dir: -12.4212}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -49.3468, ball_dir: -1.7285}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -51.4763, ball_dir: 7.5516}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -51.7081, ball_dir: 0.8036}
  - {x: 7.0, y: 7.0, accel: 0.988571, body_dir: -49.4652, ball_dir: 7.9973}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -45.9351, ball_dir: 6.1611}
  - {x: -9.0, y: 0.0, accel: 0.953351, body_dir: -46.7446, ball_dir: 5.3062}
  - {x: -6.0, y: 0.0, accel: 0.970351, body_dir: -39.1858, ball_dir: 8.9272}
  - {x: -4.0, y: 0.0, accel: 0.971889, body_dir: -37.8753, ball_dir: 15.5895}
  - {x: -2.5, y: 0.0, accel: 0.948657, body_dir: -25.1855, ball_dir: 16.1634}
  - {x: -1.2, y: 0.0, accel: 0.89556, body_dir: -25.0493, ball_dir: 17.7294}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: -37.0272, ball_dir: -30.4124}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -47.6305, ball_dir: -5.5278}
  - {x: 7.0, y: 0.0, accel: 0.995587, body_dir: -50.8747, ball_dir: -1.3255}
- obstacle: [0.0, -28.0]
  metadata:
    cell: 15
    best_fitness: 0.7134031417573137
    seed_fitness: 0.5940764260800249
    kept: GA rank 4
    validation_score: 0.8617085660146467
    seed_validation_score: 0.7673527424400829
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 11.4883, ball_dir: 0.8246}
  - {x: -12.0, y: -4.0, accel: 0.983324, body_dir: 4.8626, ball_dir: -4.2531}
  - {x: -12.0, y: -2.0, accel: 0.994147, body_dir: 4.5087, ball_dir: 7.2706}
  - {x: -12.0, y: 2.0, accel: 0.917147, body_dir: 5.7837, ball_dir: -4.6033}
  - {x: -12.0, y: 4.0, accel: 0.98347, body_dir: 4.8077, ball_dir: 0.3999}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -3.3127, ball_dir: -6.8188}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 6.0937, ball_dir: -6.6506}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 14.1703, ball_dir: 5.4505}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 8.167, ball_dir: -3.1959}
  - {x: -9.0, y: 2.0, accel: 0.986696, body_dir: 23.6068, ball_dir: 6.6536}
  - {x: -9.0, y: 4.0, accel: 0.940659, body_dir: 13.3052, ball_dir: -2.9437}
  - {x: -9.0, y: 7.0, accel: 0.996902, body_dir: 10.4837, ball_dir: -6.0672}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -1.2442, ball_dir: 5.3826}
  - {x: -6.0, y: -4.0, accel: 0.966628, body_dir: 2.2955, ball_dir: -0.3956}
  - {x: -6.0, y: -2.0, accel: 0.960448, body_dir: 1.7517, ball_dir: -11.7495}
  - {x: -6.0, y: 2.0, accel: 0.957256, body_dir: 13.7085, ball_dir: 12.7285}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 8.321, ball_dir: 15.561}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 19.1107, ball_dir: -7.1414}
  - {x: -4.0, y: -7.0, accel: 0.954301, body_dir: 8.2737, ball_dir: -8.8095}
  - {x: -4.0, y: -4.0, accel: 0.981345, body_dir: -0.841, ball_dir: -21.9988}
  - {x: -4.0, y: -2.0, accel: 0.972928, body_dir: -14.4234, ball_dir: -16.7133}
  - {x: -4.0, y: 2.0, accel: 0.914178, body_dir: 15.9172, ball_dir: 19.2846}
  - {x: -4.0, y: 4.0, accel: 0.996111, body_dir: 18.6655, ball_dir: -4.0465}
  - {x: -4.0, y: 7.0, accel: 0.989835, body_dir: 14.519, ball_dir: 1.8101}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -2.8595, ball_dir: -0.6918}
  - {x: -2.5, y: -4.0, accel: 0.999611, body_dir: 7.1985, ball_dir: -13.1644}
  - {x: -2.5, y: -2.0, accel: 0.86713, body_dir: 1.5608, ball_dir: -22.0881}
  - {x: -2.5, y: 2.0, accel: 0.928247, body_dir: 16.235, ball_dir: 30.8478}
  - {x: -2.5, y: 4.0, accel: 0.976345, body_dir: 9.7667, ball_dir: 30.3831}
  - {x: -2.5, y: 7.0, accel: 0.958156, body_dir: 0.1876, ball_dir: 0.0981}
  - {x: -1.0, y: -7.0, accel: 0.967429, body_dir: -6.5514, ball_dir: -11.2906}
  - {x: -1.0, y: -4.0, accel: 0.955764, body_dir: 4.7918, ball_dir: -18.4892}
  - {x: -1.0, y: -2.0, accel: 0.839507, body_dir: 9.6954, ball_dir: -26.5875}
  - {x: -1.0, y: 2.0, accel: 0.973096, body_dir: 20.8919, ball_dir: 23.5141}
  - {x: -1.0, y: 4.0, accel: 0.96696, body_dir: 16.9272, ball_dir: 22.3467}
  - {x: -1.0, y: 7.0, accel: 0.997408, body_dir: 12.9424, ball_dir: 20.3956}
  - {x: 0.5, y: -7.0, accel: 0.973846, body_dir: -1.0782, ball_dir: -12.2603}
  - {x: 0.5, y: -4.0, accel: 0.967332, body_dir: 9.9049, ball_dir: -24.8528}
  - {x: 0.5, y: -2.0, accel: 0.912011, body_dir: 1.6212, ball_dir: -23.503}
  - {x: 0.5, y: 2.0, accel: 0.969839, body_dir: 16.7925, ball_dir: 31.6008}
  - {x: 0.5, y: 4.0, accel: 0.961673, body_dir: 2.2499, ball_dir: 24.0485}
  - {x: 0.5, y: 7.0, accel: 0.986143, body_dir: 2.543, ball_dir: 11.9688}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 8.9305, ball_dir: -20.6897}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -4.7483, ball_dir: -13.7739}
  - {x: 2.0, y: -2.0, accel: 0.987868, body_dir: 6.9259, ball_dir: -18.6041}
  - {x: 2.0, y: 2.0, accel: 0.988697, body_dir: 12.5455, ball_dir: 20.4158}
  - {x: 2.0, y: 4.0, accel: 0.934902, body_dir: 16.8561, ball_dir: 15.6504}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 17.8454, ball_dir: 1.7007}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 1.4358, ball_dir: -0.3474}
  - {x: 4.0, y: -4.0, accel: 0.958457, body_dir: 7.6733, ball_dir: -19.534}
  - {x: 4.0, y: -2.0, accel: 0.981199, body_dir: 11.0156, ball_dir: -5.7279}
  - {x: 4.0, y: 2.0, accel: 0.985321, body_dir: 15.3525, ball_dir: 2.2475}
  - {x: 4.0, y: 4.0, accel: 0.978973, body_dir: 23.5171, ball_dir: 3.146}
  - {x: 4.0, y: 7.0, accel: 0.922858, body_dir: 13.1162, ball_dir: 9.7458}
  - {x: 7.0, y: -7.0, accel: 0.976933, body_dir: 8.1252, ball_dir: -4.7639}
  - {x: 7.0, y: -4.0, accel: 0.998851, body_dir: 8.4548, ball_dir: -7.0666}
  - {x: 7.0, y: -2.0, accel: 0.97703, body_dir: 6.2841, ball_dir: -17.4046}
  - {x: 7.0, y: 2.0, accel: 0.967557, body_dir: 13.4789, ball_dir: -3.8193}
  - {x: 7.0, y: 4.0, accel: 0.97949, body_dir: -1.8527, ball_dir: 15.3258}
  - {x: 7.0, y: 7.0, accel: 0.98114, body_dir: 11.0467, ball_dir: -6.0756}
  - {x: -12.0, y: 0.0, accel: 0.960138, body_dir: 20.1913, ball_dir: -7.0267}
  - {x: -9.0, y: 0.0, accel: 0.957911, body_dir: 27.7246, ball_dir: -0.1438}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 31.5809, ball_dir: 3.3724}
  - {x: -4.0, y: 0.0, accel: 0.929106, body_dir: 35.6639, ball_dir: 19.6362}
  - {x: -2.5, y: 0.0, accel: 0.873291, body_dir: 46.0751, ball_dir: 26.6526}
  - {x: -1.2, y: 0.0, accel: 0.840842, body_dir: 37.3736, ball_dir: 36.714}
  - {x: 1.5, y: 0.0, accel: 0.988167, body_dir: 44.6687, ball_dir: -27.5688}
  - {x: 4.0, y: 0.0, accel: 0.993472, body_dir: 9.6617, ball_dir: -9.6942}
  - {x: 7.0, y: 0.0, accel: 0.966669, body_dir: 14.58, ball_dir: 7.8951}
- obstacle: [0.0, -14.0]
  metadata:
    cell: 16
    best_fitness: 0.7185602253870935
    seed_fitness: 0.5929779166152441
    kept: GA rank 3
    validation_score: 0.8893467432612145
    seed_validation_score: 0.8046964628443537
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 32.8549, ball_dir: -1.724}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 25.6973, ball_dir: -2.6973}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 21.3267, ball_dir: -2.4115}
  - {x: -12.0, y: 2.0, accel: 0.98693, body_dir: 27.3812, ball_dir: -4.5642}
  - {x: -12.0, y: 4.0, accel: 0.999921, body_dir: 27.3078, ball_dir: 2.5039}
  - {x: -12.0, y: 7.0, accel: 0.994149, body_dir: 31.0649, ball_dir: -0.9155}
  - {x: -9.0, y: -7.0, accel: 0.983804, body_dir: 21.0146, ball_dir: 6.5754}
  - {x: -9.0, y: -4.0, accel: 0.992381, body_dir: 27.5177, ball_dir: 0.4179}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 26.2705, ball_dir: 0.2281}
  - {x: -9.0, y: 2.0, accel: 0.996277, body_dir: 28.2088, ball_dir: -2.8291}
  - {x: -9.0, y: 4.0, accel: 0.961396, body_dir: 27.8611, ball_dir: 0.1028}
  - {x: -9.0, y: 7.0, accel: 0.984868, body_dir: 24.0563, ball_dir: -4.4746}
  - {x: -6.0, y: -7.0, accel: 0.997466, body_dir: 12.4114, ball_dir: -0.6995}
  - {x: -6.0, y: -4.0, accel: 0.969777, body_dir: 24.714, ball_dir: -13.7349}
  - {x: -6.0, y: -2.0, accel: 0.991259, body_dir: 20.7537, ball_dir: -15.5445}
  - {x: -6.0, y: 2.0, accel: 0.984922, body_dir: 36.3502, ball_dir: 10.9049}
  - {x: -6.0, y: 4.0, accel: 0.976341, body_dir: 18.0709, ball_dir: 7.1352}
  - {x: -6.0, y: 7.0, accel: 0.986068, body_dir: 18.1201, ball_dir: 1.6001}
  - {x: -4.0, y: -7.0, accel: 0.997309, body_dir: 26.6206, ball_dir: -5.0051}
  - {x: -4.0, y: -4.0, accel: 0.991006, body_dir: 24.7311, ball_dir: -14.7746}
  - {x: -4.0, y: -2.0, accel: 0.939307, body_dir: 17.6141, ball_dir: -34.1225}
  - {x: -4.0, y: 2.0, accel: 0.975502, body_dir: 43.7277, ball_dir: 27.32}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 26.5301, ball_dir: 22.0991}
  - {x: -4.0, y: 7.0, accel: 0.984246, body_dir: 26.8303, ball_dir: 2.8845}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 26.6152, ball_dir: -7.9527}
  - {x: -2.5, y: -4.0, accel: 0.990236, body_dir: 24.2279, ball_dir: -24.8245}
  - {x: -2.5, y: -2.0, accel: 0.941586, body_dir: 15.0951, ball_dir: -34.5728}
  - {x: -2.5, y: 2.0, accel: 1.0, body_dir: 46.9986, ball_dir: 37.2496}
  - {x: -2.5, y: 4.0, accel: 0.965289, body_dir: 26.4214, ball_dir: 23.2969}
  - {x: -2.5, y: 7.0, accel: 0.994799, body_dir: 21.0502, ball_dir: 11.51}
  - {x: -1.0, y: -7.0, accel: 0.994055, body_dir: 26.2306, ball_dir: -6.5497}
  - {x: -1.0, y: -4.0, accel: 0.981015, body_dir: 33.6989, ball_dir: -23.9481}
  - {x: -1.0, y: -2.0, accel: 0.950118, body_dir: 5.8225, ball_dir: -37.1073}
  - {x: -1.0, y: 2.0, accel: 0.857697, body_dir: 44.0761, ball_dir: 26.1406}
  - {x: -1.0, y: 4.0, accel: 0.952696, body_dir: 26.5793, ball_dir: 30.9071}
  - {x: -1.0, y: 7.0, accel: 0.950305, body_dir: 21.1518, ball_dir: 1.9618}
  - {x: 0.5, y: -7.0, accel: 0.974702, body_dir: 27.4056, ball_dir: -13.2838}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 19.751, ball_dir: -30.9099}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 19.2806, ball_dir: -44.1094}
  - {x: 0.5, y: 2.0, accel: 0.989041, body_dir: 34.734, ball_dir: 35.126}
  - {x: 0.5, y: 4.0, accel: 0.976638, body_dir: 36.0423, ball_dir: 23.5397}
  - {x: 0.5, y: 7.0, accel: 0.9425, body_dir: 22.862, ball_dir: 6.626}
  - {x: 2.0, y: -7.0, accel: 0.966876, body_dir: 25.2493, ball_dir: -8.6034}
  - {x: 2.0, y: -4.0, accel: 0.95584, body_dir: 27.566, ball_dir: -21.8644}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 23.8076, ball_dir: -33.0411}
  - {x: 2.0, y: 2.0, accel: 0.995758, body_dir: 34.1861, ball_dir: 36.557}
  - {x: 2.0, y: 4.0, accel: 0.995092, body_dir: 17.7483, ball_dir: 27.9338}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 31.7557, ball_dir: 19.9794}
  - {x: 4.0, y: -7.0, accel: 0.970995, body_dir: 29.7831, ball_dir: -13.4887}
  - {x: 4.0, y: -4.0, accel: 0.95854, body_dir: 30.61, ball_dir: -23.6925}
  - {x: 4.0, y: -2.0, accel: 0.990837, body_dir: 22.5821, ball_dir: -19.4215}
  - {x: 4.0, y: 2.0, accel: 0.990502, body_dir: 34.3238, ball_dir: 20.7646}
  - {x: 4.0, y: 4.0, accel: 0.946526, body_dir: 33.4881, ball_dir: 15.3372}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 27.6427, ball_dir: 1.7319}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 26.4491, ball_dir: -7.4228}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 21.036, ball_dir: -1.0029}
  - {x: 7.0, y: -2.0, accel: 0.974312, body_dir: 22.1743, ball_dir: 0.7804}
  - {x: 7.0, y: 2.0, accel: 0.967153, body_dir: 34.8053, ball_dir: 0.5214}
  - {x: 7.0, y: 4.0, accel: 0.968343, body_dir: 25.2587, ball_dir: -1.4925}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 33.4621, ball_dir: 2.5875}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 33.7398, ball_dir: 12.2412}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 45.841, ball_dir: 9.0743}
  - {x: -6.0, y: 0.0, accel: 0.994465, body_dir: 54.3735, ball_dir: 13.3362}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: 55.9584, ball_dir: 26.9916}
  - {x: -2.5, y: 0.0, accel: 0.937067, body_dir: 59.2286, ball_dir: 43.1734}
  - {x: -1.2, y: 0.0, accel: 0.859174, body_dir: 73.75, ball_dir: 37.3416}
  - {x: 1.5, y: 0.0, accel: 0.968448, body_dir: 50.4462, ball_dir: -31.4109}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 41.3311, ball_dir: -5.9405}
  - {x: 7.0, y: 0.0, accel: 0.973306, body_dir: 30.2638, ball_dir: -6.886}
- obstacle: [0.0, 0.0]
  metadata:
    cell: 17
    best_fitness: 0.7112628767639272
    seed_fitness: 0.5258352025339643
    kept: GA rank 2
    validation_score: 0.864558586187039
    seed_validation_score: 0.8145465446701529
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.950749, body_dir: 12.5245, ball_dir: 13.0545}
  - {x: -12.0, y: -4.0, accel: 0.921352, body_dir: 12.5435, ball_dir: 4.4796}
  - {x: -12.0, y: -2.0, accel: 0.954606, body_dir: 2.8733, ball_dir: 9.0637}
  - {x: -12.0, y: 2.0, accel: 0.977027, body_dir: 11.8904, ball_dir: 3.5757}
  - {x: -12.0, y: 4.0, accel: 0.976181, body_dir: 2.4436, ball_dir: -4.1197}
  - {x: -12.0, y: 7.0, accel: 0.979688, body_dir: 14.7675, ball_dir: 8.8683}
  - {x: -9.0, y: -7.0, accel: 0.974753, body_dir: 3.4781, ball_dir: 0.5293}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 10.9681, ball_dir: 6.9993}
  - {x: -9.0, y: -2.0, accel: 0.999951, body_dir: 1.476, ball_dir: 1.9887}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 22.2867, ball_dir: 5.9746}
  - {x: -9.0, y: 4.0, accel: 0.997351, body_dir: 14.8175, ball_dir: -3.8119}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 9.9486, ball_dir: -3.4517}
  - {x: -6.0, y: -7.0, accel: 0.961078, body_dir: -2.9666, ball_dir: 11.6742}
  - {x: -6.0, y: -4.0, accel: 0.985994, body_dir: 4.868, ball_dir: 7.0865}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -15.9895, ball_dir: -11.4905}
  - {x: -6.0, y: 2.0, accel: 0.94026, body_dir: 17.7917, ball_dir: 18.1317}
  - {x: -6.0, y: 4.0, accel: 0.974691, body_dir: 1.9006, ball_dir: 1.1334}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 8.9536, ball_dir: 3.0357}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 13.7092, ball_dir: -8.7334}
  - {x: -4.0, y: -4.0, accel: 0.979601, body_dir: -1.5958, ball_dir: -29.7722}
  - {x: -4.0, y: -2.0, accel: 0.969359, body_dir: -1.34, ball_dir: -28.6468}
  - {x: -4.0, y: 2.0, accel: 0.978719, body_dir: 11.8928, ball_dir: 23.0976}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 14.4852, ball_dir: 15.4827}
  - {x: -4.0, y: 7.0, accel: 0.976171, body_dir: 10.1391, ball_dir: 21.2821}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 16.2605, ball_dir: -5.9996}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 11.375, ball_dir: -33.8163}
  - {x: -2.5, y: -2.0, accel: 0.992732, body_dir: -14.9828, ball_dir: -31.1127}
  - {x: -2.5, y: 2.0, accel: 0.917895, body_dir: 25.247, ball_dir: 34.2379}
  - {x: -2.5, y: 4.0, accel: 0.976422, body_dir: 3.9997, ball_dir: 21.5608}
  - {x: -2.5, y: 7.0, accel: 0.95082, body_dir: 12.6546, ball_dir: 5.6922}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 18.9342, ball_dir: -9.674}
  - {x: -1.0, y: -4.0, accel: 0.926268, body_dir: 15.6417, ball_dir: -19.2342}
  - {x: -1.0, y: -2.0, accel: 0.821708, body_dir: -7.6362, ball_dir: -37.2409}
  - {x: -1.0, y: 2.0, accel: 0.863804, body_dir: 20.2555, ball_dir: 37.1752}
  - {x: -1.0, y: 4.0, accel: 0.984828, body_dir: 11.5705, ball_dir: 29.9082}
  - {x: -1.0, y: 7.0, accel: 0.984563, body_dir: 0.7266, ball_dir: 2.5167}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 5.9163, ball_dir: -7.959}
  - {x: 0.5, y: -4.0, accel: 0.959133, body_dir: 14.39, ball_dir: -17.2856}
  - {x: 0.5, y: -2.0, accel: 0.994664, body_dir: -12.4078, ball_dir: -33.9114}
  - {x: 0.5, y: 2.0, accel: 0.993071, body_dir: 21.2912, ball_dir: 49.9306}
  - {x: 0.5, y: 4.0, accel: 0.985405, body_dir: 5.2121, ball_dir: 23.679}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 8.4063, ball_dir: -5.7551}
  - {x: 2.0, y: -7.0, accel: 0.97403, body_dir: 10.6554, ball_dir: -15.8605}
  - {x: 2.0, y: -4.0, accel: 0.964601, body_dir: 4.6953, ball_dir: -21.2146}
  - {x: 2.0, y: -2.0, accel: 0.981747, body_dir: -5.3214, ball_dir: -35.0777}
  - {x: 2.0, y: 2.0, accel: 0.977012, body_dir: 9.7564, ball_dir: 49.6444}
  - {x: 2.0, y: 4.0, accel: 0.991244, body_dir: -0.6507, ball_dir: 17.2037}
  - {x: 2.0, y: 7.0, accel: 0.9968, body_dir: 9.3873, ball_dir: 9.6868}
  - {x: 4.0, y: -7.0, accel: 0.925597, body_dir: 2.4269, ball_dir: 2.5082}
  - {x: 4.0, y: -4.0, accel: 0.914396, body_dir: 1.2244, ball_dir: -15.6396}
  - {x: 4.0, y: -2.0, accel: 0.986423, body_dir: -12.2478, ball_dir: -14.8497}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 7.9843, ball_dir: 31.7185}
  - {x: 4.0, y: 4.0, accel: 0.976359, body_dir: 0.1082, ball_dir: 22.3056}
  - {x: 4.0, y: 7.0, accel: 0.96485, body_dir: 11.3154, ball_dir: 0.0146}
  - {x: 7.0, y: -7.0, accel: 0.991524, body_dir: 0.6911, ball_dir: 3.0698}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 5.9126, ball_dir: -8.18}
  - {x: 7.0, y: -2.0, accel: 0.963073, body_dir: 11.5263, ball_dir: 5.5081}
  - {x: 7.0, y: 2.0, accel: 0.960025, body_dir: 11.1995, ball_dir: 1.2688}
  - {x: 7.0, y: 4.0, accel: 0.98903, body_dir: 11.5667, ball_dir: 3.157}
  - {x: 7.0, y: 7.0, accel: 0.943085, body_dir: 7.385, ball_dir: 4.3049}
  - {x: -12.0, y: 0.0, accel: 0.975118, body_dir: 18.9136, ball_dir: 1.9753}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 18.293, ball_dir: 3.6771}
  - {x: -6.0, y: 0.0, accel: 0.944041, body_dir: 43.0875, ball_dir: 13.7904}
  - {x: -4.0, y: 0.0, accel: 0.995854, body_dir: 29.1398, ball_dir: 17.2807}
  - {x: -2.5, y: 0.0, accel: 0.961618, body_dir: 44.512, ball_dir: 38.5567}
  - {x: -1.2, y: 0.0, accel: 0.820049, body_dir: 45.9617, ball_dir: 42.6499}
  - {x: 1.5, y: 0.0, accel: 0.980698, body_dir: 41.5317, ball_dir: -41.3599}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 11.6121, ball_dir: -14.8131}
  - {x: 7.0, y: 0.0, accel: 0.965639, body_dir: 18.1636, ball_dir: -5.2572}
- obstacle: [0.0, 14.0]
  metadata:
    cell: 18
    best_fitness: 0.715602994854381
    seed_fitness: 0.47267105807408527
    kept: GA rank 2
    validation_score: 0.8764489853083985
    seed_validation_score: 0.7232066934976599
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -65.6691, ball_dir: -5.2199}
  - {x: -12.0, y: -4.0, accel: 0.973688, body_dir: -51.7189, ball_dir: 1.4684}
  - {x: -12.0, y: -2.0, accel: 0.980625, body_dir: -56.5753, ball_dir: 10.0267}
  - {x: -12.0, y: 2.0, accel: 0.995614, body_dir: -60.2571, ball_dir: 2.0375}
  - {x: -12.0, y: 4.0, accel: 0.978219, body_dir: -57.8906, ball_dir: -1.2629}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -56.936, ball_dir: 6.2253}
  - {x: -9.0, y: -7.0, accel: 0.947494, body_dir: -51.0666, ball_dir: 8.2608}
  - {x: -9.0, y: -4.0, accel: 0.978963, body_dir: -62.5167, ball_dir: -2.2132}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -55.8853, ball_dir: 5.1908}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -58.9897, ball_dir: 4.4568}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: -69.7619, ball_dir: -6.1378}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -55.4786, ball_dir: -3.7145}
  - {x: -6.0, y: -7.0, accel: 0.979068, body_dir: -52.7012, ball_dir: 8.4688}
  - {x: -6.0, y: -4.0, accel: 0.974673, body_dir: -54.6956, ball_dir: -5.0927}
  - {x: -6.0, y: -2.0, accel: 0.998595, body_dir: -58.6427, ball_dir: 6.46}
  - {x: -6.0, y: 2.0, accel: 0.992045, body_dir: -64.4001, ball_dir: -8.959}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -53.4275, ball_dir: 6.4941}
  - {x: -6.0, y: 7.0, accel: 0.970039, body_dir: -65.4225, ball_dir: 9.4142}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -58.3803, ball_dir: 1.2996}
  - {x: -4.0, y: -4.0, accel: 0.962156, body_dir: -62.6455, ball_dir: 7.6482}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -59.3438, ball_dir: 6.2181}
  - {x: -4.0, y: 2.0, accel: 0.97548, body_dir: -62.3246, ball_dir: 9.8238}
  - {x: -4.0, y: 4.0, accel: 0.99648, body_dir: -55.3863, ball_dir: 10.6766}
  - {x: -4.0, y: 7.0, accel: 0.978582, body_dir: -61.6727, ball_dir: 5.0809}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -58.4207, ball_dir: -4.4113}
  - {x: -2.5, y: -4.0, accel: 0.991732, body_dir: -58.2908, ball_dir: 1.3986}
  - {x: -2.5, y: -2.0, accel: 0.912489, body_dir: -63.1682, ball_dir: -2.0257}
  - {x: -2.5, y: 2.0, accel: 0.920961, body_dir: -55.8298, ball_dir: 4.5494}
  - {x: -2.5, y: 4.0, accel: 0.975062, body_dir: -60.0943, ball_dir: 7.9861}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -56.5179, ball_dir: -5.7273}
  - {x: -1.0, y: -7.0, accel: 0.965632, body_dir: -59.2396, ball_dir: 6.0051}
  - {x: -1.0, y: -4.0, accel: 0.957613, body_dir: -47.8885, ball_dir: -4.9721}
  - {x: -1.0, y: -2.0, accel: 0.957512, body_dir: -62.7382, ball_dir: 4.7508}
  - {x: -1.0, y: 2.0, accel: 0.911001, body_dir: -59.5796, ball_dir: -3.7378}
  - {x: -1.0, y: 4.0, accel: 0.976612, body_dir: -68.612, ball_dir: -3.4076}
  - {x: -1.0, y: 7.0, accel: 0.984516, body_dir: -71.1473, ball_dir: 4.63}
  - {x: 0.5, y: -7.0, accel: 0.968309, body_dir: -70.5441, ball_dir: 0.9351}
  - {x: 0.5, y: -4.0, accel: 0.992418, body_dir: -64.1223, ball_dir: -6.0909}
  - {x: 0.5, y: -2.0, accel: 0.999388, body_dir: -62.3148, ball_dir: -3.8259}
  - {x: 0.5, y: 2.0, accel: 0.945127, body_dir: -60.048, ball_dir: -2.9971}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -66.1605, ball_dir: 2.2045}
  - {x: 0.5, y: 7.0, accel: 0.981597, body_dir: -50.3614, ball_dir: 1.4002}
  - {x: 2.0, y: -7.0, accel: 0.974964, body_dir: -66.0354, ball_dir: 4.7264}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -63.1828, ball_dir: -7.0761}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -48.9553, ball_dir: 8.1078}
  - {x: 2.0, y: 2.0, accel: 0.992434, body_dir: -57.2672, ball_dir: 2.0178}
  - {x: 2.0, y: 4.0, accel: 0.991849, body_dir: -61.2614, ball_dir: -9.3915}
  - {x: 2.0, y: 7.0, accel: 0.988176, body_dir: -63.4821, ball_dir: -11.94}
  - {x: 4.0, y: -7.0, accel: 0.979795, body_dir: -60.8397, ball_dir: 1.3814}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: -45.7474, ball_dir: -5.1237}
  - {x: 4.0, y: -2.0, accel: 0.99124, body_dir: -52.8957, ball_dir: -5.868}
  - {x: 4.0, y: 2.0, accel: 0.946904, body_dir: -58.18, ball_dir: 3.5219}
  - {x: 4.0, y: 4.0, accel: 0.971319, body_dir: -55.4083, ball_dir: 2.3427}
  - {x: 4.0, y: 7.0, accel: 0.981444, body_dir: -51.1308, ball_dir: -1.4904}
  - {x: 7.0, y: -7.0, accel: 0.966515, body_dir: -57.0861, ball_dir: -5.0794}
  - {x: 7.0, y: -4.0, accel: 0.97919, body_dir: -61.5377, ball_dir: -0.4317}
  - {x: 7.0, y: -2.0, accel: 0.977352, body_dir: -58.2557, ball_dir: -3.6601}
  - {x: 7.0, y: 2.0, accel: 0.942577, body_dir: -52.635, ball_dir: -3.4683}
  - {x: 7.0, y: 4.0, accel: 0.986644, body_dir: -61.7998, ball_dir: -8.017}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: -67.7859, ball_dir: 8.1997}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -65.2332, ball_dir: 7.8298}
  - {x: -9.0, y: 0.0, accel: 0.980374, body_dir: -58.4359, ball_dir: -5.4759}
  - {x: -6.0, y: 0.0, accel: 0.975384, body_dir: -56.044, ball_dir: 8.3928}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: -53.7689, ball_dir: -10.2003}
  - {x: -2.5, y: 0.0, accel: 0.993978, body_dir: -64.0663, ball_dir: 0.0143}
  - {x: -1.2, y: 0.0, accel: 0.838696, body_dir: -62.8043, ball_dir: -7.6087}
  - {x: 1.5, y: 0.0, accel: 0.953456, body_dir: -68.7798, ball_dir: 5.4911}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -56.5802, ball_dir: -9.0683}
  - {x: 7.0, y: 0.0, accel: 0.994132, body_dir: -60.1331, ball_dir: -7.366}
- obstacle: [0.0, 28.0]
  metadata:
    cell: 19
    best_fitness: 0.6949870579197586
    seed_fitness: 0.34172212099576205
    kept: GA rank 3
    validation_score: 0.9007497488184042
    seed_validation_score: 0.6090331525858546
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.98314, body_dir: -57.1012, ball_dir: 0.6864}
  - {x: -12.0, y: -4.0, accel: 0.998309, body_dir: -49.1263, ball_dir: -1.771}
  - {x: -12.0, y: -2.0, accel: 0.999058, body_dir: -53.9068, ball_dir: 5.6585}
  - {x: -12.0, y: 2.0, accel: 0.942623, body_dir: -52.7224, ball_dir: 8.523}
  - {x: -12.0, y: 4.0, accel: 0.97644, body_dir: -51.4826, ball_dir: -1.2034}
  - {x: -12.0, y: 7.0, accel: 0.973364, body_dir: -47.563, ball_dir: 1.2529}
  - {x: -9.0, y: -7.0, accel: 0.999923, body_dir: -48.1338, ball_dir: 3.1962}
  - {x: -9.0, y: -4.0, accel: 0.998106, body_dir: -57.4413, ball_dir: -1.2057}
  - {x: -9.0, y: -2.0, accel: 0.968278, body_dir: -45.688, ball_dir: 6.0312}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -46.6349, ball_dir: 5.5557}
  - {x: -9.0, y: 4.0, accel: 0.953993, body_dir: -53.8306, ball_dir: 6.6412}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -50.6575, ball_dir: 0.0932}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -52.9742, ball_dir: 0.675}
  - {x: -6.0, y: -4.0, accel: 0.994546, body_dir: -55.4739, ball_dir: -1.2409}
  - {x: -6.0, y: -2.0, accel: 0.953072, body_dir: -53.0813, ball_dir: -2.3108}
  - {x: -6.0, y: 2.0, accel: 0.982032, body_dir: -52.8851, ball_dir: 7.0833}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -46.9284, ball_dir: -2.1286}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: -47.9294, ball_dir: -1.6367}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -54.859, ball_dir: 2.0435}
  - {x: -4.0, y: -4.0, accel: 0.99135, body_dir: -58.886, ball_dir: -5.8097}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -60.9632, ball_dir: -3.117}
  - {x: -4.0, y: 2.0, accel: 0.963956, body_dir: -50.4368, ball_dir: 11.3331}
  - {x: -4.0, y: 4.0, accel: 0.999178, body_dir: -56.6482, ball_dir: 9.491}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: -47.3285, ball_dir: 7.097}
  - {x: -2.5, y: -7.0, accel: 0.983953, body_dir: -56.0947, ball_dir: -1.3701}
  - {x: -2.5, y: -4.0, accel: 0.974269, body_dir: -44.6941, ball_dir: -15.7723}
  - {x: -2.5, y: -2.0, accel: 0.966303, body_dir: -59.9951, ball_dir: -4.8259}
  - {x: -2.5, y: 2.0, accel: 0.912987, body_dir: -51.6713, ball_dir: 4.8822}
  - {x: -2.5, y: 4.0, accel: 0.982713, body_dir: -47.3818, ball_dir: 13.2677}
  - {x: -2.5, y: 7.0, accel: 0.984315, body_dir: -54.7882, ball_dir: 4.9978}
  - {x: -1.0, y: -7.0, accel: 0.942198, body_dir: -52.7496, ball_dir: 3.6512}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: -38.7492, ball_dir: -6.7303}
  - {x: -1.0, y: -2.0, accel: 0.888607, body_dir: -60.1518, ball_dir: -10.8027}
  - {x: -1.0, y: 2.0, accel: 0.941315, body_dir: -48.4512, ball_dir: 13.8264}
  - {x: -1.0, y: 4.0, accel: 0.976079, body_dir: -56.3154, ball_dir: 2.5191}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -58.6109, ball_dir: -6.3194}
  - {x: 0.5, y: -7.0, accel: 0.976735, body_dir: -54.8998, ball_dir: 4.1365}
  - {x: 0.5, y: -4.0, accel: 0.964311, body_dir: -58.1706, ball_dir: -4.4536}
  - {x: 0.5, y: -2.0, accel: 0.996176, body_dir: -58.807, ball_dir: -12.2886}
  - {x: 0.5, y: 2.0, accel: 0.979804, body_dir: -47.0048, ball_dir: 0.7347}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -49.8561, ball_dir: 15.38}
  - {x: 0.5, y: 7.0, accel: 0.991186, body_dir: -51.0596, ball_dir: 3.3899}
  - {x: 2.0, y: -7.0, accel: 0.971663, body_dir: -63.6472, ball_dir: -5.4059}
  - {x: 2.0, y: -4.0, accel: 0.998123, body_dir: -44.7418, ball_dir: -8.8844}
  - {x: 2.0, y: -2.0, accel: 0.983023, body_dir: -53.1782, ball_dir: -14.3436}
  - {x: 2.0, y: 2.0, accel: 0.990405, body_dir: -52.5963, ball_dir: 8.9462}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -58.5944, ball_dir: 14.4886}
  - {x: 2.0, y: 7.0, accel: 0.9671, body_dir: -53.7289, ball_dir: 5.6988}
  - {x: 4.0, y: -7.0, accel: 0.994551, body_dir: -55.091, ball_dir: 4.9735}
  - {x: 4.0, y: -4.0, accel: 0.973669, body_dir: -45.3311, ball_dir: -8.3655}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: -49.2593, ball_dir: -3.2425}
  - {x: 4.0, y: 2.0, accel: 0.973046, body_dir: -49.7069, ball_dir: -1.8146}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -50.1189, ball_dir: 8.3342}
  - {x: 4.0, y: 7.0, accel: 0.978982, body_dir: -48.6701, ball_dir: 6.4712}
  - {x: 7.0, y: -7.0, accel: 0.961896, body_dir: -62.4201, ball_dir: -6.5397}
  - {x: 7.0, y: -4.0, accel: 0.996973, body_dir: -63.5111, ball_dir: -4.3548}
  - {x: 7.0, y: -2.0, accel: 0.945384, body_dir: -52.9764, ball_dir: -12.431}
  - {x: 7.0, y: 2.0, accel: 0.98059, body_dir: -48.7402, ball_dir: 8.8024}
  - {x: 7.0, y: 4.0, accel: 0.980527, body_dir: -59.0626, ball_dir: 1.6243}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: -55.3299, ball_dir: 6.4697}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -59.1469, ball_dir: 1.4836}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -44.2777, ball_dir: 2.2991}
  - {x: -6.0, y: 0.0, accel: 0.997782, body_dir: -50.1235, ball_dir: 1.5449}
  - {x: -4.0, y: 0.0, accel: 0.976916, body_dir: -42.8553, ball_dir: 3.6068}
  - {x: -2.5, y: 0.0, accel: 0.915536, body_dir: -41.6226, ball_dir: 9.1712}
  - {x: -1.2, y: 0.0, accel: 0.865002, body_dir: -35.0855, ball_dir: 12.2187}
  - {x: 1.5, y: 0.0, accel: 0.975434, body_dir: -42.3018, ball_dir: -3.508}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -48.8702, ball_dir: -4.888}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -55.5419, ball_dir: -4.8388}
- obstacle: [15.0, -28.0]
  metadata:
    cell: 20
    best_fitness: 0.7267830332864798
    seed_fitness: 0.595361858039855
    kept: GA rank 3
    validation_score: 0.8585588314000991
    seed_validation_score: 0.7651947627765819
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.981109, body_dir: 25.3518, ball_dir: 6.0813}
  - {x: -12.0, y: -4.0, accel: 0.99975, body_dir: 22.7247, ball_dir: 5.3623}
  - {x: -12.0, y: -2.0, accel: 0.987254, body_dir: 7.4112, ball_dir: -3.2985}
  - {x: -12.0, y: 2.0, accel: 0.98979, body_dir: 27.5893, ball_dir: -3.8361}
  - {x: -12.0, y: 4.0, accel: 0.983299, body_dir: 22.2753, ball_dir: -6.2094}
  - {x: -12.0, y: 7.0, accel: 0.976417, body_dir: 26.4339, ball_dir: 7.5886}
  - {x: -9.0, y: -7.0, accel: 0.974308, body_dir: 26.2704, ball_dir: -2.7561}
  - {x: -9.0, y: -4.0, accel: 0.997552, body_dir: 25.3825, ball_dir: -1.4}
  - {x: -9.0, y: -2.0, accel: 0.996111, body_dir: 21.0521, ball_dir: -0.3111}
  - {x: -9.0, y: 2.0, accel: 0.983064, body_dir: 31.7336, ball_dir: 2.9177}
  - {x: -9.0, y: 4.0, accel: 0.960026, body_dir: 27.4561, ball_dir: -1.5362}
  - {x: -9.0, y: 7.0, accel: 0.979049, body_dir: 19.2828, ball_dir: -5.2525}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 15.928, ball_dir: -5.3175}
  - {x: -6.0, y: -4.0, accel: 0.998132, body_dir: 28.6196, ball_dir: -11.6945}
  - {x: -6.0, y: -2.0, accel: 0.990989, body_dir: 12.6082, ball_dir: -10.0968}
  - {x: -6.0, y: 2.0, accel: 0.992491, body_dir: 35.0281, ball_dir: 12.7809}
  - {x: -6.0, y: 4.0, accel: 0.961551, body_dir: 17.8242, ball_dir: 13.621}
  - {x: -6.0, y: 7.0, accel: 0.995881, body_dir: 23.6552, ball_dir: 6.182}
  - {x: -4.0, y: -7.0, accel: 0.98589, body_dir: 19.4758, ball_dir: -2.131}
  - {x: -4.0, y: -4.0, accel: 0.989831, body_dir: 22.4784, ball_dir: -19.4627}
  - {x: -4.0, y: -2.0, accel: 0.969594, body_dir: 12.9346, ball_dir: -29.8389}
  - {x: -4.0, y: 2.0, accel: 0.953014, body_dir: 37.683, ball_dir: 28.3902}
  - {x: -4.0, y: 4.0, accel: 0.96753, body_dir: 29.0299, ball_dir: 14.8935}
  - {x: -4.0, y: 7.0, accel: 0.971774, body_dir: 17.5461, ball_dir: 10.9375}
  - {x: -2.5, y: -7.0, accel: 0.983555, body_dir: 21.7536, ball_dir: -2.5105}
  - {x: -2.5, y: -4.0, accel: 0.977558, body_dir: 26.9208, ball_dir: -26.8971}
  - {x: -2.5, y: -2.0, accel: 0.941306, body_dir: 10.4602, ball_dir: -31.4508}
  - {x: -2.5, y: 2.0, accel: 0.939039, body_dir: 40.4293, ball_dir: 35.0203}
  - {x: -2.5, y: 4.0, accel: 0.961206, body_dir: 23.4647, ball_dir: 26.5901}
  - {x: -2.5, y: 7.0, accel: 0.989092, body_dir: 21.3942, ball_dir: 8.5259}
  - {x: -1.0, y: -7.0, accel: 0.992922, body_dir: 34.2916, ball_dir: -14.1914}
  - {x: -1.0, y: -4.0, accel: 0.995181, body_dir: 24.2112, ball_dir: -24.6732}
  - {x: -1.0, y: -2.0, accel: 0.921611, body_dir: 3.3169, ball_dir: -39.2038}
  - {x: -1.0, y: 2.0, accel: 0.903775, body_dir: 41.5739, ball_dir: 40.1361}
  - {x: -1.0, y: 4.0, accel: 0.956855, body_dir: 23.7047, ball_dir: 27.9273}
  - {x: -1.0, y: 7.0, accel: 0.989135, body_dir: 22.7632, ball_dir: 9.7753}
  - {x: 0.5, y: -7.0, accel: 0.974808, body_dir: 25.4745, ball_dir: -6.5583}
  - {x: 0.5, y: -4.0, accel: 0.994744, body_dir: 24.6333, ball_dir: -29.9653}
  - {x: 0.5, y: -2.0, accel: 0.980647, body_dir: 8.1507, ball_dir: -43.4841}
  - {x: 0.5, y: 2.0, accel: 0.975259, body_dir: 39.1594, ball_dir: 35.7002}
  - {x: 0.5, y: 4.0, accel: 0.993134, body_dir: 21.1684, ball_dir: 30.1748}
  - {x: 0.5, y: 7.0, accel: 0.977, body_dir: 22.4017, ball_dir: 9.3191}
  - {x: 2.0, y: -7.0, accel: 0.998898, body_dir: 24.1326, ball_dir: -3.6886}
  - {x: 2.0, y: -4.0, accel: 0.989898, body_dir: 24.5654, ball_dir: -29.7678}
  - {x: 2.0, y: -2.0, accel: 0.987458, body_dir: 15.9499, ball_dir: -38.1493}
  - {x: 2.0, y: 2.0, accel: 0.968405, body_dir: 33.5333, ball_dir: 33.4109}
  - {x: 2.0, y: 4.0, accel: 0.989499, body_dir: 22.8256, ball_dir: 25.6708}
  - {x: 2.0, y: 7.0, accel: 0.966429, body_dir: 22.3883, ball_dir: 11.6119}
  - {x: 4.0, y: -7.0, accel: 0.98241, body_dir: 21.4636, ball_dir: -5.6677}
  - {x: 4.0, y: -4.0, accel: 0.989393, body_dir: 20.5285, ball_dir: -23.444}
  - {x: 4.0, y: -2.0, accel: 0.976182, body_dir: 21.797, ball_dir: -21.1037}
  - {x: 4.0, y: 2.0, accel: 0.995653, body_dir: 27.7571, ball_dir: 18.2891}
  - {x: 4.0, y: 4.0, accel: 0.974084, body_dir: 21.6579, ball_dir: 25.2678}
  - {x: 4.0, y: 7.0, accel: 0.997159, body_dir: 18.6488, ball_dir: 5.8354}
  - {x: 7.0, y: -7.0, accel: 0.985934, body_dir: 17.2128, ball_dir: 3.2647}
  - {x: 7.0, y: -4.0, accel: 0.985898, body_dir: 27.0562, ball_dir: -5.7186}
  - {x: 7.0, y: -2.0, accel: 0.996143, body_dir: 22.8787, ball_dir: 1.4129}
  - {x: 7.0, y: 2.0, accel: 0.984722, body_dir: 23.4979, ball_dir: -2.2565}
  - {x: 7.0, y: 4.0, accel: 0.986479, body_dir: 28.3041, ball_dir: 4.5261}
  - {x: 7.0, y: 7.0, accel: 0.975215, body_dir: 21.4944, ball_dir: 4.8988}
  - {x: -12.0, y: 0.0, accel: 0.984501, body_dir: 37.1614, ball_dir: 1.873}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 34.9485, ball_dir: 5.6701}
  - {x: -6.0, y: 0.0, accel: 0.98605, body_dir: 48.6247, ball_dir: 17.4518}
  - {x: -4.0, y: 0.0, accel: 0.969678, body_dir: 59.7726, ball_dir: 26.2548}
  - {x: -2.5, y: 0.0, accel: 0.927151, body_dir: 65.4591, ball_dir: 40.6545}
  - {x: -1.2, y: 0.0, accel: 0.862916, body_dir: 64.876, ball_dir: 42.6654}
  - {x: 1.5, y: 0.0, accel: 0.995258, body_dir: 43.9935, ball_dir: -42.6751}
  - {x: 4.0, y: 0.0, accel: 0.983168, body_dir: 31.8604, ball_dir: -11.359}
  - {x: 7.0, y: 0.0, accel: 0.99785, body_dir: 29.32, ball_dir: -2.7326}
- obstacle: [15.0, -14.0]
  metadata:
    cell: 21
    best_fitness: 0.7170419984415137
    seed_fitness: 0.5693966147256335
    kept: GA rank 1
    validation_score: 0.8825627115257987
    seed_validation_score: 0.7984952403653232
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.988767, body_dir: 25.3, ball_dir: 2.7992}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 14.0047, ball_dir: -10.4498}
  - {x: -12.0, y: -2.0, accel: 0.99491, body_dir: 7.2431, ball_dir: -3.156}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 24.4768, ball_dir: 3.398}
  - {x: -12.0, y: 4.0, accel: 0.900634, body_dir: 22.6853, ball_dir: -9.1512}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 25.3193, ball_dir: 0.5776}
  - {x: -9.0, y: -7.0, accel: 0.989436, body_dir: 19.9385, ball_dir: -11.077}
  - {x: -9.0, y: -4.0, accel: 0.996749, body_dir: 33.3522, ball_dir: 3.3388}
  - {x: -9.0, y: -2.0, accel: 0.96536, body_dir: 14.8076, ball_dir: -3.0579}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 27.2058, ball_dir: -2.0111}
  - {x: -9.0, y: 4.0, accel: 0.952279, body_dir: 11.9206, ball_dir: 2.5318}
  - {x: -9.0, y: 7.0, accel: 0.989086, body_dir: 28.8028, ball_dir: 3.4975}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 24.2538, ball_dir: -1.3764}
  - {x: -6.0, y: -4.0, accel: 0.912036, body_dir: 20.0302, ball_dir: 2.7549}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 31.3339, ball_dir: -8.0105}
  - {x: -6.0, y: 2.0, accel: 0.931642, body_dir: 15.9058, ball_dir: 14.4299}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 11.6677, ball_dir: -1.8567}
  - {x: -6.0, y: 7.0, accel: 0.972576, body_dir: 20.5583, ball_dir: 11.6127}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 18.439, ball_dir: -10.4743}
  - {x: -4.0, y: -4.0, accel: 0.943244, body_dir: 23.9673, ball_dir: -8.8739}
  - {x: -4.0, y: -2.0, accel: 0.971504, body_dir: 12.0521, ball_dir: -29.0367}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 40.6249, ball_dir: 26.3953}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 10.2483, ball_dir: 14.424}
  - {x: -4.0, y: 7.0, accel: 0.958449, body_dir: 16.5452, ball_dir: 16.9427}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 29.2261, ball_dir: -24.5143}
  - {x: -2.5, y: -4.0, accel: 0.976613, body_dir: 16.6172, ball_dir: -26.1942}
  - {x: -2.5, y: -2.0, accel: 0.905508, body_dir: 9.864, ball_dir: -33.9314}
  - {x: -2.5, y: 2.0, accel: 1.0, body_dir: 49.5715, ball_dir: 37.6314}
  - {x: -2.5, y: 4.0, accel: 0.983312, body_dir: 15.0827, ball_dir: 21.8987}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 32.3636, ball_dir: 3.7515}
  - {x: -1.0, y: -7.0, accel: 0.998479, body_dir: 15.3042, ball_dir: -15.8226}
  - {x: -1.0, y: -4.0, accel: 0.969271, body_dir: 28.8332, ball_dir: -34.564}
  - {x: -1.0, y: -2.0, accel: 0.91443, body_dir: 8.2166, ball_dir: -49.403}
  - {x: -1.0, y: 2.0, accel: 0.932689, body_dir: 36.1271, ball_dir: 43.7153}
  - {x: -1.0, y: 4.0, accel: 0.946545, body_dir: 34.6898, ball_dir: 17.4737}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 34.7345, ball_dir: 16.287}
  - {x: 0.5, y: -7.0, accel: 0.984686, body_dir: 28.1523, ball_dir: -9.0202}
  - {x: 0.5, y: -4.0, accel: 0.934574, body_dir: 26.0016, ball_dir: -40.7116}
  - {x: 0.5, y: -2.0, accel: 0.972992, body_dir: -2.4183, ball_dir: -35.3934}
  - {x: 0.5, y: 2.0, accel: 0.954589, body_dir: 40.2512, ball_dir: 52.6008}
  - {x: 0.5, y: 4.0, accel: 0.994369, body_dir: 29.2256, ball_dir: 31.3513}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 16.8396, ball_dir: 15.823}
  - {x: 2.0, y: -7.0, accel: 0.970196, body_dir: 27.3439, ball_dir: -5.3268}
  - {x: 2.0, y: -4.0, accel: 0.977301, body_dir: 18.3511, ball_dir: -37.6667}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 18.2863, ball_dir: -28.8249}
  - {x: 2.0, y: 2.0, accel: 0.998385, body_dir: 39.8322, ball_dir: 24.4688}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 28.1989, ball_dir: 21.3126}
  - {x: 2.0, y: 7.0, accel: 0.9798, body_dir: 33.2411, ball_dir: 8.4773}
  - {x: 4.0, y: -7.0, accel: 0.99387, body_dir: 16.3947, ball_dir: -21.706}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 31.0915, ball_dir: -23.0518}
  - {x: 4.0, y: -2.0, accel: 0.978478, body_dir: 9.6371, ball_dir: -29.5964}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 38.2463, ball_dir: 19.8175}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 25.9515, ball_dir: 16.0535}
  - {x: 4.0, y: 7.0, accel: 0.99468, body_dir: 15.6955, ball_dir: 9.2551}
  - {x: 7.0, y: -7.0, accel: 0.988024, body_dir: 21.625, ball_dir: 1.0118}
  - {x: 7.0, y: -4.0, accel: 0.970485, body_dir: 20.7725, ball_dir: 7.6502}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 25.5765, ball_dir: 6.7475}
  - {x: 7.0, y: 2.0, accel: 0.996973, body_dir: 30.7032, ball_dir: -1.3236}
  - {x: 7.0, y: 4.0, accel: 0.971544, body_dir: 31.1263, ball_dir: -3.7349}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 27.7249, ball_dir: 15.441}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 34.409, ball_dir: -0.1476}
  - {x: -9.0, y: 0.0, accel: 0.97718, body_dir: 54.7666, ball_dir: -4.451}
  - {x: -6.0, y: 0.0, accel: 0.926157, body_dir: 53.3884, ball_dir: 15.1984}
  - {x: -4.0, y: 0.0, accel: 0.949035, body_dir: 66.011, ball_dir: 24.6891}
  - {x: -2.5, y: 0.0, accel: 0.932719, body_dir: 57.785, ball_dir: 29.4089}
  - {x: -1.2, y: 0.0, accel: 0.894078, body_dir: 77.9692, ball_dir: 47.7522}
  - {x: 1.5, y: 0.0, accel: 0.979313, body_dir: 58.7551, ball_dir: -35.408}
  - {x: 4.0, y: 0.0, accel: 0.973243, body_dir: 39.1564, ball_dir: -13.5834}
  - {x: 7.0, y: 0.0, accel: 0.959541, body_dir: 17.6809, ball_dir: 0.5786}
- obstacle: [15.0, 0.0]
  metadata:
    cell: 22
    best_fitness: 0.7310997859639887
    seed_fitness: 0.5578451995248337
    kept: GA rank 1
    validation_score: 0.8532079549627177
    seed_validation_score: 0.8278834765654087
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.986942, body_dir: 10.5839, ball_dir: -2.984}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 17.7767, ball_dir: 8.1379}
  - {x: -12.0, y: -2.0, accel: 0.966109, body_dir: 14.9826, ball_dir: 1.0767}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 15.486, ball_dir: 3.4633}
  - {x: -12.0, y: 4.0, accel: 0.978197, body_dir: 1.8782, ball_dir: -1.325}
  - {x: -12.0, y: 7.0, accel: 0.988585, body_dir: 5.131, ball_dir: 3.2647}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 14.0134, ball_dir: -0.0131}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 14.67, ball_dir: 1.6256}
  - {x: -9.0, y: -2.0, accel: 0.963657, body_dir: 10.8296, ball_dir: 4.5669}
  - {x: -9.0, y: 2.0, accel: 0.982529, body_dir: 19.9172, ball_dir: 2.593}
  - {x: -9.0, y: 4.0, accel: 0.987207, body_dir: 9.2074, ball_dir: 0.5645}
  - {x: -9.0, y: 7.0, accel: 0.995286, body_dir: 10.7705, ball_dir: -9.6337}
  - {x: -6.0, y: -7.0, accel: 0.969101, body_dir: 8.6749, ball_dir: -7.1269}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 9.7742, ball_dir: -2.048}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 1.8774, ball_dir: -3.2376}
  - {x: -6.0, y: 2.0, accel: 0.989723, body_dir: 18.2017, ball_dir: 15.413}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 5.7488, ball_dir: -1.247}
  - {x: -6.0, y: 7.0, accel: 0.953762, body_dir: 16.3412, ball_dir: 9.0913}
  - {x: -4.0, y: -7.0, accel: 0.980924, body_dir: 15.7993, ball_dir: 0.9443}
  - {x: -4.0, y: -4.0, accel: 0.97925, body_dir: 12.8762, ball_dir: -9.3021}
  - {x: -4.0, y: -2.0, accel: 0.994821, body_dir: 6.3374, ball_dir: -23.8213}
  - {x: -4.0, y: 2.0, accel: 0.968815, body_dir: 15.1968, ball_dir: 22.2396}
  - {x: -4.0, y: 4.0, accel: 0.973074, body_dir: 10.7593, ball_dir: 12.7736}
  - {x: -4.0, y: 7.0, accel: 0.986554, body_dir: 5.6394, ball_dir: 5.0086}
  - {x: -2.5, y: -7.0, accel: 0.990137, body_dir: 19.1336, ball_dir: -2.5614}
  - {x: -2.5, y: -4.0, accel: 0.993352, body_dir: 3.2193, ball_dir: -17.6854}
  - {x: -2.5, y: -2.0, accel: 1.0, body_dir: -10.2979, ball_dir: -21.4537}
  - {x: -2.5, y: 2.0, accel: 0.943148, body_dir: 21.655, ball_dir: 23.9458}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 11.419, ball_dir: 26.9594}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 9.5181, ball_dir: 6.7426}
  - {x: -1.0, y: -7.0, accel: 0.993974, body_dir: 6.9298, ball_dir: -3.4471}
  - {x: -1.0, y: -4.0, accel: 0.99789, body_dir: 12.4696, ball_dir: -13.2336}
  - {x: -1.0, y: -2.0, accel: 0.918739, body_dir: -1.7864, ball_dir: -25.3824}
  - {x: -1.0, y: 2.0, accel: 0.892292, body_dir: 25.5067, ball_dir: 21.9658}
  - {x: -1.0, y: 4.0, accel: 0.944141, body_dir: 7.7641, ball_dir: 21.5716}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 14.4182, ball_dir: 11.7266}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 9.9395, ball_dir: -8.0527}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 6.9425, ball_dir: -19.1362}
  - {x: 0.5, y: -2.0, accel: 0.968329, body_dir: 7.2772, ball_dir: -22.0889}
  - {x: 0.5, y: 2.0, accel: 0.971694, body_dir: 28.9679, ball_dir: 22.9896}
  - {x: 0.5, y: 4.0, accel: 0.996167, body_dir: 14.0263, ball_dir: 19.3303}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 16.0252, ball_dir: 11.0248}
  - {x: 2.0, y: -7.0, accel: 0.997526, body_dir: 5.3903, ball_dir: -5.2137}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 15.5429, ball_dir: -25.7069}
  - {x: 2.0, y: -2.0, accel: 0.984391, body_dir: 5.8093, ball_dir: -24.1674}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 21.5917, ball_dir: 27.3361}
  - {x: 2.0, y: 4.0, accel: 0.984472, body_dir: 13.7216, ball_dir: 31.1556}
  - {x: 2.0, y: 7.0, accel: 0.962843, body_dir: 6.4818, ball_dir: 2.3613}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 9.4242, ball_dir: -5.387}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 8.8448, ball_dir: -21.6695}
  - {x: 4.0, y: -2.0, accel: 0.982253, body_dir: 5.0573, ball_dir: -15.524}
  - {x: 4.0, y: 2.0, accel: 0.975798, body_dir: 9.3943, ball_dir: 10.1857}
  - {x: 4.0, y: 4.0, accel: 0.998723, body_dir: 14.3359, ball_dir: 15.5574}
  - {x: 4.0, y: 7.0, accel: 0.970201, body_dir: 12.2334, ball_dir: -0.5427}
  - {x: 7.0, y: -7.0, accel: 0.975905, body_dir: 13.9254, ball_dir: 6.2817}
  - {x: 7.0, y: -4.0, accel: 0.98081, body_dir: 13.7664, ball_dir: -7.6428}
  - {x: 7.0, y: -2.0, accel: 0.999277, body_dir: 14.7788, ball_dir: -3.1902}
  - {x: 7.0, y: 2.0, accel: 0.999894, body_dir: 13.0973, ball_dir: 2.765}
  - {x: 7.0, y: 4.0, accel: 0.99293, body_dir: 20.3653, ball_dir: 6.0702}
  - {x: 7.0, y: 7.0, accel: 0.948976, body_dir: 12.3603, ball_dir: 0.1495}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 23.2945, ball_dir: -1.3876}
  - {x: -9.0, y: 0.0, accel: 0.999953, body_dir: 26.5499, ball_dir: 2.8905}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 30.9974, ball_dir: 15.6089}
  - {x: -4.0, y: 0.0, accel: 0.995372, body_dir: 35.1494, ball_dir: 19.2927}
  - {x: -2.5, y: 0.0, accel: 0.887224, body_dir: 34.1047, ball_dir: 17.0358}
  - {x: -1.2, y: 0.0, accel: 0.863624, body_dir: 45.7458, ball_dir: 30.9936}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 24.6688, ball_dir: -19.9063}
  - {x: 4.0, y: 0.0, accel: 0.976944, body_dir: 26.0754, ball_dir: -8.0589}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 21.1674, ball_dir: -2.617}
- obstacle: [15.0, 14.0]
  metadata:
    cell: 23
    best_fitness: 0.7284062078252622
    seed_fitness: 0.4941415869394177
    kept: GA rank 2
    validation_score: 0.8987832969731936
    seed_validation_score: 0.7136815731420202
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.983643, body_dir: -46.4903, ball_dir: 0.7586}
  - {x: -12.0, y: -4.0, accel: 0.957348, body_dir: -45.7637, ball_dir: -0.5805}
  - {x: -12.0, y: -2.0, accel: 0.997441, body_dir: -56.861, ball_dir: -3.0021}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -49.8523, ball_dir: -0.7607}
  - {x: -12.0, y: 4.0, accel: 0.980689, body_dir: -45.1566, ball_dir: 3.2384}
  - {x: -12.0, y: 7.0, accel: 0.978527, body_dir: -53.1944, ball_dir: 3.4538}
  - {x: -9.0, y: -7.0, accel: 0.980164, body_dir: -34.0759, ball_dir: 6.9345}
  - {x: -9.0, y: -4.0, accel: 0.983477, body_dir: -39.3268, ball_dir: 7.666}
  - {x: -9.0, y: -2.0, accel: 0.957954, body_dir: -51.6889, ball_dir: 1.1284}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -45.2282, ball_dir: 6.1494}
  - {x: -9.0, y: 4.0, accel: 0.990315, body_dir: -53.9975, ball_dir: 3.8367}
  - {x: -9.0, y: 7.0, accel: 0.993806, body_dir: -43.2493, ball_dir: -0.31}
  - {x: -6.0, y: -7.0, accel: 0.994831, body_dir: -48.237, ball_dir: -3.4104}
  - {x: -6.0, y: -4.0, accel: 0.982785, body_dir: -42.6007, ball_dir: -9.3393}
  - {x: -6.0, y: -2.0, accel: 0.996871, body_dir: -45.1471, ball_dir: 0.7674}
  - {x: -6.0, y: 2.0, accel: 0.971144, body_dir: -48.6236, ball_dir: 5.9718}
  - {x: -6.0, y: 4.0, accel: 0.94397, body_dir: -47.6865, ball_dir: 5.1313}
  - {x: -6.0, y: 7.0, accel: 0.986427, body_dir: -48.1077, ball_dir: -5.5531}
  - {x: -4.0, y: -7.0, accel: 0.970621, body_dir: -42.0285, ball_dir: 4.5226}
  - {x: -4.0, y: -4.0, accel: 0.953151, body_dir: -50.9812, ball_dir: -8.3252}
  - {x: -4.0, y: -2.0, accel: 0.973382, body_dir: -60.8429, ball_dir: -4.3814}
  - {x: -4.0, y: 2.0, accel: 0.940932, body_dir: -46.0986, ball_dir: 6.193}
  - {x: -4.0, y: 4.0, accel: 0.966121, body_dir: -45.0365, ball_dir: 2.0633}
  - {x: -4.0, y: 7.0, accel: 0.982374, body_dir: -42.9888, ball_dir: 5.0046}
  - {x: -2.5, y: -7.0, accel: 0.979473, body_dir: -40.7456, ball_dir: -8.2357}
  - {x: -2.5, y: -4.0, accel: 0.958134, body_dir: -48.7405, ball_dir: -7.4838}
  - {x: -2.5, y: -2.0, accel: 0.948829, body_dir: -52.9768, ball_dir: -6.0289}
  - {x: -2.5, y: 2.0, accel: 0.918807, body_dir: -50.8034, ball_dir: 11.0566}
  - {x: -2.5, y: 4.0, accel: 0.931433, body_dir: -56.1034, ball_dir: 9.5262}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -44.4496, ball_dir: -0.1304}
  - {x: -1.0, y: -7.0, accel: 0.945478, body_dir: -48.5778, ball_dir: -0.8538}
  - {x: -1.0, y: -4.0, accel: 0.971282, body_dir: -39.1054, ball_dir: -14.8167}
  - {x: -1.0, y: -2.0, accel: 0.888398, body_dir: -53.202, ball_dir: -10.6349}
  - {x: -1.0, y: 2.0, accel: 0.926406, body_dir: -43.8396, ball_dir: 2.7949}
  - {x: -1.0, y: 4.0, accel: 0.981448, body_dir: -49.7872, ball_dir: 2.9464}
  - {x: -1.0, y: 7.0, accel: 0.975565, body_dir: -54.8289, ball_dir: 11.5154}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -53.9658, ball_dir: -3.7003}
  - {x: 0.5, y: -4.0, accel: 0.955011, body_dir: -45.9006, ball_dir: -12.6325}
  - {x: 0.5, y: -2.0, accel: 0.98077, body_dir: -42.5924, ball_dir: -0.9634}
  - {x: 0.5, y: 2.0, accel: 0.974428, body_dir: -32.4854, ball_dir: 18.0084}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -38.425, ball_dir: 3.761}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -48.853, ball_dir: 2.547}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -46.4066, ball_dir: -9.7411}
  - {x: 2.0, y: -4.0, accel: 0.955271, body_dir: -41.5468, ball_dir: -10.5735}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -51.3818, ball_dir: -6.5748}
  - {x: 2.0, y: 2.0, accel: 0.951486, body_dir: -43.1222, ball_dir: 12.4791}
  - {x: 2.0, y: 4.0, accel: 0.951922, body_dir: -46.6369, ball_dir: 14.0099}
  - {x: 2.0, y: 7.0, accel: 0.961098, body_dir: -39.8642, ball_dir: 1.9294}
  - {x: 4.0, y: -7.0, accel: 0.989157, body_dir: -44.5433, ball_dir: -3.6999}
  - {x: 4.0, y: -4.0, accel: 0.953478, body_dir: -43.9152, ball_dir: -1.6429}
  - {x: 4.0, y: -2.0, accel: 0.996959, body_dir: -45.5538, ball_dir: -0.0478}
  - {x: 4.0, y: 2.0, accel: 0.976091, body_dir: -43.1193, ball_dir: 8.74}
  - {x: 4.0, y: 4.0, accel: 0.959924, body_dir: -47.8504, ball_dir: 11.3872}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -46.4777, ball_dir: -6.2772}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -36.6662, ball_dir: 3.4553}
  - {x: 7.0, y: -4.0, accel: 0.99126, body_dir: -42.9147, ball_dir: -9.936}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -54.3839, ball_dir: -3.3069}
  - {x: 7.0, y: 2.0, accel: 0.974202, body_dir: -31.1581, ball_dir: 0.8907}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -45.5075, ball_dir: 7.9738}
  - {x: 7.0, y: 7.0, accel: 0.954577, body_dir: -47.5724, ball_dir: -0.3307}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -36.7365, ball_dir: 7.1394}
  - {x: -9.0, y: 0.0, accel: 0.992804, body_dir: -47.9122, ball_dir: 0.9379}
  - {x: -6.0, y: 0.0, accel: 0.937773, body_dir: -47.8584, ball_dir: 0.6887}
  - {x: -4.0, y: 0.0, accel: 0.998405, body_dir: -38.4475, ball_dir: 12.6764}
  - {x: -2.5, y: 0.0, accel: 0.904412, body_dir: -38.0868, ball_dir: 16.1035}
  - {x: -1.2, y: 0.0, accel: 0.816432, body_dir: -29.3844, ball_dir: 2.7362}
  - {x: 1.5, y: 0.0, accel: 0.967741, body_dir: -42.5699, ball_dir: -15.0921}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -42.8643, ball_dir: -14.4829}
  - {x: 7.0, y: 0.0, accel: 0.984157, body_dir: -52.9693, ball_dir: 1.7482}
- obstacle: [15.0, 28.0]
  metadata:
    cell: 24
    best_fitness: 0.7022318670331114
    seed_fitness: 0.4185163027733195
    kept: GA rank 3
    validation_score: 0.9195478887744085
    seed_validation_score: 0.5277976536753838
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.998008, body_dir: -48.7698, ball_dir: 3.1993}
  - {x: -12.0, y: -4.0, accel: 0.987986, body_dir: -44.5043, ball_dir: 0.1746}
  - {x: -12.0, y: -2.0, accel: 0.980057, body_dir: -56.7439, ball_dir: 5.2235}
  - {x: -12.0, y: 2.0, accel: 0.99017, body_dir: -46.6897, ball_dir: 0.815}
  - {x: -12.0, y: 4.0, accel: 0.967766, body_dir: -48.6489, ball_dir: 2.6408}
  - {x: -12.0, y: 7.0, accel: 0.98522, body_dir: -50.0347, ball_dir: 0.6343}
  - {x: -9.0, y: -7.0, accel: 0.990317, body_dir: -48.7499, ball_dir: -2.7893}
  - {x: -9.0, y: -4.0, accel: 0.955795, body_dir: -44.8584, ball_dir: -0.812}
  - {x: -9.0, y: -2.0, accel: 0.984394, body_dir: -55.631, ball_dir: -1.3023}
  - {x: -9.0, y: 2.0, accel: 0.999061, body_dir: -45.6808, ball_dir: 2.5112}
  - {x: -9.0, y: 4.0, accel: 0.986797, body_dir: -51.3708, ball_dir: 1.959}
  - {x: -9.0, y: 7.0, accel: 0.976958, body_dir: -51.4519, ball_dir: -4.7933}
  - {x: -6.0, y: -7.0, accel: 0.976826, body_dir: -48.6659, ball_dir: 0.66}
  - {x: -6.0, y: -4.0, accel: 0.980684, body_dir: -48.9076, ball_dir: -7.5716}
  - {x: -6.0, y: -2.0, accel: 0.996841, body_dir: -61.3342, ball_dir: -7.5926}
  - {x: -6.0, y: 2.0, accel: 0.995567, body_dir: -42.7793, ball_dir: 2.282}
  - {x: -6.0, y: 4.0, accel: 0.982764, body_dir: -47.5841, ball_dir: 3.5422}
  - {x: -6.0, y: 7.0, accel: 0.986771, body_dir: -51.371, ball_dir: 3.9846}
  - {x: -4.0, y: -7.0, accel: 0.994494, body_dir: -48.3047, ball_dir: -7.9407}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -42.6555, ball_dir: -7.9161}
  - {x: -4.0, y: -2.0, accel: 0.982038, body_dir: -54.6235, ball_dir: -13.4603}
  - {x: -4.0, y: 2.0, accel: 0.978287, body_dir: -47.4099, ball_dir: 11.8168}
  - {x: -4.0, y: 4.0, accel: 0.979787, body_dir: -50.2518, ball_dir: 4.9698}
  - {x: -4.0, y: 7.0, accel: 0.999316, body_dir: -50.8997, ball_dir: -2.4991}
  - {x: -2.5, y: -7.0, accel: 0.968625, body_dir: -48.0339, ball_dir: -5.2203}
  - {x: -2.5, y: -4.0, accel: 0.976042, body_dir: -47.632, ball_dir: -11.1483}
  - {x: -2.5, y: -2.0, accel: 0.972225, body_dir: -55.4439, ball_dir: -16.6529}
  - {x: -2.5, y: 2.0, accel: 0.95246, body_dir: -40.3923, ball_dir: 15.5616}
  - {x: -2.5, y: 4.0, accel: 0.98874, body_dir: -50.3722, ball_dir: 13.0104}
  - {x: -2.5, y: 7.0, accel: 0.96951, body_dir: -44.4839, ball_dir: 6.6932}
  - {x: -1.0, y: -7.0, accel: 0.991854, body_dir: -49.7835, ball_dir: -4.5441}
  - {x: -1.0, y: -4.0, accel: 0.975259, body_dir: -44.9881, ball_dir: -9.9779}
  - {x: -1.0, y: -2.0, accel: 0.909437, body_dir: -58.312, ball_dir: -19.9697}
  - {x: -1.0, y: 2.0, accel: 0.898829, body_dir: -37.1591, ball_dir: 19.4844}
  - {x: -1.0, y: 4.0, accel: 0.947344, body_dir: -50.5203, ball_dir: 17.8081}
  - {x: -1.0, y: 7.0, accel: 0.987761, body_dir: -54.797, ball_dir: 4.7041}
  - {x: 0.5, y: -7.0, accel: 0.986228, body_dir: -51.2489, ball_dir: -4.1541}
  - {x: 0.5, y: -4.0, accel: 0.987084, body_dir: -54.051, ball_dir: -17.5927}
  - {x: 0.5, y: -2.0, accel: 0.9885, body_dir: -57.9509, ball_dir: -22.1549}
  - {x: 0.5, y: 2.0, accel: 0.982179, body_dir: -40.8806, ball_dir: 22.013}
  - {x: 0.5, y: 4.0, accel: 0.986988, body_dir: -47.4869, ball_dir: 19.1939}
  - {x: 0.5, y: 7.0, accel: 0.971404, body_dir: -45.1931, ball_dir: 11.0654}
  - {x: 2.0, y: -7.0, accel: 0.994783, body_dir: -48.6746, ball_dir: -6.3106}
  - {x: 2.0, y: -4.0, accel: 0.988119, body_dir: -45.2081, ball_dir: -11.8373}
  - {x: 2.0, y: -2.0, accel: 0.985674, body_dir: -48.2112, ball_dir: -21.0409}
  - {x: 2.0, y: 2.0, accel: 0.972539, body_dir: -48.3693, ball_dir: 23.0951}
  - {x: 2.0, y: 4.0, accel: 0.996672, body_dir: -50.1893, ball_dir: 15.9907}
  - {x: 2.0, y: 7.0, accel: 0.989195, body_dir: -49.9396, ball_dir: 8.7085}
  - {x: 4.0, y: -7.0, accel: 0.988801, body_dir: -49.2255, ball_dir: -0.9668}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: -48.7916, ball_dir: -7.7941}
  - {x: 4.0, y: -2.0, accel: 0.976426, body_dir: -51.3922, ball_dir: -7.5048}
  - {x: 4.0, y: 2.0, accel: 0.99426, body_dir: -43.7825, ball_dir: 10.1138}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -46.4668, ball_dir: 5.3513}
  - {x: 4.0, y: 7.0, accel: 0.980186, body_dir: -46.8533, ball_dir: 1.8331}
  - {x: 7.0, y: -7.0, accel: 0.991904, body_dir: -45.4581, ball_dir: -0.3757}
  - {x: 7.0, y: -4.0, accel: 0.993939, body_dir: -46.2249, ball_dir: -3.8234}
  - {x: 7.0, y: -2.0, accel: 0.969376, body_dir: -46.9457, ball_dir: -5.5374}
  - {x: 7.0, y: 2.0, accel: 0.980459, body_dir: -50.3371, ball_dir: 3.5474}
  - {x: 7.0, y: 4.0, accel: 0.980576, body_dir: -48.2947, ball_dir: 1.2463}
  - {x: 7.0, y: 7.0, accel: 0.990675, body_dir: -48.7453, ball_dir: 3.7155}
  - {x: -12.0, y: 0.0, accel: 0.985503, body_dir: -48.1088, ball_dir: -3.0588}
  - {x: -9.0, y: 0.0, accel: 0.976467, body_dir: -39.3941, ball_dir: 4.678}
  - {x: -6.0, y: 0.0, accel: 0.99182, body_dir: -36.1771, ball_dir: 6.2914}
  - {x: -4.0, y: 0.0, accel: 0.967079, body_dir: -33.0369, ball_dir: 15.4431}
  - {x: -2.5, y: 0.0, accel: 0.93287, body_dir: -23.1813, ball_dir: 17.4792}
  - {x: -1.2, y: 0.0, accel: 0.881094, body_dir: -28.245, ball_dir: 24.3979}
  - {x: 1.5, y: 0.0, accel: 0.98694, body_dir: -36.6135, ball_dir: -20.5418}
  - {x: 4.0, y: 0.0, accel: 0.996836, body_dir: -46.2159, ball_dir: -5.3135}
  - {x: 7.0, y: 0.0, accel: 0.994921, body_dir: -50.098, ball_dir: 2.0795}
- obstacle: [30.0, -28.0]
  metadata:
    cell: 25
    best_fitness: 0.701319047701355
    seed_fitness: 0.5337493926140008
    kept: GA rank 3
    validation_score: 0.8300344901908562
    seed_validation_score: 0.813259256514017
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.988723, body_dir: 28.8426, ball_dir: -2.0944}
  - {x: -12.0, y: -4.0, accel: 0.963764, body_dir: 22.7263, ball_dir: 0.2732}
  - {x: -12.0, y: -2.0, accel: 0.964817, body_dir: 19.1388, ball_dir: -3.3085}
  - {x: -12.0, y: 2.0, accel: 0.994334, body_dir: 25.9863, ball_dir: -0.3559}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 24.9476, ball_dir: 4.1166}
  - {x: -12.0, y: 7.0, accel: 0.989408, body_dir: 29.2766, ball_dir: -5.1181}
  - {x: -9.0, y: -7.0, accel: 0.999736, body_dir: 32.3116, ball_dir: -0.7529}
  - {x: -9.0, y: -4.0, accel: 0.976649, body_dir: 21.3072, ball_dir: 6.3614}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 15.0362, ball_dir: 8.528}
  - {x: -9.0, y: 2.0, accel: 0.982782, body_dir: 36.6783, ball_dir: 1.4099}
  - {x: -9.0, y: 4.0, accel: 0.993806, body_dir: 20.7873, ball_dir: -5.8013}
  - {x: -9.0, y: 7.0, accel: 0.984676, body_dir: 33.3058, ball_dir: 2.7339}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 25.845, ball_dir: 7.4791}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 20.0896, ball_dir: -11.4444}
  - {x: -6.0, y: -2.0, accel: 0.99316, body_dir: 13.2956, ball_dir: -12.0885}
  - {x: -6.0, y: 2.0, accel: 0.963996, body_dir: 23.4001, ball_dir: 6.8878}
  - {x: -6.0, y: 4.0, accel: 0.984213, body_dir: 18.5042, ball_dir: 6.6137}
  - {x: -6.0, y: 7.0, accel: 0.993205, body_dir: 26.9502, ball_dir: 2.5248}
  - {x: -4.0, y: -7.0, accel: 0.938917, body_dir: 26.9017, ball_dir: -15.969}
  - {x: -4.0, y: -4.0, accel: 0.970619, body_dir: 21.8188, ball_dir: -17.7271}
  - {x: -4.0, y: -2.0, accel: 0.931214, body_dir: 9.7264, ball_dir: -40.7596}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 38.4908, ball_dir: 32.462}
  - {x: -4.0, y: 4.0, accel: 0.982458, body_dir: 18.0504, ball_dir: 2.2528}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 26.654, ball_dir: 5.7848}
  - {x: -2.5, y: -7.0, accel: 0.984409, body_dir: 28.4695, ball_dir: -11.3747}
  - {x: -2.5, y: -4.0, accel: 0.970211, body_dir: 22.783, ball_dir: -22.5369}
  - {x: -2.5, y: -2.0, accel: 0.972654, body_dir: -1.4489, ball_dir: -28.0108}
  - {x: -2.5, y: 2.0, accel: 0.968636, body_dir: 32.9483, ball_dir: 44.5353}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 22.2198, ball_dir: 29.1545}
  - {x: -2.5, y: 7.0, accel: 0.979984, body_dir: 25.8805, ball_dir: 8.5783}
  - {x: -1.0, y: -7.0, accel: 0.998515, body_dir: 13.048, ball_dir: -12.4943}
  - {x: -1.0, y: -4.0, accel: 0.973574, body_dir: 17.3236, ball_dir: -27.2853}
  - {x: -1.0, y: -2.0, accel: 0.869921, body_dir: 7.2579, ball_dir: -33.3096}
  - {x: -1.0, y: 2.0, accel: 0.925169, body_dir: 45.1153, ball_dir: 38.1547}
  - {x: -1.0, y: 4.0, accel: 0.963073, body_dir: 24.4752, ball_dir: 34.6394}
  - {x: -1.0, y: 7.0, accel: 0.945122, body_dir: 23.1478, ball_dir: 8.5994}
  - {x: 0.5, y: -7.0, accel: 0.983204, body_dir: 33.0957, ball_dir: -6.8721}
  - {x: 0.5, y: -4.0, accel: 0.939762, body_dir: 26.7044, ball_dir: -36.852}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 8.3811, ball_dir: -51.7942}
  - {x: 0.5, y: 2.0, accel: 0.979969, body_dir: 32.7727, ball_dir: 50.7096}
  - {x: 0.5, y: 4.0, accel: 0.99684, body_dir: 21.3835, ball_dir: 30.5059}
  - {x: 0.5, y: 7.0, accel: 0.956541, body_dir: 20.8924, ball_dir: 3.4635}
  - {x: 2.0, y: -7.0, accel: 0.995591, body_dir: 20.6412, ball_dir: -8.5041}
  - {x: 2.0, y: -4.0, accel: 0.954046, body_dir: 27.5323, ball_dir: -22.7308}
  - {x: 2.0, y: -2.0, accel: 0.986155, body_dir: 4.6676, ball_dir: -33.4185}
  - {x: 2.0, y: 2.0, accel: 0.983311, body_dir: 27.6642, ball_dir: 47.9842}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 37.1543, ball_dir: 31.2719}
  - {x: 2.0, y: 7.0, accel: 0.931464, body_dir: 27.8172, ball_dir: 19.9949}
  - {x: 4.0, y: -7.0, accel: 0.973492, body_dir: 37.9295, ball_dir: 1.0334}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 21.8669, ball_dir: -20.9512}
  - {x: 4.0, y: -2.0, accel: 0.975698, body_dir: 20.2263, ball_dir: -13.2219}
  - {x: 4.0, y: 2.0, accel: 0.989942, body_dir: 32.7913, ball_dir: 19.4666}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 26.5465, ball_dir: 7.9232}
  - {x: 4.0, y: 7.0, accel: 0.936048, body_dir: 29.5806, ball_dir: 8.203}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 16.2396, ball_dir: -1.4405}
  - {x: 7.0, y: -4.0, accel: 0.975351, body_dir: 25.1824, ball_dir: -16.3301}
  - {x: 7.0, y: -2.0, accel: 0.96033, body_dir: 30.8994, ball_dir: -18.8288}
  - {x: 7.0, y: 2.0, accel: 0.971878, body_dir: 22.6049, ball_dir: 1.0416}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 20.713, ball_dir: 5.5256}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 25.3658, ball_dir: -12.3283}
  - {x: -12.0, y: 0.0, accel: 0.979876, body_dir: 32.986, ball_dir: -5.5787}
  - {x: -9.0, y: 0.0, accel: 0.995093, body_dir: 43.413, ball_dir: 9.9546}
  - {x: -6.0, y: 0.0, accel: 0.957974, body_dir: 45.0912, ball_dir: 21.0078}
  - {x: -4.0, y: 0.0, accel: 0.939636, body_dir: 63.4241, ball_dir: 37.3981}
  - {x: -2.5, y: 0.0, accel: 0.92819, body_dir: 65.8207, ball_dir: 35.4572}
  - {x: -1.2, y: 0.0, accel: 0.84746, body_dir: 66.8014, ball_dir: 46.1285}
  - {x: 1.5, y: 0.0, accel: 0.990805, body_dir: 44.4835, ball_dir: -39.5973}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 45.1901, ball_dir: -15.7574}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 26.8001, ball_dir: 1.3499}
- obstacle: [30.0, -14.0]
  metadata:
    cell: 26
    best_fitness: 0.7257057487017698
    seed_fitness: 0.6308094473061103
    kept: GA rank 2
    validation_score: 0.8878289637646126
    seed_validation_score: 0.7851400600297173
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.979444, body_dir: 45.1079, ball_dir: 1.9751}
  - {x: -12.0, y: -4.0, accel: 0.987893, body_dir: 34.4395, ball_dir: 3.5037}
  - {x: -12.0, y: -2.0, accel: 0.943368, body_dir: 33.8125, ball_dir: -0.3677}
  - {x: -12.0, y: 2.0, accel: 0.997193, body_dir: 46.7713, ball_dir: -1.5643}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 42.0712, ball_dir: -1.9694}
  - {x: -12.0, y: 7.0, accel: 0.953161, body_dir: 43.0278, ball_dir: 1.6006}
  - {x: -9.0, y: -7.0, accel: 0.95945, body_dir: 48.114, ball_dir: -2.5941}
  - {x: -9.0, y: -4.0, accel: 0.968188, body_dir: 42.2619, ball_dir: 1.1972}
  - {x: -9.0, y: -2.0, accel: 0.993065, body_dir: 37.5113, ball_dir: 3.5861}
  - {x: -9.0, y: 2.0, accel: 0.990097, body_dir: 48.1321, ball_dir: 6.9001}
  - {x: -9.0, y: 4.0, accel: 0.978047, body_dir: 43.7754, ball_dir: -0.2785}
  - {x: -9.0, y: 7.0, accel: 0.98718, body_dir: 42.8381, ball_dir: 0.983}
  - {x: -6.0, y: -7.0, accel: 0.990084, body_dir: 49.7605, ball_dir: 2.6476}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 45.7226, ball_dir: -10.8722}
  - {x: -6.0, y: -2.0, accel: 0.966757, body_dir: 35.9512, ball_dir: -5.647}
  - {x: -6.0, y: 2.0, accel: 0.979075, body_dir: 50.5742, ball_dir: 5.16}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 46.891, ball_dir: 11.6107}
  - {x: -6.0, y: 7.0, accel: 0.99606, body_dir: 39.6165, ball_dir: 5.898}
  - {x: -4.0, y: -7.0, accel: 0.998663, body_dir: 35.6222, ball_dir: -1.7671}
  - {x: -4.0, y: -4.0, accel: 0.997878, body_dir: 40.6087, ball_dir: -7.9501}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 32.9361, ball_dir: -15.6424}
  - {x: -4.0, y: 2.0, accel: 0.952904, body_dir: 40.7871, ball_dir: 15.332}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 46.1738, ball_dir: 12.5688}
  - {x: -4.0, y: 7.0, accel: 0.977961, body_dir: 41.4902, ball_dir: 7.9786}
  - {x: -2.5, y: -7.0, accel: 0.975576, body_dir: 40.1021, ball_dir: -4.9757}
  - {x: -2.5, y: -4.0, accel: 0.984924, body_dir: 44.8268, ball_dir: -9.0048}
  - {x: -2.5, y: -2.0, accel: 0.928838, body_dir: 25.755, ball_dir: -17.3173}
  - {x: -2.5, y: 2.0, accel: 0.980375, body_dir: 50.5663, ball_dir: 15.7402}
  - {x: -2.5, y: 4.0, accel: 0.989087, body_dir: 41.9304, ball_dir: 11.0468}
  - {x: -2.5, y: 7.0, accel: 0.97452, body_dir: 44.0133, ball_dir: 6.2088}
  - {x: -1.0, y: -7.0, accel: 0.982393, body_dir: 44.1961, ball_dir: -2.6022}
  - {x: -1.0, y: -4.0, accel: 0.972758, body_dir: 47.1077, ball_dir: -21.6926}
  - {x: -1.0, y: -2.0, accel: 0.874325, body_dir: 34.6839, ball_dir: -19.9152}
  - {x: -1.0, y: 2.0, accel: 0.942703, body_dir: 47.1457, ball_dir: 17.5541}
  - {x: -1.0, y: 4.0, accel: 0.976461, body_dir: 38.5059, ball_dir: 16.2969}
  - {x: -1.0, y: 7.0, accel: 0.978789, body_dir: 50.4526, ball_dir: -0.5378}
  - {x: 0.5, y: -7.0, accel: 0.984588, body_dir: 41.6678, ball_dir: -12.375}
  - {x: 0.5, y: -4.0, accel: 0.994776, body_dir: 41.0321, ball_dir: -23.2368}
  - {x: 0.5, y: -2.0, accel: 0.973675, body_dir: 37.6425, ball_dir: -17.0528}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 51.7204, ball_dir: 23.0407}
  - {x: 0.5, y: 4.0, accel: 0.976316, body_dir: 40.2411, ball_dir: 15.2862}
  - {x: 0.5, y: 7.0, accel: 0.989019, body_dir: 33.2447, ball_dir: 5.3682}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 35.0598, ball_dir: -4.6106}
  - {x: 2.0, y: -4.0, accel: 0.948045, body_dir: 40.0121, ball_dir: -18.6846}
  - {x: 2.0, y: -2.0, accel: 0.995027, body_dir: 38.3171, ball_dir: -20.6374}
  - {x: 2.0, y: 2.0, accel: 0.981539, body_dir: 52.8295, ball_dir: 26.7023}
  - {x: 2.0, y: 4.0, accel: 0.999471, body_dir: 43.6039, ball_dir: 14.7148}
  - {x: 2.0, y: 7.0, accel: 0.985533, body_dir: 47.3395, ball_dir: 9.1599}
  - {x: 4.0, y: -7.0, accel: 0.996717, body_dir: 40.4065, ball_dir: -5.3094}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 38.4921, ball_dir: -4.2507}
  - {x: 4.0, y: -2.0, accel: 0.969357, body_dir: 38.5581, ball_dir: -6.3665}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 42.6485, ball_dir: 15.0292}
  - {x: 4.0, y: 4.0, accel: 0.989207, body_dir: 39.5465, ball_dir: 7.8689}
  - {x: 4.0, y: 7.0, accel: 0.976407, body_dir: 42.9504, ball_dir: 7.0292}
  - {x: 7.0, y: -7.0, accel: 0.981161, body_dir: 36.9974, ball_dir: -1.7827}
  - {x: 7.0, y: -4.0, accel: 0.982353, body_dir: 39.3875, ball_dir: -2.5186}
  - {x: 7.0, y: -2.0, accel: 0.985979, body_dir: 41.0732, ball_dir: -4.8908}
  - {x: 7.0, y: 2.0, accel: 0.983556, body_dir: 39.5604, ball_dir: -3.2675}
  - {x: 7.0, y: 4.0, accel: 0.994066, body_dir: 42.2226, ball_dir: 6.619}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 38.8741, ball_dir: 1.8062}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 51.8295, ball_dir: 5.0847}
  - {x: -9.0, y: 0.0, accel: 0.985915, body_dir: 51.8711, ball_dir: 3.7206}
  - {x: -6.0, y: 0.0, accel: 0.985667, body_dir: 58.985, ball_dir: 6.136}
  - {x: -4.0, y: 0.0, accel: 0.962301, body_dir: 55.8025, ball_dir: 15.8474}
  - {x: -2.5, y: 0.0, accel: 0.946806, body_dir: 60.8016, ball_dir: 26.3989}
  - {x: -1.2, y: 0.0, accel: 0.862907, body_dir: 59.4048, ball_dir: 22.0179}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 54.8821, ball_dir: -22.2459}
  - {x: 4.0, y: 0.0, accel: 0.986804, body_dir: 45.6643, ball_dir: -9.8817}
  - {x: 7.0, y: 0.0, accel: 0.96179, body_dir: 35.6911, ball_dir: 4.6485}
- obstacle: [30.0, 0.0]
  metadata:
    cell: 27
    best_fitness: 0.6992130643459928
    seed_fitness: 0.5632491653998114
    kept: GA rank 1
    validation_score: 0.785839910929801
    seed_validation_score: 0.7703901014133141
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -2.4854, ball_dir: 6.1157}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -13.6201, ball_dir: -16.8661}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 13.8037, ball_dir: 8.5516}
  - {x: -12.0, y: 2.0, accel: 0.973, body_dir: 5.1977, ball_dir: -9.1291}
  - {x: -12.0, y: 4.0, accel: 0.992652, body_dir: -8.9415, ball_dir: -9.8018}
  - {x: -12.0, y: 7.0, accel: 0.945698, body_dir: 2.033, ball_dir: -13.0523}
  - {x: -9.0, y: -7.0, accel: 0.902981, body_dir: -14.1622, ball_dir: -12.9464}
  - {x: -9.0, y: -4.0, accel: 0.911787, body_dir: -9.1917, ball_dir: 6.1326}
  - {x: -9.0, y: -2.0, accel: 0.968117, body_dir: -7.6382, ball_dir: -15.4246}
  - {x: -9.0, y: 2.0, accel: 0.982145, body_dir: -5.1148, ball_dir: -3.2613}
  - {x: -9.0, y: 4.0, accel: 0.973693, body_dir: 18.5512, ball_dir: -10.878}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -5.4456, ball_dir: -4.3834}
  - {x: -6.0, y: -7.0, accel: 0.948738, body_dir: 8.1711, ball_dir: 3.0447}
  - {x: -6.0, y: -4.0, accel: 0.99232, body_dir: -2.684, ball_dir: -5.1161}
  - {x: -6.0, y: -2.0, accel: 0.968471, body_dir: -20.0574, ball_dir: -12.4801}
  - {x: -6.0, y: 2.0, accel: 0.926843, body_dir: 17.1147, ball_dir: 19.4685}
  - {x: -6.0, y: 4.0, accel: 0.951999, body_dir: 13.0291, ball_dir: 7.0487}
  - {x: -6.0, y: 7.0, accel: 0.953509, body_dir: -7.7861, ball_dir: 3.9326}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -11.766, ball_dir: 4.5558}
  - {x: -4.0, y: -4.0, accel: 0.979655, body_dir: 12.5602, ball_dir: -22.2206}
  - {x: -4.0, y: -2.0, accel: 0.967369, body_dir: 0.8853, ball_dir: -7.8148}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 27.0066, ball_dir: 16.8357}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: -0.3244, ball_dir: 19.5209}
  - {x: -4.0, y: 7.0, accel: 0.973807, body_dir: -6.2088, ball_dir: 17.1853}
  - {x: -2.5, y: -7.0, accel: 0.966541, body_dir: 6.0393, ball_dir: -6.4838}
  - {x: -2.5, y: -4.0, accel: 0.984746, body_dir: -11.8392, ball_dir: -25.2049}
  - {x: -2.5, y: -2.0, accel: 0.90983, body_dir: -11.8293, ball_dir: -52.8884}
  - {x: -2.5, y: 2.0, accel: 1.0, body_dir: 14.6735, ball_dir: 43.1449}
  - {x: -2.5, y: 4.0, accel: 0.973938, body_dir: -7.5097, ball_dir: 19.2523}
  - {x: -2.5, y: 7.0, accel: 0.975824, body_dir: -22.6212, ball_dir: 25.4405}
  - {x: -1.0, y: -7.0, accel: 0.975906, body_dir: -0.4954, ball_dir: 3.9916}
  - {x: -1.0, y: -4.0, accel: 0.913846, body_dir: 5.0413, ball_dir: -16.5075}
  - {x: -1.0, y: -2.0, accel: 0.8691, body_dir: -17.0744, ball_dir: -34.8379}
  - {x: -1.0, y: 2.0, accel: 0.901365, body_dir: 5.0587, ball_dir: 48.6957}
  - {x: -1.0, y: 4.0, accel: 0.956772, body_dir: -10.8379, ball_dir: 40.2977}
  - {x: -1.0, y: 7.0, accel: 0.975491, body_dir: 21.4641, ball_dir: -2.0318}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -12.6558, ball_dir: -14.4041}
  - {x: 0.5, y: -4.0, accel: 0.961752, body_dir: 6.6332, ball_dir: -24.7145}
  - {x: 0.5, y: -2.0, accel: 0.944033, body_dir: -17.3476, ball_dir: -39.8255}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 7.0606, ball_dir: 46.0112}
  - {x: 0.5, y: 4.0, accel: 0.963657, body_dir: 9.6912, ball_dir: 23.6972}
  - {x: 0.5, y: 7.0, accel: 0.909373, body_dir: -13.1947, ball_dir: 8.1451}
  - {x: 2.0, y: -7.0, accel: 0.948398, body_dir: 7.7881, ball_dir: -21.8892}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 16.2154, ball_dir: -29.6666}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -5.7805, ball_dir: -47.382}
  - {x: 2.0, y: 2.0, accel: 0.911752, body_dir: 9.2123, ball_dir: 35.7812}
  - {x: 2.0, y: 4.0, accel: 0.937378, body_dir: -12.2215, ball_dir: 39.4614}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 11.63, ball_dir: 13.7581}
  - {x: 4.0, y: -7.0, accel: 0.96187, body_dir: -4.447, ball_dir: -8.9527}
  - {x: 4.0, y: -4.0, accel: 0.988841, body_dir: 1.7799, ball_dir: -18.2101}
  - {x: 4.0, y: -2.0, accel: 0.966469, body_dir: -5.9225, ball_dir: -17.999}
  - {x: 4.0, y: 2.0, accel: 0.917215, body_dir: -7.4137, ball_dir: 14.8289}
  - {x: 4.0, y: 4.0, accel: 0.977882, body_dir: 4.0118, ball_dir: 16.9188}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 1.3689, ball_dir: 7.3246}
  - {x: 7.0, y: -7.0, accel: 0.989258, body_dir: -18.1896, ball_dir: -7.0216}
  - {x: 7.0, y: -4.0, accel: 0.99978, body_dir: -10.681, ball_dir: 3.0342}
  - {x: 7.0, y: -2.0, accel: 0.924016, body_dir: 12.18, ball_dir: -5.1537}
  - {x: 7.0, y: 2.0, accel: 0.985063, body_dir: 3.9253, ball_dir: -12.724}
  - {x: 7.0, y: 4.0, accel: 0.949658, body_dir: -8.5691, ball_dir: 11.3926}
  - {x: 7.0, y: 7.0, accel: 0.986278, body_dir: 5.7018, ball_dir: 8.4111}
  - {x: -12.0, y: 0.0, accel: 0.932508, body_dir: 12.8961, ball_dir: -13.8603}
  - {x: -9.0, y: 0.0, accel: 0.986627, body_dir: 17.6896, ball_dir: 4.011}
  - {x: -6.0, y: 0.0, accel: 0.924542, body_dir: 33.8161, ball_dir: 1.1415}
  - {x: -4.0, y: 0.0, accel: 0.944948, body_dir: 36.8609, ball_dir: 30.6441}
  - {x: -2.5, y: 0.0, accel: 0.8929, body_dir: 35.0552, ball_dir: 42.3791}
  - {x: -1.2, y: 0.0, accel: 0.870605, body_dir: 37.7219, ball_dir: 40.5696}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 20.5902, ball_dir: -32.5192}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 7.7529, ball_dir: 4.5019}
  - {x: 7.0, y: 0.0, accel: 0.960869, body_dir: -4.1585, ball_dir: 7.1101}
- obstacle: [30.0, 14.0]
  metadata:
    cell: 28
    best_fitness: 0.6926358324419
    seed_fitness: 0.5490208086573694
    kept: GA rank 2
    validation_score: 0.8556589794262879
    seed_validation_score: 0.7609585480153062
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.971957, body_dir: -53.1712, ball_dir: 2.7285}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -39.0309, ball_dir: -2.5183}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: -38.3346, ball_dir: -3.4031}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -39.6285, ball_dir: 7.514}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: -45.0275, ball_dir: 1.4231}
  - {x: -12.0, y: 7.0, accel: 0.976327, body_dir: -48.1519, ball_dir: -4.937}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -38.566, ball_dir: 4.7407}
  - {x: -9.0, y: -4.0, accel: 0.993082, body_dir: -37.6487, ball_dir: 4.343}
  - {x: -9.0, y: -2.0, accel: 0.955714, body_dir: -36.3282, ball_dir: -1.888}
  - {x: -9.0, y: 2.0, accel: 0.960436, body_dir: -42.9991, ball_dir: -4.5519}
  - {x: -9.0, y: 4.0, accel: 0.98252, body_dir: -44.7095, ball_dir: -13.8949}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -39.5219, ball_dir: -4.8356}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -36.7212, ball_dir: -4.1004}
  - {x: -6.0, y: -4.0, accel: 0.971343, body_dir: -48.1645, ball_dir: -7.3299}
  - {x: -6.0, y: -2.0, accel: 0.999584, body_dir: -40.7563, ball_dir: -0.5698}
  - {x: -6.0, y: 2.0, accel: 0.993995, body_dir: -42.013, ball_dir: -0.8874}
  - {x: -6.0, y: 4.0, accel: 0.986415, body_dir: -34.8204, ball_dir: -2.8849}
  - {x: -6.0, y: 7.0, accel: 0.988256, body_dir: -41.7546, ball_dir: 3.2468}
  - {x: -4.0, y: -7.0, accel: 0.941649, body_dir: -36.3143, ball_dir: 2.3309}
  - {x: -4.0, y: -4.0, accel: 0.998776, body_dir: -39.1659, ball_dir: -1.9125}
  - {x: -4.0, y: -2.0, accel: 0.976268, body_dir: -35.8982, ball_dir: 7.2088}
  - {x: -4.0, y: 2.0, accel: 0.993257, body_dir: -45.5938, ball_dir: -12.7282}
  - {x: -4.0, y: 4.0, accel: 0.992887, body_dir: -37.5808, ball_dir: 1.2123}
  - {x: -4.0, y: 7.0, accel: 0.957715, body_dir: -40.1703, ball_dir: -1.2953}
  - {x: -2.5, y: -7.0, accel: 0.932154, body_dir: -35.4467, ball_dir: -0.8656}
  - {x: -2.5, y: -4.0, accel: 0.963669, body_dir: -41.4789, ball_dir: -2.9707}
  - {x: -2.5, y: -2.0, accel: 0.957523, body_dir: -43.5809, ball_dir: -9.0201}
  - {x: -2.5, y: 2.0, accel: 0.928529, body_dir: -39.0025, ball_dir: -0.1179}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: -37.3597, ball_dir: -3.2529}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -44.2533, ball_dir: -7.9797}
  - {x: -1.0, y: -7.0, accel: 0.968653, body_dir: -40.1145, ball_dir: 1.5002}
  - {x: -1.0, y: -4.0, accel: 0.956935, body_dir: -42.1707, ball_dir: -0.617}
  - {x: -1.0, y: -2.0, accel: 0.902437, body_dir: -46.4218, ball_dir: 4.8655}
  - {x: -1.0, y: 2.0, accel: 0.916571, body_dir: -40.4789, ball_dir: -2.6379}
  - {x: -1.0, y: 4.0, accel: 0.97727, body_dir: -38.9508, ball_dir: 7.3551}
  - {x: -1.0, y: 7.0, accel: 0.960846, body_dir: -29.8536, ball_dir: -5.1878}
  - {x: 0.5, y: -7.0, accel: 0.947923, body_dir: -47.6631, ball_dir: -4.2216}
  - {x: 0.5, y: -4.0, accel: 0.969863, body_dir: -33.0061, ball_dir: 0.4436}
  - {x: 0.5, y: -2.0, accel: 0.982759, body_dir: -46.1987, ball_dir: -2.4361}
  - {x: 0.5, y: 2.0, accel: 0.977454, body_dir: -41.5834, ball_dir: -2.8776}
  - {x: 0.5, y: 4.0, accel: 0.994318, body_dir: -45.2162, ball_dir: 3.1729}
  - {x: 0.5, y: 7.0, accel: 0.968283, body_dir: -37.7145, ball_dir: -2.4637}
  - {x: 2.0, y: -7.0, accel: 0.967985, body_dir: -35.4953, ball_dir: -0.2827}
  - {x: 2.0, y: -4.0, accel: 0.965852, body_dir: -49.3805, ball_dir: -0.0327}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -39.0745, ball_dir: -5.6782}
  - {x: 2.0, y: 2.0, accel: 0.970505, body_dir: -45.2184, ball_dir: -0.6909}
  - {x: 2.0, y: 4.0, accel: 0.99695, body_dir: -34.2955, ball_dir: 4.3272}
  - {x: 2.0, y: 7.0, accel: 0.957851, body_dir: -43.6816, ball_dir: 2.3021}
  - {x: 4.0, y: -7.0, accel: 0.983398, body_dir: -35.114, ball_dir: 2.2558}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: -43.8438, ball_dir: -2.5973}
  - {x: 4.0, y: -2.0, accel: 0.989858, body_dir: -44.7329, ball_dir: 8.0575}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -46.8395, ball_dir: -2.8716}
  - {x: 4.0, y: 4.0, accel: 0.977657, body_dir: -41.6573, ball_dir: -2.1821}
  - {x: 4.0, y: 7.0, accel: 0.982428, body_dir: -43.2978, ball_dir: 0.1075}
  - {x: 7.0, y: -7.0, accel: 0.968685, body_dir: -42.9775, ball_dir: 0.6017}
  - {x: 7.0, y: -4.0, accel: 0.993431, body_dir: -37.4581, ball_dir: 1.835}
  - {x: 7.0, y: -2.0, accel: 0.997104, body_dir: -34.2798, ball_dir: -3.2694}
  - {x: 7.0, y: 2.0, accel: 0.987825, body_dir: -41.8867, ball_dir: 4.3119}
  - {x: 7.0, y: 4.0, accel: 0.98897, body_dir: -41.7376, ball_dir: 2.0287}
  - {x: 7.0, y: 7.0, accel: 0.991259, body_dir: -35.5352, ball_dir: 3.2264}
  - {x: -12.0, y: 0.0, accel: 0.964975, body_dir: -34.562, ball_dir: 1.6255}
  - {x: -9.0, y: 0.0, accel: 0.951695, body_dir: -42.9543, ball_dir: -10.7482}
  - {x: -6.0, y: 0.0, accel: 0.993518, body_dir: -48.4609, ball_dir: -3.1794}
  - {x: -4.0, y: 0.0, accel: 0.939712, body_dir: -35.9255, ball_dir: 3.0362}
  - {x: -2.5, y: 0.0, accel: 0.920334, body_dir: -40.8217, ball_dir: 0.0168}
  - {x: -1.2, y: 0.0, accel: 0.889503, body_dir: -39.815, ball_dir: 2.0173}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: -40.1442, ball_dir: -3.0971}
  - {x: 4.0, y: 0.0, accel: 0.997561, body_dir: -47.8966, ball_dir: 0.5052}
  - {x: 7.0, y: 0.0, accel: 0.967075, body_dir: -46.2385, ball_dir: -0.796}
- obstacle: [30.0, 28.0]
  metadata:
    cell: 29
    best_fitness: 0.717747416978331
    seed_fitness: 0.4161894359393443
    kept: GA rank 2
    validation_score: 0.9104433282422129
    seed_validation_score: 0.5952054600605499
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.99084, body_dir: -47.8558, ball_dir: -2.8013}
  - {x: -12.0, y: -4.0, accel: 0.989619, body_dir: -50.3955, ball_dir: 1.924}
  - {x: -12.0, y: -2.0, accel: 0.976272, body_dir: -46.4028, ball_dir: 2.5124}
  - {x: -12.0, y: 2.0, accel: 0.990099, body_dir: -46.59, ball_dir: -1.4473}
  - {x: -12.0, y: 4.0, accel: 0.99465, body_dir: -47.7333, ball_dir: 0.9211}
  - {x: -12.0, y: 7.0, accel: 0.975574, body_dir: -49.798, ball_dir: -6.007}
  - {x: -9.0, y: -7.0, accel: 0.983166, body_dir: -50.1001, ball_dir: -3.2249}
  - {x: -9.0, y: -4.0, accel: 0.992072, body_dir: -43.9564, ball_dir: -4.7617}
  - {x: -9.0, y: -2.0, accel: 0.963328, body_dir: -54.0805, ball_dir: 0.1398}
  - {x: -9.0, y: 2.0, accel: 0.994208, body_dir: -41.7103, ball_dir: -3.9144}
  - {x: -9.0, y: 4.0, accel: 0.976573, body_dir: -50.3974, ball_dir: 0.1561}
  - {x: -9.0, y: 7.0, accel: 0.975978, body_dir: -47.581, ball_dir: 0.4427}
  - {x: -6.0, y: -7.0, accel: 0.997126, body_dir: -46.5003, ball_dir: -1.7935}
  - {x: -6.0, y: -4.0, accel: 0.987795, body_dir: -42.0953, ball_dir: -1.2053}
  - {x: -6.0, y: -2.0, accel: 0.97034, body_dir: -59.5655, ball_dir: -8.5261}
  - {x: -6.0, y: 2.0, accel: 0.991937, body_dir: -48.2678, ball_dir: 9.1791}
  - {x: -6.0, y: 4.0, accel: 0.972554, body_dir: -47.7343, ball_dir: 6.8895}
  - {x: -6.0, y: 7.0, accel: 0.987996, body_dir: -50.9192, ball_dir: 3.0257}
  - {x: -4.0, y: -7.0, accel: 0.984005, body_dir: -49.7093, ball_dir: 1.0224}
  - {x: -4.0, y: -4.0, accel: 0.965924, body_dir: -47.1228, ball_dir: -9.9545}
  - {x: -4.0, y: -2.0, accel: 0.973662, body_dir: -59.8417, ball_dir: -16.7071}
  - {x: -4.0, y: 2.0, accel: 0.978896, body_dir: -37.9257, ball_dir: 16.6267}
  - {x: -4.0, y: 4.0, accel: 0.977669, body_dir: -51.7458, ball_dir: 3.5895}
  - {x: -4.0, y: 7.0, accel: 0.975406, body_dir: -49.8485, ball_dir: 6.0437}
  - {x: -2.5, y: -7.0, accel: 0.986062, body_dir: -50.0908, ball_dir: -9.8451}
  - {x: -2.5, y: -4.0, accel: 0.984272, body_dir: -44.337, ball_dir: -20.9278}
  - {x: -2.5, y: -2.0, accel: 0.941815, body_dir: -59.0839, ball_dir: -28.1692}
  - {x: -2.5, y: 2.0, accel: 0.940148, body_dir: -35.2231, ball_dir: 24.5398}
  - {x: -2.5, y: 4.0, accel: 0.984634, body_dir: -48.1949, ball_dir: 18.5019}
  - {x: -2.5, y: 7.0, accel: 0.98649, body_dir: -48.8904, ball_dir: 4.4093}
  - {x: -1.0, y: -7.0, accel: 0.979908, body_dir: -49.3189, ball_dir: -3.6751}
  - {x: -1.0, y: -4.0, accel: 0.949025, body_dir: -47.0082, ball_dir: -23.3281}
  - {x: -1.0, y: -2.0, accel: 0.909789, body_dir: -58.7475, ball_dir: -28.0895}
  - {x: -1.0, y: 2.0, accel: 0.921878, body_dir: -35.1136, ball_dir: 23.2787}
  - {x: -1.0, y: 4.0, accel: 0.972681, body_dir: -50.6032, ball_dir: 20.5009}
  - {x: -1.0, y: 7.0, accel: 0.985111, body_dir: -47.602, ball_dir: 0.9368}
  - {x: 0.5, y: -7.0, accel: 0.969972, body_dir: -45.8623, ball_dir: -4.8398}
  - {x: 0.5, y: -4.0, accel: 0.996588, body_dir: -45.3609, ball_dir: -24.1407}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: -56.6702, ball_dir: -28.6373}
  - {x: 0.5, y: 2.0, accel: 0.987494, body_dir: -35.4316, ball_dir: 23.4744}
  - {x: 0.5, y: 4.0, accel: 0.994407, body_dir: -51.2296, ball_dir: 15.4671}
  - {x: 0.5, y: 7.0, accel: 0.995637, body_dir: -49.2539, ball_dir: 13.6445}
  - {x: 2.0, y: -7.0, accel: 0.986728, body_dir: -52.101, ball_dir: -6.4789}
  - {x: 2.0, y: -4.0, accel: 0.986939, body_dir: -45.1344, ball_dir: -20.2929}
  - {x: 2.0, y: -2.0, accel: 0.978933, body_dir: -54.1733, ball_dir: -25.0105}
  - {x: 2.0, y: 2.0, accel: 0.988857, body_dir: -44.6509, ball_dir: 24.3154}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -43.6555, ball_dir: 20.0058}
  - {x: 2.0, y: 7.0, accel: 0.98541, body_dir: -48.5534, ball_dir: 8.051}
  - {x: 4.0, y: -7.0, accel: 0.966342, body_dir: -50.8936, ball_dir: -6.9602}
  - {x: 4.0, y: -4.0, accel: 0.991821, body_dir: -47.5169, ball_dir: -14.5372}
  - {x: 4.0, y: -2.0, accel: 0.985139, body_dir: -54.2411, ball_dir: -9.4616}
  - {x: 4.0, y: 2.0, accel: 0.996969, body_dir: -46.4356, ball_dir: 9.5669}
  - {x: 4.0, y: 4.0, accel: 0.997643, body_dir: -45.2919, ball_dir: 15.2872}
  - {x: 4.0, y: 7.0, accel: 0.996465, body_dir: -45.1825, ball_dir: 4.5394}
  - {x: 7.0, y: -7.0, accel: 0.980389, body_dir: -42.8783, ball_dir: -1.8811}
  - {x: 7.0, y: -4.0, accel: 0.980955, body_dir: -45.417, ball_dir: -1.682}
  - {x: 7.0, y: -2.0, accel: 0.987394, body_dir: -49.9959, ball_dir: -3.817}
  - {x: 7.0, y: 2.0, accel: 0.989605, body_dir: -43.1552, ball_dir: 3.9841}
  - {x: 7.0, y: 4.0, accel: 0.97376, body_dir: -48.4464, ball_dir: 3.5042}
  - {x: 7.0, y: 7.0, accel: 0.981823, body_dir: -45.1648, ball_dir: -4.6407}
  - {x: -12.0, y: 0.0, accel: 0.986204, body_dir: -41.996, ball_dir: -0.2239}
  - {x: -9.0, y: 0.0, accel: 0.967423, body_dir: -44.526, ball_dir: -1.4787}
  - {x: -6.0, y: 0.0, accel: 0.970062, body_dir: -33.6123, ball_dir: 7.4917}
  - {x: -4.0, y: 0.0, accel: 0.985434, body_dir: -25.2509, ball_dir: 22.4191}
  - {x: -2.5, y: 0.0, accel: 0.918079, body_dir: -17.1547, ball_dir: 26.947}
  - {x: -1.2, y: 0.0, accel: 0.867853, body_dir: -19.1678, ball_dir: 28.4311}
  - {x: 1.5, y: 0.0, accel: 0.978667, body_dir: -30.3954, ball_dir: -24.6985}
  - {x: 4.0, y: 0.0, accel: 0.986003, body_dir: -41.8642, ball_dir: -6.7602}
  - {x: 7.0, y: 0.0, accel: 0.989168, body_dir: -41.0122, ball_dir: 3.5713}
- obstacle: [45.0, -28.0]
  metadata:
    cell: 30
    best_fitness: 0.7008962167064694
    seed_fitness: 0.4885533157273868
    kept: GA rank 3
    validation_score: 0.9024065780311904
    seed_validation_score: 0.8271070942029805
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.962469, body_dir: 3.6126, ball_dir: 7.9799}
  - {x: -12.0, y: -4.0, accel: 0.940671, body_dir: -1.8859, ball_dir: -2.0843}
  - {x: -12.0, y: -2.0, accel: 0.966545, body_dir: -9.1904, ball_dir: -0.8214}
  - {x: -12.0, y: 2.0, accel: 0.964568, body_dir: 19.2701, ball_dir: 2.5532}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: -2.9407, ball_dir: -3.2995}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 5.3102, ball_dir: 0.3238}
  - {x: -9.0, y: -7.0, accel: 0.953934, body_dir: 6.2742, ball_dir: -8.8377}
  - {x: -9.0, y: -4.0, accel: 0.997686, body_dir: -1.2271, ball_dir: 4.1978}
  - {x: -9.0, y: -2.0, accel: 0.9745, body_dir: -2.7515, ball_dir: -1.1768}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 8.3359, ball_dir: 1.3505}
  - {x: -9.0, y: 4.0, accel: 0.995333, body_dir: 12.2738, ball_dir: 5.2783}
  - {x: -9.0, y: 7.0, accel: 0.994357, body_dir: 0.3977, ball_dir: -1.7968}
  - {x: -6.0, y: -7.0, accel: 0.981104, body_dir: 1.1727, ball_dir: -7.6197}
  - {x: -6.0, y: -4.0, accel: 0.981806, body_dir: 5.6667, ball_dir: -2.7028}
  - {x: -6.0, y: -2.0, accel: 0.983303, body_dir: -8.3706, ball_dir: -11.2596}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 18.1893, ball_dir: 18.0709}
  - {x: -6.0, y: 4.0, accel: 0.992633, body_dir: 7.1759, ball_dir: 15.7463}
  - {x: -6.0, y: 7.0, accel: 0.970773, body_dir: 6.7748, ball_dir: -2.8648}
  - {x: -4.0, y: -7.0, accel: 0.946288, body_dir: -7.3725, ball_dir: -10.2785}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 1.2929, ball_dir: -18.5641}
  - {x: -4.0, y: -2.0, accel: 0.996761, body_dir: -12.1572, ball_dir: -27.2535}
  - {x: -4.0, y: 2.0, accel: 0.998114, body_dir: 6.3196, ball_dir: 27.8011}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 5.6615, ball_dir: 20.3895}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 17.0638, ball_dir: 1.3787}
  - {x: -2.5, y: -7.0, accel: 0.973152, body_dir: -1.148, ball_dir: -0.7221}
  - {x: -2.5, y: -4.0, accel: 0.981545, body_dir: -0.1468, ball_dir: -30.5652}
  - {x: -2.5, y: -2.0, accel: 0.916452, body_dir: -22.5381, ball_dir: -39.5648}
  - {x: -2.5, y: 2.0, accel: 0.97778, body_dir: 22.8069, ball_dir: 40.0208}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: -5.1807, ball_dir: 27.2631}
  - {x: -2.5, y: 7.0, accel: 0.950481, body_dir: 17.0341, ball_dir: 12.9176}
  - {x: -1.0, y: -7.0, accel: 0.988278, body_dir: 16.4789, ball_dir: -15.3561}
  - {x: -1.0, y: -4.0, accel: 0.983834, body_dir: 8.6799, ball_dir: -24.0076}
  - {x: -1.0, y: -2.0, accel: 0.902208, body_dir: -12.7509, ball_dir: -30.1206}
  - {x: -1.0, y: 2.0, accel: 0.990298, body_dir: 25.8197, ball_dir: 36.2925}
  - {x: -1.0, y: 4.0, accel: 0.989574, body_dir: -5.1433, ball_dir: 30.5174}
  - {x: -1.0, y: 7.0, accel: 0.979912, body_dir: -0.7953, ball_dir: 13.0626}
  - {x: 0.5, y: -7.0, accel: 0.943848, body_dir: 4.4085, ball_dir: -9.0548}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 2.9162, ball_dir: -34.9722}
  - {x: 0.5, y: -2.0, accel: 0.949932, body_dir: -15.5474, ball_dir: -37.9399}
  - {x: 0.5, y: 2.0, accel: 0.967195, body_dir: 28.4191, ball_dir: 36.8274}
  - {x: 0.5, y: 4.0, accel: 0.990101, body_dir: -5.6804, ball_dir: 34.1312}
  - {x: 0.5, y: 7.0, accel: 0.971468, body_dir: 16.2076, ball_dir: 12.4235}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -2.3084, ball_dir: -9.5215}
  - {x: 2.0, y: -4.0, accel: 0.995872, body_dir: 9.1108, ball_dir: -34.1223}
  - {x: 2.0, y: -2.0, accel: 0.986863, body_dir: -2.9447, ball_dir: -44.9175}
  - {x: 2.0, y: 2.0, accel: 0.977234, body_dir: 17.0838, ball_dir: 29.1929}
  - {x: 2.0, y: 4.0, accel: 0.990494, body_dir: 12.2849, ball_dir: 32.6575}
  - {x: 2.0, y: 7.0, accel: 0.967325, body_dir: -9.7204, ball_dir: 14.0437}
  - {x: 4.0, y: -7.0, accel: 0.963786, body_dir: -2.3238, ball_dir: -5.8761}
  - {x: 4.0, y: -4.0, accel: 0.969596, body_dir: 5.183, ball_dir: -23.0411}
  - {x: 4.0, y: -2.0, accel: 0.989207, body_dir: 6.2861, ball_dir: -37.4474}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -1.4272, ball_dir: 21.0202}
  - {x: 4.0, y: 4.0, accel: 0.972521, body_dir: 6.7759, ball_dir: 30.3182}
  - {x: 4.0, y: 7.0, accel: 0.998388, body_dir: 8.3779, ball_dir: 4.8272}
  - {x: 7.0, y: -7.0, accel: 0.99293, body_dir: 4.8194, ball_dir: -5.1229}
  - {x: 7.0, y: -4.0, accel: 0.963335, body_dir: 11.5498, ball_dir: -4.6448}
  - {x: 7.0, y: -2.0, accel: 0.99032, body_dir: 0.4155, ball_dir: 7.6589}
  - {x: 7.0, y: 2.0, accel: 0.976776, body_dir: 12.6728, ball_dir: -1.5292}
  - {x: 7.0, y: 4.0, accel: 0.954868, body_dir: -4.5497, ball_dir: 10.6473}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 4.7018, ball_dir: -0.955}
  - {x: -12.0, y: 0.0, accel: 0.994757, body_dir: 22.5302, ball_dir: -7.5944}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 30.7489, ball_dir: -3.5205}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 34.3222, ball_dir: 15.7289}
  - {x: -4.0, y: 0.0, accel: 0.922599, body_dir: 37.2141, ball_dir: 40.6707}
  - {x: -2.5, y: 0.0, accel: 0.915393, body_dir: 51.7253, ball_dir: 29.7568}
  - {x: -1.2, y: 0.0, accel: 0.853106, body_dir: 37.9894, ball_dir: 39.027}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 24.3882, ball_dir: -40.0402}
  - {x: 4.0, y: 0.0, accel: 0.992511, body_dir: 9.1666, ball_dir: -21.0304}
  - {x: 7.0, y: 0.0, accel: 0.980723, body_dir: 4.121, ball_dir: -3.2757}
- obstacle: [45.0, -14.0]
  metadata:
    cell: 31
    best_fitness: 0.6894481700437312
    seed_fitness: 0.4156582915869886
    kept: GA rank 4
    validation_score: 0.8499742686338502
    seed_validation_score: 0.7448201355691926
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.989718, body_dir: 36.2149, ball_dir: 0.0676}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 33.3919, ball_dir: -10.6728}
  - {x: -12.0, y: -2.0, accel: 0.954697, body_dir: 36.6585, ball_dir: -3.9103}
  - {x: -12.0, y: 2.0, accel: 0.98786, body_dir: 48.6704, ball_dir: -4.0768}
  - {x: -12.0, y: 4.0, accel: 0.992742, body_dir: 42.7387, ball_dir: -2.7586}
  - {x: -12.0, y: 7.0, accel: 0.971643, body_dir: 39.4227, ball_dir: 2.9187}
  - {x: -9.0, y: -7.0, accel: 0.996822, body_dir: 38.2076, ball_dir: 0.0309}
  - {x: -9.0, y: -4.0, accel: 0.969301, body_dir: 39.7658, ball_dir: -8.3651}
  - {x: -9.0, y: -2.0, accel: 0.963403, body_dir: 28.2961, ball_dir: -11.7309}
  - {x: -9.0, y: 2.0, accel: 0.992526, body_dir: 39.6474, ball_dir: -3.9207}
  - {x: -9.0, y: 4.0, accel: 0.98377, body_dir: 41.1791, ball_dir: 11.5456}
  - {x: -9.0, y: 7.0, accel: 0.973407, body_dir: 30.4333, ball_dir: -0.6351}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 42.2874, ball_dir: -2.2242}
  - {x: -6.0, y: -4.0, accel: 0.934494, body_dir: 38.5066, ball_dir: -4.3961}
  - {x: -6.0, y: -2.0, accel: 0.9898, body_dir: 38.2451, ball_dir: -7.6698}
  - {x: -6.0, y: 2.0, accel: 0.94954, body_dir: 47.6679, ball_dir: 19.1569}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 36.6782, ball_dir: -0.4928}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 42.1991, ball_dir: -0.6969}
  - {x: -4.0, y: -7.0, accel: 0.961576, body_dir: 38.6162, ball_dir: -8.6344}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 40.588, ball_dir: -10.3626}
  - {x: -4.0, y: -2.0, accel: 0.988513, body_dir: 35.0149, ball_dir: -23.8609}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 42.2004, ball_dir: 17.6168}
  - {x: -4.0, y: 4.0, accel: 0.986447, body_dir: 36.0137, ball_dir: 9.647}
  - {x: -4.0, y: 7.0, accel: 0.996706, body_dir: 42.2279, ball_dir: 3.6636}
  - {x: -2.5, y: -7.0, accel: 0.990379, body_dir: 25.2325, ball_dir: -2.2957}
  - {x: -2.5, y: -4.0, accel: 0.948139, body_dir: 38.4145, ball_dir: -13.7354}
  - {x: -2.5, y: -2.0, accel: 0.954779, body_dir: 26.6101, ball_dir: -24.5567}
  - {x: -2.5, y: 2.0, accel: 0.963878, body_dir: 49.7469, ball_dir: 26.3779}
  - {x: -2.5, y: 4.0, accel: 0.981671, body_dir: 32.6777, ball_dir: 11.2368}
  - {x: -2.5, y: 7.0, accel: 0.966044, body_dir: 27.7519, ball_dir: 18.1334}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 33.1502, ball_dir: -2.0248}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 37.791, ball_dir: -22.0226}
  - {x: -1.0, y: -2.0, accel: 0.91156, body_dir: 16.6602, ball_dir: -26.1121}
  - {x: -1.0, y: 2.0, accel: 0.885916, body_dir: 45.3818, ball_dir: 19.7865}
  - {x: -1.0, y: 4.0, accel: 0.957069, body_dir: 42.5245, ball_dir: 19.2543}
  - {x: -1.0, y: 7.0, accel: 0.978956, body_dir: 32.087, ball_dir: -0.6597}
  - {x: 0.5, y: -7.0, accel: 0.968371, body_dir: 27.354, ball_dir: -2.8479}
  - {x: 0.5, y: -4.0, accel: 0.94191, body_dir: 37.9156, ball_dir: -12.292}
  - {x: 0.5, y: -2.0, accel: 0.980026, body_dir: 33.0146, ball_dir: -31.5598}
  - {x: 0.5, y: 2.0, accel: 0.933077, body_dir: 41.4056, ball_dir: 33.0683}
  - {x: 0.5, y: 4.0, accel: 0.977548, body_dir: 40.8924, ball_dir: 10.741}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 31.9453, ball_dir: 8.2302}
  - {x: 2.0, y: -7.0, accel: 0.985011, body_dir: 42.1334, ball_dir: -9.1135}
  - {x: 2.0, y: -4.0, accel: 0.995434, body_dir: 41.5662, ball_dir: -18.9409}
  - {x: 2.0, y: -2.0, accel: 0.962111, body_dir: 34.3005, ball_dir: -21.4026}
  - {x: 2.0, y: 2.0, accel: 0.973106, body_dir: 37.9065, ball_dir: 27.5375}
  - {x: 2.0, y: 4.0, accel: 0.979049, body_dir: 38.8714, ball_dir: 21.3914}
  - {x: 2.0, y: 7.0, accel: 0.963146, body_dir: 36.0043, ball_dir: 8.5994}
  - {x: 4.0, y: -7.0, accel: 0.976277, body_dir: 32.6274, ball_dir: -5.5808}
  - {x: 4.0, y: -4.0, accel: 0.949952, body_dir: 33.5304, ball_dir: -12.0806}
  - {x: 4.0, y: -2.0, accel: 0.932728, body_dir: 18.1472, ball_dir: -16.6371}
  - {x: 4.0, y: 2.0, accel: 0.999512, body_dir: 38.2256, ball_dir: 11.5364}
  - {x: 4.0, y: 4.0, accel: 0.993503, body_dir: 45.2196, ball_dir: 15.4148}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 32.2553, ball_dir: 4.4277}
  - {x: 7.0, y: -7.0, accel: 0.989855, body_dir: 27.4497, ball_dir: -3.5693}
  - {x: 7.0, y: -4.0, accel: 0.977173, body_dir: 33.0836, ball_dir: 2.1159}
  - {x: 7.0, y: -2.0, accel: 0.998867, body_dir: 36.042, ball_dir: 2.4073}
  - {x: 7.0, y: 2.0, accel: 0.991501, body_dir: 29.3832, ball_dir: 4.8951}
  - {x: 7.0, y: 4.0, accel: 0.974457, body_dir: 40.8801, ball_dir: -5.5765}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 33.7557, ball_dir: -0.9297}
  - {x: -12.0, y: 0.0, accel: 0.966879, body_dir: 42.5741, ball_dir: 0.4877}
  - {x: -9.0, y: 0.0, accel: 0.969618, body_dir: 48.3327, ball_dir: 6.5159}
  - {x: -6.0, y: 0.0, accel: 0.970949, body_dir: 53.6352, ball_dir: 11.6914}
  - {x: -4.0, y: 0.0, accel: 0.936805, body_dir: 58.5914, ball_dir: 26.1776}
  - {x: -2.5, y: 0.0, accel: 0.940839, body_dir: 65.9198, ball_dir: 31.649}
  - {x: -1.2, y: 0.0, accel: 0.827128, body_dir: 66.3647, ball_dir: 37.348}
  - {x: 1.5, y: 0.0, accel: 0.986884, body_dir: 56.491, ball_dir: -23.9886}
  - {x: 4.0, y: 0.0, accel: 0.950031, body_dir: 41.2383, ball_dir: -20.3477}
  - {x: 7.0, y: 0.0, accel: 0.990722, body_dir: 39.4896, ball_dir: -0.2998}
- obstacle: [45.0, 0.0]
  metadata:
    cell: 32
    best_fitness: 0.7027056270004185
    seed_fitness: 0.5567362434940264
    kept: GA rank 1
    validation_score: 0.765452210570547
    seed_validation_score: 0.7245702369422476
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -1.5861, ball_dir: -2.0533}
  - {x: -12.0, y: -4.0, accel: 0.959975, body_dir: -2.4602, ball_dir: -6.9114}
  - {x: -12.0, y: -2.0, accel: 0.991677, body_dir: -1.4267, ball_dir: -10.4325}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 13.0096, ball_dir: 3.7713}
  - {x: -12.0, y: 4.0, accel: 0.938644, body_dir: -0.0503, ball_dir: -0.1252}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 4.2966, ball_dir: -18.2243}
  - {x: -9.0, y: -7.0, accel: 0.914916, body_dir: -16.0083, ball_dir: -14.3098}
  - {x: -9.0, y: -4.0, accel: 0.962421, body_dir: -6.4289, ball_dir: -0.3313}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 2.0748, ball_dir: 10.6856}
  - {x: -9.0, y: 2.0, accel: 0.965026, body_dir: 14.3324, ball_dir: 8.0691}
  - {x: -9.0, y: 4.0, accel: 0.911311, body_dir: -1.5231, ball_dir: -9.4061}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 22.9016, ball_dir: 7.5664}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 3.4028, ball_dir: 19.0543}
  - {x: -6.0, y: -4.0, accel: 0.968628, body_dir: 2.5663, ball_dir: -12.84}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -15.2826, ball_dir: -13.4468}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 3.6704, ball_dir: 10.0907}
  - {x: -6.0, y: 4.0, accel: 0.993285, body_dir: 0.8803, ball_dir: -1.4365}
  - {x: -6.0, y: 7.0, accel: 0.932648, body_dir: 2.5614, ball_dir: 0.8033}
  - {x: -4.0, y: -7.0, accel: 0.949414, body_dir: -2.0779, ball_dir: 9.2218}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 0.9675, ball_dir: -23.9944}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -13.2745, ball_dir: -42.4686}
  - {x: -4.0, y: 2.0, accel: 0.956785, body_dir: 20.5854, ball_dir: 24.6198}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 9.8075, ball_dir: 26.4179}
  - {x: -4.0, y: 7.0, accel: 0.972757, body_dir: -13.3685, ball_dir: 7.8304}
  - {x: -2.5, y: -7.0, accel: 0.988189, body_dir: 14.9673, ball_dir: -6.8932}
  - {x: -2.5, y: -4.0, accel: 0.99989, body_dir: -11.2475, ball_dir: -8.5022}
  - {x: -2.5, y: -2.0, accel: 0.938436, body_dir: -32.6625, ball_dir: -54.3675}
  - {x: -2.5, y: 2.0, accel: 0.994752, body_dir: 21.2266, ball_dir: 40.554}
  - {x: -2.5, y: 4.0, accel: 0.988862, body_dir: 0.2359, ball_dir: 20.32}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 7.0133, ball_dir: -1.5327}
  - {x: -1.0, y: -7.0, accel: 0.977712, body_dir: -16.4124, ball_dir: -1.6528}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 5.5007, ball_dir: -37.0902}
  - {x: -1.0, y: -2.0, accel: 0.810037, body_dir: -9.7755, ball_dir: -51.1556}
  - {x: -1.0, y: 2.0, accel: 0.830174, body_dir: 14.4238, ball_dir: 29.0912}
  - {x: -1.0, y: 4.0, accel: 0.960192, body_dir: -0.7455, ball_dir: 38.8994}
  - {x: -1.0, y: 7.0, accel: 0.955815, body_dir: 12.5462, ball_dir: 0.1633}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -12.7107, ball_dir: -14.1335}
  - {x: 0.5, y: -4.0, accel: 0.9461, body_dir: -9.9946, ball_dir: -14.2648}
  - {x: 0.5, y: -2.0, accel: 0.961183, body_dir: -20.7944, ball_dir: -28.598}
  - {x: 0.5, y: 2.0, accel: 0.877709, body_dir: 13.7098, ball_dir: 32.7981}
  - {x: 0.5, y: 4.0, accel: 0.944706, body_dir: -5.0131, ball_dir: 39.1079}
  - {x: 0.5, y: 7.0, accel: 0.96809, body_dir: 0.1461, ball_dir: 13.794}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -9.4393, ball_dir: -19.8359}
  - {x: 2.0, y: -4.0, accel: 0.957178, body_dir: 5.2895, ball_dir: -41.8879}
  - {x: 2.0, y: -2.0, accel: 0.898333, body_dir: -19.5409, ball_dir: -28.9425}
  - {x: 2.0, y: 2.0, accel: 0.999355, body_dir: 27.0646, ball_dir: 32.02}
  - {x: 2.0, y: 4.0, accel: 0.992626, body_dir: -8.0265, ball_dir: 28.9409}
  - {x: 2.0, y: 7.0, accel: 0.946863, body_dir: 0.8518, ball_dir: 0.5243}
  - {x: 4.0, y: -7.0, accel: 0.986518, body_dir: -3.7797, ball_dir: -18.6557}
  - {x: 4.0, y: -4.0, accel: 0.918696, body_dir: -2.454, ball_dir: -13.817}
  - {x: 4.0, y: -2.0, accel: 0.967106, body_dir: -22.0678, ball_dir: -23.0118}
  - {x: 4.0, y: 2.0, accel: 0.98086, body_dir: 4.51, ball_dir: 36.2997}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -12.9798, ball_dir: 21.7856}
  - {x: 4.0, y: 7.0, accel: 0.992018, body_dir: -0.7035, ball_dir: 6.3865}
  - {x: 7.0, y: -7.0, accel: 0.974449, body_dir: -11.1799, ball_dir: -15.8634}
  - {x: 7.0, y: -4.0, accel: 0.974006, body_dir: -9.6962, ball_dir: -17.7044}
  - {x: 7.0, y: -2.0, accel: 0.933741, body_dir: -3.848, ball_dir: -13.8476}
  - {x: 7.0, y: 2.0, accel: 0.974254, body_dir: 7.9962, ball_dir: 15.358}
  - {x: 7.0, y: 4.0, accel: 0.942996, body_dir: 2.9261, ball_dir: 12.017}
  - {x: 7.0, y: 7.0, accel: 0.917083, body_dir: -1.3115, ball_dir: -12.3706}
  - {x: -12.0, y: 0.0, accel: 0.943717, body_dir: 10.4815, ball_dir: 5.7562}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 8.4578, ball_dir: -0.8936}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 30.9262, ball_dir: 6.3776}
  - {x: -4.0, y: 0.0, accel: 0.951519, body_dir: 31.8506, ball_dir: 37.1823}
  - {x: -2.5, y: 0.0, accel: 0.878654, body_dir: 54.9089, ball_dir: 47.3715}
  - {x: -1.2, y: 0.0, accel: 0.885039, body_dir: 35.5051, ball_dir: 41.01}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 22.0237, ball_dir: -43.8551}
  - {x: 4.0, y: 0.0, accel: 0.997211, body_dir: 4.4765, ball_dir: -25.8156}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -7.0491, ball_dir: 8.5875}
- obstacle: [45.0, 14.0]
  metadata:
    cell: 33
    best_fitness: 0.7001616463843066
    seed_fitness: 0.5292622794186842
    kept: GA rank 2
    validation_score: 0.8533270387172268
    seed_validation_score: 0.7313256201393377
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.985618, body_dir: -61.2003, ball_dir: -1.4665}
  - {x: -12.0, y: -4.0, accel: 0.975704, body_dir: -63.597, ball_dir: -0.2637}
  - {x: -12.0, y: -2.0, accel: 0.983305, body_dir: -58.6758, ball_dir: 0.1776}
  - {x: -12.0, y: 2.0, accel: 0.99854, body_dir: -57.6524, ball_dir: 5.627}
  - {x: -12.0, y: 4.0, accel: 0.997011, body_dir: -67.7671, ball_dir: 3.7054}
  - {x: -12.0, y: 7.0, accel: 0.997954, body_dir: -59.0282, ball_dir: -2.9067}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -51.7363, ball_dir: -1.8743}
  - {x: -9.0, y: -4.0, accel: 0.964341, body_dir: -58.8498, ball_dir: 1.6675}
  - {x: -9.0, y: -2.0, accel: 0.980956, body_dir: -61.1601, ball_dir: 3.4097}
  - {x: -9.0, y: 2.0, accel: 0.95635, body_dir: -60.2126, ball_dir: -2.5172}
  - {x: -9.0, y: 4.0, accel: 0.997591, body_dir: -56.4343, ball_dir: -1.8187}
  - {x: -9.0, y: 7.0, accel: 0.987517, body_dir: -61.1593, ball_dir: 6.8546}
  - {x: -6.0, y: -7.0, accel: 0.997384, body_dir: -59.5804, ball_dir: -4.4844}
  - {x: -6.0, y: -4.0, accel: 0.989616, body_dir: -61.5931, ball_dir: -5.085}
  - {x: -6.0, y: -2.0, accel: 0.960132, body_dir: -64.4074, ball_dir: -5.6939}
  - {x: -6.0, y: 2.0, accel: 0.998804, body_dir: -63.8652, ball_dir: 0.6091}
  - {x: -6.0, y: 4.0, accel: 0.995879, body_dir: -58.2193, ball_dir: 0.2208}
  - {x: -6.0, y: 7.0, accel: 0.968074, body_dir: -53.7527, ball_dir: -3.6873}
  - {x: -4.0, y: -7.0, accel: 0.984628, body_dir: -61.3422, ball_dir: 0.7679}
  - {x: -4.0, y: -4.0, accel: 0.99079, body_dir: -63.0297, ball_dir: -3.8179}
  - {x: -4.0, y: -2.0, accel: 0.978028, body_dir: -59.5318, ball_dir: -1.3939}
  - {x: -4.0, y: 2.0, accel: 0.943016, body_dir: -60.1845, ball_dir: 2.7112}
  - {x: -4.0, y: 4.0, accel: 0.98571, body_dir: -64.2376, ball_dir: 5.2172}
  - {x: -4.0, y: 7.0, accel: 0.988258, body_dir: -60.8194, ball_dir: 1.2371}
  - {x: -2.5, y: -7.0, accel: 0.969174, body_dir: -55.4388, ball_dir: -1.8177}
  - {x: -2.5, y: -4.0, accel: 0.967418, body_dir: -53.7949, ball_dir: -5.6018}
  - {x: -2.5, y: -2.0, accel: 0.942809, body_dir: -70.6722, ball_dir: -6.0762}
  - {x: -2.5, y: 2.0, accel: 0.94524, body_dir: -49.6139, ball_dir: 5.9892}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: -54.3418, ball_dir: 3.8207}
  - {x: -2.5, y: 7.0, accel: 0.964647, body_dir: -60.6736, ball_dir: 6.9583}
  - {x: -1.0, y: -7.0, accel: 0.97541, body_dir: -63.2062, ball_dir: -1.2148}
  - {x: -1.0, y: -4.0, accel: 0.961641, body_dir: -59.9023, ball_dir: -8.6766}
  - {x: -1.0, y: -2.0, accel: 0.916969, body_dir: -63.0121, ball_dir: -6.1603}
  - {x: -1.0, y: 2.0, accel: 0.905857, body_dir: -60.17, ball_dir: 13.043}
  - {x: -1.0, y: 4.0, accel: 0.995354, body_dir: -61.3462, ball_dir: 9.7234}
  - {x: -1.0, y: 7.0, accel: 0.99268, body_dir: -65.75, ball_dir: 2.7545}
  - {x: 0.5, y: -7.0, accel: 0.983628, body_dir: -65.7845, ball_dir: -2.399}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -60.1833, ball_dir: -8.5859}
  - {x: 0.5, y: -2.0, accel: 0.991706, body_dir: -59.6018, ball_dir: -11.964}
  - {x: 0.5, y: 2.0, accel: 0.985337, body_dir: -64.9416, ball_dir: 8.2227}
  - {x: 0.5, y: 4.0, accel: 0.985774, body_dir: -64.2996, ball_dir: 5.5043}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -58.5757, ball_dir: 2.6843}
  - {x: 2.0, y: -7.0, accel: 0.998322, body_dir: -63.9199, ball_dir: -3.5741}
  - {x: 2.0, y: -4.0, accel: 0.993271, body_dir: -58.8167, ball_dir: -7.5601}
  - {x: 2.0, y: -2.0, accel: 0.994811, body_dir: -59.9093, ball_dir: -11.2441}
  - {x: 2.0, y: 2.0, accel: 0.987401, body_dir: -53.9637, ball_dir: 13.6972}
  - {x: 2.0, y: 4.0, accel: 0.978386, body_dir: -59.5662, ball_dir: 0.0096}
  - {x: 2.0, y: 7.0, accel: 0.975832, body_dir: -61.6293, ball_dir: -1.5103}
  - {x: 4.0, y: -7.0, accel: 0.97408, body_dir: -63.2405, ball_dir: -4.6808}
  - {x: 4.0, y: -4.0, accel: 0.979337, body_dir: -61.7128, ball_dir: -5.9735}
  - {x: 4.0, y: -2.0, accel: 0.99512, body_dir: -56.4866, ball_dir: -0.809}
  - {x: 4.0, y: 2.0, accel: 0.995489, body_dir: -58.9395, ball_dir: -4.1208}
  - {x: 4.0, y: 4.0, accel: 0.985303, body_dir: -61.9652, ball_dir: 1.6194}
  - {x: 4.0, y: 7.0, accel: 0.993183, body_dir: -56.2447, ball_dir: 1.6209}
  - {x: 7.0, y: -7.0, accel: 0.992718, body_dir: -61.4384, ball_dir: -0.8289}
  - {x: 7.0, y: -4.0, accel: 0.980987, body_dir: -55.141, ball_dir: 6.0995}
  - {x: 7.0, y: -2.0, accel: 0.994705, body_dir: -63.3952, ball_dir: 0.9399}
  - {x: 7.0, y: 2.0, accel: 0.990438, body_dir: -56.9262, ball_dir: 4.6094}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -55.1556, ball_dir: -0.0427}
  - {x: 7.0, y: 7.0, accel: 0.987412, body_dir: -55.3874, ball_dir: 1.4461}
  - {x: -12.0, y: 0.0, accel: 0.991229, body_dir: -50.3236, ball_dir: -6.8998}
  - {x: -9.0, y: 0.0, accel: 0.977044, body_dir: -54.1232, ball_dir: 0.8555}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: -58.5829, ball_dir: 3.8378}
  - {x: -4.0, y: 0.0, accel: 0.970542, body_dir: -51.0714, ball_dir: 10.7046}
  - {x: -2.5, y: 0.0, accel: 0.935917, body_dir: -51.4137, ball_dir: 12.18}
  - {x: -1.2, y: 0.0, accel: 0.880083, body_dir: -55.4182, ball_dir: 11.7498}
  - {x: 1.5, y: 0.0, accel: 0.993375, body_dir: -52.1758, ball_dir: -12.0449}
  - {x: 4.0, y: 0.0, accel: 0.990616, body_dir: -57.5846, ball_dir: -3.9203}
  - {x: 7.0, y: 0.0, accel: 0.98317, body_dir: -58.9819, ball_dir: -0.5514}
- obstacle: [45.0, 28.0]
  metadata:
    cell: 34
    best_fitness: 0.713635004458486
    seed_fitness: 0.5026502862764282
    kept: GA rank 3
    validation_score: 0.9150508507607871
    seed_validation_score: 0.5962371249149159
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -27.9373, ball_dir: 4.282}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -34.5017, ball_dir: -5.9445}
  - {x: -12.0, y: -2.0, accel: 0.99801, body_dir: -26.4002, ball_dir: 1.5025}
  - {x: -12.0, y: 2.0, accel: 0.994713, body_dir: -34.3596, ball_dir: 2.0827}
  - {x: -12.0, y: 4.0, accel: 0.991339, body_dir: -33.3173, ball_dir: -1.2663}
  - {x: -12.0, y: 7.0, accel: 0.996846, body_dir: -36.4793, ball_dir: -7.5282}
  - {x: -9.0, y: -7.0, accel: 0.927858, body_dir: -27.0263, ball_dir: 8.5915}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -33.8145, ball_dir: -0.7772}
  - {x: -9.0, y: -2.0, accel: 0.950962, body_dir: -27.0676, ball_dir: -5.2196}
  - {x: -9.0, y: 2.0, accel: 0.981963, body_dir: -38.5382, ball_dir: 9.0528}
  - {x: -9.0, y: 4.0, accel: 0.967469, body_dir: -28.8478, ball_dir: -2.3399}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -44.5793, ball_dir: 1.0398}
  - {x: -6.0, y: -7.0, accel: 0.999486, body_dir: -32.6564, ball_dir: 6.7921}
  - {x: -6.0, y: -4.0, accel: 0.966455, body_dir: -28.8355, ball_dir: 0.4846}
  - {x: -6.0, y: -2.0, accel: 0.978012, body_dir: -35.3592, ball_dir: -3.9114}
  - {x: -6.0, y: 2.0, accel: 0.980359, body_dir: -27.8017, ball_dir: 8.5246}
  - {x: -6.0, y: 4.0, accel: 0.963045, body_dir: -47.5557, ball_dir: 1.6233}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: -27.0976, ball_dir: -8.1294}
  - {x: -4.0, y: -7.0, accel: 0.974581, body_dir: -35.8968, ball_dir: 0.2218}
  - {x: -4.0, y: -4.0, accel: 0.999218, body_dir: -39.304, ball_dir: -11.7553}
  - {x: -4.0, y: -2.0, accel: 0.89803, body_dir: -35.7195, ball_dir: -10.7659}
  - {x: -4.0, y: 2.0, accel: 0.992052, body_dir: -21.3543, ball_dir: 5.9799}
  - {x: -4.0, y: 4.0, accel: 0.962015, body_dir: -32.8496, ball_dir: 7.938}
  - {x: -4.0, y: 7.0, accel: 0.972853, body_dir: -36.3806, ball_dir: 0.5012}
  - {x: -2.5, y: -7.0, accel: 0.97389, body_dir: -35.0224, ball_dir: 1.3694}
  - {x: -2.5, y: -4.0, accel: 0.959679, body_dir: -34.7447, ball_dir: 3.3198}
  - {x: -2.5, y: -2.0, accel: 0.963551, body_dir: -36.1602, ball_dir: -15.1338}
  - {x: -2.5, y: 2.0, accel: 0.962678, body_dir: -19.367, ball_dir: 7.8751}
  - {x: -2.5, y: 4.0, accel: 0.966491, body_dir: -37.5167, ball_dir: 7.7022}
  - {x: -2.5, y: 7.0, accel: 0.965125, body_dir: -33.6652, ball_dir: -3.2208}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -46.5545, ball_dir: 3.9089}
  - {x: -1.0, y: -4.0, accel: 0.960926, body_dir: -25.1043, ball_dir: -1.4259}
  - {x: -1.0, y: -2.0, accel: 0.884126, body_dir: -45.7127, ball_dir: -8.1802}
  - {x: -1.0, y: 2.0, accel: 0.910541, body_dir: -33.2755, ball_dir: 10.6225}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: -36.7833, ball_dir: 1.2937}
  - {x: -1.0, y: 7.0, accel: 0.974636, body_dir: -39.6633, ball_dir: 4.895}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -43.6769, ball_dir: -5.2705}
  - {x: 0.5, y: -4.0, accel: 0.978265, body_dir: -27.3429, ball_dir: -13.6191}
  - {x: 0.5, y: -2.0, accel: 0.985117, body_dir: -30.2742, ball_dir: -15.5663}
  - {x: 0.5, y: 2.0, accel: 0.977879, body_dir: -40.9121, ball_dir: 2.0613}
  - {x: 0.5, y: 4.0, accel: 0.994856, body_dir: -40.08, ball_dir: 9.1805}
  - {x: 0.5, y: 7.0, accel: 0.935179, body_dir: -34.6055, ball_dir: 0.3855}
  - {x: 2.0, y: -7.0, accel: 0.978566, body_dir: -37.1436, ball_dir: -5.4469}
  - {x: 2.0, y: -4.0, accel: 0.928054, body_dir: -33.04, ball_dir: -4.407}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -20.3005, ball_dir: -11.4227}
  - {x: 2.0, y: 2.0, accel: 0.96943, body_dir: -41.184, ball_dir: 12.3565}
  - {x: 2.0, y: 4.0, accel: 0.958912, body_dir: -31.0935, ball_dir: 1.2957}
  - {x: 2.0, y: 7.0, accel: 0.947623, body_dir: -37.3845, ball_dir: 7.614}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: -30.9434, ball_dir: 7.8279}
  - {x: 4.0, y: -4.0, accel: 0.968423, body_dir: -28.0852, ball_dir: 0.6372}
  - {x: 4.0, y: -2.0, accel: 0.968062, body_dir: -31.6799, ball_dir: -4.7244}
  - {x: 4.0, y: 2.0, accel: 0.969581, body_dir: -28.3887, ball_dir: -1.0798}
  - {x: 4.0, y: 4.0, accel: 0.983749, body_dir: -22.8804, ball_dir: 6.9025}
  - {x: 4.0, y: 7.0, accel: 0.978672, body_dir: -22.4951, ball_dir: 1.8665}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -35.8442, ball_dir: -5.5938}
  - {x: 7.0, y: -4.0, accel: 0.92579, body_dir: -35.6065, ball_dir: -3.3509}
  - {x: 7.0, y: -2.0, accel: 0.989008, body_dir: -32.5555, ball_dir: 6.3688}
  - {x: 7.0, y: 2.0, accel: 0.92927, body_dir: -38.454, ball_dir: 5.8411}
  - {x: 7.0, y: 4.0, accel: 0.996254, body_dir: -33.3294, ball_dir: 4.2674}
  - {x: 7.0, y: 7.0, accel: 0.933253, body_dir: -22.6676, ball_dir: 3.3189}
  - {x: -12.0, y: 0.0, accel: 0.988034, body_dir: -27.9371, ball_dir: -3.1293}
  - {x: -9.0, y: 0.0, accel: 0.924638, body_dir: -27.3343, ball_dir: 2.5044}
  - {x: -6.0, y: 0.0, accel: 0.960876, body_dir: -32.4754, ball_dir: 8.0787}
  - {x: -4.0, y: 0.0, accel: 0.95375, body_dir: -35.8674, ball_dir: 4.0044}
  - {x: -2.5, y: 0.0, accel: 0.967378, body_dir: -35.0753, ball_dir: 2.9589}
  - {x: -1.2, y: 0.0, accel: 0.932451, body_dir: -29.8156, ball_dir: -4.8231}
  - {x: 1.5, y: 0.0, accel: 0.996421, body_dir: -34.3498, ball_dir: -4.6196}
  - {x: 4.0, y: 0.0, accel: 0.974591, body_dir: -17.1553, ball_dir: -8.5458}
  - {x: 7.0, y: 0.0, accel: 0.98451, body_dir: -27.5548, ball_dir: 13.7996}

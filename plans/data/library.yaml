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
    best_fitness: 0.6163662937082129
    seed_fitness: 0.3564755128365957
    kept: GA rank 2
    validation_score: 0.6452370036188647
    seed_validation_score: 0.458093727209544
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.986993, body_dir: 39.0063, ball_dir: 0.2908}
  - {x: -12.0, y: -4.0, accel: 0.985985, body_dir: 42.9831, ball_dir: -1.026}
  - {x: -12.0, y: -2.0, accel: 0.999032, body_dir: 38.9294, ball_dir: 3.4014}
  - {x: -12.0, y: 2.0, accel: 0.995106, body_dir: 53.1618, ball_dir: 0.983}
  - {x: -12.0, y: 4.0, accel: 0.982061, body_dir: 46.3616, ball_dir: -0.9885}
  - {x: -12.0, y: 7.0, accel: 0.985697, body_dir: 40.1782, ball_dir: 0.6926}
  - {x: -9.0, y: -7.0, accel: 0.958164, body_dir: 47.0266, ball_dir: 0.5816}
  - {x: -9.0, y: -4.0, accel: 0.964876, body_dir: 45.9134, ball_dir: 4.5252}
  - {x: -9.0, y: -2.0, accel: 0.993415, body_dir: 38.9114, ball_dir: -11.0701}
  - {x: -9.0, y: 2.0, accel: 0.957796, body_dir: 56.0399, ball_dir: -3.9666}
  - {x: -9.0, y: 4.0, accel: 0.976427, body_dir: 41.9768, ball_dir: 1.8315}
  - {x: -9.0, y: 7.0, accel: 0.979418, body_dir: 43.4973, ball_dir: 0.7284}
  - {x: -6.0, y: -7.0, accel: 0.975321, body_dir: 40.2945, ball_dir: -3.5255}
  - {x: -6.0, y: -4.0, accel: 0.971102, body_dir: 35.228, ball_dir: -3.2002}
  - {x: -6.0, y: -2.0, accel: 0.963149, body_dir: 37.6575, ball_dir: -18.9903}
  - {x: -6.0, y: 2.0, accel: 0.979637, body_dir: 50.786, ball_dir: 12.9232}
  - {x: -6.0, y: 4.0, accel: 0.942349, body_dir: 51.0816, ball_dir: 9.7078}
  - {x: -6.0, y: 7.0, accel: 0.994519, body_dir: 42.1492, ball_dir: 0.2914}
  - {x: -4.0, y: -7.0, accel: 0.955759, body_dir: 49.7743, ball_dir: -9.6632}
  - {x: -4.0, y: -4.0, accel: 0.9759, body_dir: 52.5041, ball_dir: -18.4416}
  - {x: -4.0, y: -2.0, accel: 0.967834, body_dir: 27.5475, ball_dir: -30.5889}
  - {x: -4.0, y: 2.0, accel: 0.963038, body_dir: 54.4591, ball_dir: 30.5184}
  - {x: -4.0, y: 4.0, accel: 0.971647, body_dir: 42.6146, ball_dir: 15.4}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 49.498, ball_dir: 9.9628}
  - {x: -2.5, y: -7.0, accel: 0.99919, body_dir: 43.0484, ball_dir: -10.6484}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 39.1584, ball_dir: -17.817}
  - {x: -2.5, y: -2.0, accel: 0.973938, body_dir: 26.7104, ball_dir: -42.581}
  - {x: -2.5, y: 2.0, accel: 0.944671, body_dir: 71.5829, ball_dir: 33.3694}
  - {x: -2.5, y: 4.0, accel: 0.957628, body_dir: 52.3923, ball_dir: 21.1798}
  - {x: -2.5, y: 7.0, accel: 0.985191, body_dir: 42.6302, ball_dir: 6.3249}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 40.5836, ball_dir: -14.8708}
  - {x: -1.0, y: -4.0, accel: 0.982004, body_dir: 48.4859, ball_dir: -28.748}
  - {x: -1.0, y: -2.0, accel: 0.949037, body_dir: 31.5957, ball_dir: -45.3589}
  - {x: -1.0, y: 2.0, accel: 0.91273, body_dir: 61.7908, ball_dir: 35.8162}
  - {x: -1.0, y: 4.0, accel: 0.990896, body_dir: 47.3192, ball_dir: 35.2258}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 43.387, ball_dir: 7.7657}
  - {x: 0.5, y: -7.0, accel: 0.984647, body_dir: 38.1479, ball_dir: -5.6922}
  - {x: 0.5, y: -4.0, accel: 0.985003, body_dir: 40.3489, ball_dir: -37.1403}
  - {x: 0.5, y: -2.0, accel: 0.985226, body_dir: 32.093, ball_dir: -36.9928}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 60.3182, ball_dir: 40.4221}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 53.7708, ball_dir: 31.2519}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 50.6373, ball_dir: 17.1535}
  - {x: 2.0, y: -7.0, accel: 0.99281, body_dir: 41.4578, ball_dir: -9.4243}
  - {x: 2.0, y: -4.0, accel: 0.973585, body_dir: 41.8459, ball_dir: -21.4081}
  - {x: 2.0, y: -2.0, accel: 0.999025, body_dir: 36.5735, ball_dir: -45.2007}
  - {x: 2.0, y: 2.0, accel: 0.970569, body_dir: 54.6896, ball_dir: 43.5915}
  - {x: 2.0, y: 4.0, accel: 0.990118, body_dir: 48.4296, ball_dir: 22.2877}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 40.9031, ball_dir: 12.8319}
  - {x: 4.0, y: -7.0, accel: 0.949677, body_dir: 43.8882, ball_dir: -6.4368}
  - {x: 4.0, y: -4.0, accel: 0.989529, body_dir: 43.9804, ball_dir: -22.2391}
  - {x: 4.0, y: -2.0, accel: 0.993086, body_dir: 41.2084, ball_dir: -26.1052}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 50.0389, ball_dir: 22.516}
  - {x: 4.0, y: 4.0, accel: 0.981155, body_dir: 38.7445, ball_dir: 20.4354}
  - {x: 4.0, y: 7.0, accel: 0.965976, body_dir: 45.0271, ball_dir: 13.9591}
  - {x: 7.0, y: -7.0, accel: 0.988277, body_dir: 50.7975, ball_dir: -6.3765}
  - {x: 7.0, y: -4.0, accel: 0.996547, body_dir: 46.8854, ball_dir: -4.4062}
  - {x: 7.0, y: -2.0, accel: 0.953802, body_dir: 46.3912, ball_dir: 2.6337}
  - {x: 7.0, y: 2.0, accel: 0.984027, body_dir: 48.1049, ball_dir: 0.0063}
  - {x: 7.0, y: 4.0, accel: 0.93849, body_dir: 40.0401, ball_dir: -2.0532}
  - {x: 7.0, y: 7.0, accel: 0.991886, body_dir: 50.5663, ball_dir: 2.6922}
  - {x: -12.0, y: 0.0, accel: 0.99463, body_dir: 53.141, ball_dir: 1.9729}
  - {x: -9.0, y: 0.0, accel: 0.979039, body_dir: 68.4665, ball_dir: 3.6035}
  - {x: -6.0, y: 0.0, accel: 0.976193, body_dir: 75.1378, ball_dir: 18.4122}
  - {x: -4.0, y: 0.0, accel: 0.978103, body_dir: 75.2296, ball_dir: 30.4285}
  - {x: -2.5, y: 0.0, accel: 0.952197, body_dir: 79.969, ball_dir: 40.1628}
  - {x: -1.2, y: 0.0, accel: 0.844032, body_dir: 89.5328, ball_dir: 48.8423}
  - {x: 1.5, y: 0.0, accel: 0.99254, body_dir: 73.8033, ball_dir: -45.6739}
  - {x: 4.0, y: 0.0, accel: 0.96454, body_dir: 55.6956, ball_dir: -14.486}
  - {x: 7.0, y: 0.0, accel: 0.971937, body_dir: 38.3831, ball_dir: -6.7727}
- obstacle: [-45.0, -14.0]
  metadata:
    cell: 1
    best_fitness: 0.6720920928745645
    seed_fitness: 0.501941151043555
    kept: GA rank 1
    validation_score: 0.6969474478900651
    seed_validation_score: 0.5119274435629871
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.971808, body_dir: 32.0957, ball_dir: 0.5171}
  - {x: -12.0, y: -4.0, accel: 0.942884, body_dir: 35.5472, ball_dir: 11.1727}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 37.0837, ball_dir: -2.5946}
  - {x: -12.0, y: 2.0, accel: 0.987275, body_dir: 42.7158, ball_dir: 0.7393}
  - {x: -12.0, y: 4.0, accel: 0.991476, body_dir: 29.3695, ball_dir: 4.6615}
  - {x: -12.0, y: 7.0, accel: 0.973866, body_dir: 38.421, ball_dir: 7.6879}
  - {x: -9.0, y: -7.0, accel: 0.949962, body_dir: 44.9558, ball_dir: 1.4283}
  - {x: -9.0, y: -4.0, accel: 0.957413, body_dir: 32.6371, ball_dir: -4.6752}
  - {x: -9.0, y: -2.0, accel: 0.982224, body_dir: 33.2502, ball_dir: -6.1597}
  - {x: -9.0, y: 2.0, accel: 0.979918, body_dir: 47.1912, ball_dir: 6.0158}
  - {x: -9.0, y: 4.0, accel: 0.982627, body_dir: 34.6364, ball_dir: 2.4441}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 34.9971, ball_dir: -5.9901}
  - {x: -6.0, y: -7.0, accel: 0.998157, body_dir: 37.67, ball_dir: -0.573}
  - {x: -6.0, y: -4.0, accel: 0.966673, body_dir: 37.9373, ball_dir: -9.7081}
  - {x: -6.0, y: -2.0, accel: 0.984725, body_dir: 26.3693, ball_dir: -15.3115}
  - {x: -6.0, y: 2.0, accel: 0.996962, body_dir: 50.3686, ball_dir: 8.9633}
  - {x: -6.0, y: 4.0, accel: 0.977541, body_dir: 42.0033, ball_dir: 10.4247}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 40.9661, ball_dir: 11.3106}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 33.1277, ball_dir: -1.8395}
  - {x: -4.0, y: -4.0, accel: 0.9837, body_dir: 40.2513, ball_dir: -24.4477}
  - {x: -4.0, y: -2.0, accel: 0.95242, body_dir: 24.3694, ball_dir: -24.9119}
  - {x: -4.0, y: 2.0, accel: 0.927531, body_dir: 41.7573, ball_dir: 32.5589}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 43.1772, ball_dir: 17.4165}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 38.4564, ball_dir: 7.3698}
  - {x: -2.5, y: -7.0, accel: 0.983294, body_dir: 43.9774, ball_dir: -2.5056}
  - {x: -2.5, y: -4.0, accel: 0.935378, body_dir: 35.1295, ball_dir: -18.3505}
  - {x: -2.5, y: -2.0, accel: 0.930665, body_dir: 10.7606, ball_dir: -39.4888}
  - {x: -2.5, y: 2.0, accel: 0.93671, body_dir: 59.8832, ball_dir: 42.4222}
  - {x: -2.5, y: 4.0, accel: 0.986312, body_dir: 39.1082, ball_dir: 30.1659}
  - {x: -2.5, y: 7.0, accel: 0.938291, body_dir: 39.9803, ball_dir: 12.4311}
  - {x: -1.0, y: -7.0, accel: 0.958557, body_dir: 32.3433, ball_dir: -15.901}
  - {x: -1.0, y: -4.0, accel: 0.949031, body_dir: 27.2935, ball_dir: -26.5236}
  - {x: -1.0, y: -2.0, accel: 0.906338, body_dir: 14.7175, ball_dir: -42.1269}
  - {x: -1.0, y: 2.0, accel: 0.929324, body_dir: 56.5045, ball_dir: 44.3346}
  - {x: -1.0, y: 4.0, accel: 0.973242, body_dir: 32.4738, ball_dir: 27.8976}
  - {x: -1.0, y: 7.0, accel: 0.997194, body_dir: 28.0051, ball_dir: 7.6153}
  - {x: 0.5, y: -7.0, accel: 0.993158, body_dir: 30.7297, ball_dir: -15.9769}
  - {x: 0.5, y: -4.0, accel: 0.957609, body_dir: 32.5694, ball_dir: -23.2979}
  - {x: 0.5, y: -2.0, accel: 0.935816, body_dir: 17.8591, ball_dir: -47.7785}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 49.5927, ball_dir: 49.5727}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 33.7006, ball_dir: 29.8533}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 36.6072, ball_dir: 9.1882}
  - {x: 2.0, y: -7.0, accel: 0.98745, body_dir: 23.5226, ball_dir: -9.5997}
  - {x: 2.0, y: -4.0, accel: 0.927586, body_dir: 31.218, ball_dir: -29.7775}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 19.5166, ball_dir: -41.8628}
  - {x: 2.0, y: 2.0, accel: 0.946329, body_dir: 57.3476, ball_dir: 48.5153}
  - {x: 2.0, y: 4.0, accel: 0.973885, body_dir: 33.5306, ball_dir: 32.3641}
  - {x: 2.0, y: 7.0, accel: 0.980349, body_dir: 41.5814, ball_dir: 12.7609}
  - {x: 4.0, y: -7.0, accel: 0.998275, body_dir: 37.4701, ball_dir: -7.8795}
  - {x: 4.0, y: -4.0, accel: 0.99156, body_dir: 31.0558, ball_dir: -14.275}
  - {x: 4.0, y: -2.0, accel: 0.999601, body_dir: 30.4309, ball_dir: -26.2722}
  - {x: 4.0, y: 2.0, accel: 0.956109, body_dir: 35.4996, ball_dir: 26.6855}
  - {x: 4.0, y: 4.0, accel: 0.960122, body_dir: 32.239, ball_dir: 19.6414}
  - {x: 4.0, y: 7.0, accel: 0.998617, body_dir: 30.1833, ball_dir: 14.4403}
  - {x: 7.0, y: -7.0, accel: 0.970974, body_dir: 42.8296, ball_dir: 0.6886}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 40.5222, ball_dir: -13.8387}
  - {x: 7.0, y: -2.0, accel: 0.995056, body_dir: 33.4872, ball_dir: -3.7029}
  - {x: 7.0, y: 2.0, accel: 0.979083, body_dir: 34.1136, ball_dir: 10.3153}
  - {x: 7.0, y: 4.0, accel: 0.978421, body_dir: 38.2415, ball_dir: -3.2419}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 40.305, ball_dir: 10.9873}
  - {x: -12.0, y: 0.0, accel: 0.996203, body_dir: 57.202, ball_dir: -0.4942}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 61.5926, ball_dir: 4.6785}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 65.736, ball_dir: 19.3789}
  - {x: -4.0, y: 0.0, accel: 0.965828, body_dir: 79.2216, ball_dir: 34.3553}
  - {x: -2.5, y: 0.0, accel: 0.955647, body_dir: 77.5238, ball_dir: 36.0377}
  - {x: -1.2, y: 0.0, accel: 0.846238, body_dir: 74.1921, ball_dir: 42.341}
  - {x: 1.5, y: 0.0, accel: 0.965283, body_dir: 69.7379, ball_dir: -42.6778}
  - {x: 4.0, y: 0.0, accel: 0.930612, body_dir: 48.7187, ball_dir: -10.7624}
  - {x: 7.0, y: 0.0, accel: 0.949734, body_dir: 44.6083, ball_dir: -3.7065}
- obstacle: [-45.0, 0.0]
  metadata:
    cell: 2
    best_fitness: 0.6705814562080565
    seed_fitness: 0.42309523643695124
    kept: GA rank 2
    validation_score: 0.7282003468135201
    seed_validation_score: 0.5741339735751267
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 31.441, ball_dir: 4.7992}
  - {x: -12.0, y: -4.0, accel: 0.937697, body_dir: 33.9689, ball_dir: 6.5091}
  - {x: -12.0, y: -2.0, accel: 0.921979, body_dir: 22.9788, ball_dir: -0.7849}
  - {x: -12.0, y: 2.0, accel: 0.947696, body_dir: 45.8963, ball_dir: 4.845}
  - {x: -12.0, y: 4.0, accel: 0.950796, body_dir: 40.575, ball_dir: 6.8163}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 32.0876, ball_dir: -6.7497}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 22.2116, ball_dir: 5.9716}
  - {x: -9.0, y: -4.0, accel: 0.913815, body_dir: 23.8101, ball_dir: 0.0264}
  - {x: -9.0, y: -2.0, accel: 0.955609, body_dir: 37.6553, ball_dir: -5.1805}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 28.1952, ball_dir: -16.2989}
  - {x: -9.0, y: 4.0, accel: 0.953567, body_dir: 49.2596, ball_dir: -4.5523}
  - {x: -9.0, y: 7.0, accel: 0.999459, body_dir: 33.0777, ball_dir: -3.7684}
  - {x: -6.0, y: -7.0, accel: 0.940313, body_dir: 46.5111, ball_dir: -7.1252}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 28.201, ball_dir: 4.4847}
  - {x: -6.0, y: -2.0, accel: 0.987263, body_dir: 37.9488, ball_dir: -13.6413}
  - {x: -6.0, y: 2.0, accel: 0.984461, body_dir: 46.7895, ball_dir: 9.4678}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 33.4457, ball_dir: 7.9832}
  - {x: -6.0, y: 7.0, accel: 0.999012, body_dir: 50.239, ball_dir: 1.4881}
  - {x: -4.0, y: -7.0, accel: 0.950814, body_dir: 31.9866, ball_dir: -5.0731}
  - {x: -4.0, y: -4.0, accel: 0.969587, body_dir: 49.4622, ball_dir: -6.1233}
  - {x: -4.0, y: -2.0, accel: 0.987574, body_dir: 18.6446, ball_dir: -10.5106}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 43.2003, ball_dir: 7.3534}
  - {x: -4.0, y: 4.0, accel: 0.983326, body_dir: 36.7423, ball_dir: 18.6168}
  - {x: -4.0, y: 7.0, accel: 0.953918, body_dir: 34.4735, ball_dir: -7.0503}
  - {x: -2.5, y: -7.0, accel: 0.99586, body_dir: 27.9355, ball_dir: -3.3347}
  - {x: -2.5, y: -4.0, accel: 0.945718, body_dir: 33.7727, ball_dir: -20.9218}
  - {x: -2.5, y: -2.0, accel: 0.93233, body_dir: 24.623, ball_dir: -25.5901}
  - {x: -2.5, y: 2.0, accel: 0.894878, body_dir: 47.5288, ball_dir: 22.5025}
  - {x: -2.5, y: 4.0, accel: 0.965203, body_dir: 35.5937, ball_dir: 7.7062}
  - {x: -2.5, y: 7.0, accel: 0.99923, body_dir: 44.136, ball_dir: -5.3764}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 41.8605, ball_dir: -1.4226}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 38.9888, ball_dir: -27.8383}
  - {x: -1.0, y: -2.0, accel: 0.955507, body_dir: 26.126, ball_dir: -18.5241}
  - {x: -1.0, y: 2.0, accel: 0.865149, body_dir: 51.7459, ball_dir: 19.4354}
  - {x: -1.0, y: 4.0, accel: 0.901379, body_dir: 43.8073, ball_dir: 18.7978}
  - {x: -1.0, y: 7.0, accel: 0.97192, body_dir: 38.6654, ball_dir: 10.1505}
  - {x: 0.5, y: -7.0, accel: 0.976169, body_dir: 39.9045, ball_dir: -10.5665}
  - {x: 0.5, y: -4.0, accel: 0.971348, body_dir: 22.9088, ball_dir: -25.6987}
  - {x: 0.5, y: -2.0, accel: 0.958122, body_dir: 34.964, ball_dir: -26.8594}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 45.1308, ball_dir: 30.5728}
  - {x: 0.5, y: 4.0, accel: 0.991318, body_dir: 44.3106, ball_dir: 19.513}
  - {x: 0.5, y: 7.0, accel: 0.969345, body_dir: 35.3832, ball_dir: 7.9435}
  - {x: 2.0, y: -7.0, accel: 0.991735, body_dir: 33.5242, ball_dir: -7.0045}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 50.8264, ball_dir: -22.0955}
  - {x: 2.0, y: -2.0, accel: 0.970464, body_dir: 25.6947, ball_dir: -21.0224}
  - {x: 2.0, y: 2.0, accel: 0.990495, body_dir: 50.5096, ball_dir: 22.6215}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 44.4532, ball_dir: 16.758}
  - {x: 2.0, y: 7.0, accel: 0.947172, body_dir: 35.3452, ball_dir: 4.054}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 36.7126, ball_dir: -22.5778}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 38.5471, ball_dir: -18.5251}
  - {x: 4.0, y: -2.0, accel: 0.960024, body_dir: 29.3546, ball_dir: -18.8026}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 41.6131, ball_dir: 15.2434}
  - {x: 4.0, y: 4.0, accel: 0.974242, body_dir: 36.4408, ball_dir: 12.361}
  - {x: 4.0, y: 7.0, accel: 0.954968, body_dir: 32.6688, ball_dir: -5.4017}
  - {x: 7.0, y: -7.0, accel: 0.987906, body_dir: 35.7612, ball_dir: -6.0302}
  - {x: 7.0, y: -4.0, accel: 0.978393, body_dir: 30.5878, ball_dir: -2.2035}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 23.6104, ball_dir: -7.3823}
  - {x: 7.0, y: 2.0, accel: 0.970765, body_dir: 38.2439, ball_dir: 1.6757}
  - {x: 7.0, y: 4.0, accel: 0.960998, body_dir: 34.5119, ball_dir: 0.498}
  - {x: 7.0, y: 7.0, accel: 0.9725, body_dir: 38.7859, ball_dir: -6.9919}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 40.8774, ball_dir: 13.806}
  - {x: -9.0, y: 0.0, accel: 0.962749, body_dir: 44.3344, ball_dir: 8.503}
  - {x: -6.0, y: 0.0, accel: 0.977864, body_dir: 59.8075, ball_dir: 9.5006}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: 50.4792, ball_dir: 16.8399}
  - {x: -2.5, y: 0.0, accel: 0.900357, body_dir: 67.5923, ball_dir: 19.4906}
  - {x: -1.2, y: 0.0, accel: 0.884721, body_dir: 50.4452, ball_dir: 18.2511}
  - {x: 1.5, y: 0.0, accel: 0.937729, body_dir: 54.1177, ball_dir: -35.7349}
  - {x: 4.0, y: 0.0, accel: 0.992819, body_dir: 47.2164, ball_dir: -14.5082}
  - {x: 7.0, y: 0.0, accel: 0.915034, body_dir: 39.5016, ball_dir: 10.3047}
- obstacle: [-45.0, 14.0]
  metadata:
    cell: 3
    best_fitness: 0.657083979807333
    seed_fitness: 0.4931076189560931
    kept: GA rank 3
    validation_score: 0.6737264459042066
    seed_validation_score: 0.6003005897173217
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.973495, body_dir: -62.5104, ball_dir: -5.8143}
  - {x: -12.0, y: -4.0, accel: 0.981842, body_dir: -57.6368, ball_dir: -4.1416}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: -70.1505, ball_dir: -10.3773}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -75.1451, ball_dir: -5.1549}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: -54.5163, ball_dir: 4.2713}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -59.0874, ball_dir: 2.3772}
  - {x: -9.0, y: -7.0, accel: 0.997533, body_dir: -53.0519, ball_dir: -7.1791}
  - {x: -9.0, y: -4.0, accel: 0.999829, body_dir: -52.2752, ball_dir: 3.776}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -51.101, ball_dir: -8.8691}
  - {x: -9.0, y: 2.0, accel: 0.944876, body_dir: -56.1761, ball_dir: -3.6758}
  - {x: -9.0, y: 4.0, accel: 0.967852, body_dir: -61.3009, ball_dir: 1.5765}
  - {x: -9.0, y: 7.0, accel: 0.979715, body_dir: -48.3772, ball_dir: 4.1411}
  - {x: -6.0, y: -7.0, accel: 0.952967, body_dir: -63.4717, ball_dir: 2.4219}
  - {x: -6.0, y: -4.0, accel: 0.966187, body_dir: -49.5189, ball_dir: 7.1928}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -69.099, ball_dir: 2.6552}
  - {x: -6.0, y: 2.0, accel: 0.942988, body_dir: -62.0814, ball_dir: 6.2181}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -55.3266, ball_dir: -4.4065}
  - {x: -6.0, y: 7.0, accel: 0.977702, body_dir: -62.4876, ball_dir: -5.26}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -59.2214, ball_dir: 3.7555}
  - {x: -4.0, y: -4.0, accel: 0.963653, body_dir: -58.7412, ball_dir: 5.3038}
  - {x: -4.0, y: -2.0, accel: 0.947864, body_dir: -59.4442, ball_dir: -2.6795}
  - {x: -4.0, y: 2.0, accel: 0.946012, body_dir: -63.899, ball_dir: 0.7015}
  - {x: -4.0, y: 4.0, accel: 0.979303, body_dir: -60.5722, ball_dir: -1.2523}
  - {x: -4.0, y: 7.0, accel: 0.981722, body_dir: -63.5622, ball_dir: 0.1055}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -67.265, ball_dir: 3.3645}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: -73.4757, ball_dir: 5.5171}
  - {x: -2.5, y: -2.0, accel: 0.930356, body_dir: -57.1627, ball_dir: -2.2471}
  - {x: -2.5, y: 2.0, accel: 0.950997, body_dir: -63.452, ball_dir: 1.4228}
  - {x: -2.5, y: 4.0, accel: 0.91911, body_dir: -59.1337, ball_dir: -0.8788}
  - {x: -2.5, y: 7.0, accel: 0.99936, body_dir: -53.7618, ball_dir: -5.993}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -72.7641, ball_dir: 0.2488}
  - {x: -1.0, y: -4.0, accel: 0.986836, body_dir: -69.8615, ball_dir: 1.5399}
  - {x: -1.0, y: -2.0, accel: 0.960302, body_dir: -57.5367, ball_dir: -4.1576}
  - {x: -1.0, y: 2.0, accel: 0.885762, body_dir: -58.0143, ball_dir: -1.2694}
  - {x: -1.0, y: 4.0, accel: 0.896242, body_dir: -52.7675, ball_dir: 11.9721}
  - {x: -1.0, y: 7.0, accel: 0.982029, body_dir: -59.6636, ball_dir: -15.5398}
  - {x: 0.5, y: -7.0, accel: 0.950808, body_dir: -58.4454, ball_dir: -4.0529}
  - {x: 0.5, y: -4.0, accel: 0.973023, body_dir: -63.1137, ball_dir: 12.226}
  - {x: 0.5, y: -2.0, accel: 0.99094, body_dir: -60.3066, ball_dir: -10.8996}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: -44.807, ball_dir: -1.9867}
  - {x: 0.5, y: 4.0, accel: 0.936408, body_dir: -69.0386, ball_dir: 9.662}
  - {x: 0.5, y: 7.0, accel: 0.964462, body_dir: -43.5733, ball_dir: 5.6715}
  - {x: 2.0, y: -7.0, accel: 0.945107, body_dir: -56.0509, ball_dir: -17.0515}
  - {x: 2.0, y: -4.0, accel: 0.992581, body_dir: -49.0606, ball_dir: 9.7164}
  - {x: 2.0, y: -2.0, accel: 0.961977, body_dir: -65.3903, ball_dir: 5.4187}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: -52.8499, ball_dir: -0.1861}
  - {x: 2.0, y: 4.0, accel: 0.995382, body_dir: -59.6262, ball_dir: 11.2459}
  - {x: 2.0, y: 7.0, accel: 0.993855, body_dir: -60.7963, ball_dir: 11.4363}
  - {x: 4.0, y: -7.0, accel: 0.956749, body_dir: -48.6852, ball_dir: 5.3624}
  - {x: 4.0, y: -4.0, accel: 0.946966, body_dir: -58.6426, ball_dir: 11.7533}
  - {x: 4.0, y: -2.0, accel: 0.989415, body_dir: -59.5748, ball_dir: 1.2111}
  - {x: 4.0, y: 2.0, accel: 0.98126, body_dir: -58.5136, ball_dir: -2.6132}
  - {x: 4.0, y: 4.0, accel: 0.981752, body_dir: -49.8487, ball_dir: 3.5036}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -53.023, ball_dir: -4.6758}
  - {x: 7.0, y: -7.0, accel: 0.985998, body_dir: -62.2292, ball_dir: -3.5657}
  - {x: 7.0, y: -4.0, accel: 0.904705, body_dir: -71.1075, ball_dir: -4.5917}
  - {x: 7.0, y: -2.0, accel: 0.978837, body_dir: -61.4024, ball_dir: 9.062}
  - {x: 7.0, y: 2.0, accel: 0.978966, body_dir: -51.566, ball_dir: 2.383}
  - {x: 7.0, y: 4.0, accel: 0.972668, body_dir: -58.3641, ball_dir: 6.5724}
  - {x: 7.0, y: 7.0, accel: 0.99547, body_dir: -51.0989, ball_dir: 8.9282}
  - {x: -12.0, y: 0.0, accel: 0.985558, body_dir: -62.4948, ball_dir: -10.8834}
  - {x: -9.0, y: 0.0, accel: 0.991374, body_dir: -76.4047, ball_dir: 1.977}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: -65.3355, ball_dir: -9.5361}
  - {x: -4.0, y: 0.0, accel: 0.93364, body_dir: -62.0216, ball_dir: 2.8159}
  - {x: -2.5, y: 0.0, accel: 0.954007, body_dir: -55.284, ball_dir: 4.0731}
  - {x: -1.2, y: 0.0, accel: 0.892343, body_dir: -57.6798, ball_dir: -6.918}
  - {x: 1.5, y: 0.0, accel: 0.978027, body_dir: -54.3123, ball_dir: 1.5485}
  - {x: 4.0, y: 0.0, accel: 0.996459, body_dir: -54.2477, ball_dir: -0.0823}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -58.9077, ball_dir: 1.2108}
- obstacle: [-45.0, 28.0]
  metadata:
    cell: 4
    best_fitness: 0.6217245819536913
    seed_fitness: 0.40844750832381993
    kept: GA rank 5
    validation_score: 0.6715491618142656
    seed_validation_score: 0.5753913193617087
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -57.9166, ball_dir: -10.4013}
  - {x: -12.0, y: -4.0, accel: 0.996368, body_dir: -50.6551, ball_dir: 6.656}
  - {x: -12.0, y: -2.0, accel: 0.947435, body_dir: -50.4657, ball_dir: 9.2834}
  - {x: -12.0, y: 2.0, accel: 0.95666, body_dir: -51.5448, ball_dir: 0.3405}
  - {x: -12.0, y: 4.0, accel: 0.958642, body_dir: -65.1049, ball_dir: 7.8049}
  - {x: -12.0, y: 7.0, accel: 0.988534, body_dir: -61.3416, ball_dir: -2.9712}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -50.6088, ball_dir: -5.1075}
  - {x: -9.0, y: -4.0, accel: 0.978928, body_dir: -61.7748, ball_dir: -4.8964}
  - {x: -9.0, y: -2.0, accel: 0.967682, body_dir: -51.8046, ball_dir: -4.781}
  - {x: -9.0, y: 2.0, accel: 0.961556, body_dir: -64.8219, ball_dir: -0.6678}
  - {x: -9.0, y: 4.0, accel: 0.994446, body_dir: -66.5369, ball_dir: 4.7543}
  - {x: -9.0, y: 7.0, accel: 0.990716, body_dir: -50.4387, ball_dir: 3.8144}
  - {x: -6.0, y: -7.0, accel: 0.984321, body_dir: -60.5859, ball_dir: 5.642}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -53.5378, ball_dir: -14.399}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -60.1398, ball_dir: -4.0517}
  - {x: -6.0, y: 2.0, accel: 0.974921, body_dir: -61.558, ball_dir: -8.5085}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -50.9735, ball_dir: -3.5428}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: -54.0017, ball_dir: 8.9727}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -60.5053, ball_dir: 6.2546}
  - {x: -4.0, y: -4.0, accel: 0.982114, body_dir: -54.6853, ball_dir: -7.2017}
  - {x: -4.0, y: -2.0, accel: 0.98709, body_dir: -64.0031, ball_dir: -9.4944}
  - {x: -4.0, y: 2.0, accel: 0.974728, body_dir: -58.6342, ball_dir: 0.1666}
  - {x: -4.0, y: 4.0, accel: 0.97584, body_dir: -56.7657, ball_dir: -2.4593}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: -54.4048, ball_dir: 0.6258}
  - {x: -2.5, y: -7.0, accel: 0.940534, body_dir: -62.804, ball_dir: -5.0878}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: -65.7291, ball_dir: -2.1961}
  - {x: -2.5, y: -2.0, accel: 0.988589, body_dir: -68.2737, ball_dir: -5.3648}
  - {x: -2.5, y: 2.0, accel: 0.959066, body_dir: -54.9758, ball_dir: 5.5167}
  - {x: -2.5, y: 4.0, accel: 0.951971, body_dir: -64.1052, ball_dir: -2.3638}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -70.7339, ball_dir: 10.0853}
  - {x: -1.0, y: -7.0, accel: 0.923829, body_dir: -67.2896, ball_dir: 4.1409}
  - {x: -1.0, y: -4.0, accel: 0.987836, body_dir: -64.4949, ball_dir: 2.6125}
  - {x: -1.0, y: -2.0, accel: 0.940656, body_dir: -67.6665, ball_dir: 2.6545}
  - {x: -1.0, y: 2.0, accel: 0.941428, body_dir: -57.1422, ball_dir: 3.7751}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: -65.4, ball_dir: -10.0022}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -54.3259, ball_dir: -4.4783}
  - {x: 0.5, y: -7.0, accel: 0.968577, body_dir: -55.7181, ball_dir: -1.1718}
  - {x: 0.5, y: -4.0, accel: 0.96586, body_dir: -68.6561, ball_dir: -0.1061}
  - {x: 0.5, y: -2.0, accel: 0.959761, body_dir: -54.1027, ball_dir: -2.2608}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: -52.1485, ball_dir: 1.5515}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -63.0203, ball_dir: -3.8207}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -67.8929, ball_dir: 4.9772}
  - {x: 2.0, y: -7.0, accel: 0.976923, body_dir: -60.4285, ball_dir: 2.5787}
  - {x: 2.0, y: -4.0, accel: 0.981473, body_dir: -51.5596, ball_dir: 6.4503}
  - {x: 2.0, y: -2.0, accel: 0.951345, body_dir: -51.4794, ball_dir: -2.5368}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: -74.9812, ball_dir: 5.8805}
  - {x: 2.0, y: 4.0, accel: 0.964819, body_dir: -73.6122, ball_dir: 6.4236}
  - {x: 2.0, y: 7.0, accel: 0.949122, body_dir: -62.9891, ball_dir: 3.5683}
  - {x: 4.0, y: -7.0, accel: 0.996377, body_dir: -56.1193, ball_dir: 12.4039}
  - {x: 4.0, y: -4.0, accel: 0.961332, body_dir: -68.2866, ball_dir: -1.1957}
  - {x: 4.0, y: -2.0, accel: 0.997483, body_dir: -53.9655, ball_dir: 10.1103}
  - {x: 4.0, y: 2.0, accel: 0.990974, body_dir: -55.8361, ball_dir: -6.2804}
  - {x: 4.0, y: 4.0, accel: 0.972532, body_dir: -54.375, ball_dir: 5.4438}
  - {x: 4.0, y: 7.0, accel: 0.978263, body_dir: -64.8426, ball_dir: -2.257}
  - {x: 7.0, y: -7.0, accel: 0.960068, body_dir: -57.7834, ball_dir: -3.5334}
  - {x: 7.0, y: -4.0, accel: 0.996752, body_dir: -60.9241, ball_dir: 6.7457}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: -65.0575, ball_dir: -1.2277}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -55.7825, ball_dir: 0.0736}
  - {x: 7.0, y: 4.0, accel: 0.955775, body_dir: -56.1453, ball_dir: -6.8855}
  - {x: 7.0, y: 7.0, accel: 0.994377, body_dir: -52.5163, ball_dir: -3.4251}
  - {x: -12.0, y: 0.0, accel: 0.991, body_dir: -54.9245, ball_dir: 2.1716}
  - {x: -9.0, y: 0.0, accel: 0.987979, body_dir: -52.297, ball_dir: 8.292}
  - {x: -6.0, y: 0.0, accel: 0.972389, body_dir: -57.6243, ball_dir: -1.7719}
  - {x: -4.0, y: 0.0, accel: 0.991249, body_dir: -63.5472, ball_dir: -0.3124}
  - {x: -2.5, y: 0.0, accel: 0.90915, body_dir: -55.5744, ball_dir: -2.809}
  - {x: -1.2, y: 0.0, accel: 0.851826, body_dir: -59.2798, ball_dir: 2.5253}
  - {x: 1.5, y: 0.0, accel: 0.988839, body_dir: -53.2878, ball_dir: -16.502}
  - {x: 4.0, y: 0.0, accel: 0.996012, body_dir: -51.1806, ball_dir: 5.0598}
  - {x: 7.0, y: 0.0, accel: 0.999601, body_dir: -48.4861, ball_dir: 7.9242}
- obstacle: [-30.0, -28.0]
  metadata:
    cell: 5
    best_fitness: 0.6479128801452259
    seed_fitness: 0.48327646334781593
    kept: GA rank 1
    validation_score: 0.7337049925007655
    seed_validation_score: 0.5666484015548935
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 34.4635, ball_dir: 4.9005}
  - {x: -12.0, y: -4.0, accel: 0.970497, body_dir: 30.6077, ball_dir: -6.9115}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 23.6771, ball_dir: 2.503}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 28.8372, ball_dir: 4.0781}
  - {x: -12.0, y: 4.0, accel: 0.966363, body_dir: 25.4351, ball_dir: 6.0582}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 35.9061, ball_dir: -0.8929}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 29.8199, ball_dir: -0.1998}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 31.7535, ball_dir: -8.8404}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 27.9367, ball_dir: 0.6853}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 32.839, ball_dir: -2.537}
  - {x: -9.0, y: 4.0, accel: 0.989265, body_dir: 27.0052, ball_dir: 7.7071}
  - {x: -9.0, y: 7.0, accel: 0.974282, body_dir: 30.5397, ball_dir: -8.2372}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 24.0997, ball_dir: -7.5648}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 33.6821, ball_dir: -7.3289}
  - {x: -6.0, y: -2.0, accel: 0.982633, body_dir: 19.292, ball_dir: -6.0581}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 35.8036, ball_dir: 22.2824}
  - {x: -6.0, y: 4.0, accel: 0.971875, body_dir: 24.0049, ball_dir: 13.6609}
  - {x: -6.0, y: 7.0, accel: 0.986887, body_dir: 28.1971, ball_dir: -1.8414}
  - {x: -4.0, y: -7.0, accel: 0.978059, body_dir: 33.8478, ball_dir: -0.0875}
  - {x: -4.0, y: -4.0, accel: 0.96468, body_dir: 23.7296, ball_dir: -23.0016}
  - {x: -4.0, y: -2.0, accel: 0.992354, body_dir: 6.8499, ball_dir: -23.1828}
  - {x: -4.0, y: 2.0, accel: 0.981218, body_dir: 46.212, ball_dir: 29.1268}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 26.6439, ball_dir: 21.0201}
  - {x: -4.0, y: 7.0, accel: 0.990169, body_dir: 32.1049, ball_dir: 11.3342}
  - {x: -2.5, y: -7.0, accel: 0.981834, body_dir: 24.3884, ball_dir: -9.6269}
  - {x: -2.5, y: -4.0, accel: 0.98229, body_dir: 25.2676, ball_dir: -23.7447}
  - {x: -2.5, y: -2.0, accel: 0.944936, body_dir: 7.7582, ball_dir: -39.0912}
  - {x: -2.5, y: 2.0, accel: 0.944357, body_dir: 50.5802, ball_dir: 43.7841}
  - {x: -2.5, y: 4.0, accel: 0.973681, body_dir: 29.2502, ball_dir: 21.1998}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 29.0785, ball_dir: 7.1304}
  - {x: -1.0, y: -7.0, accel: 0.98512, body_dir: 28.6167, ball_dir: -5.8956}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 34.8062, ball_dir: -28.2641}
  - {x: -1.0, y: -2.0, accel: 0.93199, body_dir: 9.7399, ball_dir: -43.7517}
  - {x: -1.0, y: 2.0, accel: 0.919353, body_dir: 52.1979, ball_dir: 47.1333}
  - {x: -1.0, y: 4.0, accel: 0.955341, body_dir: 33.7497, ball_dir: 20.3641}
  - {x: -1.0, y: 7.0, accel: 0.987607, body_dir: 27.2107, ball_dir: 7.2789}
  - {x: 0.5, y: -7.0, accel: 0.981998, body_dir: 29.8585, ball_dir: -8.5173}
  - {x: 0.5, y: -4.0, accel: 0.977074, body_dir: 25.9507, ball_dir: -33.3905}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 7.4711, ball_dir: -46.5643}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 52.0363, ball_dir: 39.6434}
  - {x: 0.5, y: 4.0, accel: 0.992249, body_dir: 30.6611, ball_dir: 21.8619}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 33.9647, ball_dir: 20.2093}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 25.1696, ball_dir: -7.1413}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 23.6228, ball_dir: -30.0171}
  - {x: 2.0, y: -2.0, accel: 0.991404, body_dir: 21.5906, ball_dir: -40.2558}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 39.5319, ball_dir: 41.8926}
  - {x: 2.0, y: 4.0, accel: 0.997497, body_dir: 32.1823, ball_dir: 20.6984}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 38.7966, ball_dir: 13.4635}
  - {x: 4.0, y: -7.0, accel: 0.999884, body_dir: 26.9283, ball_dir: -6.2342}
  - {x: 4.0, y: -4.0, accel: 0.970965, body_dir: 31.7053, ball_dir: -16.6435}
  - {x: 4.0, y: -2.0, accel: 0.997731, body_dir: 24.2697, ball_dir: -14.1089}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 28.3327, ball_dir: 21.7015}
  - {x: 4.0, y: 4.0, accel: 0.979091, body_dir: 35.4713, ball_dir: 13.363}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 24.0972, ball_dir: 11.3873}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 24.3986, ball_dir: -1.1454}
  - {x: 7.0, y: -4.0, accel: 0.975057, body_dir: 30.4589, ball_dir: -5.1234}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 27.9801, ball_dir: 3.8077}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 35.9346, ball_dir: 2.3322}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 38.179, ball_dir: 8.0247}
  - {x: 7.0, y: 7.0, accel: 0.95931, body_dir: 24.7303, ball_dir: 0.2415}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 43.9764, ball_dir: 1.0701}
  - {x: -9.0, y: 0.0, accel: 0.985881, body_dir: 52.9385, ball_dir: -5.8146}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 53.7249, ball_dir: 12.7744}
  - {x: -4.0, y: 0.0, accel: 0.974019, body_dir: 63.3742, ball_dir: 33.2904}
  - {x: -2.5, y: 0.0, accel: 0.929402, body_dir: 77.2795, ball_dir: 44.9582}
  - {x: -1.2, y: 0.0, accel: 0.842922, body_dir: 69.82, ball_dir: 40.7181}
  - {x: 1.5, y: 0.0, accel: 0.966533, body_dir: 54.4177, ball_dir: -32.5896}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 43.5352, ball_dir: -9.0458}
  - {x: 7.0, y: 0.0, accel: 0.970766, body_dir: 38.1323, ball_dir: -8.452}
- obstacle: [-30.0, -14.0]
  metadata:
    cell: 6
    best_fitness: 0.6644426184416948
    seed_fitness: 0.4485649506177998
    kept: GA rank 2
    validation_score: 0.7431485374396658
    seed_validation_score: 0.6422574155918677
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 66.9161, ball_dir: 1.7545}
  - {x: -12.0, y: -4.0, accel: 0.995971, body_dir: 59.2735, ball_dir: -0.5682}
  - {x: -12.0, y: -2.0, accel: 0.992716, body_dir: 59.3557, ball_dir: -2.1239}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 65.6144, ball_dir: 1.1064}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 60.9979, ball_dir: 0.8954}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 52.9331, ball_dir: -2.9789}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 62.8546, ball_dir: 1.2264}
  - {x: -9.0, y: -4.0, accel: 0.997086, body_dir: 57.9266, ball_dir: 5.244}
  - {x: -9.0, y: -2.0, accel: 0.98379, body_dir: 59.7425, ball_dir: -2.6602}
  - {x: -9.0, y: 2.0, accel: 0.996501, body_dir: 58.6911, ball_dir: -1.537}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 62.4997, ball_dir: -1.9009}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 62.3681, ball_dir: -2.6551}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 60.3015, ball_dir: 0.5849}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 60.693, ball_dir: 6.0665}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 61.786, ball_dir: -0.6456}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 56.049, ball_dir: 0.4633}
  - {x: -6.0, y: 4.0, accel: 0.969249, body_dir: 61.2606, ball_dir: -5.5543}
  - {x: -6.0, y: 7.0, accel: 0.97575, body_dir: 56.0512, ball_dir: 4.3241}
  - {x: -4.0, y: -7.0, accel: 0.99767, body_dir: 60.568, ball_dir: -0.7786}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 58.4652, ball_dir: -4.1824}
  - {x: -4.0, y: -2.0, accel: 0.990733, body_dir: 62.2755, ball_dir: -1.0022}
  - {x: -4.0, y: 2.0, accel: 0.969093, body_dir: 58.8009, ball_dir: -4.4147}
  - {x: -4.0, y: 4.0, accel: 0.960108, body_dir: 59.1554, ball_dir: -1.8873}
  - {x: -4.0, y: 7.0, accel: 0.984651, body_dir: 54.4471, ball_dir: 3.3955}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 59.9827, ball_dir: -2.2092}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 62.8458, ball_dir: -2.3119}
  - {x: -2.5, y: -2.0, accel: 0.967385, body_dir: 61.8354, ball_dir: -1.2521}
  - {x: -2.5, y: 2.0, accel: 0.96301, body_dir: 57.4099, ball_dir: -3.2913}
  - {x: -2.5, y: 4.0, accel: 0.978344, body_dir: 56.4847, ball_dir: 1.3253}
  - {x: -2.5, y: 7.0, accel: 0.973186, body_dir: 59.0697, ball_dir: -4.909}
  - {x: -1.0, y: -7.0, accel: 0.981381, body_dir: 58.7997, ball_dir: 3.1682}
  - {x: -1.0, y: -4.0, accel: 0.967423, body_dir: 60.915, ball_dir: -4.9971}
  - {x: -1.0, y: -2.0, accel: 0.927775, body_dir: 62.6207, ball_dir: 1.4394}
  - {x: -1.0, y: 2.0, accel: 0.91916, body_dir: 53.575, ball_dir: 3.3126}
  - {x: -1.0, y: 4.0, accel: 0.970526, body_dir: 60.0438, ball_dir: -6.9679}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 59.79, ball_dir: -6.2146}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 58.3184, ball_dir: 4.1511}
  - {x: 0.5, y: -4.0, accel: 0.978848, body_dir: 60.3792, ball_dir: -5.463}
  - {x: 0.5, y: -2.0, accel: 0.995215, body_dir: 56.3063, ball_dir: 0.2037}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 59.025, ball_dir: -2.7842}
  - {x: 0.5, y: 4.0, accel: 0.976721, body_dir: 58.852, ball_dir: 0.7413}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 57.8896, ball_dir: -0.3792}
  - {x: 2.0, y: -7.0, accel: 0.992854, body_dir: 60.5155, ball_dir: 2.2523}
  - {x: 2.0, y: -4.0, accel: 0.979357, body_dir: 64.3905, ball_dir: -5.7271}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 61.0695, ball_dir: -3.0356}
  - {x: 2.0, y: 2.0, accel: 0.983102, body_dir: 60.3894, ball_dir: 7.07}
  - {x: 2.0, y: 4.0, accel: 0.997489, body_dir: 57.9686, ball_dir: 1.1282}
  - {x: 2.0, y: 7.0, accel: 0.996491, body_dir: 62.5915, ball_dir: -5.9513}
  - {x: 4.0, y: -7.0, accel: 0.992336, body_dir: 57.4076, ball_dir: -0.9921}
  - {x: 4.0, y: -4.0, accel: 0.995362, body_dir: 58.4231, ball_dir: 2.3142}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: 61.8318, ball_dir: -1.2569}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 63.1594, ball_dir: 4.4021}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 54.8979, ball_dir: -3.7638}
  - {x: 4.0, y: 7.0, accel: 0.979969, body_dir: 57.6486, ball_dir: -1.524}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 56.9067, ball_dir: -1.7608}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 57.9527, ball_dir: 2.2991}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 62.9077, ball_dir: 6.8529}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 56.798, ball_dir: -0.2088}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 64.0557, ball_dir: -4.8143}
  - {x: 7.0, y: 7.0, accel: 0.988617, body_dir: 57.6213, ball_dir: 1.708}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 55.885, ball_dir: -3.0687}
  - {x: -9.0, y: 0.0, accel: 0.978638, body_dir: 63.2967, ball_dir: 3.489}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 59.5225, ball_dir: 1.7015}
  - {x: -4.0, y: 0.0, accel: 0.990508, body_dir: 55.393, ball_dir: -3.0724}
  - {x: -2.5, y: 0.0, accel: 0.910082, body_dir: 62.0248, ball_dir: 4.5635}
  - {x: -1.2, y: 0.0, accel: 0.892504, body_dir: 65.3155, ball_dir: 6.0919}
  - {x: 1.5, y: 0.0, accel: 0.98201, body_dir: 58.4576, ball_dir: -5.9957}
  - {x: 4.0, y: 0.0, accel: 0.979084, body_dir: 59.4709, ball_dir: -1.9378}
  - {x: 7.0, y: 0.0, accel: 0.988984, body_dir: 64.7544, ball_dir: 5.5597}
- obstacle: [-30.0, 0.0]
  metadata:
    cell: 7
    best_fitness: 0.6607791918228172
    seed_fitness: 0.5167732232122859
    kept: seed
    validation_score: 0.7575431044721063
    seed_validation_score: 0.7575431044721063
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
- obstacle: [-30.0, 14.0]
  metadata:
    cell: 8
    best_fitness: 0.6211804119923162
    seed_fitness: 0.5005995026299848
    kept: GA rank 2
    validation_score: 0.7535014932275175
    seed_validation_score: 0.6180887889201343
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.993806, body_dir: -54.1983, ball_dir: 1.1255}
  - {x: -12.0, y: -4.0, accel: 0.969301, body_dir: -54.9849, ball_dir: 8.047}
  - {x: -12.0, y: -2.0, accel: 0.997283, body_dir: -62.9199, ball_dir: 4.9911}
  - {x: -12.0, y: 2.0, accel: 0.976667, body_dir: -46.0898, ball_dir: -2.3989}
  - {x: -12.0, y: 4.0, accel: 0.989206, body_dir: -55.3979, ball_dir: 6.484}
  - {x: -12.0, y: 7.0, accel: 0.994984, body_dir: -51.7954, ball_dir: 0.391}
  - {x: -9.0, y: -7.0, accel: 0.969406, body_dir: -48.4063, ball_dir: 0.6113}
  - {x: -9.0, y: -4.0, accel: 0.949439, body_dir: -62.0217, ball_dir: 7.02}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -57.3403, ball_dir: 3.9212}
  - {x: -9.0, y: 2.0, accel: 0.955989, body_dir: -55.8082, ball_dir: -1.0741}
  - {x: -9.0, y: 4.0, accel: 0.985927, body_dir: -50.2505, ball_dir: -7.3097}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -45.4826, ball_dir: 9.6261}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -62.667, ball_dir: -1.3211}
  - {x: -6.0, y: -4.0, accel: 0.985573, body_dir: -60.0961, ball_dir: -1.6639}
  - {x: -6.0, y: -2.0, accel: 0.961523, body_dir: -51.1042, ball_dir: 5.1119}
  - {x: -6.0, y: 2.0, accel: 0.946144, body_dir: -58.3535, ball_dir: -7.6188}
  - {x: -6.0, y: 4.0, accel: 0.999977, body_dir: -71.4901, ball_dir: 8.7343}
  - {x: -6.0, y: 7.0, accel: 0.995268, body_dir: -51.4331, ball_dir: -1.2972}
  - {x: -4.0, y: -7.0, accel: 0.998319, body_dir: -57.9125, ball_dir: 1.0699}
  - {x: -4.0, y: -4.0, accel: 0.959571, body_dir: -55.2333, ball_dir: 11.0653}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -53.2303, ball_dir: -3.484}
  - {x: -4.0, y: 2.0, accel: 0.960339, body_dir: -54.8334, ball_dir: -6.5514}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: -65.6604, ball_dir: -9.3401}
  - {x: -4.0, y: 7.0, accel: 0.99739, body_dir: -57.0195, ball_dir: -5.0755}
  - {x: -2.5, y: -7.0, accel: 0.985919, body_dir: -57.2109, ball_dir: 10.2204}
  - {x: -2.5, y: -4.0, accel: 0.970431, body_dir: -60.2944, ball_dir: 6.0769}
  - {x: -2.5, y: -2.0, accel: 0.927018, body_dir: -49.5081, ball_dir: 3.8268}
  - {x: -2.5, y: 2.0, accel: 0.977473, body_dir: -52.7932, ball_dir: -8.7034}
  - {x: -2.5, y: 4.0, accel: 0.960885, body_dir: -49.0227, ball_dir: -4.5691}
  - {x: -2.5, y: 7.0, accel: 0.975792, body_dir: -58.859, ball_dir: -3.8223}
  - {x: -1.0, y: -7.0, accel: 0.989908, body_dir: -61.98, ball_dir: -0.8348}
  - {x: -1.0, y: -4.0, accel: 0.973056, body_dir: -55.3858, ball_dir: 17.7558}
  - {x: -1.0, y: -2.0, accel: 0.857634, body_dir: -54.8893, ball_dir: 6.1109}
  - {x: -1.0, y: 2.0, accel: 0.876853, body_dir: -57.4875, ball_dir: 7.0683}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: -66.3001, ball_dir: 2.8647}
  - {x: -1.0, y: 7.0, accel: 0.989946, body_dir: -64.3557, ball_dir: -1.1242}
  - {x: 0.5, y: -7.0, accel: 0.99444, body_dir: -49.5422, ball_dir: 4.5536}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -57.673, ball_dir: -6.9259}
  - {x: 0.5, y: -2.0, accel: 0.965014, body_dir: -63.7032, ball_dir: 0.4916}
  - {x: 0.5, y: 2.0, accel: 0.9496, body_dir: -61.1175, ball_dir: 4.3396}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -62.3509, ball_dir: 0.0762}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -47.6325, ball_dir: 1.8273}
  - {x: 2.0, y: -7.0, accel: 0.995184, body_dir: -70.2394, ball_dir: 3.0882}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -62.1894, ball_dir: 0.9418}
  - {x: 2.0, y: -2.0, accel: 0.984944, body_dir: -60.523, ball_dir: 10.5199}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: -60.3783, ball_dir: 2.2916}
  - {x: 2.0, y: 4.0, accel: 0.968637, body_dir: -63.6588, ball_dir: -1.7698}
  - {x: 2.0, y: 7.0, accel: 0.973111, body_dir: -50.5716, ball_dir: 2.1789}
  - {x: 4.0, y: -7.0, accel: 0.950327, body_dir: -47.6621, ball_dir: 5.0439}
  - {x: 4.0, y: -4.0, accel: 0.979657, body_dir: -52.1657, ball_dir: 10.9189}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: -68.9814, ball_dir: -10.12}
  - {x: 4.0, y: 2.0, accel: 0.985175, body_dir: -74.7959, ball_dir: 6.3621}
  - {x: 4.0, y: 4.0, accel: 0.938372, body_dir: -61.1562, ball_dir: -4.7216}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -64.0918, ball_dir: 6.6277}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -65.4074, ball_dir: 1.2845}
  - {x: 7.0, y: -4.0, accel: 0.992753, body_dir: -58.9138, ball_dir: 0.2397}
  - {x: 7.0, y: -2.0, accel: 0.98514, body_dir: -52.8516, ball_dir: -5.0642}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -63.8851, ball_dir: 5.5452}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -56.7697, ball_dir: -2.8405}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: -65.2767, ball_dir: -13.0466}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -63.7681, ball_dir: -0.938}
  - {x: -9.0, y: 0.0, accel: 0.959414, body_dir: -60.5736, ball_dir: -2.7409}
  - {x: -6.0, y: 0.0, accel: 0.987487, body_dir: -58.7139, ball_dir: -5.6756}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: -60.3784, ball_dir: 8.3159}
  - {x: -2.5, y: 0.0, accel: 1.0, body_dir: -60.5835, ball_dir: 1.9691}
  - {x: -1.2, y: 0.0, accel: 0.796308, body_dir: -53.3381, ball_dir: -5.1247}
  - {x: 1.5, y: 0.0, accel: 0.987, body_dir: -57.2167, ball_dir: 4.1886}
  - {x: 4.0, y: 0.0, accel: 0.9916, body_dir: -56.7468, ball_dir: 2.9055}
  - {x: 7.0, y: 0.0, accel: 0.942804, body_dir: -57.9069, ball_dir: 1.8497}
- obstacle: [-30.0, 28.0]
  metadata:
    cell: 9
    best_fitness: 0.6132264359131372
    seed_fitness: 0.48158184317945874
    kept: GA rank 2
    validation_score: 0.6891731319913597
    seed_validation_score: 0.5344857930396435
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: -49.8367, ball_dir: 12.9354}
  - {x: -12.0, y: -4.0, accel: 0.991343, body_dir: -59.2901, ball_dir: -7.9089}
  - {x: -12.0, y: -2.0, accel: 0.944326, body_dir: -72.0045, ball_dir: -15.5866}
  - {x: -12.0, y: 2.0, accel: 0.990747, body_dir: -52.8386, ball_dir: 12.3591}
  - {x: -12.0, y: 4.0, accel: 0.971705, body_dir: -65.8764, ball_dir: 4.875}
  - {x: -12.0, y: 7.0, accel: 0.988008, body_dir: -62.374, ball_dir: 9.6922}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -59.244, ball_dir: -9.3183}
  - {x: -9.0, y: -4.0, accel: 0.995471, body_dir: -60.1855, ball_dir: -9.4646}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -58.7605, ball_dir: -0.1314}
  - {x: -9.0, y: 2.0, accel: 0.957035, body_dir: -53.2525, ball_dir: -1.2816}
  - {x: -9.0, y: 4.0, accel: 0.99687, body_dir: -64.9182, ball_dir: 2.3849}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -59.2823, ball_dir: 2.1003}
  - {x: -6.0, y: -7.0, accel: 0.999669, body_dir: -64.0169, ball_dir: -15.5421}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -54.0387, ball_dir: -13.0601}
  - {x: -6.0, y: -2.0, accel: 0.955987, body_dir: -58.1157, ball_dir: -18.055}
  - {x: -6.0, y: 2.0, accel: 0.943145, body_dir: -40.9862, ball_dir: 20.7839}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -67.0656, ball_dir: 5.002}
  - {x: -6.0, y: 7.0, accel: 0.97403, body_dir: -48.7461, ball_dir: 5.1832}
  - {x: -4.0, y: -7.0, accel: 0.933684, body_dir: -66.1749, ball_dir: -10.8633}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -62.5045, ball_dir: -26.96}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -85.0944, ball_dir: -34.8513}
  - {x: -4.0, y: 2.0, accel: 0.983211, body_dir: -59.4298, ball_dir: 31.0653}
  - {x: -4.0, y: 4.0, accel: 0.9912, body_dir: -60.9719, ball_dir: 29.0798}
  - {x: -4.0, y: 7.0, accel: 0.962917, body_dir: -60.2984, ball_dir: 1.1567}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -58.4325, ball_dir: -12.0005}
  - {x: -2.5, y: -4.0, accel: 0.935206, body_dir: -60.7181, ball_dir: -28.2284}
  - {x: -2.5, y: -2.0, accel: 0.932666, body_dir: -72.5751, ball_dir: -33.5385}
  - {x: -2.5, y: 2.0, accel: 0.905087, body_dir: -44.2892, ball_dir: 39.6484}
  - {x: -2.5, y: 4.0, accel: 0.988913, body_dir: -65.0725, ball_dir: 30.7928}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -51.7142, ball_dir: -4.6727}
  - {x: -1.0, y: -7.0, accel: 0.929509, body_dir: -45.1459, ball_dir: -6.6533}
  - {x: -1.0, y: -4.0, accel: 0.955827, body_dir: -53.1651, ball_dir: -35.5459}
  - {x: -1.0, y: -2.0, accel: 0.88834, body_dir: -76.1495, ball_dir: -37.5397}
  - {x: -1.0, y: 2.0, accel: 0.883356, body_dir: -44.2606, ball_dir: 34.3602}
  - {x: -1.0, y: 4.0, accel: 0.977353, body_dir: -52.9142, ball_dir: 25.7382}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -60.6887, ball_dir: 12.9387}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -65.3531, ball_dir: -6.4509}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -61.0879, ball_dir: -27.6352}
  - {x: 0.5, y: -2.0, accel: 0.992276, body_dir: -73.9636, ball_dir: -50.3907}
  - {x: 0.5, y: 2.0, accel: 0.945945, body_dir: -42.9988, ball_dir: 46.8541}
  - {x: 0.5, y: 4.0, accel: 0.9666, body_dir: -67.3315, ball_dir: 32.552}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -66.7543, ball_dir: 8.6154}
  - {x: 2.0, y: -7.0, accel: 0.992697, body_dir: -61.7445, ball_dir: -7.3806}
  - {x: 2.0, y: -4.0, accel: 0.970893, body_dir: -54.3783, ball_dir: -26.006}
  - {x: 2.0, y: -2.0, accel: 0.969629, body_dir: -75.4358, ball_dir: -36.6191}
  - {x: 2.0, y: 2.0, accel: 0.945862, body_dir: -42.6523, ball_dir: 49.4786}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -60.8809, ball_dir: 23.5389}
  - {x: 2.0, y: 7.0, accel: 0.985528, body_dir: -53.3274, ball_dir: 11.1927}
  - {x: 4.0, y: -7.0, accel: 0.943774, body_dir: -65.391, ball_dir: -0.6443}
  - {x: 4.0, y: -4.0, accel: 0.960468, body_dir: -60.1354, ball_dir: -28.9896}
  - {x: 4.0, y: -2.0, accel: 0.952034, body_dir: -72.4002, ball_dir: -14.1848}
  - {x: 4.0, y: 2.0, accel: 0.987114, body_dir: -63.1224, ball_dir: 29.2651}
  - {x: 4.0, y: 4.0, accel: 0.980449, body_dir: -73.9649, ball_dir: 20.1625}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -58.3843, ball_dir: 0.3921}
  - {x: 7.0, y: -7.0, accel: 0.997835, body_dir: -55.2007, ball_dir: -0.4161}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -51.9162, ball_dir: -11.4038}
  - {x: 7.0, y: -2.0, accel: 0.965314, body_dir: -71.9204, ball_dir: 3.0857}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -59.2894, ball_dir: 1.0527}
  - {x: 7.0, y: 4.0, accel: 0.955015, body_dir: -58.8865, ball_dir: 2.373}
  - {x: 7.0, y: 7.0, accel: 0.970041, body_dir: -46.9741, ball_dir: -8.5803}
  - {x: -12.0, y: 0.0, accel: 0.948866, body_dir: -51.4905, ball_dir: 4.1985}
  - {x: -9.0, y: 0.0, accel: 0.971898, body_dir: -44.7153, ball_dir: 7.0416}
  - {x: -6.0, y: 0.0, accel: 0.991999, body_dir: -28.0773, ball_dir: 14.7199}
  - {x: -4.0, y: 0.0, accel: 0.989352, body_dir: -20.6427, ball_dir: 39.913}
  - {x: -2.5, y: 0.0, accel: 0.875176, body_dir: -10.2655, ball_dir: 38.3126}
  - {x: -1.2, y: 0.0, accel: 0.82649, body_dir: -22.8933, ball_dir: 53.2625}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: -28.1749, ball_dir: -40.0345}
  - {x: 4.0, y: 0.0, accel: 0.980889, body_dir: -48.8069, ball_dir: -16.9938}
  - {x: 7.0, y: 0.0, accel: 0.98033, body_dir: -59.284, ball_dir: 10.7657}
- obstacle: [-15.0, -28.0]
  metadata:
    cell: 10
    best_fitness: 0.6923241266161291
    seed_fitness: 0.5370212695180023
    kept: GA rank 2
    validation_score: 0.7857966108742719
    seed_validation_score: 0.688788027505304
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.987487, body_dir: 40.6253, ball_dir: -6.2176}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 47.3448, ball_dir: 10.0846}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 42.9084, ball_dir: 1.9399}
  - {x: -12.0, y: 2.0, accel: 0.967419, body_dir: 39.7228, ball_dir: -1.0933}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 43.0215, ball_dir: -7.2202}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 45.1186, ball_dir: 7.82}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 50.2742, ball_dir: -2.6491}
  - {x: -9.0, y: -4.0, accel: 0.978815, body_dir: 41.2483, ball_dir: 5.1288}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 46.1002, ball_dir: 9.9982}
  - {x: -9.0, y: 2.0, accel: 0.961479, body_dir: 33.9678, ball_dir: -2.1378}
  - {x: -9.0, y: 4.0, accel: 0.982475, body_dir: 38.2052, ball_dir: -5.3709}
  - {x: -9.0, y: 7.0, accel: 0.965209, body_dir: 35.0373, ball_dir: -4.4965}
  - {x: -6.0, y: -7.0, accel: 0.987642, body_dir: 49.9761, ball_dir: -8.1112}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 33.6835, ball_dir: 10.9608}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 45.3317, ball_dir: 1.3518}
  - {x: -6.0, y: 2.0, accel: 0.926838, body_dir: 39.433, ball_dir: 1.8755}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 39.7922, ball_dir: -3.3301}
  - {x: -6.0, y: 7.0, accel: 0.986907, body_dir: 46.9564, ball_dir: -5.4771}
  - {x: -4.0, y: -7.0, accel: 0.988932, body_dir: 37.2906, ball_dir: -6.9697}
  - {x: -4.0, y: -4.0, accel: 0.948664, body_dir: 45.6129, ball_dir: 1.0709}
  - {x: -4.0, y: -2.0, accel: 0.98612, body_dir: 47.3644, ball_dir: 0.4988}
  - {x: -4.0, y: 2.0, accel: 0.978251, body_dir: 43.9591, ball_dir: 11.2099}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 44.2496, ball_dir: 4.5797}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 43.3196, ball_dir: -0.3912}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 48.5399, ball_dir: -0.3857}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 52.0845, ball_dir: 0.707}
  - {x: -2.5, y: -2.0, accel: 0.911843, body_dir: 53.0688, ball_dir: 8.6461}
  - {x: -2.5, y: 2.0, accel: 0.941995, body_dir: 33.9908, ball_dir: 4.1703}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 45.9594, ball_dir: -2.1279}
  - {x: -2.5, y: 7.0, accel: 0.993736, body_dir: 40.6686, ball_dir: 12.7824}
  - {x: -1.0, y: -7.0, accel: 0.984189, body_dir: 37.2642, ball_dir: -0.617}
  - {x: -1.0, y: -4.0, accel: 0.971041, body_dir: 47.5453, ball_dir: 1.4101}
  - {x: -1.0, y: -2.0, accel: 0.951581, body_dir: 56.4427, ball_dir: -0.2659}
  - {x: -1.0, y: 2.0, accel: 0.933787, body_dir: 41.3781, ball_dir: 9.1306}
  - {x: -1.0, y: 4.0, accel: 0.985003, body_dir: 39.1615, ball_dir: -0.1977}
  - {x: -1.0, y: 7.0, accel: 0.962735, body_dir: 53.3946, ball_dir: 6.3485}
  - {x: 0.5, y: -7.0, accel: 0.984499, body_dir: 48.2372, ball_dir: -3.0575}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 35.9531, ball_dir: -9.3067}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 30.4317, ball_dir: 1.6317}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 46.2316, ball_dir: -5.5316}
  - {x: 0.5, y: 4.0, accel: 0.979237, body_dir: 42.228, ball_dir: 5.1371}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 54.8383, ball_dir: -1.0201}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 39.5367, ball_dir: -3.4049}
  - {x: 2.0, y: -4.0, accel: 0.995438, body_dir: 51.0059, ball_dir: 6.7487}
  - {x: 2.0, y: -2.0, accel: 0.977011, body_dir: 50.7743, ball_dir: 5.3719}
  - {x: 2.0, y: 2.0, accel: 0.990182, body_dir: 44.3804, ball_dir: -0.3344}
  - {x: 2.0, y: 4.0, accel: 0.919674, body_dir: 44.074, ball_dir: 0.6265}
  - {x: 2.0, y: 7.0, accel: 0.959835, body_dir: 47.6904, ball_dir: -3.5195}
  - {x: 4.0, y: -7.0, accel: 0.991507, body_dir: 39.0939, ball_dir: 0.3766}
  - {x: 4.0, y: -4.0, accel: 0.967818, body_dir: 46.8289, ball_dir: -11.1717}
  - {x: 4.0, y: -2.0, accel: 0.978643, body_dir: 51.6676, ball_dir: -5.4199}
  - {x: 4.0, y: 2.0, accel: 0.968536, body_dir: 38.3039, ball_dir: 1.5126}
  - {x: 4.0, y: 4.0, accel: 0.963543, body_dir: 43.3159, ball_dir: 8.774}
  - {x: 4.0, y: 7.0, accel: 0.938803, body_dir: 49.2331, ball_dir: 4.8721}
  - {x: 7.0, y: -7.0, accel: 0.970568, body_dir: 37.983, ball_dir: 5.7516}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 47.2785, ball_dir: 5.6371}
  - {x: 7.0, y: -2.0, accel: 0.998422, body_dir: 42.243, ball_dir: -4.5644}
  - {x: 7.0, y: 2.0, accel: 0.955831, body_dir: 49.9964, ball_dir: 3.3277}
  - {x: 7.0, y: 4.0, accel: 0.97239, body_dir: 36.4564, ball_dir: -3.828}
  - {x: 7.0, y: 7.0, accel: 0.948251, body_dir: 43.1167, ball_dir: 3.7258}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 40.2211, ball_dir: 2.2362}
  - {x: -9.0, y: 0.0, accel: 0.99468, body_dir: 47.0244, ball_dir: -6.5835}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 48.4357, ball_dir: -7.4725}
  - {x: -4.0, y: 0.0, accel: 0.97501, body_dir: 44.1468, ball_dir: -4.5229}
  - {x: -2.5, y: 0.0, accel: 0.916473, body_dir: 46.1016, ball_dir: -5.6668}
  - {x: -1.2, y: 0.0, accel: 0.862973, body_dir: 49.3684, ball_dir: -2.6643}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 54.6891, ball_dir: 6.2552}
  - {x: 4.0, y: 0.0, accel: 0.958206, body_dir: 46.8756, ball_dir: -0.9631}
  - {x: 7.0, y: 0.0, accel: 0.949017, body_dir: 39.8013, ball_dir: -6.9629}
- obstacle: [-15.0, -14.0]
  metadata:
    cell: 11
    best_fitness: 0.6651691666820366
    seed_fitness: 0.6092811929508779
    kept: GA rank 2
    validation_score: 0.7776048237267895
    seed_validation_score: 0.6810050503884698
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.987524, body_dir: 4.3048, ball_dir: -4.9651}
  - {x: -12.0, y: -4.0, accel: 0.992579, body_dir: -2.9396, ball_dir: -8.4396}
  - {x: -12.0, y: -2.0, accel: 0.963373, body_dir: 6.8912, ball_dir: -13.7043}
  - {x: -12.0, y: 2.0, accel: 0.999827, body_dir: 10.2232, ball_dir: 5.1749}
  - {x: -12.0, y: 4.0, accel: 0.962173, body_dir: -3.2656, ball_dir: 6.4562}
  - {x: -12.0, y: 7.0, accel: 0.963949, body_dir: 4.2072, ball_dir: -0.5009}
  - {x: -9.0, y: -7.0, accel: 0.980733, body_dir: -1.3798, ball_dir: -7.732}
  - {x: -9.0, y: -4.0, accel: 0.988824, body_dir: 0.7383, ball_dir: -11.3759}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -11.6356, ball_dir: 0.7495}
  - {x: -9.0, y: 2.0, accel: 0.951172, body_dir: 8.9443, ball_dir: 0.2707}
  - {x: -9.0, y: 4.0, accel: 0.978939, body_dir: -1.934, ball_dir: 7.6347}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -7.4229, ball_dir: 2.6467}
  - {x: -6.0, y: -7.0, accel: 0.969607, body_dir: 0.5905, ball_dir: -9.1655}
  - {x: -6.0, y: -4.0, accel: 0.963812, body_dir: -5.8942, ball_dir: -10.4575}
  - {x: -6.0, y: -2.0, accel: 0.989368, body_dir: -11.557, ball_dir: 1.3081}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 16.4923, ball_dir: 11.0881}
  - {x: -6.0, y: 4.0, accel: 0.985063, body_dir: -0.7971, ball_dir: 5.5709}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 0.2296, ball_dir: 6.2509}
  - {x: -4.0, y: -7.0, accel: 0.992212, body_dir: 0.2985, ball_dir: 4.0153}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 7.9124, ball_dir: -9.8782}
  - {x: -4.0, y: -2.0, accel: 0.962327, body_dir: -17.9794, ball_dir: -37.9944}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 14.9143, ball_dir: 24.3258}
  - {x: -4.0, y: 4.0, accel: 0.980506, body_dir: -3.3034, ball_dir: 23.2826}
  - {x: -4.0, y: 7.0, accel: 0.943387, body_dir: -9.5845, ball_dir: 6.413}
  - {x: -2.5, y: -7.0, accel: 0.96669, body_dir: 1.6078, ball_dir: -2.3823}
  - {x: -2.5, y: -4.0, accel: 0.97823, body_dir: 10.7549, ball_dir: -31.224}
  - {x: -2.5, y: -2.0, accel: 0.941377, body_dir: -16.7791, ball_dir: -38.1111}
  - {x: -2.5, y: 2.0, accel: 0.928183, body_dir: 15.1769, ball_dir: 38.424}
  - {x: -2.5, y: 4.0, accel: 0.979197, body_dir: 2.718, ball_dir: 26.6991}
  - {x: -2.5, y: 7.0, accel: 0.991557, body_dir: 1.0931, ball_dir: 6.5605}
  - {x: -1.0, y: -7.0, accel: 0.984483, body_dir: 7.8356, ball_dir: -13.6192}
  - {x: -1.0, y: -4.0, accel: 0.950806, body_dir: 7.1335, ball_dir: -24.6907}
  - {x: -1.0, y: -2.0, accel: 0.893966, body_dir: -29.8849, ball_dir: -39.9393}
  - {x: -1.0, y: 2.0, accel: 0.916291, body_dir: 17.1128, ball_dir: 44.3494}
  - {x: -1.0, y: 4.0, accel: 0.952709, body_dir: -3.0059, ball_dir: 25.0636}
  - {x: -1.0, y: 7.0, accel: 0.992039, body_dir: -2.4968, ball_dir: 12.2771}
  - {x: 0.5, y: -7.0, accel: 0.993665, body_dir: 2.8814, ball_dir: -15.9363}
  - {x: 0.5, y: -4.0, accel: 0.953954, body_dir: 1.6527, ball_dir: -33.7147}
  - {x: 0.5, y: -2.0, accel: 0.942883, body_dir: -16.5367, ball_dir: -48.6787}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 15.0328, ball_dir: 42.7067}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 7.0759, ball_dir: 36.8574}
  - {x: 0.5, y: 7.0, accel: 0.95019, body_dir: 4.4618, ball_dir: 8.7098}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 3.1891, ball_dir: -12.1226}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 12.9559, ball_dir: -25.635}
  - {x: 2.0, y: -2.0, accel: 0.966253, body_dir: -13.8665, ball_dir: -34.837}
  - {x: 2.0, y: 2.0, accel: 0.950413, body_dir: 10.7412, ball_dir: 46.8255}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -2.4947, ball_dir: 24.6244}
  - {x: 2.0, y: 7.0, accel: 0.909337, body_dir: -2.9153, ball_dir: 8.1537}
  - {x: 4.0, y: -7.0, accel: 0.984255, body_dir: 0.3533, ball_dir: -3.9168}
  - {x: 4.0, y: -4.0, accel: 0.979406, body_dir: -2.5336, ball_dir: -18.2377}
  - {x: 4.0, y: -2.0, accel: 0.997238, body_dir: -0.8842, ball_dir: -15.3829}
  - {x: 4.0, y: 2.0, accel: 0.98272, body_dir: 16.2042, ball_dir: 28.4829}
  - {x: 4.0, y: 4.0, accel: 0.956283, body_dir: 3.3115, ball_dir: 18.303}
  - {x: 4.0, y: 7.0, accel: 0.990868, body_dir: 9.7553, ball_dir: 6.7899}
  - {x: 7.0, y: -7.0, accel: 0.987956, body_dir: 4.0803, ball_dir: -0.3121}
  - {x: 7.0, y: -4.0, accel: 0.983701, body_dir: 5.1222, ball_dir: -2.3921}
  - {x: 7.0, y: -2.0, accel: 0.990495, body_dir: -9.3347, ball_dir: -8.996}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 0.3315, ball_dir: -3.3704}
  - {x: 7.0, y: 4.0, accel: 0.970264, body_dir: -4.9876, ball_dir: 5.8708}
  - {x: 7.0, y: 7.0, accel: 0.991102, body_dir: 3.0154, ball_dir: -4.8542}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 15.3418, ball_dir: -0.2503}
  - {x: -9.0, y: 0.0, accel: 0.949406, body_dir: 12.3236, ball_dir: 3.3529}
  - {x: -6.0, y: 0.0, accel: 0.968899, body_dir: 31.3584, ball_dir: 8.8164}
  - {x: -4.0, y: 0.0, accel: 0.971353, body_dir: 30.6647, ball_dir: 30.5436}
  - {x: -2.5, y: 0.0, accel: 0.958759, body_dir: 41.1246, ball_dir: 34.4617}
  - {x: -1.2, y: 0.0, accel: 0.928169, body_dir: 39.5412, ball_dir: 39.9999}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 28.7435, ball_dir: -38.6941}
  - {x: 4.0, y: 0.0, accel: 0.956172, body_dir: 12.5309, ball_dir: -20.6518}
  - {x: 7.0, y: 0.0, accel: 0.977171, body_dir: 10.8395, ball_dir: 3.2409}
- obstacle: [-15.0, 0.0]
  metadata:
    cell: 12
    best_fitness: 0.7150134538740274
    seed_fitness: 0.5698472059557647
    kept: GA rank 5
    validation_score: 0.7810401883605184
    seed_validation_score: 0.7712557398433811
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.999811, body_dir: 25.2177, ball_dir: -1.0491}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 21.4223, ball_dir: -4.3674}
  - {x: -12.0, y: -2.0, accel: 0.995581, body_dir: 10.4756, ball_dir: 2.8245}
  - {x: -12.0, y: 2.0, accel: 0.970404, body_dir: 13.7934, ball_dir: 10.5597}
  - {x: -12.0, y: 4.0, accel: 0.999249, body_dir: 6.02, ball_dir: 0.1936}
  - {x: -12.0, y: 7.0, accel: 0.989341, body_dir: 36.267, ball_dir: -2.4554}
  - {x: -9.0, y: -7.0, accel: 0.919239, body_dir: 20.7506, ball_dir: 5.3116}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 26.4448, ball_dir: 8.1185}
  - {x: -9.0, y: -2.0, accel: 0.978148, body_dir: 13.4928, ball_dir: 5.6547}
  - {x: -9.0, y: 2.0, accel: 0.977505, body_dir: 36.9541, ball_dir: 7.2195}
  - {x: -9.0, y: 4.0, accel: 0.968751, body_dir: 26.8398, ball_dir: 16.4963}
  - {x: -9.0, y: 7.0, accel: 0.94102, body_dir: 23.8998, ball_dir: 5.1687}
  - {x: -6.0, y: -7.0, accel: 0.969891, body_dir: 7.0946, ball_dir: 2.2033}
  - {x: -6.0, y: -4.0, accel: 0.99182, body_dir: 30.9514, ball_dir: -24.9983}
  - {x: -6.0, y: -2.0, accel: 0.98738, body_dir: 19.8481, ball_dir: -6.0897}
  - {x: -6.0, y: 2.0, accel: 0.976221, body_dir: 39.3574, ball_dir: 13.5896}
  - {x: -6.0, y: 4.0, accel: 0.98037, body_dir: 26.8456, ball_dir: 12.5372}
  - {x: -6.0, y: 7.0, accel: 0.997785, body_dir: 33.7352, ball_dir: 2.1993}
  - {x: -4.0, y: -7.0, accel: 0.998379, body_dir: 21.1308, ball_dir: -2.9944}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 24.0834, ball_dir: -22.5121}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 7.6997, ball_dir: -34.6132}
  - {x: -4.0, y: 2.0, accel: 0.972194, body_dir: 33.8068, ball_dir: 34.3521}
  - {x: -4.0, y: 4.0, accel: 0.983281, body_dir: 18.8189, ball_dir: 19.8646}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 23.8136, ball_dir: 18.4259}
  - {x: -2.5, y: -7.0, accel: 0.966723, body_dir: 16.513, ball_dir: -22.8995}
  - {x: -2.5, y: -4.0, accel: 0.938013, body_dir: 15.4305, ball_dir: -25.9902}
  - {x: -2.5, y: -2.0, accel: 0.979728, body_dir: 2.1064, ball_dir: -49.5576}
  - {x: -2.5, y: 2.0, accel: 0.858881, body_dir: 50.8321, ball_dir: 30.0369}
  - {x: -2.5, y: 4.0, accel: 0.919253, body_dir: 25.333, ball_dir: 21.8158}
  - {x: -2.5, y: 7.0, accel: 0.947203, body_dir: 15.9967, ball_dir: 13.7897}
  - {x: -1.0, y: -7.0, accel: 0.986232, body_dir: 17.3319, ball_dir: -6.7655}
  - {x: -1.0, y: -4.0, accel: 0.984644, body_dir: 22.9184, ball_dir: -34.7517}
  - {x: -1.0, y: -2.0, accel: 0.905695, body_dir: 5.2552, ball_dir: -52.6059}
  - {x: -1.0, y: 2.0, accel: 0.910801, body_dir: 42.4309, ball_dir: 42.132}
  - {x: -1.0, y: 4.0, accel: 0.937268, body_dir: 19.4511, ball_dir: 30.028}
  - {x: -1.0, y: 7.0, accel: 0.960053, body_dir: 19.2362, ball_dir: 14.3261}
  - {x: 0.5, y: -7.0, accel: 0.965766, body_dir: 28.825, ball_dir: -16.2605}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 18.4183, ball_dir: -31.5538}
  - {x: 0.5, y: -2.0, accel: 0.924431, body_dir: 1.6914, ball_dir: -37.1206}
  - {x: 0.5, y: 2.0, accel: 0.974722, body_dir: 40.615, ball_dir: 43.5876}
  - {x: 0.5, y: 4.0, accel: 0.994937, body_dir: 15.337, ball_dir: 34.3072}
  - {x: 0.5, y: 7.0, accel: 0.977163, body_dir: 18.3411, ball_dir: 11.4935}
  - {x: 2.0, y: -7.0, accel: 0.95688, body_dir: 24.3337, ball_dir: -8.1397}
  - {x: 2.0, y: -4.0, accel: 0.989237, body_dir: 22.9808, ball_dir: -30.5558}
  - {x: 2.0, y: -2.0, accel: 0.978499, body_dir: 12.8586, ball_dir: -41.3129}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 37.2185, ball_dir: 51.1846}
  - {x: 2.0, y: 4.0, accel: 0.959813, body_dir: 15.7599, ball_dir: 32.4962}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 29.4569, ball_dir: 11.3654}
  - {x: 4.0, y: -7.0, accel: 0.966942, body_dir: 18.8631, ball_dir: -22.0922}
  - {x: 4.0, y: -4.0, accel: 0.958868, body_dir: 35.4637, ball_dir: -26.3267}
  - {x: 4.0, y: -2.0, accel: 0.943237, body_dir: 18.5953, ball_dir: -24.6516}
  - {x: 4.0, y: 2.0, accel: 0.984038, body_dir: 46.3383, ball_dir: 12.5949}
  - {x: 4.0, y: 4.0, accel: 0.941007, body_dir: 28.9858, ball_dir: 20.0627}
  - {x: 4.0, y: 7.0, accel: 0.945634, body_dir: 34.5107, ball_dir: 8.6541}
  - {x: 7.0, y: -7.0, accel: 0.943971, body_dir: 31.8142, ball_dir: 4.1313}
  - {x: 7.0, y: -4.0, accel: 0.977175, body_dir: 29.8095, ball_dir: -8.481}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 34.3583, ball_dir: -8.9873}
  - {x: 7.0, y: 2.0, accel: 0.966989, body_dir: 22.0463, ball_dir: 5.0157}
  - {x: 7.0, y: 4.0, accel: 0.999232, body_dir: 23.7836, ball_dir: -2.1097}
  - {x: 7.0, y: 7.0, accel: 0.977048, body_dir: 21.3287, ball_dir: 3.0342}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 32.8789, ball_dir: -0.2852}
  - {x: -9.0, y: 0.0, accel: 0.9813, body_dir: 55.5674, ball_dir: 3.6795}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 63.9837, ball_dir: 10.2622}
  - {x: -4.0, y: 0.0, accel: 0.965967, body_dir: 56.3027, ball_dir: 26.4213}
  - {x: -2.5, y: 0.0, accel: 0.880741, body_dir: 61.2602, ball_dir: 45.7941}
  - {x: -1.2, y: 0.0, accel: 0.86606, body_dir: 66.5568, ball_dir: 40.6338}
  - {x: 1.5, y: 0.0, accel: 0.973449, body_dir: 54.5295, ball_dir: -34.7137}
  - {x: 4.0, y: 0.0, accel: 0.984339, body_dir: 31.3363, ball_dir: -13.2763}
  - {x: 7.0, y: 0.0, accel: 0.976256, body_dir: 32.1151, ball_dir: -3.5719}
- obstacle: [-15.0, 14.0]
  metadata:
    cell: 13
    best_fitness: 0.6813661168305482
    seed_fitness: 0.5528361084006126
    kept: GA rank 4
    validation_score: 0.745843402669482
    seed_validation_score: 0.7141967366223443
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.988944, body_dir: 5.0221, ball_dir: 6.1704}
  - {x: -12.0, y: -4.0, accel: 0.984903, body_dir: -3.9323, ball_dir: -3.2523}
  - {x: -12.0, y: -2.0, accel: 0.995242, body_dir: -2.2079, ball_dir: -1.1424}
  - {x: -12.0, y: 2.0, accel: 0.981402, body_dir: 6.4455, ball_dir: 3.4073}
  - {x: -12.0, y: 4.0, accel: 0.951579, body_dir: 2.9469, ball_dir: -1.9316}
  - {x: -12.0, y: 7.0, accel: 0.972258, body_dir: 0.482, ball_dir: 4.2901}
  - {x: -9.0, y: -7.0, accel: 0.981712, body_dir: 1.4474, ball_dir: -1.8671}
  - {x: -9.0, y: -4.0, accel: 0.998931, body_dir: -0.8477, ball_dir: -2.3732}
  - {x: -9.0, y: -2.0, accel: 0.997777, body_dir: -5.7984, ball_dir: -5.96}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 9.2983, ball_dir: 5.5333}
  - {x: -9.0, y: 4.0, accel: 0.999141, body_dir: -1.2177, ball_dir: 1.567}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -0.8834, ball_dir: 2.0618}
  - {x: -6.0, y: -7.0, accel: 0.990868, body_dir: -3.8333, ball_dir: 1.485}
  - {x: -6.0, y: -4.0, accel: 0.97322, body_dir: 1.2439, ball_dir: -8.9148}
  - {x: -6.0, y: -2.0, accel: 0.987244, body_dir: -6.1684, ball_dir: -14.5179}
  - {x: -6.0, y: 2.0, accel: 0.984175, body_dir: 8.1776, ball_dir: 13.9119}
  - {x: -6.0, y: 4.0, accel: 0.952902, body_dir: -2.7223, ball_dir: 11.0361}
  - {x: -6.0, y: 7.0, accel: 0.98399, body_dir: 8.3196, ball_dir: -0.6446}
  - {x: -4.0, y: -7.0, accel: 0.988385, body_dir: -7.1574, ball_dir: -0.3585}
  - {x: -4.0, y: -4.0, accel: 0.972747, body_dir: -1.3205, ball_dir: -19.3131}
  - {x: -4.0, y: -2.0, accel: 0.978564, body_dir: -8.59, ball_dir: -32.8946}
  - {x: -4.0, y: 2.0, accel: 0.979652, body_dir: 19.5877, ball_dir: 27.2766}
  - {x: -4.0, y: 4.0, accel: 0.996667, body_dir: 8.6277, ball_dir: 14.6723}
  - {x: -4.0, y: 7.0, accel: 0.992892, body_dir: 0.3176, ball_dir: 3.9604}
  - {x: -2.5, y: -7.0, accel: 0.968175, body_dir: 1.894, ball_dir: -15.5723}
  - {x: -2.5, y: -4.0, accel: 0.988796, body_dir: 2.128, ball_dir: -19.1484}
  - {x: -2.5, y: -2.0, accel: 0.920482, body_dir: -18.7443, ball_dir: -43.4385}
  - {x: -2.5, y: 2.0, accel: 0.925984, body_dir: 16.9642, ball_dir: 36.133}
  - {x: -2.5, y: 4.0, accel: 0.99125, body_dir: -2.3528, ball_dir: 26.1707}
  - {x: -2.5, y: 7.0, accel: 0.967799, body_dir: -2.5061, ball_dir: 16.261}
  - {x: -1.0, y: -7.0, accel: 0.994154, body_dir: -4.3613, ball_dir: -6.7104}
  - {x: -1.0, y: -4.0, accel: 0.940813, body_dir: 4.4614, ball_dir: -29.9928}
  - {x: -1.0, y: -2.0, accel: 0.922309, body_dir: -19.1716, ball_dir: -37.9013}
  - {x: -1.0, y: 2.0, accel: 0.904745, body_dir: 11.8572, ball_dir: 41.0159}
  - {x: -1.0, y: 4.0, accel: 0.961868, body_dir: 0.4344, ball_dir: 30.9204}
  - {x: -1.0, y: 7.0, accel: 0.998464, body_dir: 4.9345, ball_dir: 15.1974}
  - {x: 0.5, y: -7.0, accel: 0.960294, body_dir: -0.5568, ball_dir: -9.002}
  - {x: 0.5, y: -4.0, accel: 0.976679, body_dir: 6.1241, ball_dir: -39.6839}
  - {x: 0.5, y: -2.0, accel: 0.995651, body_dir: -19.7695, ball_dir: -45.7845}
  - {x: 0.5, y: 2.0, accel: 0.983187, body_dir: 13.4833, ball_dir: 42.7657}
  - {x: 0.5, y: 4.0, accel: 0.995189, body_dir: -1.3593, ball_dir: 38.8397}
  - {x: 0.5, y: 7.0, accel: 0.988934, body_dir: -1.4229, ball_dir: 4.7615}
  - {x: 2.0, y: -7.0, accel: 0.975712, body_dir: 7.7872, ball_dir: -5.1023}
  - {x: 2.0, y: -4.0, accel: 0.979196, body_dir: -2.3044, ball_dir: -31.3909}
  - {x: 2.0, y: -2.0, accel: 0.982339, body_dir: -7.7367, ball_dir: -36.178}
  - {x: 2.0, y: 2.0, accel: 0.974077, body_dir: 9.6078, ball_dir: 36.8607}
  - {x: 2.0, y: 4.0, accel: 0.98603, body_dir: 5.465, ball_dir: 23.4625}
  - {x: 2.0, y: 7.0, accel: 0.990294, body_dir: -8.2449, ball_dir: 0.8941}
  - {x: 4.0, y: -7.0, accel: 0.991707, body_dir: 9.0911, ball_dir: -15.1741}
  - {x: 4.0, y: -4.0, accel: 0.993899, body_dir: -4.0574, ball_dir: -13.4857}
  - {x: 4.0, y: -2.0, accel: 0.984539, body_dir: 4.4977, ball_dir: -22.5814}
  - {x: 4.0, y: 2.0, accel: 0.994191, body_dir: 5.2394, ball_dir: 26.752}
  - {x: 4.0, y: 4.0, accel: 0.96121, body_dir: 2.1995, ball_dir: 18.6733}
  - {x: 4.0, y: 7.0, accel: 0.982722, body_dir: 7.6335, ball_dir: 1.0334}
  - {x: 7.0, y: -7.0, accel: 0.981323, body_dir: -1.0541, ball_dir: -8.473}
  - {x: 7.0, y: -4.0, accel: 0.992095, body_dir: 5.0586, ball_dir: -1.9821}
  - {x: 7.0, y: -2.0, accel: 0.992001, body_dir: 6.8395, ball_dir: 2.2649}
  - {x: 7.0, y: 2.0, accel: 0.947943, body_dir: 2.5058, ball_dir: 11.48}
  - {x: 7.0, y: 4.0, accel: 0.979886, body_dir: 9.306, ball_dir: -3.8629}
  - {x: 7.0, y: 7.0, accel: 0.979859, body_dir: 1.0065, ball_dir: 3.4748}
  - {x: -12.0, y: 0.0, accel: 0.981368, body_dir: 16.8118, ball_dir: 3.3513}
  - {x: -9.0, y: 0.0, accel: 0.990333, body_dir: 13.5715, ball_dir: 3.0828}
  - {x: -6.0, y: 0.0, accel: 0.996618, body_dir: 31.1314, ball_dir: 15.0807}
  - {x: -4.0, y: 0.0, accel: 0.94053, body_dir: 39.0551, ball_dir: 35.0049}
  - {x: -2.5, y: 0.0, accel: 0.888514, body_dir: 42.9058, ball_dir: 37.2671}
  - {x: -1.2, y: 0.0, accel: 0.857201, body_dir: 43.3086, ball_dir: 45.4736}
  - {x: 1.5, y: 0.0, accel: 0.993485, body_dir: 30.3361, ball_dir: -36.6213}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 11.1717, ball_dir: -11.2979}
  - {x: 7.0, y: 0.0, accel: 0.991546, body_dir: 3.8209, ball_dir: -1.0165}
- obstacle: [-15.0, 28.0]
  metadata:
    cell: 14
    best_fitness: 0.6831551916571585
    seed_fitness: 0.5543277304765256
    kept: GA rank 5
    validation_score: 0.7820219371288197
    seed_validation_score: 0.5641782706528694
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.990478, body_dir: -47.2371, ball_dir: -5.5197}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: -53.0691, ball_dir: 8.2306}
  - {x: -12.0, y: -2.0, accel: 0.99825, body_dir: -48.8797, ball_dir: 22.0673}
  - {x: -12.0, y: 2.0, accel: 0.95807, body_dir: -51.8702, ball_dir: -0.4086}
  - {x: -12.0, y: 4.0, accel: 0.992725, body_dir: -46.1994, ball_dir: -2.0018}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -45.9364, ball_dir: 2.1655}
  - {x: -9.0, y: -7.0, accel: 0.970094, body_dir: -53.6098, ball_dir: -0.3305}
  - {x: -9.0, y: -4.0, accel: 0.987521, body_dir: -53.7994, ball_dir: -6.8766}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -61.1577, ball_dir: -15.2842}
  - {x: -9.0, y: 2.0, accel: 0.935953, body_dir: -49.6385, ball_dir: -0.6879}
  - {x: -9.0, y: 4.0, accel: 0.931544, body_dir: -39.4968, ball_dir: 2.488}
  - {x: -9.0, y: 7.0, accel: 0.948963, body_dir: -50.3036, ball_dir: 4.2934}
  - {x: -6.0, y: -7.0, accel: 0.89888, body_dir: -62.1157, ball_dir: -11.8255}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -60.6861, ball_dir: 0.1795}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -54.2129, ball_dir: -1.031}
  - {x: -6.0, y: 2.0, accel: 0.959544, body_dir: -44.6224, ball_dir: 20.935}
  - {x: -6.0, y: 4.0, accel: 0.958865, body_dir: -36.9617, ball_dir: 17.2613}
  - {x: -6.0, y: 7.0, accel: 0.94805, body_dir: -40.6402, ball_dir: 1.8047}
  - {x: -4.0, y: -7.0, accel: 0.994169, body_dir: -56.6553, ball_dir: -4.6791}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: -56.1186, ball_dir: -1.6564}
  - {x: -4.0, y: -2.0, accel: 0.962481, body_dir: -71.6093, ball_dir: -14.4597}
  - {x: -4.0, y: 2.0, accel: 0.982099, body_dir: -43.1162, ball_dir: 11.6348}
  - {x: -4.0, y: 4.0, accel: 0.96704, body_dir: -57.9762, ball_dir: 3.7202}
  - {x: -4.0, y: 7.0, accel: 0.981182, body_dir: -63.359, ball_dir: -7.8879}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -42.9259, ball_dir: -6.9189}
  - {x: -2.5, y: -4.0, accel: 0.99149, body_dir: -66.2508, ball_dir: -15.2063}
  - {x: -2.5, y: -2.0, accel: 0.922861, body_dir: -68.6413, ball_dir: -15.7415}
  - {x: -2.5, y: 2.0, accel: 0.921216, body_dir: -36.8201, ball_dir: 16.8704}
  - {x: -2.5, y: 4.0, accel: 0.968767, body_dir: -42.6582, ball_dir: 19.3568}
  - {x: -2.5, y: 7.0, accel: 0.957182, body_dir: -58.0217, ball_dir: 1.5363}
  - {x: -1.0, y: -7.0, accel: 0.955049, body_dir: -38.9985, ball_dir: -20.7063}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: -52.7639, ball_dir: -18.726}
  - {x: -1.0, y: -2.0, accel: 0.944752, body_dir: -65.1975, ball_dir: -20.0912}
  - {x: -1.0, y: 2.0, accel: 0.924266, body_dir: -49.141, ball_dir: 38.9946}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: -51.2424, ball_dir: 7.7801}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -57.3409, ball_dir: 6.7457}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -52.5094, ball_dir: -0.8036}
  - {x: 0.5, y: -4.0, accel: 0.975545, body_dir: -59.2361, ball_dir: -12.6953}
  - {x: 0.5, y: -2.0, accel: 0.979981, body_dir: -67.0549, ball_dir: -23.5496}
  - {x: 0.5, y: 2.0, accel: 0.952798, body_dir: -37.9274, ball_dir: 27.0507}
  - {x: 0.5, y: 4.0, accel: 0.998375, body_dir: -68.9415, ball_dir: 28.3743}
  - {x: 0.5, y: 7.0, accel: 0.945963, body_dir: -40.0296, ball_dir: 5.1768}
  - {x: 2.0, y: -7.0, accel: 0.998532, body_dir: -60.8281, ball_dir: -0.1108}
  - {x: 2.0, y: -4.0, accel: 0.994358, body_dir: -51.7931, ball_dir: -16.1052}
  - {x: 2.0, y: -2.0, accel: 0.983509, body_dir: -56.203, ball_dir: -29.7354}
  - {x: 2.0, y: 2.0, accel: 0.953299, body_dir: -39.0343, ball_dir: 8.8059}
  - {x: 2.0, y: 4.0, accel: 0.952707, body_dir: -51.2916, ball_dir: -1.5653}
  - {x: 2.0, y: 7.0, accel: 0.944077, body_dir: -54.9299, ball_dir: -4.4779}
  - {x: 4.0, y: -7.0, accel: 0.998724, body_dir: -54.6294, ball_dir: -0.6526}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: -55.1216, ball_dir: -7.7616}
  - {x: 4.0, y: -2.0, accel: 0.908492, body_dir: -49.147, ball_dir: -16.7662}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -48.8108, ball_dir: 21.1703}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -41.606, ball_dir: 13.5283}
  - {x: 4.0, y: 7.0, accel: 0.936275, body_dir: -49.6658, ball_dir: 13.2274}
  - {x: 7.0, y: -7.0, accel: 0.951553, body_dir: -52.4299, ball_dir: 0.8293}
  - {x: 7.0, y: -4.0, accel: 0.973393, body_dir: -46.2387, ball_dir: -6.6516}
  - {x: 7.0, y: -2.0, accel: 0.947224, body_dir: -45.2442, ball_dir: -3.0479}
  - {x: 7.0, y: 2.0, accel: 0.952722, body_dir: -44.7885, ball_dir: 11.3529}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -48.5844, ball_dir: 3.6599}
  - {x: 7.0, y: 7.0, accel: 0.958427, body_dir: -48.3077, ball_dir: -2.705}
  - {x: -12.0, y: 0.0, accel: 0.995249, body_dir: -38.3873, ball_dir: -3.3735}
  - {x: -9.0, y: 0.0, accel: 0.986406, body_dir: -38.7319, ball_dir: -0.1854}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: -41.7404, ball_dir: -7.718}
  - {x: -4.0, y: 0.0, accel: 0.977713, body_dir: -22.4123, ball_dir: 17.8916}
  - {x: -2.5, y: 0.0, accel: 0.945163, body_dir: -25.2402, ball_dir: 21.6051}
  - {x: -1.2, y: 0.0, accel: 0.885348, body_dir: -27.6479, ball_dir: 30.1452}
  - {x: 1.5, y: 0.0, accel: 0.960545, body_dir: -40.3083, ball_dir: -27.82}
  - {x: 4.0, y: 0.0, accel: 0.926717, body_dir: -45.4361, ball_dir: -4.1141}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -39.8952, ball_dir: 5.7266}
- obstacle: [0.0, -28.0]
  metadata:
    cell: 15
    best_fitness: 0.6790148250504966
    seed_fitness: 0.518159149608212
    kept: GA rank 4
    validation_score: 0.7318748996659553
    seed_validation_score: 0.6213488981965828
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.996837, body_dir: 37.3466, ball_dir: 0.1493}
  - {x: -12.0, y: -4.0, accel: 0.974983, body_dir: 26.2105, ball_dir: -1.9802}
  - {x: -12.0, y: -2.0, accel: 0.975488, body_dir: 32.4948, ball_dir: -4.0198}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 30.946, ball_dir: -6.6346}
  - {x: -12.0, y: 4.0, accel: 0.978478, body_dir: 30.0095, ball_dir: -0.0974}
  - {x: -12.0, y: 7.0, accel: 0.946665, body_dir: 31.6315, ball_dir: -4.361}
  - {x: -9.0, y: -7.0, accel: 0.989049, body_dir: 37.8268, ball_dir: 6.8943}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 25.5151, ball_dir: 3.1439}
  - {x: -9.0, y: -2.0, accel: 0.967877, body_dir: 24.9597, ball_dir: 2.765}
  - {x: -9.0, y: 2.0, accel: 0.968759, body_dir: 43.0904, ball_dir: 4.7281}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 32.7462, ball_dir: -7.8896}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 24.3221, ball_dir: -7.2016}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 31.4092, ball_dir: -5.224}
  - {x: -6.0, y: -4.0, accel: 0.980614, body_dir: 29.9586, ball_dir: -10.1141}
  - {x: -6.0, y: -2.0, accel: 0.975992, body_dir: 23.3312, ball_dir: -16.6606}
  - {x: -6.0, y: 2.0, accel: 0.969424, body_dir: 46.1388, ball_dir: 16.7918}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 38.3, ball_dir: 11.6301}
  - {x: -6.0, y: 7.0, accel: 0.997306, body_dir: 32.8871, ball_dir: -4.963}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 28.169, ball_dir: -9.6011}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 27.2547, ball_dir: -22.3754}
  - {x: -4.0, y: -2.0, accel: 0.952016, body_dir: 17.2718, ball_dir: -32.1685}
  - {x: -4.0, y: 2.0, accel: 0.970951, body_dir: 43.4146, ball_dir: 23.0877}
  - {x: -4.0, y: 4.0, accel: 0.988869, body_dir: 33.9635, ball_dir: 15.3168}
  - {x: -4.0, y: 7.0, accel: 0.991264, body_dir: 20.8676, ball_dir: 9.5054}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 35.3089, ball_dir: -9.6426}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 28.6636, ball_dir: -21.0704}
  - {x: -2.5, y: -2.0, accel: 0.96718, body_dir: 19.8824, ball_dir: -31.0224}
  - {x: -2.5, y: 2.0, accel: 0.952103, body_dir: 45.5445, ball_dir: 31.5836}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 30.972, ball_dir: 24.9267}
  - {x: -2.5, y: 7.0, accel: 0.951509, body_dir: 28.3294, ball_dir: 3.9758}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 34.3537, ball_dir: -13.9826}
  - {x: -1.0, y: -4.0, accel: 0.957175, body_dir: 24.7324, ball_dir: -32.6691}
  - {x: -1.0, y: -2.0, accel: 0.898173, body_dir: 9.9406, ball_dir: -44.6492}
  - {x: -1.0, y: 2.0, accel: 0.94389, body_dir: 56.4658, ball_dir: 42.2636}
  - {x: -1.0, y: 4.0, accel: 0.968783, body_dir: 28.4534, ball_dir: 30.5914}
  - {x: -1.0, y: 7.0, accel: 0.956379, body_dir: 33.9133, ball_dir: 7.7925}
  - {x: 0.5, y: -7.0, accel: 0.990339, body_dir: 29.4623, ball_dir: -9.263}
  - {x: 0.5, y: -4.0, accel: 0.973828, body_dir: 34.6422, ball_dir: -36.1162}
  - {x: 0.5, y: -2.0, accel: 0.980153, body_dir: 12.9431, ball_dir: -44.9203}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 46.2807, ball_dir: 42.0249}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 34.4049, ball_dir: 30.0592}
  - {x: 0.5, y: 7.0, accel: 0.99309, body_dir: 29.5912, ball_dir: 13.4639}
  - {x: 2.0, y: -7.0, accel: 0.990215, body_dir: 30.6211, ball_dir: -13.8921}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 27.6933, ball_dir: -26.0946}
  - {x: 2.0, y: -2.0, accel: 0.98472, body_dir: 19.8161, ball_dir: -42.2237}
  - {x: 2.0, y: 2.0, accel: 0.975058, body_dir: 37.5325, ball_dir: 39.0113}
  - {x: 2.0, y: 4.0, accel: 0.969182, body_dir: 29.8718, ball_dir: 34.1761}
  - {x: 2.0, y: 7.0, accel: 0.993435, body_dir: 33.3075, ball_dir: 7.2953}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 30.6185, ball_dir: -7.4938}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 27.7179, ball_dir: -16.9377}
  - {x: 4.0, y: -2.0, accel: 0.969915, body_dir: 25.2649, ball_dir: -16.5724}
  - {x: 4.0, y: 2.0, accel: 0.997176, body_dir: 38.3471, ball_dir: 28.808}
  - {x: 4.0, y: 4.0, accel: 0.997021, body_dir: 37.2742, ball_dir: 15.5893}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 33.5375, ball_dir: 11.3661}
  - {x: 7.0, y: -7.0, accel: 0.975662, body_dir: 33.86, ball_dir: -4.1591}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 25.7201, ball_dir: -0.3073}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 33.0788, ball_dir: -2.1698}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 27.9818, ball_dir: 2.8396}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 27.5289, ball_dir: 1.5549}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 33.7525, ball_dir: 5.0789}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 49.0935, ball_dir: 4.146}
  - {x: -9.0, y: 0.0, accel: 0.959974, body_dir: 44.7036, ball_dir: 8.2821}
  - {x: -6.0, y: 0.0, accel: 0.982604, body_dir: 56.9306, ball_dir: 14.2086}
  - {x: -4.0, y: 0.0, accel: 0.999822, body_dir: 69.2481, ball_dir: 32.3811}
  - {x: -2.5, y: 0.0, accel: 0.943959, body_dir: 72.8378, ball_dir: 41.355}
  - {x: -1.2, y: 0.0, accel: 0.872305, body_dir: 77.0222, ball_dir: 39.5484}
  - {x: 1.5, y: 0.0, accel: 0.993705, body_dir: 57.305, ball_dir: -37.3037}
  - {x: 4.0, y: 0.0, accel: 0.995924, body_dir: 42.3686, ball_dir: -11.3823}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 39.3933, ball_dir: 0.8416}
- obstacle: [0.0, -14.0]
  metadata:
    cell: 16
    best_fitness: 0.685673016740586
    seed_fitness: 0.4715466144335658
    kept: GA rank 5
    validation_score: 0.8057433930558777
    seed_validation_score: 0.7123973912397926
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.997558, body_dir: 57.0335, ball_dir: 4.8977}
  - {x: -12.0, y: -4.0, accel: 0.997551, body_dir: 59.4726, ball_dir: -3.8246}
  - {x: -12.0, y: -2.0, accel: 0.994845, body_dir: 57.1734, ball_dir: 6.3482}
  - {x: -12.0, y: 2.0, accel: 0.946179, body_dir: 61.684, ball_dir: 0.1991}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 45.7679, ball_dir: -8.8847}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 51.9007, ball_dir: 5.1001}
  - {x: -9.0, y: -7.0, accel: 0.971532, body_dir: 55.1301, ball_dir: 7.1754}
  - {x: -9.0, y: -4.0, accel: 0.99248, body_dir: 45.3841, ball_dir: 2.9327}
  - {x: -9.0, y: -2.0, accel: 0.991326, body_dir: 55.1034, ball_dir: -3.893}
  - {x: -9.0, y: 2.0, accel: 0.97125, body_dir: 49.5594, ball_dir: 0.2513}
  - {x: -9.0, y: 4.0, accel: 0.966225, body_dir: 40.2252, ball_dir: 1.3224}
  - {x: -9.0, y: 7.0, accel: 0.97632, body_dir: 49.5955, ball_dir: -6.2798}
  - {x: -6.0, y: -7.0, accel: 0.994202, body_dir: 43.8014, ball_dir: -1.5067}
  - {x: -6.0, y: -4.0, accel: 0.995695, body_dir: 57.2801, ball_dir: 5.6309}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 56.9935, ball_dir: -8.1807}
  - {x: -6.0, y: 2.0, accel: 0.968348, body_dir: 54.8865, ball_dir: -7.3155}
  - {x: -6.0, y: 4.0, accel: 0.965627, body_dir: 48.3116, ball_dir: 2.9003}
  - {x: -6.0, y: 7.0, accel: 0.985414, body_dir: 51.5291, ball_dir: -0.831}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 59.6064, ball_dir: 0.2008}
  - {x: -4.0, y: -4.0, accel: 0.967569, body_dir: 56.1553, ball_dir: 1.0967}
  - {x: -4.0, y: -2.0, accel: 0.978343, body_dir: 42.1898, ball_dir: -3.7241}
  - {x: -4.0, y: 2.0, accel: 0.988105, body_dir: 56.7789, ball_dir: 16.9728}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 53.7425, ball_dir: 3.8464}
  - {x: -4.0, y: 7.0, accel: 0.994148, body_dir: 54.8145, ball_dir: -4.1622}
  - {x: -2.5, y: -7.0, accel: 0.984554, body_dir: 54.8431, ball_dir: -4.808}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 60.0366, ball_dir: -2.0261}
  - {x: -2.5, y: -2.0, accel: 0.938653, body_dir: 47.7298, ball_dir: -11.4403}
  - {x: -2.5, y: 2.0, accel: 0.944698, body_dir: 49.632, ball_dir: 10.8462}
  - {x: -2.5, y: 4.0, accel: 0.955836, body_dir: 52.6491, ball_dir: 3.4287}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 52.1002, ball_dir: 1.3187}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 52.8137, ball_dir: 3.2828}
  - {x: -1.0, y: -4.0, accel: 0.988759, body_dir: 56.7728, ball_dir: -9.71}
  - {x: -1.0, y: -2.0, accel: 0.916525, body_dir: 47.9974, ball_dir: -7.4392}
  - {x: -1.0, y: 2.0, accel: 0.90529, body_dir: 60.8785, ball_dir: 13.3334}
  - {x: -1.0, y: 4.0, accel: 0.98642, body_dir: 55.4066, ball_dir: -0.2762}
  - {x: -1.0, y: 7.0, accel: 0.988039, body_dir: 56.8068, ball_dir: 2.723}
  - {x: 0.5, y: -7.0, accel: 0.995158, body_dir: 45.4718, ball_dir: -4.1698}
  - {x: 0.5, y: -4.0, accel: 0.97777, body_dir: 49.9256, ball_dir: -5.9132}
  - {x: 0.5, y: -2.0, accel: 0.999179, body_dir: 48.5319, ball_dir: -11.5201}
  - {x: 0.5, y: 2.0, accel: 0.949369, body_dir: 60.5262, ball_dir: 15.5069}
  - {x: 0.5, y: 4.0, accel: 0.976377, body_dir: 50.6066, ball_dir: 5.1893}
  - {x: 0.5, y: 7.0, accel: 0.97918, body_dir: 56.0141, ball_dir: 8.0283}
  - {x: 2.0, y: -7.0, accel: 0.964913, body_dir: 55.3844, ball_dir: -1.94}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 53.3806, ball_dir: -5.684}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 45.7925, ball_dir: -15.3207}
  - {x: 2.0, y: 2.0, accel: 0.997632, body_dir: 59.7113, ball_dir: 9.75}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 47.9469, ball_dir: 11.4705}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 50.7221, ball_dir: -0.8329}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 51.3987, ball_dir: 0.3345}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 55.3983, ball_dir: -10.7769}
  - {x: 4.0, y: -2.0, accel: 0.98865, body_dir: 60.685, ball_dir: 2.049}
  - {x: 4.0, y: 2.0, accel: 0.982418, body_dir: 53.4141, ball_dir: 6.696}
  - {x: 4.0, y: 4.0, accel: 0.995741, body_dir: 50.8491, ball_dir: 9.3621}
  - {x: 4.0, y: 7.0, accel: 0.994024, body_dir: 47.2386, ball_dir: 4.0939}
  - {x: 7.0, y: -7.0, accel: 0.977439, body_dir: 53.7783, ball_dir: -5.6183}
  - {x: 7.0, y: -4.0, accel: 0.941084, body_dir: 55.4819, ball_dir: -5.2132}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 50.8783, ball_dir: 4.5535}
  - {x: 7.0, y: 2.0, accel: 0.993324, body_dir: 46.5651, ball_dir: 8.7992}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 49.3162, ball_dir: 5.7441}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 51.6306, ball_dir: 0.5729}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 53.1613, ball_dir: 2.7506}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 54.7801, ball_dir: 2.3132}
  - {x: -6.0, y: 0.0, accel: 0.95431, body_dir: 55.0236, ball_dir: 4.5654}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: 57.8729, ball_dir: 8.3864}
  - {x: -2.5, y: 0.0, accel: 0.919178, body_dir: 50.5995, ball_dir: 9.5804}
  - {x: -1.2, y: 0.0, accel: 0.896743, body_dir: 62.5852, ball_dir: 3.1467}
  - {x: 1.5, y: 0.0, accel: 0.949207, body_dir: 63.7895, ball_dir: -9.8261}
  - {x: 4.0, y: 0.0, accel: 0.98018, body_dir: 47.7772, ball_dir: 2.3706}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 51.4707, ball_dir: -2.2438}
- obstacle: [0.0, 0.0]
  metadata:
    cell: 17
    best_fitness: 0.6792989014206494
    seed_fitness: 0.5042869240080937
    kept: GA rank 3
    validation_score: 0.7537762876315488
    seed_validation_score: 0.715235070544137
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.989387, body_dir: 39.189, ball_dir: 1.5223}
  - {x: -12.0, y: -4.0, accel: 0.996437, body_dir: 28.8958, ball_dir: -3.898}
  - {x: -12.0, y: -2.0, accel: 0.993165, body_dir: 21.0672, ball_dir: 2.6275}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 38.0758, ball_dir: 6.3474}
  - {x: -12.0, y: 4.0, accel: 0.995319, body_dir: 26.6432, ball_dir: -3.8507}
  - {x: -12.0, y: 7.0, accel: 0.971831, body_dir: 35.7457, ball_dir: 6.1892}
  - {x: -9.0, y: -7.0, accel: 0.981144, body_dir: 27.8432, ball_dir: -1.1887}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 26.401, ball_dir: -2.2348}
  - {x: -9.0, y: -2.0, accel: 0.9713, body_dir: 14.1001, ball_dir: -3.5448}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: 45.7621, ball_dir: -4.8078}
  - {x: -9.0, y: 4.0, accel: 0.964336, body_dir: 28.4195, ball_dir: 8.014}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 39.1005, ball_dir: 0.299}
  - {x: -6.0, y: -7.0, accel: 0.986416, body_dir: 38.5739, ball_dir: -2.591}
  - {x: -6.0, y: -4.0, accel: 0.988061, body_dir: 34.1007, ball_dir: -5.8711}
  - {x: -6.0, y: -2.0, accel: 0.992721, body_dir: 17.9144, ball_dir: -14.3391}
  - {x: -6.0, y: 2.0, accel: 0.945494, body_dir: 46.1265, ball_dir: 7.856}
  - {x: -6.0, y: 4.0, accel: 0.972897, body_dir: 24.0592, ball_dir: 8.6297}
  - {x: -6.0, y: 7.0, accel: 0.987431, body_dir: 44.8787, ball_dir: 1.5546}
  - {x: -4.0, y: -7.0, accel: 0.984562, body_dir: 33.3533, ball_dir: -9.2873}
  - {x: -4.0, y: -4.0, accel: 0.987342, body_dir: 25.862, ball_dir: -24.2318}
  - {x: -4.0, y: -2.0, accel: 0.939855, body_dir: 19.4883, ball_dir: -29.7606}
  - {x: -4.0, y: 2.0, accel: 0.971066, body_dir: 48.6411, ball_dir: 23.8827}
  - {x: -4.0, y: 4.0, accel: 0.957581, body_dir: 31.7592, ball_dir: 21.4146}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 26.8851, ball_dir: 6.7988}
  - {x: -2.5, y: -7.0, accel: 0.996996, body_dir: 25.5155, ball_dir: -16.2162}
  - {x: -2.5, y: -4.0, accel: 0.971156, body_dir: 27.9646, ball_dir: -34.2247}
  - {x: -2.5, y: -2.0, accel: 0.919247, body_dir: 14.806, ball_dir: -31.5612}
  - {x: -2.5, y: 2.0, accel: 0.913156, body_dir: 57.3896, ball_dir: 28.0176}
  - {x: -2.5, y: 4.0, accel: 0.937821, body_dir: 29.6393, ball_dir: 22.9822}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 27.3678, ball_dir: 18.5958}
  - {x: -1.0, y: -7.0, accel: 0.996795, body_dir: 25.5543, ball_dir: -5.3369}
  - {x: -1.0, y: -4.0, accel: 0.945104, body_dir: 32.9686, ball_dir: -17.1815}
  - {x: -1.0, y: -2.0, accel: 0.955704, body_dir: 13.9686, ball_dir: -37.7807}
  - {x: -1.0, y: 2.0, accel: 0.911547, body_dir: 52.6499, ball_dir: 43.0787}
  - {x: -1.0, y: 4.0, accel: 0.995018, body_dir: 39.2877, ball_dir: 21.9049}
  - {x: -1.0, y: 7.0, accel: 0.987501, body_dir: 33.0836, ball_dir: 13.3102}
  - {x: 0.5, y: -7.0, accel: 0.972674, body_dir: 25.7282, ball_dir: -14.5607}
  - {x: 0.5, y: -4.0, accel: 0.976743, body_dir: 32.8599, ball_dir: -30.7268}
  - {x: 0.5, y: -2.0, accel: 0.979134, body_dir: 21.7886, ball_dir: -36.266}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 48.9316, ball_dir: 45.6035}
  - {x: 0.5, y: 4.0, accel: 0.971399, body_dir: 29.3148, ball_dir: 31.6544}
  - {x: 0.5, y: 7.0, accel: 0.985187, body_dir: 28.62, ball_dir: 2.8756}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 35.8368, ball_dir: 1.1065}
  - {x: 2.0, y: -4.0, accel: 0.990856, body_dir: 31.2385, ball_dir: -29.4136}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 31.0517, ball_dir: -45.7061}
  - {x: 2.0, y: 2.0, accel: 0.989157, body_dir: 48.2947, ball_dir: 33.1472}
  - {x: 2.0, y: 4.0, accel: 0.99591, body_dir: 23.3941, ball_dir: 25.0683}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 23.867, ball_dir: 11.1953}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 28.3752, ball_dir: -1.3791}
  - {x: 4.0, y: -4.0, accel: 0.989603, body_dir: 38.0938, ball_dir: -16.8845}
  - {x: 4.0, y: -2.0, accel: 0.949754, body_dir: 33.3511, ball_dir: -21.9999}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 40.1892, ball_dir: 12.9031}
  - {x: 4.0, y: 4.0, accel: 0.988408, body_dir: 35.5352, ball_dir: 13.8852}
  - {x: 4.0, y: 7.0, accel: 0.965074, body_dir: 34.4686, ball_dir: 6.1778}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 33.9875, ball_dir: 0.534}
  - {x: 7.0, y: -4.0, accel: 0.962987, body_dir: 32.3471, ball_dir: -14.4671}
  - {x: 7.0, y: -2.0, accel: 0.981254, body_dir: 22.1111, ball_dir: -0.1269}
  - {x: 7.0, y: 2.0, accel: 0.969447, body_dir: 32.9477, ball_dir: -0.5628}
  - {x: 7.0, y: 4.0, accel: 0.93259, body_dir: 36.3454, ball_dir: 2.8245}
  - {x: 7.0, y: 7.0, accel: 0.935305, body_dir: 42.7435, ball_dir: -1.6789}
  - {x: -12.0, y: 0.0, accel: 0.999505, body_dir: 42.0267, ball_dir: 2.376}
  - {x: -9.0, y: 0.0, accel: 0.992926, body_dir: 48.7511, ball_dir: 3.0126}
  - {x: -6.0, y: 0.0, accel: 0.966498, body_dir: 57.4253, ball_dir: 13.4972}
  - {x: -4.0, y: 0.0, accel: 0.979216, body_dir: 69.4342, ball_dir: 40.9177}
  - {x: -2.5, y: 0.0, accel: 0.920554, body_dir: 66.295, ball_dir: 38.3054}
  - {x: -1.2, y: 0.0, accel: 0.825046, body_dir: 84.9382, ball_dir: 35.9472}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 56.1893, ball_dir: -42.4784}
  - {x: 4.0, y: 0.0, accel: 0.975136, body_dir: 47.3593, ball_dir: -12.055}
  - {x: 7.0, y: 0.0, accel: 0.998256, body_dir: 44.841, ball_dir: 2.9545}
- obstacle: [0.0, 14.0]
  metadata:
    cell: 18
    best_fitness: 0.6691900136251082
    seed_fitness: 0.4967078955595766
    kept: GA rank 2
    validation_score: 0.7470702195437968
    seed_validation_score: 0.6750513318302365
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 1.0509, ball_dir: 9.2951}
  - {x: -12.0, y: -4.0, accel: 0.976329, body_dir: 1.9469, ball_dir: -7.9121}
  - {x: -12.0, y: -2.0, accel: 0.980986, body_dir: 5.1006, ball_dir: 4.8911}
  - {x: -12.0, y: 2.0, accel: 0.992926, body_dir: 5.1091, ball_dir: -3.3458}
  - {x: -12.0, y: 4.0, accel: 0.951819, body_dir: 1.77, ball_dir: -3.4614}
  - {x: -12.0, y: 7.0, accel: 0.97704, body_dir: 0.5827, ball_dir: -6.1407}
  - {x: -9.0, y: -7.0, accel: 0.973567, body_dir: -1.3159, ball_dir: -0.7351}
  - {x: -9.0, y: -4.0, accel: 0.98841, body_dir: -0.2208, ball_dir: 5.2046}
  - {x: -9.0, y: -2.0, accel: 0.972512, body_dir: -0.4902, ball_dir: 3.7602}
  - {x: -9.0, y: 2.0, accel: 0.981875, body_dir: 2.1551, ball_dir: 2.9397}
  - {x: -9.0, y: 4.0, accel: 0.985304, body_dir: 7.2775, ball_dir: -0.6425}
  - {x: -9.0, y: 7.0, accel: 0.990782, body_dir: 4.7736, ball_dir: 0.2745}
  - {x: -6.0, y: -7.0, accel: 0.977619, body_dir: 3.0508, ball_dir: -5.6512}
  - {x: -6.0, y: -4.0, accel: 0.976929, body_dir: -2.1499, ball_dir: -8.9246}
  - {x: -6.0, y: -2.0, accel: 0.995122, body_dir: -6.311, ball_dir: -2.7798}
  - {x: -6.0, y: 2.0, accel: 0.963358, body_dir: 14.8094, ball_dir: 1.525}
  - {x: -6.0, y: 4.0, accel: 0.98153, body_dir: 1.4755, ball_dir: 7.9273}
  - {x: -6.0, y: 7.0, accel: 0.991603, body_dir: 0.7381, ball_dir: 0.3941}
  - {x: -4.0, y: -7.0, accel: 0.990971, body_dir: 5.2537, ball_dir: -8.202}
  - {x: -4.0, y: -4.0, accel: 0.982407, body_dir: -5.3484, ball_dir: -20.4308}
  - {x: -4.0, y: -2.0, accel: 0.991913, body_dir: -9.4587, ball_dir: -14.5851}
  - {x: -4.0, y: 2.0, accel: 0.969095, body_dir: 14.4706, ball_dir: 17.7618}
  - {x: -4.0, y: 4.0, accel: 0.972462, body_dir: 2.0484, ball_dir: 21.1982}
  - {x: -4.0, y: 7.0, accel: 0.970986, body_dir: 1.6466, ball_dir: 2.9494}
  - {x: -2.5, y: -7.0, accel: 0.98641, body_dir: -3.1737, ball_dir: -10.6518}
  - {x: -2.5, y: -4.0, accel: 0.951284, body_dir: -0.6488, ball_dir: -15.8271}
  - {x: -2.5, y: -2.0, accel: 0.930869, body_dir: -12.3324, ball_dir: -24.0133}
  - {x: -2.5, y: 2.0, accel: 0.978746, body_dir: 13.3077, ball_dir: 35.6508}
  - {x: -2.5, y: 4.0, accel: 0.97786, body_dir: -1.9293, ball_dir: 16.1351}
  - {x: -2.5, y: 7.0, accel: 0.974999, body_dir: 6.6224, ball_dir: 11.3017}
  - {x: -1.0, y: -7.0, accel: 0.982989, body_dir: 6.9619, ball_dir: -1.4049}
  - {x: -1.0, y: -4.0, accel: 0.959101, body_dir: 6.0241, ball_dir: -25.7957}
  - {x: -1.0, y: -2.0, accel: 0.940074, body_dir: -7.6269, ball_dir: -33.9909}
  - {x: -1.0, y: 2.0, accel: 0.917923, body_dir: 11.8785, ball_dir: 35.5143}
  - {x: -1.0, y: 4.0, accel: 0.957354, body_dir: -0.8411, ball_dir: 25.1851}
  - {x: -1.0, y: 7.0, accel: 0.996184, body_dir: -1.196, ball_dir: 9.311}
  - {x: 0.5, y: -7.0, accel: 0.972003, body_dir: 2.7193, ball_dir: -4.8573}
  - {x: 0.5, y: -4.0, accel: 0.986027, body_dir: 5.7204, ball_dir: -18.8566}
  - {x: 0.5, y: -2.0, accel: 0.984375, body_dir: -15.129, ball_dir: -32.4963}
  - {x: 0.5, y: 2.0, accel: 0.968423, body_dir: 12.5224, ball_dir: 28.8327}
  - {x: 0.5, y: 4.0, accel: 0.970866, body_dir: 0.0996, ball_dir: 20.0147}
  - {x: 0.5, y: 7.0, accel: 0.96775, body_dir: 5.0228, ball_dir: 15.7334}
  - {x: 2.0, y: -7.0, accel: 0.983403, body_dir: 4.5745, ball_dir: -6.7782}
  - {x: 2.0, y: -4.0, accel: 0.987823, body_dir: -1.6606, ball_dir: -20.3601}
  - {x: 2.0, y: -2.0, accel: 0.976093, body_dir: -4.8086, ball_dir: -26.1975}
  - {x: 2.0, y: 2.0, accel: 0.982069, body_dir: 9.3812, ball_dir: 25.1011}
  - {x: 2.0, y: 4.0, accel: 0.997633, body_dir: 2.504, ball_dir: 11.4039}
  - {x: 2.0, y: 7.0, accel: 0.961259, body_dir: -2.3953, ball_dir: 10.0742}
  - {x: 4.0, y: -7.0, accel: 0.987704, body_dir: -1.9279, ball_dir: 3.4084}
  - {x: 4.0, y: -4.0, accel: 0.975593, body_dir: 7.3087, ball_dir: -14.4965}
  - {x: 4.0, y: -2.0, accel: 0.948458, body_dir: 0.0056, ball_dir: -7.0673}
  - {x: 4.0, y: 2.0, accel: 0.990391, body_dir: 2.0735, ball_dir: 14.5066}
  - {x: 4.0, y: 4.0, accel: 0.967027, body_dir: -1.0764, ball_dir: 11.2814}
  - {x: 4.0, y: 7.0, accel: 0.984062, body_dir: 0.739, ball_dir: 0.3352}
  - {x: 7.0, y: -7.0, accel: 0.966318, body_dir: -1.6008, ball_dir: -3.5579}
  - {x: 7.0, y: -4.0, accel: 0.992642, body_dir: 7.4127, ball_dir: -3.3333}
  - {x: 7.0, y: -2.0, accel: 0.978729, body_dir: -4.1749, ball_dir: -10.4608}
  - {x: 7.0, y: 2.0, accel: 0.982439, body_dir: 4.968, ball_dir: 5.2531}
  - {x: 7.0, y: 4.0, accel: 0.938861, body_dir: 2.9824, ball_dir: 10.3183}
  - {x: 7.0, y: 7.0, accel: 0.967906, body_dir: 8.9802, ball_dir: 1.7757}
  - {x: -12.0, y: 0.0, accel: 0.988182, body_dir: 6.3786, ball_dir: 2.5814}
  - {x: -9.0, y: 0.0, accel: 0.991112, body_dir: 14.7759, ball_dir: -2.7192}
  - {x: -6.0, y: 0.0, accel: 0.993479, body_dir: 33.4909, ball_dir: 13.2195}
  - {x: -4.0, y: 0.0, accel: 0.975966, body_dir: 26.376, ball_dir: 20.404}
  - {x: -2.5, y: 0.0, accel: 0.910066, body_dir: 29.4473, ball_dir: 31.6158}
  - {x: -1.2, y: 0.0, accel: 0.835505, body_dir: 29.0419, ball_dir: 32.6508}
  - {x: 1.5, y: 0.0, accel: 0.981802, body_dir: 14.774, ball_dir: -27.4577}
  - {x: 4.0, y: 0.0, accel: 0.974404, body_dir: 14.3596, ball_dir: -8.1384}
  - {x: 7.0, y: 0.0, accel: 0.973424, body_dir: 9.5956, ball_dir: -1.0728}
- obstacle: [0.0, 28.0]
  metadata:
    cell: 19
    best_fitness: 0.7041173222613946
    seed_fitness: 0.5105127803103084
    kept: GA rank 3
    validation_score: 0.8036027248527913
    seed_validation_score: 0.6081880999523219
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.957425, body_dir: -40.8869, ball_dir: -0.1613}
  - {x: -12.0, y: -4.0, accel: 0.999441, body_dir: -36.3233, ball_dir: 0.1287}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: -33.2271, ball_dir: 9.0015}
  - {x: -12.0, y: 2.0, accel: 0.966016, body_dir: -25.4617, ball_dir: -0.2741}
  - {x: -12.0, y: 4.0, accel: 0.97644, body_dir: -28.798, ball_dir: 1.3953}
  - {x: -12.0, y: 7.0, accel: 0.96893, body_dir: -26.9599, ball_dir: 1.3901}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -33.779, ball_dir: 5.5369}
  - {x: -9.0, y: -4.0, accel: 0.994673, body_dir: -33.1653, ball_dir: -1.4562}
  - {x: -9.0, y: -2.0, accel: 0.968278, body_dir: -36.2275, ball_dir: -0.4702}
  - {x: -9.0, y: 2.0, accel: 1.0, body_dir: -18.7723, ball_dir: -2.9601}
  - {x: -9.0, y: 4.0, accel: 0.967349, body_dir: -31.4596, ball_dir: 0.1665}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: -32.7281, ball_dir: -5.1729}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: -32.9649, ball_dir: -5.4024}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -31.4999, ball_dir: -6.1974}
  - {x: -6.0, y: -2.0, accel: 0.972365, body_dir: -39.5726, ball_dir: -1.5427}
  - {x: -6.0, y: 2.0, accel: 0.982032, body_dir: -35.3767, ball_dir: 3.5706}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: -25.6207, ball_dir: 7.2056}
  - {x: -6.0, y: 7.0, accel: 0.985234, body_dir: -27.9012, ball_dir: -2.074}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -33.8369, ball_dir: -1.8007}
  - {x: -4.0, y: -4.0, accel: 0.99135, body_dir: -30.9572, ball_dir: -7.8462}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: -42.0729, ball_dir: -4.1584}
  - {x: -4.0, y: 2.0, accel: 0.935977, body_dir: -17.9475, ball_dir: 24.1908}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: -37.8905, ball_dir: 15.2188}
  - {x: -4.0, y: 7.0, accel: 0.986313, body_dir: -26.7721, ball_dir: 9.7531}
  - {x: -2.5, y: -7.0, accel: 0.964502, body_dir: -37.6915, ball_dir: 2.4229}
  - {x: -2.5, y: -4.0, accel: 0.954079, body_dir: -33.2129, ball_dir: -14.7007}
  - {x: -2.5, y: -2.0, accel: 0.911032, body_dir: -40.1311, ball_dir: -17.4938}
  - {x: -2.5, y: 2.0, accel: 0.931731, body_dir: -23.0316, ball_dir: 13.8203}
  - {x: -2.5, y: 4.0, accel: 0.996983, body_dir: -26.6976, ball_dir: 14.9399}
  - {x: -2.5, y: 7.0, accel: 0.994713, body_dir: -28.6535, ball_dir: 4.4242}
  - {x: -1.0, y: -7.0, accel: 0.988916, body_dir: -35.1043, ball_dir: 5.7819}
  - {x: -1.0, y: -4.0, accel: 0.988281, body_dir: -26.3154, ball_dir: -9.449}
  - {x: -1.0, y: -2.0, accel: 0.900723, body_dir: -38.2787, ball_dir: -10.4443}
  - {x: -1.0, y: 2.0, accel: 0.944341, body_dir: -24.2157, ball_dir: 19.1218}
  - {x: -1.0, y: 4.0, accel: 0.976079, body_dir: -33.3876, ball_dir: 4.9886}
  - {x: -1.0, y: 7.0, accel: 0.973263, body_dir: -40.1604, ball_dir: -1.4024}
  - {x: 0.5, y: -7.0, accel: 0.966201, body_dir: -29.5462, ball_dir: -8.1541}
  - {x: 0.5, y: -4.0, accel: 0.933107, body_dir: -37.5374, ball_dir: -15.035}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: -37.1483, ball_dir: -16.9403}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: -21.6928, ball_dir: 18.7886}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -33.6791, ball_dir: 18.763}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -31.125, ball_dir: 0.9177}
  - {x: 2.0, y: -7.0, accel: 0.9654, body_dir: -43.3887, ball_dir: -7.4927}
  - {x: 2.0, y: -4.0, accel: 0.999804, body_dir: -26.7659, ball_dir: -11.8196}
  - {x: 2.0, y: -2.0, accel: 0.983023, body_dir: -37.9908, ball_dir: -14.1035}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: -24.327, ball_dir: 20.8142}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: -37.1848, ball_dir: 18.2621}
  - {x: 2.0, y: 7.0, accel: 0.98405, body_dir: -35.9521, ball_dir: 10.4107}
  - {x: 4.0, y: -7.0, accel: 0.996323, body_dir: -27.4165, ball_dir: -2.7433}
  - {x: 4.0, y: -4.0, accel: 0.960923, body_dir: -31.3644, ball_dir: -1.982}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: -36.5436, ball_dir: 0.4244}
  - {x: 4.0, y: 2.0, accel: 0.962586, body_dir: -27.9424, ball_dir: 2.2002}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -35.5742, ball_dir: 4.2593}
  - {x: 4.0, y: 7.0, accel: 0.941193, body_dir: -35.6458, ball_dir: 1.4612}
  - {x: 7.0, y: -7.0, accel: 0.972571, body_dir: -33.2398, ball_dir: -4.316}
  - {x: 7.0, y: -4.0, accel: 0.980617, body_dir: -39.5064, ball_dir: -7.337}
  - {x: 7.0, y: -2.0, accel: 0.980832, body_dir: -36.7934, ball_dir: -14.5368}
  - {x: 7.0, y: 2.0, accel: 0.996157, body_dir: -25.9006, ball_dir: 1.457}
  - {x: 7.0, y: 4.0, accel: 0.96637, body_dir: -33.1991, ball_dir: 4.7}
  - {x: 7.0, y: 7.0, accel: 0.989007, body_dir: -31.6869, ball_dir: -1.8646}
  - {x: -12.0, y: 0.0, accel: 0.992517, body_dir: -29.5409, ball_dir: 4.2632}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -21.9654, ball_dir: -3.273}
  - {x: -6.0, y: 0.0, accel: 0.997782, body_dir: -20.2779, ball_dir: -1.3637}
  - {x: -4.0, y: 0.0, accel: 0.948433, body_dir: -18.0026, ball_dir: 17.9816}
  - {x: -2.5, y: 0.0, accel: 0.938398, body_dir: -2.6398, ball_dir: 16.9206}
  - {x: -1.2, y: 0.0, accel: 0.896831, body_dir: -12.8761, ball_dir: 23.0601}
  - {x: 1.5, y: 0.0, accel: 0.980689, body_dir: -20.2759, ball_dir: -7.3832}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -30.4365, ball_dir: -0.5051}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -29.7478, ball_dir: -2.5421}
- obstacle: [15.0, -28.0]
  metadata:
    cell: 20
    best_fitness: 0.688553466430756
    seed_fitness: 0.5482110279948154
    kept: GA rank 2
    validation_score: 0.7600409524038881
    seed_validation_score: 0.6557460860110247
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.9656, body_dir: 47.6226, ball_dir: 3.3983}
  - {x: -12.0, y: -4.0, accel: 0.993086, body_dir: 48.5118, ball_dir: -2.5023}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 41.2547, ball_dir: -4.2424}
  - {x: -12.0, y: 2.0, accel: 0.979064, body_dir: 36.3601, ball_dir: -1.2292}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 47.9146, ball_dir: -7.1376}
  - {x: -12.0, y: 7.0, accel: 0.974042, body_dir: 39.7867, ball_dir: 2.0306}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 42.7776, ball_dir: 6.3099}
  - {x: -9.0, y: -4.0, accel: 0.967554, body_dir: 51.7592, ball_dir: -2.7268}
  - {x: -9.0, y: -2.0, accel: 0.972206, body_dir: 51.6978, ball_dir: -2.5974}
  - {x: -9.0, y: 2.0, accel: 0.992745, body_dir: 31.1205, ball_dir: -3.4381}
  - {x: -9.0, y: 4.0, accel: 0.965236, body_dir: 47.2018, ball_dir: -1.9548}
  - {x: -9.0, y: 7.0, accel: 0.961479, body_dir: 45.1858, ball_dir: -3.3476}
  - {x: -6.0, y: -7.0, accel: 0.973481, body_dir: 44.624, ball_dir: -6.2336}
  - {x: -6.0, y: -4.0, accel: 0.97811, body_dir: 49.2802, ball_dir: 2.0361}
  - {x: -6.0, y: -2.0, accel: 0.963089, body_dir: 41.8317, ball_dir: 0.9985}
  - {x: -6.0, y: 2.0, accel: 0.992009, body_dir: 43.8464, ball_dir: -3.8103}
  - {x: -6.0, y: 4.0, accel: 0.975828, body_dir: 43.0721, ball_dir: -7.8784}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 43.0504, ball_dir: -7.4223}
  - {x: -4.0, y: -7.0, accel: 0.922741, body_dir: 43.1458, ball_dir: 4.5572}
  - {x: -4.0, y: -4.0, accel: 0.990417, body_dir: 47.5652, ball_dir: -3.0368}
  - {x: -4.0, y: -2.0, accel: 0.982532, body_dir: 42.5031, ball_dir: 4.489}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 45.41, ball_dir: 6.4981}
  - {x: -4.0, y: 4.0, accel: 0.997777, body_dir: 50.156, ball_dir: -7.5853}
  - {x: -4.0, y: 7.0, accel: 0.98891, body_dir: 51.2172, ball_dir: -1.3461}
  - {x: -2.5, y: -7.0, accel: 0.9696, body_dir: 32.1936, ball_dir: 12.9022}
  - {x: -2.5, y: -4.0, accel: 0.941212, body_dir: 46.9646, ball_dir: -3.6317}
  - {x: -2.5, y: -2.0, accel: 0.945718, body_dir: 40.5982, ball_dir: 2.4358}
  - {x: -2.5, y: 2.0, accel: 0.946178, body_dir: 40.0548, ball_dir: -8.7128}
  - {x: -2.5, y: 4.0, accel: 0.981889, body_dir: 41.2832, ball_dir: 8.388}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 53.7242, ball_dir: -1.966}
  - {x: -1.0, y: -7.0, accel: 0.990343, body_dir: 34.6697, ball_dir: 3.1253}
  - {x: -1.0, y: -4.0, accel: 0.998881, body_dir: 45.0019, ball_dir: -8.8758}
  - {x: -1.0, y: -2.0, accel: 0.921987, body_dir: 40.7397, ball_dir: -7.131}
  - {x: -1.0, y: 2.0, accel: 0.907632, body_dir: 39.7969, ball_dir: 3.8521}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 39.4466, ball_dir: 13.5421}
  - {x: -1.0, y: 7.0, accel: 0.977427, body_dir: 40.6131, ball_dir: -0.9897}
  - {x: 0.5, y: -7.0, accel: 0.989948, body_dir: 45.8002, ball_dir: -1.6706}
  - {x: 0.5, y: -4.0, accel: 0.974403, body_dir: 48.4805, ball_dir: 2.6178}
  - {x: 0.5, y: -2.0, accel: 0.996696, body_dir: 55.1153, ball_dir: -1.3219}
  - {x: 0.5, y: 2.0, accel: 0.95313, body_dir: 46.1365, ball_dir: 4.5292}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 44.1816, ball_dir: 0.3908}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 54.9914, ball_dir: -2.46}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 53.4027, ball_dir: 1.4938}
  - {x: 2.0, y: -4.0, accel: 0.95925, body_dir: 47.4335, ball_dir: -5.8811}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 41.5879, ball_dir: -5.1349}
  - {x: 2.0, y: 2.0, accel: 0.963237, body_dir: 51.9683, ball_dir: 2.3485}
  - {x: 2.0, y: 4.0, accel: 0.952295, body_dir: 33.2228, ball_dir: 4.2199}
  - {x: 2.0, y: 7.0, accel: 0.988149, body_dir: 48.9072, ball_dir: -8.4725}
  - {x: 4.0, y: -7.0, accel: 0.992861, body_dir: 43.6308, ball_dir: -2.6085}
  - {x: 4.0, y: -4.0, accel: 0.994129, body_dir: 56.7901, ball_dir: -10.5584}
  - {x: 4.0, y: -2.0, accel: 0.984405, body_dir: 50.1037, ball_dir: -3.0609}
  - {x: 4.0, y: 2.0, accel: 0.970681, body_dir: 46.5854, ball_dir: -1.1496}
  - {x: 4.0, y: 4.0, accel: 0.989298, body_dir: 46.384, ball_dir: -2.3819}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 29.9679, ball_dir: -4.7006}
  - {x: 7.0, y: -7.0, accel: 0.970057, body_dir: 50.8896, ball_dir: -8.7869}
  - {x: 7.0, y: -4.0, accel: 0.995261, body_dir: 40.3913, ball_dir: -9.2459}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 53.1923, ball_dir: -0.9817}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 49.1983, ball_dir: 1.5198}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 49.0835, ball_dir: -1.7348}
  - {x: 7.0, y: 7.0, accel: 0.950764, body_dir: 38.7719, ball_dir: 7.7403}
  - {x: -12.0, y: 0.0, accel: 0.991949, body_dir: 45.7881, ball_dir: 6.8948}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 55.1648, ball_dir: -13.4204}
  - {x: -6.0, y: 0.0, accel: 0.972908, body_dir: 53.6377, ball_dir: 2.2166}
  - {x: -4.0, y: 0.0, accel: 0.953774, body_dir: 46.6042, ball_dir: -4.2866}
  - {x: -2.5, y: 0.0, accel: 0.895594, body_dir: 47.0177, ball_dir: 5.4047}
  - {x: -1.2, y: 0.0, accel: 0.884345, body_dir: 49.3195, ball_dir: 8.4888}
  - {x: 1.5, y: 0.0, accel: 0.969703, body_dir: 47.6522, ball_dir: -2.7812}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 44.6291, ball_dir: 3.9677}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 61.082, ball_dir: 0.5048}
- obstacle: [15.0, -14.0]
  metadata:
    cell: 21
    best_fitness: 0.658298850485111
    seed_fitness: 0.43165186280229806
    kept: GA rank 2
    validation_score: 0.8124154254193433
    seed_validation_score: 0.6603352436055437
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.929264, body_dir: 18.7136, ball_dir: -11.1366}
  - {x: -12.0, y: -4.0, accel: 0.984837, body_dir: 25.7431, ball_dir: 8.2632}
  - {x: -12.0, y: -2.0, accel: 0.994607, body_dir: 25.8306, ball_dir: -8.9755}
  - {x: -12.0, y: 2.0, accel: 0.924915, body_dir: 24.5786, ball_dir: -7.1154}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: 21.5802, ball_dir: -0.4496}
  - {x: -12.0, y: 7.0, accel: 0.99367, body_dir: 23.0756, ball_dir: 13.1622}
  - {x: -9.0, y: -7.0, accel: 0.966334, body_dir: 26.498, ball_dir: 6.5362}
  - {x: -9.0, y: -4.0, accel: 0.94927, body_dir: 31.9021, ball_dir: 5.3318}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 9.0556, ball_dir: 4.2056}
  - {x: -9.0, y: 2.0, accel: 0.993135, body_dir: 24.2823, ball_dir: -2.3178}
  - {x: -9.0, y: 4.0, accel: 0.988235, body_dir: 36.6945, ball_dir: -1.836}
  - {x: -9.0, y: 7.0, accel: 0.99516, body_dir: 13.7255, ball_dir: 6.1526}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 22.9108, ball_dir: 0.9125}
  - {x: -6.0, y: -4.0, accel: 0.971687, body_dir: 34.3313, ball_dir: -4.0889}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 26.887, ball_dir: 0.0014}
  - {x: -6.0, y: 2.0, accel: 0.930852, body_dir: 29.2926, ball_dir: -3.3824}
  - {x: -6.0, y: 4.0, accel: 0.994561, body_dir: 37.3187, ball_dir: 3.5434}
  - {x: -6.0, y: 7.0, accel: 0.978531, body_dir: 20.8157, ball_dir: 1.893}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 24.3112, ball_dir: 1.3733}
  - {x: -4.0, y: -4.0, accel: 0.996282, body_dir: 23.5366, ball_dir: -18.4592}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 25.2373, ball_dir: 0.115}
  - {x: -4.0, y: 2.0, accel: 0.96055, body_dir: 34.1947, ball_dir: 13.0855}
  - {x: -4.0, y: 4.0, accel: 0.953441, body_dir: 29.9444, ball_dir: -1.3165}
  - {x: -4.0, y: 7.0, accel: 0.975533, body_dir: 34.4862, ball_dir: 2.6545}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 30.5222, ball_dir: -6.4265}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 14.8282, ball_dir: -3.5268}
  - {x: -2.5, y: -2.0, accel: 0.985774, body_dir: 19.3203, ball_dir: -11.5442}
  - {x: -2.5, y: 2.0, accel: 0.960771, body_dir: 29.0471, ball_dir: 6.5976}
  - {x: -2.5, y: 4.0, accel: 0.973671, body_dir: 31.0087, ball_dir: 0.4284}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 21.4544, ball_dir: 9.2749}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 22.085, ball_dir: -2.4962}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 15.8571, ball_dir: -4.7494}
  - {x: -1.0, y: -2.0, accel: 0.941157, body_dir: 13.402, ball_dir: -8.5642}
  - {x: -1.0, y: 2.0, accel: 0.927111, body_dir: 20.0609, ball_dir: 19.6867}
  - {x: -1.0, y: 4.0, accel: 0.979232, body_dir: 40.5179, ball_dir: 10.6623}
  - {x: -1.0, y: 7.0, accel: 0.948785, body_dir: 29.8121, ball_dir: 13.0028}
  - {x: 0.5, y: -7.0, accel: 0.955501, body_dir: 22.5287, ball_dir: -6.8175}
  - {x: 0.5, y: -4.0, accel: 0.981234, body_dir: 15.2833, ball_dir: -2.8953}
  - {x: 0.5, y: -2.0, accel: 0.994785, body_dir: 10.8125, ball_dir: -6.1008}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 30.4343, ball_dir: 6.0517}
  - {x: 0.5, y: 4.0, accel: 0.97035, body_dir: 29.8101, ball_dir: 0.9033}
  - {x: 0.5, y: 7.0, accel: 0.952479, body_dir: 16.1784, ball_dir: 17.078}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 31.131, ball_dir: -15.8773}
  - {x: 2.0, y: -4.0, accel: 0.953038, body_dir: 23.6616, ball_dir: -10.2162}
  - {x: 2.0, y: -2.0, accel: 0.935492, body_dir: 31.2108, ball_dir: -2.5011}
  - {x: 2.0, y: 2.0, accel: 0.984406, body_dir: 24.4148, ball_dir: 6.9602}
  - {x: 2.0, y: 4.0, accel: 0.955441, body_dir: 25.9032, ball_dir: -1.897}
  - {x: 2.0, y: 7.0, accel: 0.942931, body_dir: 18.6414, ball_dir: 2.475}
  - {x: 4.0, y: -7.0, accel: 0.997611, body_dir: 10.802, ball_dir: -1.9216}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 26.3181, ball_dir: -11.1766}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: 12.6843, ball_dir: 2.3037}
  - {x: 4.0, y: 2.0, accel: 0.996019, body_dir: 19.7708, ball_dir: 0.2308}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 32.6037, ball_dir: 0.517}
  - {x: 4.0, y: 7.0, accel: 0.962304, body_dir: 32.7501, ball_dir: 8.4529}
  - {x: 7.0, y: -7.0, accel: 0.993784, body_dir: 24.1386, ball_dir: -1.1193}
  - {x: 7.0, y: -4.0, accel: 0.966606, body_dir: 34.3964, ball_dir: -14.7806}
  - {x: 7.0, y: -2.0, accel: 0.947029, body_dir: 29.8804, ball_dir: -9.1494}
  - {x: 7.0, y: 2.0, accel: 0.969568, body_dir: 27.5059, ball_dir: 1.9669}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 28.1931, ball_dir: -3.0376}
  - {x: 7.0, y: 7.0, accel: 0.947647, body_dir: 36.6349, ball_dir: -2.9667}
  - {x: -12.0, y: 0.0, accel: 0.978838, body_dir: 41.0264, ball_dir: 8.2429}
  - {x: -9.0, y: 0.0, accel: 0.986418, body_dir: 29.4184, ball_dir: 2.7714}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 33.7111, ball_dir: 15.6173}
  - {x: -4.0, y: 0.0, accel: 1.0, body_dir: 32.3397, ball_dir: 5.634}
  - {x: -2.5, y: 0.0, accel: 0.923488, body_dir: 34.1464, ball_dir: 0.8483}
  - {x: -1.2, y: 0.0, accel: 0.897622, body_dir: 36.708, ball_dir: 12.0357}
  - {x: 1.5, y: 0.0, accel: 0.992811, body_dir: 32.0692, ball_dir: -15.7066}
  - {x: 4.0, y: 0.0, accel: 0.971558, body_dir: 34.4007, ball_dir: -1.2538}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 28.3285, ball_dir: -12.6424}
- obstacle: [15.0, 0.0]
  metadata:
    cell: 22
    best_fitness: 0.7068028487021228
    seed_fitness: 0.49476602319260854
    kept: GA rank 2
    validation_score: 0.792496840342688
    seed_validation_score: 0.7423560214863189
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.946384, body_dir: 16.027, ball_dir: -1.125}
  - {x: -12.0, y: -4.0, accel: 0.940838, body_dir: 13.6821, ball_dir: -6.6127}
  - {x: -12.0, y: -2.0, accel: 0.999757, body_dir: -0.6692, ball_dir: 5.9619}
  - {x: -12.0, y: 2.0, accel: 0.964621, body_dir: 11.0613, ball_dir: -1.2113}
  - {x: -12.0, y: 4.0, accel: 0.985698, body_dir: 4.6623, ball_dir: -4.023}
  - {x: -12.0, y: 7.0, accel: 0.981685, body_dir: -7.3066, ball_dir: 6.2992}
  - {x: -9.0, y: -7.0, accel: 0.968549, body_dir: 13.1939, ball_dir: -1.4625}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -5.5003, ball_dir: -4.4275}
  - {x: -9.0, y: -2.0, accel: 0.961241, body_dir: 8.1252, ball_dir: 5.8987}
  - {x: -9.0, y: 2.0, accel: 0.991134, body_dir: 9.6775, ball_dir: 4.8513}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 2.5307, ball_dir: 12.2141}
  - {x: -9.0, y: 7.0, accel: 0.911676, body_dir: 1.9437, ball_dir: -9.3426}
  - {x: -6.0, y: -7.0, accel: 0.953569, body_dir: -2.6739, ball_dir: -4.1573}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 6.6672, ball_dir: -8.0874}
  - {x: -6.0, y: -2.0, accel: 0.945892, body_dir: -1.0776, ball_dir: -22.7312}
  - {x: -6.0, y: 2.0, accel: 0.946288, body_dir: 15.0028, ball_dir: 19.2527}
  - {x: -6.0, y: 4.0, accel: 0.983751, body_dir: 3.6001, ball_dir: 7.2998}
  - {x: -6.0, y: 7.0, accel: 0.962035, body_dir: 12.4605, ball_dir: 1.7286}
  - {x: -4.0, y: -7.0, accel: 0.957595, body_dir: 4.7131, ball_dir: -7.7441}
  - {x: -4.0, y: -4.0, accel: 0.97094, body_dir: 0.9884, ball_dir: -28.0042}
  - {x: -4.0, y: -2.0, accel: 0.993632, body_dir: -11.1804, ball_dir: -37.0861}
  - {x: -4.0, y: 2.0, accel: 0.967954, body_dir: 17.4016, ball_dir: 29.2159}
  - {x: -4.0, y: 4.0, accel: 0.974218, body_dir: -0.458, ball_dir: 21.0236}
  - {x: -4.0, y: 7.0, accel: 0.961076, body_dir: 12.8956, ball_dir: 20.3463}
  - {x: -2.5, y: -7.0, accel: 0.980687, body_dir: 2.5436, ball_dir: -15.603}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: -5.3232, ball_dir: -25.3009}
  - {x: -2.5, y: -2.0, accel: 0.982959, body_dir: -11.0041, ball_dir: -23.5983}
  - {x: -2.5, y: 2.0, accel: 0.997579, body_dir: 21.5038, ball_dir: 28.1958}
  - {x: -2.5, y: 4.0, accel: 0.959714, body_dir: 3.7895, ball_dir: 22.5612}
  - {x: -2.5, y: 7.0, accel: 0.938489, body_dir: -4.935, ball_dir: 11.6556}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -3.7849, ball_dir: -2.6653}
  - {x: -1.0, y: -4.0, accel: 0.988483, body_dir: -6.153, ball_dir: -14.5697}
  - {x: -1.0, y: -2.0, accel: 0.899579, body_dir: -10.4161, ball_dir: -29.3891}
  - {x: -1.0, y: 2.0, accel: 0.864998, body_dir: 20.6705, ball_dir: 49.6284}
  - {x: -1.0, y: 4.0, accel: 0.967493, body_dir: 13.3581, ball_dir: 34.3167}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -1.3779, ball_dir: 17.8104}
  - {x: 0.5, y: -7.0, accel: 0.952458, body_dir: -0.4568, ball_dir: -11.1734}
  - {x: 0.5, y: -4.0, accel: 0.966743, body_dir: 13.2486, ball_dir: -19.7651}
  - {x: 0.5, y: -2.0, accel: 0.98662, body_dir: -10.4671, ball_dir: -27.1109}
  - {x: 0.5, y: 2.0, accel: 0.994534, body_dir: 12.3676, ball_dir: 25.2728}
  - {x: 0.5, y: 4.0, accel: 0.988092, body_dir: 6.7641, ball_dir: 26.0922}
  - {x: 0.5, y: 7.0, accel: 0.981421, body_dir: -0.0181, ball_dir: 18.1179}
  - {x: 2.0, y: -7.0, accel: 0.957613, body_dir: -1.2112, ball_dir: -11.05}
  - {x: 2.0, y: -4.0, accel: 0.96918, body_dir: 6.5521, ball_dir: -31.7029}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 5.5509, ball_dir: -21.3947}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 26.6253, ball_dir: 29.4555}
  - {x: 2.0, y: 4.0, accel: 0.962704, body_dir: 4.4015, ball_dir: 22.1781}
  - {x: 2.0, y: 7.0, accel: 0.968865, body_dir: 2.8767, ball_dir: 3.2227}
  - {x: 4.0, y: -7.0, accel: 0.950783, body_dir: 3.6633, ball_dir: -1.9633}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 5.5706, ball_dir: -7.358}
  - {x: 4.0, y: -2.0, accel: 0.972881, body_dir: 1.8667, ball_dir: -9.9792}
  - {x: 4.0, y: 2.0, accel: 0.964821, body_dir: 11.246, ball_dir: 24.8708}
  - {x: 4.0, y: 4.0, accel: 0.973648, body_dir: 1.9067, ball_dir: 21.2385}
  - {x: 4.0, y: 7.0, accel: 0.997568, body_dir: 9.4154, ball_dir: 8.5864}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 4.5777, ball_dir: 1.7782}
  - {x: 7.0, y: -4.0, accel: 0.98311, body_dir: 16.2663, ball_dir: -0.4919}
  - {x: 7.0, y: -2.0, accel: 0.951429, body_dir: -9.5103, ball_dir: -8.5025}
  - {x: 7.0, y: 2.0, accel: 0.991454, body_dir: 0.9554, ball_dir: 4.0416}
  - {x: 7.0, y: 4.0, accel: 0.98229, body_dir: -0.7943, ball_dir: 11.7788}
  - {x: 7.0, y: 7.0, accel: 0.970339, body_dir: -3.6128, ball_dir: 7.2935}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 27.7069, ball_dir: 0.8554}
  - {x: -9.0, y: 0.0, accel: 0.951544, body_dir: 15.4572, ball_dir: 0.9481}
  - {x: -6.0, y: 0.0, accel: 0.964622, body_dir: 36.7411, ball_dir: 20.7243}
  - {x: -4.0, y: 0.0, accel: 0.919144, body_dir: 35.3858, ball_dir: 20.6207}
  - {x: -2.5, y: 0.0, accel: 0.906471, body_dir: 50.7576, ball_dir: 22.9738}
  - {x: -1.2, y: 0.0, accel: 0.854729, body_dir: 28.8495, ball_dir: 42.4893}
  - {x: 1.5, y: 0.0, accel: 0.994381, body_dir: 39.5856, ball_dir: -31.4391}
  - {x: 4.0, y: 0.0, accel: 0.971562, body_dir: 16.2445, ball_dir: -6.3804}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 6.6244, ball_dir: -1.9879}
- obstacle: [15.0, 14.0]
  metadata:
    cell: 23
    best_fitness: 0.6715417240610644
    seed_fitness: 0.4357991569927513
    kept: seed
    validation_score: 0.7577754284140817
    seed_validation_score: 0.7577754284140817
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
- obstacle: [15.0, 28.0]
  metadata:
    cell: 24
    best_fitness: 0.6929249300737463
    seed_fitness: 0.5300979932856937
    kept: GA rank 5
    validation_score: 0.8745735864506909
    seed_validation_score: 0.5897506091416554
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.968042, body_dir: -41.6402, ball_dir: 1.6887}
  - {x: -12.0, y: -4.0, accel: 0.972017, body_dir: -42.8553, ball_dir: 12.4667}
  - {x: -12.0, y: -2.0, accel: 0.963203, body_dir: -49.9547, ball_dir: -9.2612}
  - {x: -12.0, y: 2.0, accel: 0.959764, body_dir: -40.19, ball_dir: -5.0563}
  - {x: -12.0, y: 4.0, accel: 0.976221, body_dir: -55.5173, ball_dir: -5.7339}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: -51.2552, ball_dir: -2.0564}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -49.9571, ball_dir: -2.0518}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: -53.4659, ball_dir: -0.848}
  - {x: -9.0, y: -2.0, accel: 0.990044, body_dir: -51.6184, ball_dir: 0.8989}
  - {x: -9.0, y: 2.0, accel: 0.951839, body_dir: -40.9139, ball_dir: 2.3182}
  - {x: -9.0, y: 4.0, accel: 0.991871, body_dir: -44.6868, ball_dir: 1.5694}
  - {x: -9.0, y: 7.0, accel: 0.955913, body_dir: -47.7165, ball_dir: -6.0959}
  - {x: -6.0, y: -7.0, accel: 0.946321, body_dir: -45.844, ball_dir: -3.9065}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -50.6316, ball_dir: -11.636}
  - {x: -6.0, y: -2.0, accel: 0.947623, body_dir: -53.5412, ball_dir: -12.1713}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: -34.8992, ball_dir: 12.9417}
  - {x: -6.0, y: 4.0, accel: 0.952938, body_dir: -42.8772, ball_dir: 8.0487}
  - {x: -6.0, y: 7.0, accel: 0.986223, body_dir: -41.0318, ball_dir: 4.532}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: -41.6586, ball_dir: 0.4563}
  - {x: -4.0, y: -4.0, accel: 0.962209, body_dir: -42.1014, ball_dir: -5.293}
  - {x: -4.0, y: -2.0, accel: 0.987681, body_dir: -52.8282, ball_dir: -17.9396}
  - {x: -4.0, y: 2.0, accel: 0.992193, body_dir: -34.2381, ball_dir: 17.9699}
  - {x: -4.0, y: 4.0, accel: 0.93912, body_dir: -37.2225, ball_dir: 7.4661}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: -50.2535, ball_dir: 7.0932}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: -49.0276, ball_dir: -10.63}
  - {x: -2.5, y: -4.0, accel: 0.989153, body_dir: -50.571, ball_dir: -18.1106}
  - {x: -2.5, y: -2.0, accel: 0.896734, body_dir: -57.2771, ball_dir: -21.4959}
  - {x: -2.5, y: 2.0, accel: 0.929851, body_dir: -40.1628, ball_dir: 24.8813}
  - {x: -2.5, y: 4.0, accel: 0.970636, body_dir: -42.9261, ball_dir: 5.3985}
  - {x: -2.5, y: 7.0, accel: 0.975675, body_dir: -43.7299, ball_dir: 10.3889}
  - {x: -1.0, y: -7.0, accel: 0.987276, body_dir: -45.6605, ball_dir: -10.2801}
  - {x: -1.0, y: -4.0, accel: 0.981347, body_dir: -48.7174, ball_dir: -25.8372}
  - {x: -1.0, y: -2.0, accel: 0.925011, body_dir: -56.4686, ball_dir: -28.8392}
  - {x: -1.0, y: 2.0, accel: 0.927602, body_dir: -40.7183, ball_dir: 22.8565}
  - {x: -1.0, y: 4.0, accel: 0.92447, body_dir: -38.7912, ball_dir: 21.4532}
  - {x: -1.0, y: 7.0, accel: 0.937545, body_dir: -51.6935, ball_dir: 0.5608}
  - {x: 0.5, y: -7.0, accel: 0.992747, body_dir: -42.5084, ball_dir: -7.9666}
  - {x: 0.5, y: -4.0, accel: 0.984639, body_dir: -38.8824, ball_dir: -18.0386}
  - {x: 0.5, y: -2.0, accel: 0.938003, body_dir: -57.4454, ball_dir: -27.4291}
  - {x: 0.5, y: 2.0, accel: 0.981511, body_dir: -29.2579, ball_dir: 31.175}
  - {x: 0.5, y: 4.0, accel: 0.995763, body_dir: -42.3938, ball_dir: 15.8601}
  - {x: 0.5, y: 7.0, accel: 0.975293, body_dir: -48.7567, ball_dir: 6.1366}
  - {x: 2.0, y: -7.0, accel: 0.979578, body_dir: -51.254, ball_dir: -0.2914}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -44.3644, ball_dir: -16.5293}
  - {x: 2.0, y: -2.0, accel: 0.964662, body_dir: -45.4488, ball_dir: -28.5662}
  - {x: 2.0, y: 2.0, accel: 0.954848, body_dir: -32.8256, ball_dir: 22.3186}
  - {x: 2.0, y: 4.0, accel: 0.989495, body_dir: -52.3913, ball_dir: 25.7864}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: -44.4343, ball_dir: 6.8491}
  - {x: 4.0, y: -7.0, accel: 0.972008, body_dir: -38.9608, ball_dir: -7.3148}
  - {x: 4.0, y: -4.0, accel: 0.976869, body_dir: -43.7432, ball_dir: -11.1715}
  - {x: 4.0, y: -2.0, accel: 0.971236, body_dir: -56.4993, ball_dir: -14.7219}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: -48.0594, ball_dir: 18.1914}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: -47.5827, ball_dir: 4.8247}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: -43.2023, ball_dir: 7.5456}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: -47.6816, ball_dir: 0.1117}
  - {x: 7.0, y: -4.0, accel: 0.984772, body_dir: -40.9151, ball_dir: 2.7264}
  - {x: 7.0, y: -2.0, accel: 0.971926, body_dir: -45.5127, ball_dir: -1.462}
  - {x: 7.0, y: 2.0, accel: 0.955179, body_dir: -45.5589, ball_dir: -1.335}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -37.0862, ball_dir: 3.059}
  - {x: 7.0, y: 7.0, accel: 0.954674, body_dir: -44.9517, ball_dir: -2.4713}
  - {x: -12.0, y: 0.0, accel: 0.969958, body_dir: -42.874, ball_dir: 1.0222}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -46.806, ball_dir: -2.5064}
  - {x: -6.0, y: 0.0, accel: 0.998118, body_dir: -30.4638, ball_dir: 17.0085}
  - {x: -4.0, y: 0.0, accel: 0.988414, body_dir: -25.4794, ball_dir: 16.0052}
  - {x: -2.5, y: 0.0, accel: 0.905392, body_dir: -26.9061, ball_dir: 22.2493}
  - {x: -1.2, y: 0.0, accel: 0.886714, body_dir: -21.5661, ball_dir: 36.9818}
  - {x: 1.5, y: 0.0, accel: 0.962508, body_dir: -28.0106, ball_dir: -14.401}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: -32.8118, ball_dir: -8.8424}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -43.3765, ball_dir: -0.2997}
- obstacle: [30.0, -28.0]
  metadata:
    cell: 25
    best_fitness: 0.6611331411621071
    seed_fitness: 0.5374485716127189
    kept: GA rank 5
    validation_score: 0.7865586025149814
    seed_validation_score: 0.6445216046373273
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.971448, body_dir: -9.0158, ball_dir: -1.1758}
  - {x: -12.0, y: -4.0, accel: 0.999851, body_dir: -0.0464, ball_dir: 6.9078}
  - {x: -12.0, y: -2.0, accel: 0.949516, body_dir: 4.2395, ball_dir: -6.3228}
  - {x: -12.0, y: 2.0, accel: 0.968734, body_dir: 6.6709, ball_dir: 4.0764}
  - {x: -12.0, y: 4.0, accel: 0.957876, body_dir: -7.8975, ball_dir: 6.0821}
  - {x: -12.0, y: 7.0, accel: 0.974557, body_dir: -0.0779, ball_dir: 2.311}
  - {x: -9.0, y: -7.0, accel: 0.960242, body_dir: -12.7596, ball_dir: 3.1896}
  - {x: -9.0, y: -4.0, accel: 0.992317, body_dir: 10.6526, ball_dir: -0.9541}
  - {x: -9.0, y: -2.0, accel: 0.963755, body_dir: -4.7592, ball_dir: 0.886}
  - {x: -9.0, y: 2.0, accel: 0.955209, body_dir: 16.577, ball_dir: 1.9916}
  - {x: -9.0, y: 4.0, accel: 0.98839, body_dir: 2.1015, ball_dir: -7.0691}
  - {x: -9.0, y: 7.0, accel: 0.965131, body_dir: -6.3933, ball_dir: -7.0033}
  - {x: -6.0, y: -7.0, accel: 0.957178, body_dir: -7.8843, ball_dir: 8.1552}
  - {x: -6.0, y: -4.0, accel: 0.961095, body_dir: 4.7898, ball_dir: -4.0867}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: -12.1902, ball_dir: -21.9657}
  - {x: -6.0, y: 2.0, accel: 0.990473, body_dir: 8.5704, ball_dir: 5.4357}
  - {x: -6.0, y: 4.0, accel: 0.952849, body_dir: -3.3815, ball_dir: 11.6707}
  - {x: -6.0, y: 7.0, accel: 0.988409, body_dir: -6.1759, ball_dir: 4.9212}
  - {x: -4.0, y: -7.0, accel: 0.995694, body_dir: 2.0961, ball_dir: -17.2514}
  - {x: -4.0, y: -4.0, accel: 0.939776, body_dir: -1.3322, ball_dir: -7.2632}
  - {x: -4.0, y: -2.0, accel: 0.967636, body_dir: -16.3193, ball_dir: -26.1644}
  - {x: -4.0, y: 2.0, accel: 0.961701, body_dir: 16.1076, ball_dir: 26.879}
  - {x: -4.0, y: 4.0, accel: 0.976423, body_dir: -0.7446, ball_dir: 24.3084}
  - {x: -4.0, y: 7.0, accel: 0.994165, body_dir: -10.351, ball_dir: -2.1888}
  - {x: -2.5, y: -7.0, accel: 0.984957, body_dir: 6.8315, ball_dir: -18.6962}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: -0.6522, ball_dir: -29.3963}
  - {x: -2.5, y: -2.0, accel: 0.974069, body_dir: -14.5035, ball_dir: -24.2038}
  - {x: -2.5, y: 2.0, accel: 0.950534, body_dir: 23.3799, ball_dir: 35.6849}
  - {x: -2.5, y: 4.0, accel: 0.984204, body_dir: -5.2227, ball_dir: 21.2746}
  - {x: -2.5, y: 7.0, accel: 0.957482, body_dir: -0.2878, ball_dir: -1.9533}
  - {x: -1.0, y: -7.0, accel: 0.992321, body_dir: 5.8208, ball_dir: -12.2369}
  - {x: -1.0, y: -4.0, accel: 0.951696, body_dir: -8.5732, ball_dir: -28.8175}
  - {x: -1.0, y: -2.0, accel: 0.891278, body_dir: -17.2553, ball_dir: -43.472}
  - {x: -1.0, y: 2.0, accel: 0.915344, body_dir: 10.898, ball_dir: 43.0531}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 0.4967, ball_dir: 20.3511}
  - {x: -1.0, y: 7.0, accel: 0.965665, body_dir: 11.3764, ball_dir: 5.7131}
  - {x: 0.5, y: -7.0, accel: 0.972959, body_dir: 0.0544, ball_dir: -9.6614}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -6.7549, ball_dir: -35.9433}
  - {x: 0.5, y: -2.0, accel: 0.986231, body_dir: -6.4707, ball_dir: -44.0831}
  - {x: 0.5, y: 2.0, accel: 1.0, body_dir: 20.42, ball_dir: 45.5348}
  - {x: 0.5, y: 4.0, accel: 0.958924, body_dir: -1.3531, ball_dir: 34.0964}
  - {x: 0.5, y: 7.0, accel: 0.984473, body_dir: -10.2828, ball_dir: 5.0449}
  - {x: 2.0, y: -7.0, accel: 0.952099, body_dir: -6.3315, ball_dir: -19.5613}
  - {x: 2.0, y: -4.0, accel: 0.953826, body_dir: -4.5858, ball_dir: -27.9133}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: -14.4101, ball_dir: -28.2076}
  - {x: 2.0, y: 2.0, accel: 0.965191, body_dir: 14.2207, ball_dir: 29.5984}
  - {x: 2.0, y: 4.0, accel: 0.983998, body_dir: -4.5813, ball_dir: 32.6795}
  - {x: 2.0, y: 7.0, accel: 0.998648, body_dir: 9.3053, ball_dir: 8.0499}
  - {x: 4.0, y: -7.0, accel: 0.986078, body_dir: -1.0039, ball_dir: -5.3849}
  - {x: 4.0, y: -4.0, accel: 0.982255, body_dir: 0.4085, ball_dir: -27.8535}
  - {x: 4.0, y: -2.0, accel: 0.994128, body_dir: 1.8237, ball_dir: -17.0114}
  - {x: 4.0, y: 2.0, accel: 0.979388, body_dir: 3.6351, ball_dir: 13.7004}
  - {x: 4.0, y: 4.0, accel: 0.997244, body_dir: -2.6677, ball_dir: 18.3683}
  - {x: 4.0, y: 7.0, accel: 0.979743, body_dir: -3.4237, ball_dir: 4.6536}
  - {x: 7.0, y: -7.0, accel: 0.985262, body_dir: -1.5841, ball_dir: -2.5176}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -0.3178, ball_dir: -5.5834}
  - {x: 7.0, y: -2.0, accel: 0.980174, body_dir: 11.3962, ball_dir: -10.0468}
  - {x: 7.0, y: 2.0, accel: 0.977317, body_dir: -7.5382, ball_dir: 4.0237}
  - {x: 7.0, y: 4.0, accel: 0.961299, body_dir: -0.2015, ball_dir: 7.6135}
  - {x: 7.0, y: 7.0, accel: 0.982882, body_dir: 0.5955, ball_dir: -4.6337}
  - {x: -12.0, y: 0.0, accel: 0.982086, body_dir: 19.97, ball_dir: -5.9078}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 24.3695, ball_dir: -2.007}
  - {x: -6.0, y: 0.0, accel: 0.972334, body_dir: 29.7933, ball_dir: 5.4727}
  - {x: -4.0, y: 0.0, accel: 0.962137, body_dir: 37.1945, ball_dir: 30.5665}
  - {x: -2.5, y: 0.0, accel: 0.896969, body_dir: 51.7543, ball_dir: 43.2549}
  - {x: -1.2, y: 0.0, accel: 0.844848, body_dir: 45.3806, ball_dir: 57.1555}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 28.2336, ball_dir: -39.5043}
  - {x: 4.0, y: 0.0, accel: 0.997302, body_dir: 13.858, ball_dir: -15.8939}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 9.9615, ball_dir: -5.6388}
- obstacle: [30.0, -14.0]
  metadata:
    cell: 26
    best_fitness: 0.6935166700428922
    seed_fitness: 0.5536670701197088
    kept: GA rank 2
    validation_score: 0.7735706612105296
    seed_validation_score: 0.6193827447004904
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.953419, body_dir: 45.8118, ball_dir: -13.2218}
  - {x: -12.0, y: -4.0, accel: 0.953295, body_dir: 29.1925, ball_dir: 4.9642}
  - {x: -12.0, y: -2.0, accel: 0.951237, body_dir: 45.639, ball_dir: -0.2364}
  - {x: -12.0, y: 2.0, accel: 0.963687, body_dir: 37.3918, ball_dir: -2.5971}
  - {x: -12.0, y: 4.0, accel: 0.940577, body_dir: 40.5221, ball_dir: 8.8935}
  - {x: -12.0, y: 7.0, accel: 0.943081, body_dir: 46.533, ball_dir: -2.0162}
  - {x: -9.0, y: -7.0, accel: 0.961964, body_dir: 33.7576, ball_dir: 8.7258}
  - {x: -9.0, y: -4.0, accel: 1.0, body_dir: 45.3102, ball_dir: -5.0415}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 31.9941, ball_dir: 7.0705}
  - {x: -9.0, y: 2.0, accel: 0.961523, body_dir: 57.5633, ball_dir: -10.9711}
  - {x: -9.0, y: 4.0, accel: 0.998243, body_dir: 38.6693, ball_dir: 2.0919}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 40.1489, ball_dir: 4.6185}
  - {x: -6.0, y: -7.0, accel: 1.0, body_dir: 33.753, ball_dir: 0.9104}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 46.3524, ball_dir: -1.2325}
  - {x: -6.0, y: -2.0, accel: 0.934447, body_dir: 37.1108, ball_dir: -7.9048}
  - {x: -6.0, y: 2.0, accel: 0.964321, body_dir: 52.149, ball_dir: -2.5072}
  - {x: -6.0, y: 4.0, accel: 0.973779, body_dir: 34.3727, ball_dir: 3.5428}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 45.1217, ball_dir: 5.0917}
  - {x: -4.0, y: -7.0, accel: 1.0, body_dir: 43.8011, ball_dir: -9.791}
  - {x: -4.0, y: -4.0, accel: 0.981987, body_dir: 43.9934, ball_dir: -17.2846}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 31.739, ball_dir: -8.8476}
  - {x: -4.0, y: 2.0, accel: 0.9558, body_dir: 57.8909, ball_dir: 14.6778}
  - {x: -4.0, y: 4.0, accel: 0.932507, body_dir: 51.5629, ball_dir: 14.4273}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 49.1291, ball_dir: -1.7041}
  - {x: -2.5, y: -7.0, accel: 0.967677, body_dir: 41.957, ball_dir: -12.7666}
  - {x: -2.5, y: -4.0, accel: 0.941306, body_dir: 43.8945, ball_dir: -4.2695}
  - {x: -2.5, y: -2.0, accel: 0.973005, body_dir: 38.0508, ball_dir: -18.8776}
  - {x: -2.5, y: 2.0, accel: 0.964603, body_dir: 60.8812, ball_dir: 26.7321}
  - {x: -2.5, y: 4.0, accel: 0.944442, body_dir: 51.8995, ball_dir: 16.3955}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: 32.7806, ball_dir: 7.3188}
  - {x: -1.0, y: -7.0, accel: 0.998102, body_dir: 49.7863, ball_dir: 1.1144}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 45.7594, ball_dir: -16.5438}
  - {x: -1.0, y: -2.0, accel: 0.903222, body_dir: 47.2056, ball_dir: -32.2021}
  - {x: -1.0, y: 2.0, accel: 0.892204, body_dir: 48.7747, ball_dir: 21.0995}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 37.6995, ball_dir: 20.7179}
  - {x: -1.0, y: 7.0, accel: 0.981652, body_dir: 46.5521, ball_dir: 17.3557}
  - {x: 0.5, y: -7.0, accel: 0.976631, body_dir: 44.0895, ball_dir: -8.9001}
  - {x: 0.5, y: -4.0, accel: 0.958445, body_dir: 35.8276, ball_dir: -10.1387}
  - {x: 0.5, y: -2.0, accel: 0.986059, body_dir: 26.1704, ball_dir: -29.1344}
  - {x: 0.5, y: 2.0, accel: 0.928648, body_dir: 53.0278, ball_dir: 17.0775}
  - {x: 0.5, y: 4.0, accel: 0.960327, body_dir: 47.4212, ball_dir: 15.7528}
  - {x: 0.5, y: 7.0, accel: 0.962707, body_dir: 38.5364, ball_dir: 3.1387}
  - {x: 2.0, y: -7.0, accel: 0.993692, body_dir: 40.5614, ball_dir: -6.1806}
  - {x: 2.0, y: -4.0, accel: 0.930517, body_dir: 54.422, ball_dir: -16.7214}
  - {x: 2.0, y: -2.0, accel: 1.0, body_dir: 32.8423, ball_dir: -21.3318}
  - {x: 2.0, y: 2.0, accel: 0.978952, body_dir: 47.1547, ball_dir: 22.9104}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 46.0169, ball_dir: 9.7088}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 33.8861, ball_dir: 10.8941}
  - {x: 4.0, y: -7.0, accel: 0.981226, body_dir: 49.0249, ball_dir: -1.9611}
  - {x: 4.0, y: -4.0, accel: 0.966354, body_dir: 44.5487, ball_dir: -3.9591}
  - {x: 4.0, y: -2.0, accel: 0.977185, body_dir: 39.1808, ball_dir: -14.6734}
  - {x: 4.0, y: 2.0, accel: 0.982096, body_dir: 46.5469, ball_dir: 3.8099}
  - {x: 4.0, y: 4.0, accel: 0.950613, body_dir: 28.5453, ball_dir: 9.2822}
  - {x: 4.0, y: 7.0, accel: 0.987264, body_dir: 41.8849, ball_dir: 9.4506}
  - {x: 7.0, y: -7.0, accel: 0.984867, body_dir: 45.8098, ball_dir: 12.196}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 48.4256, ball_dir: 1.1623}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 38.3686, ball_dir: 4.1069}
  - {x: 7.0, y: 2.0, accel: 0.995268, body_dir: 45.5032, ball_dir: 0.0099}
  - {x: 7.0, y: 4.0, accel: 0.983827, body_dir: 30.5548, ball_dir: 0.8847}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 52.0588, ball_dir: 2.3709}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 48.8799, ball_dir: -2.5894}
  - {x: -9.0, y: 0.0, accel: 0.967388, body_dir: 52.2573, ball_dir: 10.8735}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 59.3673, ball_dir: 13.4377}
  - {x: -4.0, y: 0.0, accel: 0.963717, body_dir: 57.3807, ball_dir: 11.4647}
  - {x: -2.5, y: 0.0, accel: 0.91557, body_dir: 67.9322, ball_dir: 19.535}
  - {x: -1.2, y: 0.0, accel: 0.849941, body_dir: 48.1458, ball_dir: 18.5849}
  - {x: 1.5, y: 0.0, accel: 0.983146, body_dir: 55.4178, ball_dir: -21.9954}
  - {x: 4.0, y: 0.0, accel: 0.942468, body_dir: 60.1297, ball_dir: -6.3578}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 58.6753, ball_dir: 1.7477}
- obstacle: [30.0, 0.0]
  metadata:
    cell: 27
    best_fitness: 0.6725094892137965
    seed_fitness: 0.560721750004219
    kept: GA rank 3
    validation_score: 0.7569034868133809
    seed_validation_score: 0.6707676175231195
  nodes:
  - {x: -12.0, y: -7.0, accel: 1.0, body_dir: 14.4874, ball_dir: -6.7785}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 17.3202, ball_dir: -0.5761}
  - {x: -12.0, y: -2.0, accel: 0.989108, body_dir: 6.0777, ball_dir: 0.4732}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: 22.4716, ball_dir: 4.2226}
  - {x: -12.0, y: 4.0, accel: 0.972565, body_dir: 9.1744, ball_dir: -4.7022}
  - {x: -12.0, y: 7.0, accel: 1.0, body_dir: 12.2132, ball_dir: 4.2251}
  - {x: -9.0, y: -7.0, accel: 0.977922, body_dir: 11.4986, ball_dir: 0.4182}
  - {x: -9.0, y: -4.0, accel: 0.996226, body_dir: 10.6941, ball_dir: 0.1983}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: 8.451, ball_dir: -1.4549}
  - {x: -9.0, y: 2.0, accel: 0.987558, body_dir: 20.2621, ball_dir: 2.5532}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: 18.839, ball_dir: 1.9479}
  - {x: -9.0, y: 7.0, accel: 0.98768, body_dir: 15.1129, ball_dir: -0.8459}
  - {x: -6.0, y: -7.0, accel: 0.973166, body_dir: 16.1706, ball_dir: -3.8567}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: 16.6844, ball_dir: -12.7317}
  - {x: -6.0, y: -2.0, accel: 0.961843, body_dir: 0.0056, ball_dir: -14.2915}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 22.9633, ball_dir: 17.7985}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 11.0352, ball_dir: 7.0676}
  - {x: -6.0, y: 7.0, accel: 0.997719, body_dir: 14.3596, ball_dir: -0.3848}
  - {x: -4.0, y: -7.0, accel: 0.973341, body_dir: 10.6282, ball_dir: -10.8051}
  - {x: -4.0, y: -4.0, accel: 0.995515, body_dir: 13.919, ball_dir: -17.4868}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 5.0213, ball_dir: -25.5964}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 31.3798, ball_dir: 23.4441}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 9.6825, ball_dir: 25.0407}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 9.2831, ball_dir: 6.671}
  - {x: -2.5, y: -7.0, accel: 0.986256, body_dir: 15.3817, ball_dir: -7.2874}
  - {x: -2.5, y: -4.0, accel: 1.0, body_dir: 14.4243, ball_dir: -24.1163}
  - {x: -2.5, y: -2.0, accel: 0.941347, body_dir: -2.1069, ball_dir: -36.673}
  - {x: -2.5, y: 2.0, accel: 0.93118, body_dir: 32.5272, ball_dir: 36.5169}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 16.4913, ball_dir: 30.0726}
  - {x: -2.5, y: 7.0, accel: 0.998383, body_dir: 10.4533, ball_dir: 12.8429}
  - {x: -1.0, y: -7.0, accel: 0.993687, body_dir: 17.2956, ball_dir: -8.9281}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 13.2879, ball_dir: -33.7008}
  - {x: -1.0, y: -2.0, accel: 0.889007, body_dir: -4.5256, ball_dir: -41.5471}
  - {x: -1.0, y: 2.0, accel: 0.935897, body_dir: 39.1527, ball_dir: 42.9301}
  - {x: -1.0, y: 4.0, accel: 0.989271, body_dir: 11.8076, ball_dir: 33.0447}
  - {x: -1.0, y: 7.0, accel: 0.989761, body_dir: 14.2492, ball_dir: 3.963}
  - {x: 0.5, y: -7.0, accel: 0.994137, body_dir: 17.0657, ball_dir: -11.5905}
  - {x: 0.5, y: -4.0, accel: 0.988997, body_dir: 16.0778, ball_dir: -27.2419}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 2.7185, ball_dir: -44.3748}
  - {x: 0.5, y: 2.0, accel: 0.975103, body_dir: 31.1123, ball_dir: 46.989}
  - {x: 0.5, y: 4.0, accel: 0.994704, body_dir: 16.707, ball_dir: 27.8443}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 10.2032, ball_dir: 8.7608}
  - {x: 2.0, y: -7.0, accel: 0.985479, body_dir: 11.6631, ball_dir: -9.8107}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 11.6564, ball_dir: -29.7756}
  - {x: 2.0, y: -2.0, accel: 0.998244, body_dir: 6.5166, ball_dir: -37.1775}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 25.3028, ball_dir: 45.4602}
  - {x: 2.0, y: 4.0, accel: 1.0, body_dir: 14.5436, ball_dir: 27.9748}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 18.9931, ball_dir: 15.0903}
  - {x: 4.0, y: -7.0, accel: 0.99503, body_dir: 15.4512, ball_dir: -4.8974}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 12.9876, ball_dir: -13.0366}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: 10.7903, ball_dir: -21.2402}
  - {x: 4.0, y: 2.0, accel: 0.990712, body_dir: 20.2816, ball_dir: 24.0912}
  - {x: 4.0, y: 4.0, accel: 1.0, body_dir: 19.52, ball_dir: 19.5421}
  - {x: 4.0, y: 7.0, accel: 0.975798, body_dir: 13.7281, ball_dir: 5.1469}
  - {x: 7.0, y: -7.0, accel: 0.970336, body_dir: 17.1068, ball_dir: -3.2996}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 14.6435, ball_dir: -8.5162}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 9.8536, ball_dir: -6.1306}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 20.5464, ball_dir: 2.1939}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 13.3558, ball_dir: 9.3432}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 18.0068, ball_dir: 0.9831}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 26.7071, ball_dir: -1.276}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 32.2204, ball_dir: -0.191}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 40.2545, ball_dir: 13.0183}
  - {x: -4.0, y: 0.0, accel: 0.977818, body_dir: 51.0075, ball_dir: 28.5363}
  - {x: -2.5, y: 0.0, accel: 0.927601, body_dir: 62.7681, ball_dir: 38.0942}
  - {x: -1.2, y: 0.0, accel: 0.864346, body_dir: 63.2233, ball_dir: 42.8857}
  - {x: 1.5, y: 0.0, accel: 1.0, body_dir: 42.9127, ball_dir: -39.541}
  - {x: 4.0, y: 0.0, accel: 0.988201, body_dir: 29.6202, ball_dir: -12.0759}
  - {x: 7.0, y: 0.0, accel: 0.989282, body_dir: 23.2489, ball_dir: -5.0442}
- obstacle: [30.0, 14.0]
  metadata:
    cell: 28
    best_fitness: 0.6686694495330383
    seed_fitness: 0.48332293354111
    kept: GA rank 5
    validation_score: 0.7768587013056946
    seed_validation_score: 0.7489801011496908
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.993277, body_dir: -6.6407, ball_dir: 1.2371}
  - {x: -12.0, y: -4.0, accel: 0.980894, body_dir: -5.4633, ball_dir: 1.6657}
  - {x: -12.0, y: -2.0, accel: 0.999894, body_dir: -15.7384, ball_dir: 3.4901}
  - {x: -12.0, y: 2.0, accel: 0.962508, body_dir: -5.4914, ball_dir: 2.3386}
  - {x: -12.0, y: 4.0, accel: 0.990027, body_dir: -9.2829, ball_dir: 0.6002}
  - {x: -12.0, y: 7.0, accel: 0.982949, body_dir: -6.7312, ball_dir: -1.7319}
  - {x: -9.0, y: -7.0, accel: 0.99282, body_dir: -13.6265, ball_dir: -2.2514}
  - {x: -9.0, y: -4.0, accel: 0.988218, body_dir: -9.1506, ball_dir: -3.601}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -16.6922, ball_dir: -2.6089}
  - {x: -9.0, y: 2.0, accel: 0.996885, body_dir: 1.5113, ball_dir: 0.8066}
  - {x: -9.0, y: 4.0, accel: 0.981656, body_dir: -11.5483, ball_dir: 1.5723}
  - {x: -9.0, y: 7.0, accel: 0.999262, body_dir: -13.6511, ball_dir: -1.6349}
  - {x: -6.0, y: -7.0, accel: 0.999285, body_dir: -7.2668, ball_dir: 0.1483}
  - {x: -6.0, y: -4.0, accel: 0.982244, body_dir: -6.5362, ball_dir: -13.8661}
  - {x: -6.0, y: -2.0, accel: 0.995792, body_dir: -15.4415, ball_dir: -9.0749}
  - {x: -6.0, y: 2.0, accel: 0.998389, body_dir: 3.9705, ball_dir: 17.1231}
  - {x: -6.0, y: 4.0, accel: 0.982149, body_dir: -10.6925, ball_dir: 11.876}
  - {x: -6.0, y: 7.0, accel: 0.982549, body_dir: -4.6426, ball_dir: 4.7011}
  - {x: -4.0, y: -7.0, accel: 0.973444, body_dir: -9.44, ball_dir: -2.2698}
  - {x: -4.0, y: -4.0, accel: 0.997511, body_dir: -3.2909, ball_dir: -15.6481}
  - {x: -4.0, y: -2.0, accel: 0.971117, body_dir: -23.111, ball_dir: -28.9124}
  - {x: -4.0, y: 2.0, accel: 0.983265, body_dir: 4.1533, ball_dir: 31.1241}
  - {x: -4.0, y: 4.0, accel: 0.985164, body_dir: -11.4243, ball_dir: 17.8754}
  - {x: -4.0, y: 7.0, accel: 0.991744, body_dir: -7.5621, ball_dir: 5.0355}
  - {x: -2.5, y: -7.0, accel: 0.975965, body_dir: -7.6186, ball_dir: -5.898}
  - {x: -2.5, y: -4.0, accel: 0.985739, body_dir: -6.4335, ball_dir: -25.4361}
  - {x: -2.5, y: -2.0, accel: 0.945386, body_dir: -24.2685, ball_dir: -36.0544}
  - {x: -2.5, y: 2.0, accel: 0.957075, body_dir: 9.607, ball_dir: 36.3749}
  - {x: -2.5, y: 4.0, accel: 0.988637, body_dir: -9.0401, ball_dir: 29.6292}
  - {x: -2.5, y: 7.0, accel: 0.997067, body_dir: -7.061, ball_dir: 9.4785}
  - {x: -1.0, y: -7.0, accel: 0.996108, body_dir: -8.6154, ball_dir: -6.9526}
  - {x: -1.0, y: -4.0, accel: 0.962059, body_dir: -7.4386, ball_dir: -34.9321}
  - {x: -1.0, y: -2.0, accel: 0.918977, body_dir: -26.8261, ball_dir: -45.9911}
  - {x: -1.0, y: 2.0, accel: 0.889055, body_dir: 10.7757, ball_dir: 42.3999}
  - {x: -1.0, y: 4.0, accel: 0.975622, body_dir: -9.2955, ball_dir: 32.7052}
  - {x: -1.0, y: 7.0, accel: 0.997651, body_dir: -9.1488, ball_dir: 6.9653}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -3.0834, ball_dir: -6.7922}
  - {x: 0.5, y: -4.0, accel: 0.996047, body_dir: -13.0347, ball_dir: -29.1853}
  - {x: 0.5, y: -2.0, accel: 0.9815, body_dir: -22.3046, ball_dir: -40.9422}
  - {x: 0.5, y: 2.0, accel: 0.987083, body_dir: 6.142, ball_dir: 45.205}
  - {x: 0.5, y: 4.0, accel: 0.981256, body_dir: -7.568, ball_dir: 33.6824}
  - {x: 0.5, y: 7.0, accel: 0.999871, body_dir: -8.5707, ball_dir: 11.778}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: -8.8645, ball_dir: -9.2156}
  - {x: 2.0, y: -4.0, accel: 0.994601, body_dir: -4.6774, ball_dir: -29.9198}
  - {x: 2.0, y: -2.0, accel: 0.999119, body_dir: -15.3959, ball_dir: -40.9806}
  - {x: 2.0, y: 2.0, accel: 0.9969, body_dir: 4.1921, ball_dir: 34.4429}
  - {x: 2.0, y: 4.0, accel: 0.975243, body_dir: -6.8284, ball_dir: 29.4604}
  - {x: 2.0, y: 7.0, accel: 0.991887, body_dir: -7.9921, ball_dir: 12.1632}
  - {x: 4.0, y: -7.0, accel: 0.967685, body_dir: -5.853, ball_dir: -7.1047}
  - {x: 4.0, y: -4.0, accel: 0.99689, body_dir: -13.3335, ball_dir: -18.5501}
  - {x: 4.0, y: -2.0, accel: 0.976156, body_dir: -12.0358, ball_dir: -21.3683}
  - {x: 4.0, y: 2.0, accel: 0.986018, body_dir: -0.6879, ball_dir: 21.7021}
  - {x: 4.0, y: 4.0, accel: 0.986172, body_dir: -8.1736, ball_dir: 18.5925}
  - {x: 4.0, y: 7.0, accel: 0.995, body_dir: -4.4215, ball_dir: 5.0969}
  - {x: 7.0, y: -7.0, accel: 0.979429, body_dir: -6.6541, ball_dir: 2.6752}
  - {x: 7.0, y: -4.0, accel: 0.987928, body_dir: -7.8483, ball_dir: -7.5302}
  - {x: 7.0, y: -2.0, accel: 0.992316, body_dir: -6.7104, ball_dir: -2.117}
  - {x: 7.0, y: 2.0, accel: 0.971359, body_dir: -6.8587, ball_dir: 7.6832}
  - {x: 7.0, y: 4.0, accel: 0.998423, body_dir: -2.0536, ball_dir: 6.8557}
  - {x: 7.0, y: 7.0, accel: 0.983796, body_dir: -8.3729, ball_dir: 3.9638}
  - {x: -12.0, y: 0.0, accel: 0.988198, body_dir: 7.3706, ball_dir: 0.4663}
  - {x: -9.0, y: 0.0, accel: 0.998523, body_dir: 9.852, ball_dir: 2.2052}
  - {x: -6.0, y: 0.0, accel: 0.997759, body_dir: 17.4211, ball_dir: 13.677}
  - {x: -4.0, y: 0.0, accel: 0.956039, body_dir: 28.2145, ball_dir: 28.7551}
  - {x: -2.5, y: 0.0, accel: 0.909957, body_dir: 39.905, ball_dir: 44.7361}
  - {x: -1.2, y: 0.0, accel: 0.851207, body_dir: 40.1397, ball_dir: 49.6337}
  - {x: 1.5, y: 0.0, accel: 0.978046, body_dir: 20.5016, ball_dir: -42.5838}
  - {x: 4.0, y: 0.0, accel: 0.997303, body_dir: 1.6941, ball_dir: -9.8985}
  - {x: 7.0, y: 0.0, accel: 0.999786, body_dir: -3.7198, ball_dir: 3.4737}
- obstacle: [30.0, 28.0]
  metadata:
    cell: 29
    best_fitness: 0.6830797806438893
    seed_fitness: 0.3810068323704011
    kept: GA rank 1
    validation_score: 0.8212966485839714
    seed_validation_score: 0.5657556083878758
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.951565, body_dir: -43.3885, ball_dir: -1.9437}
  - {x: -12.0, y: -4.0, accel: 0.989719, body_dir: -64.04, ball_dir: 0.9051}
  - {x: -12.0, y: -2.0, accel: 0.989174, body_dir: -52.4586, ball_dir: -5.5118}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -41.8232, ball_dir: -3.102}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: -55.5764, ball_dir: 1.6343}
  - {x: -12.0, y: 7.0, accel: 0.982953, body_dir: -53.5377, ball_dir: -5.1382}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: -57.7168, ball_dir: -3.8524}
  - {x: -9.0, y: -4.0, accel: 0.999064, body_dir: -49.4121, ball_dir: 2.6191}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -44.0214, ball_dir: -2.0926}
  - {x: -9.0, y: 2.0, accel: 0.968137, body_dir: -49.4197, ball_dir: 7.5785}
  - {x: -9.0, y: 4.0, accel: 1.0, body_dir: -52.9341, ball_dir: 6.3353}
  - {x: -9.0, y: 7.0, accel: 0.989774, body_dir: -53.9602, ball_dir: 3.5297}
  - {x: -6.0, y: -7.0, accel: 0.957117, body_dir: -54.4292, ball_dir: -2.3315}
  - {x: -6.0, y: -4.0, accel: 0.948574, body_dir: -49.7763, ball_dir: 4.0127}
  - {x: -6.0, y: -2.0, accel: 0.988916, body_dir: -56.1333, ball_dir: -2.456}
  - {x: -6.0, y: 2.0, accel: 0.981111, body_dir: -45.7291, ball_dir: 9.0387}
  - {x: -6.0, y: 4.0, accel: 0.984258, body_dir: -57.4721, ball_dir: 12.4861}
  - {x: -6.0, y: 7.0, accel: 0.981259, body_dir: -41.9802, ball_dir: -3.5069}
  - {x: -4.0, y: -7.0, accel: 0.929077, body_dir: -42.7322, ball_dir: 0.7712}
  - {x: -4.0, y: -4.0, accel: 0.99412, body_dir: -44.9711, ball_dir: -7.528}
  - {x: -4.0, y: -2.0, accel: 0.994693, body_dir: -56.7869, ball_dir: -11.9087}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: -43.5702, ball_dir: 14.6287}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: -53.6505, ball_dir: 17.9617}
  - {x: -4.0, y: 7.0, accel: 0.990707, body_dir: -48.2643, ball_dir: -2.1021}
  - {x: -2.5, y: -7.0, accel: 0.99509, body_dir: -55.7882, ball_dir: -1.1759}
  - {x: -2.5, y: -4.0, accel: 0.998947, body_dir: -54.5615, ball_dir: -15.514}
  - {x: -2.5, y: -2.0, accel: 0.992354, body_dir: -55.1208, ball_dir: -19.2062}
  - {x: -2.5, y: 2.0, accel: 0.966285, body_dir: -46.5846, ball_dir: 23.5113}
  - {x: -2.5, y: 4.0, accel: 0.973737, body_dir: -56.4822, ball_dir: 4.5889}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -44.8942, ball_dir: 8.3204}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -40.5724, ball_dir: -0.7674}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: -43.3259, ball_dir: -19.2038}
  - {x: -1.0, y: -2.0, accel: 0.856047, body_dir: -56.4057, ball_dir: -20.3413}
  - {x: -1.0, y: 2.0, accel: 0.934185, body_dir: -45.5252, ball_dir: 23.8338}
  - {x: -1.0, y: 4.0, accel: 0.971, body_dir: -61.6953, ball_dir: 17.6823}
  - {x: -1.0, y: 7.0, accel: 0.948755, body_dir: -50.6913, ball_dir: 1.6478}
  - {x: 0.5, y: -7.0, accel: 0.967404, body_dir: -55.7152, ball_dir: -6.0759}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: -45.1805, ball_dir: -16.9511}
  - {x: 0.5, y: -2.0, accel: 0.984239, body_dir: -61.0634, ball_dir: -27.3912}
  - {x: 0.5, y: 2.0, accel: 0.991739, body_dir: -28.8276, ball_dir: 20.9431}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: -41.8882, ball_dir: 13.5717}
  - {x: 0.5, y: 7.0, accel: 0.981945, body_dir: -56.0008, ball_dir: 3.5228}
  - {x: 2.0, y: -7.0, accel: 0.986406, body_dir: -47.9204, ball_dir: -6.227}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: -59.4872, ball_dir: -23.5812}
  - {x: 2.0, y: -2.0, accel: 0.965483, body_dir: -59.1891, ball_dir: -17.9995}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: -39.4754, ball_dir: 19.6808}
  - {x: 2.0, y: 4.0, accel: 0.978024, body_dir: -48.6612, ball_dir: 7.6478}
  - {x: 2.0, y: 7.0, accel: 0.970404, body_dir: -58.4071, ball_dir: 0.1277}
  - {x: 4.0, y: -7.0, accel: 0.95609, body_dir: -53.526, ball_dir: -7.3687}
  - {x: 4.0, y: -4.0, accel: 0.966318, body_dir: -49.4095, ball_dir: -5.8131}
  - {x: 4.0, y: -2.0, accel: 0.929235, body_dir: -61.7373, ball_dir: -8.7609}
  - {x: 4.0, y: 2.0, accel: 0.985272, body_dir: -51.0398, ball_dir: 1.7396}
  - {x: 4.0, y: 4.0, accel: 0.94987, body_dir: -53.1572, ball_dir: 12.2507}
  - {x: 4.0, y: 7.0, accel: 0.923869, body_dir: -55.7361, ball_dir: 4.1623}
  - {x: 7.0, y: -7.0, accel: 0.996322, body_dir: -63.6509, ball_dir: 3.3732}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -50.8348, ball_dir: -1.1991}
  - {x: 7.0, y: -2.0, accel: 0.982701, body_dir: -44.6382, ball_dir: 4.1765}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: -56.2896, ball_dir: -2.6543}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: -51.6544, ball_dir: 7.1879}
  - {x: 7.0, y: 7.0, accel: 0.974372, body_dir: -47.3251, ball_dir: 9.1217}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: -55.1206, ball_dir: 10.225}
  - {x: -9.0, y: 0.0, accel: 0.986979, body_dir: -44.2742, ball_dir: 2.1712}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: -37.2299, ball_dir: 8.3868}
  - {x: -4.0, y: 0.0, accel: 0.990682, body_dir: -33.6843, ball_dir: 16.1357}
  - {x: -2.5, y: 0.0, accel: 0.958303, body_dir: -30.5464, ball_dir: 23.0725}
  - {x: -1.2, y: 0.0, accel: 0.849347, body_dir: -35.1691, ball_dir: 21.9523}
  - {x: 1.5, y: 0.0, accel: 0.930436, body_dir: -38.536, ball_dir: -25.5225}
  - {x: 4.0, y: 0.0, accel: 0.995129, body_dir: -47.5324, ball_dir: 1.6931}
  - {x: 7.0, y: 0.0, accel: 0.970271, body_dir: -53.765, ball_dir: -6.8314}
- obstacle: [45.0, -28.0]
  metadata:
    cell: 30
    best_fitness: 0.7187758579913297
    seed_fitness: 0.5687425522077618
    kept: GA rank 1
    validation_score: 0.7965443578374708
    seed_validation_score: 0.7200141509289473
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.991918, body_dir: 20.2223, ball_dir: -2.4778}
  - {x: -12.0, y: -4.0, accel: 1.0, body_dir: 23.0292, ball_dir: -0.1839}
  - {x: -12.0, y: -2.0, accel: 1.0, body_dir: 16.613, ball_dir: -1.1686}
  - {x: -12.0, y: 2.0, accel: 0.991249, body_dir: 28.2409, ball_dir: -2.5376}
  - {x: -12.0, y: 4.0, accel: 0.965916, body_dir: 25.399, ball_dir: 2.8554}
  - {x: -12.0, y: 7.0, accel: 0.984559, body_dir: 23.4115, ball_dir: 1.3153}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 24.6881, ball_dir: 0.52}
  - {x: -9.0, y: -4.0, accel: 0.992568, body_dir: 15.1742, ball_dir: 0.7811}
  - {x: -9.0, y: -2.0, accel: 0.986558, body_dir: 14.2352, ball_dir: 1.3266}
  - {x: -9.0, y: 2.0, accel: 0.998774, body_dir: 28.7257, ball_dir: 5.8796}
  - {x: -9.0, y: 4.0, accel: 0.983434, body_dir: 23.3668, ball_dir: 2.9786}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 21.3074, ball_dir: 3.0023}
  - {x: -6.0, y: -7.0, accel: 0.997814, body_dir: 22.9757, ball_dir: -7.2241}
  - {x: -6.0, y: -4.0, accel: 0.990027, body_dir: 27.3458, ball_dir: -6.9357}
  - {x: -6.0, y: -2.0, accel: 0.985699, body_dir: 13.6091, ball_dir: -8.6691}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: 27.4819, ball_dir: 11.4106}
  - {x: -6.0, y: 4.0, accel: 0.998197, body_dir: 27.5282, ball_dir: 9.3768}
  - {x: -6.0, y: 7.0, accel: 0.997898, body_dir: 20.2638, ball_dir: -5.7667}
  - {x: -4.0, y: -7.0, accel: 0.983279, body_dir: 24.4481, ball_dir: -9.9644}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 25.1796, ball_dir: -10.46}
  - {x: -4.0, y: -2.0, accel: 0.977198, body_dir: 13.1878, ball_dir: -24.6895}
  - {x: -4.0, y: 2.0, accel: 0.990934, body_dir: 33.1233, ball_dir: 22.8258}
  - {x: -4.0, y: 4.0, accel: 0.975578, body_dir: 19.8987, ball_dir: 13.8893}
  - {x: -4.0, y: 7.0, accel: 1.0, body_dir: 19.3217, ball_dir: 2.7615}
  - {x: -2.5, y: -7.0, accel: 1.0, body_dir: 27.3559, ball_dir: -7.6567}
  - {x: -2.5, y: -4.0, accel: 0.969723, body_dir: 24.4308, ball_dir: -26.0754}
  - {x: -2.5, y: -2.0, accel: 0.929932, body_dir: 13.5319, ball_dir: -30.4315}
  - {x: -2.5, y: 2.0, accel: 0.951012, body_dir: 40.5745, ball_dir: 33.2937}
  - {x: -2.5, y: 4.0, accel: 1.0, body_dir: 27.1634, ball_dir: 23.6785}
  - {x: -2.5, y: 7.0, accel: 0.993163, body_dir: 24.8146, ball_dir: 7.9522}
  - {x: -1.0, y: -7.0, accel: 0.990828, body_dir: 22.5888, ball_dir: -3.174}
  - {x: -1.0, y: -4.0, accel: 0.962614, body_dir: 18.7302, ball_dir: -19.016}
  - {x: -1.0, y: -2.0, accel: 0.934732, body_dir: 7.4775, ball_dir: -34.6368}
  - {x: -1.0, y: 2.0, accel: 0.949826, body_dir: 40.125, ball_dir: 38.4691}
  - {x: -1.0, y: 4.0, accel: 0.947783, body_dir: 25.5166, ball_dir: 27.4922}
  - {x: -1.0, y: 7.0, accel: 0.99407, body_dir: 25.2248, ball_dir: 7.0349}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 22.6215, ball_dir: -9.4259}
  - {x: 0.5, y: -4.0, accel: 1.0, body_dir: 22.2187, ball_dir: -23.1248}
  - {x: 0.5, y: -2.0, accel: 0.997982, body_dir: 18.08, ball_dir: -39.4681}
  - {x: 0.5, y: 2.0, accel: 0.967575, body_dir: 35.7117, ball_dir: 38.4759}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 20.7946, ball_dir: 20.3319}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: 20.045, ball_dir: 13.1252}
  - {x: 2.0, y: -7.0, accel: 0.964043, body_dir: 19.7702, ball_dir: -9.2347}
  - {x: 2.0, y: -4.0, accel: 0.957124, body_dir: 25.9894, ball_dir: -24.5357}
  - {x: 2.0, y: -2.0, accel: 0.974011, body_dir: 14.7893, ball_dir: -31.4725}
  - {x: 2.0, y: 2.0, accel: 0.995643, body_dir: 26.1959, ball_dir: 28.5042}
  - {x: 2.0, y: 4.0, accel: 0.989415, body_dir: 24.0794, ball_dir: 18.0231}
  - {x: 2.0, y: 7.0, accel: 1.0, body_dir: 27.0382, ball_dir: 2.5435}
  - {x: 4.0, y: -7.0, accel: 0.999562, body_dir: 20.0819, ball_dir: -9.9699}
  - {x: 4.0, y: -4.0, accel: 1.0, body_dir: 26.6798, ball_dir: -16.9466}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: 15.3869, ball_dir: -16.1621}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 31.7419, ball_dir: 14.9151}
  - {x: 4.0, y: 4.0, accel: 0.989254, body_dir: 20.014, ball_dir: 17.6236}
  - {x: 4.0, y: 7.0, accel: 0.985414, body_dir: 24.538, ball_dir: 4.5108}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 19.3784, ball_dir: -1.5925}
  - {x: 7.0, y: -4.0, accel: 0.978158, body_dir: 21.8183, ball_dir: -9.655}
  - {x: 7.0, y: -2.0, accel: 0.982369, body_dir: 18.4227, ball_dir: -1.4397}
  - {x: 7.0, y: 2.0, accel: 1.0, body_dir: 32.155, ball_dir: 7.9599}
  - {x: 7.0, y: 4.0, accel: 1.0, body_dir: 20.7563, ball_dir: 3.1463}
  - {x: 7.0, y: 7.0, accel: 1.0, body_dir: 22.9843, ball_dir: 7.1416}
  - {x: -12.0, y: 0.0, accel: 1.0, body_dir: 32.0661, ball_dir: 0.2983}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: 41.0512, ball_dir: 0.8845}
  - {x: -6.0, y: 0.0, accel: 1.0, body_dir: 43.9451, ball_dir: 12.9333}
  - {x: -4.0, y: 0.0, accel: 0.970951, body_dir: 59.251, ball_dir: 25.9999}
  - {x: -2.5, y: 0.0, accel: 0.955452, body_dir: 65.2732, ball_dir: 29.48}
  - {x: -1.2, y: 0.0, accel: 0.871367, body_dir: 56.5203, ball_dir: 36.2308}
  - {x: 1.5, y: 0.0, accel: 0.974485, body_dir: 45.0051, ball_dir: -30.2785}
  - {x: 4.0, y: 0.0, accel: 0.980915, body_dir: 32.9025, ball_dir: -16.4421}
  - {x: 7.0, y: 0.0, accel: 0.997327, body_dir: 23.9319, ball_dir: -1.6839}
- obstacle: [45.0, -14.0]
  metadata:
    cell: 31
    best_fitness: 0.6468915155413668
    seed_fitness: 0.36592899413428626
    kept: GA rank 5
    validation_score: 0.7518000774789753
    seed_validation_score: 0.6544595500701242
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.997863, body_dir: 26.7561, ball_dir: 2.5894}
  - {x: -12.0, y: -4.0, accel: 0.98007, body_dir: 29.9951, ball_dir: 14.0877}
  - {x: -12.0, y: -2.0, accel: 0.979992, body_dir: 38.6765, ball_dir: 2.1045}
  - {x: -12.0, y: 2.0, accel: 0.928868, body_dir: 37.1974, ball_dir: 5.2471}
  - {x: -12.0, y: 4.0, accel: 0.986933, body_dir: 31.1143, ball_dir: 2.3562}
  - {x: -12.0, y: 7.0, accel: 0.963699, body_dir: 30.1265, ball_dir: -2.0977}
  - {x: -9.0, y: -7.0, accel: 1.0, body_dir: 34.2628, ball_dir: 1.2235}
  - {x: -9.0, y: -4.0, accel: 0.956237, body_dir: 38.0813, ball_dir: 5.8868}
  - {x: -9.0, y: -2.0, accel: 0.981888, body_dir: 31.9467, ball_dir: -1.0185}
  - {x: -9.0, y: 2.0, accel: 0.983808, body_dir: 35.0806, ball_dir: -2.2459}
  - {x: -9.0, y: 4.0, accel: 0.984356, body_dir: 35.1867, ball_dir: -5.8324}
  - {x: -9.0, y: 7.0, accel: 1.0, body_dir: 29.3546, ball_dir: 5.0287}
  - {x: -6.0, y: -7.0, accel: 0.97144, body_dir: 32.0505, ball_dir: -2.6415}
  - {x: -6.0, y: -4.0, accel: 0.990312, body_dir: 24.7642, ball_dir: -12.0499}
  - {x: -6.0, y: -2.0, accel: 1.0, body_dir: 24.5427, ball_dir: -4.0855}
  - {x: -6.0, y: 2.0, accel: 0.966841, body_dir: 34.9711, ball_dir: 10.4848}
  - {x: -6.0, y: 4.0, accel: 1.0, body_dir: 40.6768, ball_dir: 11.3391}
  - {x: -6.0, y: 7.0, accel: 1.0, body_dir: 30.0724, ball_dir: 5.0898}
  - {x: -4.0, y: -7.0, accel: 0.987158, body_dir: 30.7457, ball_dir: 0.9721}
  - {x: -4.0, y: -4.0, accel: 1.0, body_dir: 34.4308, ball_dir: -8.0194}
  - {x: -4.0, y: -2.0, accel: 1.0, body_dir: 22.4009, ball_dir: -21.1982}
  - {x: -4.0, y: 2.0, accel: 1.0, body_dir: 36.4935, ball_dir: 14.8244}
  - {x: -4.0, y: 4.0, accel: 1.0, body_dir: 39.5696, ball_dir: 5.3268}
  - {x: -4.0, y: 7.0, accel: 0.970121, body_dir: 40.0963, ball_dir: 8.268}
  - {x: -2.5, y: -7.0, accel: 0.972006, body_dir: 38.2446, ball_dir: -4.1508}
  - {x: -2.5, y: -4.0, accel: 0.995526, body_dir: 19.7036, ball_dir: -7.1072}
  - {x: -2.5, y: -2.0, accel: 0.934445, body_dir: 25.5107, ball_dir: -26.9741}
  - {x: -2.5, y: 2.0, accel: 0.938591, body_dir: 37.5984, ball_dir: 19.9479}
  - {x: -2.5, y: 4.0, accel: 0.998611, body_dir: 26.8851, ball_dir: 4.9907}
  - {x: -2.5, y: 7.0, accel: 0.956889, body_dir: 28.0929, ball_dir: -1.5001}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: 23.2793, ball_dir: -8.763}
  - {x: -1.0, y: -4.0, accel: 1.0, body_dir: 36.4456, ball_dir: -14.598}
  - {x: -1.0, y: -2.0, accel: 0.895116, body_dir: 12.8582, ball_dir: -21.1058}
  - {x: -1.0, y: 2.0, accel: 0.964749, body_dir: 37.2772, ball_dir: 21.4649}
  - {x: -1.0, y: 4.0, accel: 1.0, body_dir: 31.6622, ball_dir: 12.8193}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: 27.7753, ball_dir: 4.449}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: 29.9017, ball_dir: -6.8396}
  - {x: 0.5, y: -4.0, accel: 0.968587, body_dir: 24.2863, ball_dir: -21.3421}
  - {x: 0.5, y: -2.0, accel: 1.0, body_dir: 26.7495, ball_dir: -17.2876}
  - {x: 0.5, y: 2.0, accel: 0.967881, body_dir: 36.1309, ball_dir: 20.6567}
  - {x: 0.5, y: 4.0, accel: 1.0, body_dir: 30.9425, ball_dir: 9.7164}
  - {x: 0.5, y: 7.0, accel: 0.993534, body_dir: 34.2182, ball_dir: 1.1797}
  - {x: 2.0, y: -7.0, accel: 1.0, body_dir: 23.7246, ball_dir: -9.4462}
  - {x: 2.0, y: -4.0, accel: 1.0, body_dir: 29.7585, ball_dir: -16.3883}
  - {x: 2.0, y: -2.0, accel: 0.932517, body_dir: 32.0579, ball_dir: -10.7171}
  - {x: 2.0, y: 2.0, accel: 1.0, body_dir: 36.8195, ball_dir: 18.1285}
  - {x: 2.0, y: 4.0, accel: 0.987677, body_dir: 31.7583, ball_dir: 13.7678}
  - {x: 2.0, y: 7.0, accel: 0.995272, body_dir: 34.9134, ball_dir: 7.0524}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: 20.8525, ball_dir: 3.4679}
  - {x: 4.0, y: -4.0, accel: 0.992028, body_dir: 35.7016, ball_dir: -5.8455}
  - {x: 4.0, y: -2.0, accel: 0.98201, body_dir: 31.2122, ball_dir: -10.3836}
  - {x: 4.0, y: 2.0, accel: 1.0, body_dir: 34.3056, ball_dir: 16.3877}
  - {x: 4.0, y: 4.0, accel: 0.98934, body_dir: 25.5704, ball_dir: 11.4048}
  - {x: 4.0, y: 7.0, accel: 1.0, body_dir: 31.4106, ball_dir: 5.0411}
  - {x: 7.0, y: -7.0, accel: 1.0, body_dir: 21.2933, ball_dir: -5.9651}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: 25.3524, ball_dir: -3.1109}
  - {x: 7.0, y: -2.0, accel: 1.0, body_dir: 31.582, ball_dir: -6.8759}
  - {x: 7.0, y: 2.0, accel: 0.96567, body_dir: 33.7382, ball_dir: -3.924}
  - {x: 7.0, y: 4.0, accel: 0.999912, body_dir: 29.2184, ball_dir: -0.0692}
  - {x: 7.0, y: 7.0, accel: 0.993383, body_dir: 27.53, ball_dir: 1.1456}
  - {x: -12.0, y: 0.0, accel: 0.999342, body_dir: 31.151, ball_dir: -1.3574}
  - {x: -9.0, y: 0.0, accel: 0.929285, body_dir: 49.4465, ball_dir: 0.6632}
  - {x: -6.0, y: 0.0, accel: 0.990994, body_dir: 47.2888, ball_dir: 12.3357}
  - {x: -4.0, y: 0.0, accel: 0.965814, body_dir: 53.9566, ball_dir: 13.5446}
  - {x: -2.5, y: 0.0, accel: 0.969402, body_dir: 49.6266, ball_dir: 19.7794}
  - {x: -1.2, y: 0.0, accel: 0.925464, body_dir: 55.0428, ball_dir: 13.6306}
  - {x: 1.5, y: 0.0, accel: 0.997937, body_dir: 42.7888, ball_dir: -18.305}
  - {x: 4.0, y: 0.0, accel: 1.0, body_dir: 34.6948, ball_dir: -12.7302}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: 30.0209, ball_dir: -5.7453}
- obstacle: [45.0, 0.0]
  metadata:
    cell: 32
    best_fitness: 0.6508284764732895
    seed_fitness: 0.49921873586747
    kept: GA rank 3
    validation_score: 0.707850867375916
    seed_validation_score: 0.6700703646535823
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.980267, body_dir: 24.5786, ball_dir: -8.5282}
  - {x: -12.0, y: -4.0, accel: 0.999863, body_dir: 21.5071, ball_dir: -0.7872}
  - {x: -12.0, y: -2.0, accel: 0.997414, body_dir: 20.6507, ball_dir: -3.1801}
  - {x: -12.0, y: 2.0, accel: 0.989561, body_dir: 22.1599, ball_dir: 1.5611}
  - {x: -12.0, y: 4.0, accel: 0.951789, body_dir: 9.3735, ball_dir: -0.2596}
  - {x: -12.0, y: 7.0, accel: 0.973555, body_dir: 20.9891, ball_dir: 5.3818}
  - {x: -9.0, y: -7.0, accel: 0.997816, body_dir: 19.1908, ball_dir: -4.4232}
  - {x: -9.0, y: -4.0, accel: 0.972851, body_dir: 19.1155, ball_dir: -0.5932}
  - {x: -9.0, y: -2.0, accel: 0.987334, body_dir: 4.8457, ball_dir: -2.0046}
  - {x: -9.0, y: 2.0, accel: 0.959919, body_dir: 26.877, ball_dir: 8.5362}
  - {x: -9.0, y: 4.0, accel: 0.976156, body_dir: 14.6345, ball_dir: 9.0722}
  - {x: -9.0, y: 7.0, accel: 0.966016, body_dir: 22.2772, ball_dir: 9.1587}
  - {x: -6.0, y: -7.0, accel: 0.985735, body_dir: 19.1344, ball_dir: -7.627}
  - {x: -6.0, y: -4.0, accel: 0.979673, body_dir: 17.2946, ball_dir: -14.0089}
  - {x: -6.0, y: -2.0, accel: 0.979635, body_dir: 7.7297, ball_dir: -17.5701}
  - {x: -6.0, y: 2.0, accel: 0.971073, body_dir: 27.8352, ball_dir: 12.5473}
  - {x: -6.0, y: 4.0, accel: 0.996594, body_dir: 10.8263, ball_dir: 20.2112}
  - {x: -6.0, y: 7.0, accel: 0.977917, body_dir: 17.9177, ball_dir: 1.2467}
  - {x: -4.0, y: -7.0, accel: 0.980721, body_dir: 22.432, ball_dir: -0.5893}
  - {x: -4.0, y: -4.0, accel: 0.986092, body_dir: 15.7468, ball_dir: -16.7036}
  - {x: -4.0, y: -2.0, accel: 0.966394, body_dir: 4.7896, ball_dir: -34.0883}
  - {x: -4.0, y: 2.0, accel: 0.935722, body_dir: 40.1838, ball_dir: 28.9022}
  - {x: -4.0, y: 4.0, accel: 0.97119, body_dir: 24.6787, ball_dir: 19.131}
  - {x: -4.0, y: 7.0, accel: 0.972259, body_dir: 14.9558, ball_dir: 4.931}
  - {x: -2.5, y: -7.0, accel: 0.970641, body_dir: 14.7044, ball_dir: -20.9459}
  - {x: -2.5, y: -4.0, accel: 0.995342, body_dir: 33.841, ball_dir: -18.3838}
  - {x: -2.5, y: -2.0, accel: 0.969201, body_dir: 3.952, ball_dir: -34.273}
  - {x: -2.5, y: 2.0, accel: 0.966635, body_dir: 22.8363, ball_dir: 40.0521}
  - {x: -2.5, y: 4.0, accel: 0.982912, body_dir: 16.0903, ball_dir: 23.5881}
  - {x: -2.5, y: 7.0, accel: 0.98058, body_dir: 12.7713, ball_dir: 16.0133}
  - {x: -1.0, y: -7.0, accel: 0.992965, body_dir: 19.9624, ball_dir: -11.8845}
  - {x: -1.0, y: -4.0, accel: 0.975851, body_dir: 27.6563, ball_dir: -25.9993}
  - {x: -1.0, y: -2.0, accel: 0.920009, body_dir: 2.2951, ball_dir: -32.908}
  - {x: -1.0, y: 2.0, accel: 0.946804, body_dir: 34.0291, ball_dir: 44.9444}
  - {x: -1.0, y: 4.0, accel: 0.979848, body_dir: 24.6023, ball_dir: 27.4229}
  - {x: -1.0, y: 7.0, accel: 0.970013, body_dir: 16.8685, ball_dir: 14.8067}
  - {x: 0.5, y: -7.0, accel: 0.992107, body_dir: 10.2813, ball_dir: -16.5917}
  - {x: 0.5, y: -4.0, accel: 0.990918, body_dir: 22.9319, ball_dir: -43.9162}
  - {x: 0.5, y: -2.0, accel: 0.998731, body_dir: 7.1728, ball_dir: -46.1024}
  - {x: 0.5, y: 2.0, accel: 0.953067, body_dir: 34.2273, ball_dir: 46.3567}
  - {x: 0.5, y: 4.0, accel: 0.97896, body_dir: 13.9401, ball_dir: 33.8013}
  - {x: 0.5, y: 7.0, accel: 0.975106, body_dir: 18.1162, ball_dir: 15.1636}
  - {x: 2.0, y: -7.0, accel: 0.99959, body_dir: 19.565, ball_dir: 0.4069}
  - {x: 2.0, y: -4.0, accel: 0.949859, body_dir: 18.7847, ball_dir: -32.6788}
  - {x: 2.0, y: -2.0, accel: 0.953116, body_dir: 14.4812, ball_dir: -35.1798}
  - {x: 2.0, y: 2.0, accel: 0.982339, body_dir: 22.5923, ball_dir: 38.9011}
  - {x: 2.0, y: 4.0, accel: 0.99861, body_dir: 22.4557, ball_dir: 26.1414}
  - {x: 2.0, y: 7.0, accel: 0.991352, body_dir: 14.0654, ball_dir: 10.4344}
  - {x: 4.0, y: -7.0, accel: 0.985522, body_dir: 11.1438, ball_dir: -10.6102}
  - {x: 4.0, y: -4.0, accel: 0.977478, body_dir: 13.6479, ball_dir: -11.6632}
  - {x: 4.0, y: -2.0, accel: 0.975902, body_dir: 16.0656, ball_dir: -21.125}
  - {x: 4.0, y: 2.0, accel: 0.967786, body_dir: 26.6887, ball_dir: 21.7481}
  - {x: 4.0, y: 4.0, accel: 0.95843, body_dir: 22.1268, ball_dir: 17.9754}
  - {x: 4.0, y: 7.0, accel: 0.960191, body_dir: 17.3426, ball_dir: 3.7791}
  - {x: 7.0, y: -7.0, accel: 0.99991, body_dir: 16.8454, ball_dir: 4.2427}
  - {x: 7.0, y: -4.0, accel: 0.985983, body_dir: 18.7963, ball_dir: -10.6408}
  - {x: 7.0, y: -2.0, accel: 0.95922, body_dir: 17.7047, ball_dir: -0.2711}
  - {x: 7.0, y: 2.0, accel: 0.997297, body_dir: 20.6602, ball_dir: 9.2247}
  - {x: 7.0, y: 4.0, accel: 0.972094, body_dir: 22.0111, ball_dir: 5.9483}
  - {x: 7.0, y: 7.0, accel: 0.982512, body_dir: 10.2242, ball_dir: -2.0199}
  - {x: -12.0, y: 0.0, accel: 0.986055, body_dir: 41.128, ball_dir: 2.2307}
  - {x: -9.0, y: 0.0, accel: 0.961518, body_dir: 34.5399, ball_dir: 5.1701}
  - {x: -6.0, y: 0.0, accel: 0.967472, body_dir: 45.3633, ball_dir: 12.4459}
  - {x: -4.0, y: 0.0, accel: 0.946033, body_dir: 59.5594, ball_dir: 29.2865}
  - {x: -2.5, y: 0.0, accel: 0.933047, body_dir: 57.7669, ball_dir: 38.297}
  - {x: -1.2, y: 0.0, accel: 0.846317, body_dir: 55.1177, ball_dir: 44.0254}
  - {x: 1.5, y: 0.0, accel: 0.945403, body_dir: 41.2714, ball_dir: -39.625}
  - {x: 4.0, y: 0.0, accel: 0.982133, body_dir: 21.8759, ball_dir: -19.288}
  - {x: 7.0, y: 0.0, accel: 0.98952, body_dir: 20.9651, ball_dir: -5.2987}
- obstacle: [45.0, 14.0]
  metadata:
    cell: 33
    best_fitness: 0.6992327386056787
    seed_fitness: 0.5207140545461187
    kept: GA rank 2
    validation_score: 0.8317878121460374
    seed_validation_score: 0.699996444841429
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.951747, body_dir: -44.2662, ball_dir: -3.1096}
  - {x: -12.0, y: -4.0, accel: 0.982735, body_dir: -40.5424, ball_dir: -3.725}
  - {x: -12.0, y: -2.0, accel: 0.991454, body_dir: -54.298, ball_dir: 3.3128}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -40.3453, ball_dir: 13.8306}
  - {x: -12.0, y: 4.0, accel: 1.0, body_dir: -42.8325, ball_dir: -7.3584}
  - {x: -12.0, y: 7.0, accel: 0.984513, body_dir: -38.5091, ball_dir: -1.9042}
  - {x: -9.0, y: -7.0, accel: 0.984578, body_dir: -42.108, ball_dir: 1.1707}
  - {x: -9.0, y: -4.0, accel: 0.951907, body_dir: -46.6799, ball_dir: -2.2579}
  - {x: -9.0, y: -2.0, accel: 1.0, body_dir: -50.0941, ball_dir: -7.0357}
  - {x: -9.0, y: 2.0, accel: 0.945012, body_dir: -35.1847, ball_dir: 1.5226}
  - {x: -9.0, y: 4.0, accel: 0.980924, body_dir: -44.7057, ball_dir: 0.2949}
  - {x: -9.0, y: 7.0, accel: 0.991628, body_dir: -43.4784, ball_dir: -5.1112}
  - {x: -6.0, y: -7.0, accel: 0.983237, body_dir: -36.3275, ball_dir: -0.2486}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -49.0693, ball_dir: -7.7147}
  - {x: -6.0, y: -2.0, accel: 0.963343, body_dir: -50.2383, ball_dir: 1.3348}
  - {x: -6.0, y: 2.0, accel: 0.982408, body_dir: -34.0741, ball_dir: 13.6844}
  - {x: -6.0, y: 4.0, accel: 0.97021, body_dir: -44.0864, ball_dir: 3.4981}
  - {x: -6.0, y: 7.0, accel: 0.976304, body_dir: -45.2687, ball_dir: 5.3643}
  - {x: -4.0, y: -7.0, accel: 0.975049, body_dir: -43.4695, ball_dir: -3.3916}
  - {x: -4.0, y: -4.0, accel: 0.950821, body_dir: -36.955, ball_dir: -27.9654}
  - {x: -4.0, y: -2.0, accel: 0.975906, body_dir: -53.4717, ball_dir: -24.5217}
  - {x: -4.0, y: 2.0, accel: 0.976363, body_dir: -38.3778, ball_dir: 26.702}
  - {x: -4.0, y: 4.0, accel: 0.968972, body_dir: -41.9942, ball_dir: 18.6841}
  - {x: -4.0, y: 7.0, accel: 0.956575, body_dir: -43.4311, ball_dir: 3.7949}
  - {x: -2.5, y: -7.0, accel: 0.952635, body_dir: -40.8938, ball_dir: -7.7288}
  - {x: -2.5, y: -4.0, accel: 0.984366, body_dir: -37.9798, ball_dir: -24.1063}
  - {x: -2.5, y: -2.0, accel: 0.930825, body_dir: -61.8376, ball_dir: -34.314}
  - {x: -2.5, y: 2.0, accel: 1.0, body_dir: -27.064, ball_dir: 42.325}
  - {x: -2.5, y: 4.0, accel: 0.977581, body_dir: -39.8293, ball_dir: 18.7745}
  - {x: -2.5, y: 7.0, accel: 0.991538, body_dir: -37.8796, ball_dir: -0.0085}
  - {x: -1.0, y: -7.0, accel: 1.0, body_dir: -43.7866, ball_dir: -8.8808}
  - {x: -1.0, y: -4.0, accel: 0.997479, body_dir: -39.8463, ball_dir: -26.5877}
  - {x: -1.0, y: -2.0, accel: 0.974493, body_dir: -56.232, ball_dir: -34.0992}
  - {x: -1.0, y: 2.0, accel: 0.910218, body_dir: -21.2772, ball_dir: 35.2646}
  - {x: -1.0, y: 4.0, accel: 0.949659, body_dir: -36.2771, ball_dir: 22.8801}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -42.6661, ball_dir: 2.2621}
  - {x: 0.5, y: -7.0, accel: 1.0, body_dir: -42.4377, ball_dir: -14.8444}
  - {x: 0.5, y: -4.0, accel: 0.933811, body_dir: -44.0682, ball_dir: -19.0538}
  - {x: 0.5, y: -2.0, accel: 0.990013, body_dir: -58.2275, ball_dir: -35.774}
  - {x: 0.5, y: 2.0, accel: 0.988167, body_dir: -27.2062, ball_dir: 30.023}
  - {x: 0.5, y: 4.0, accel: 0.976527, body_dir: -42.8664, ball_dir: 21.9846}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -44.9028, ball_dir: 8.2571}
  - {x: 2.0, y: -7.0, accel: 0.969459, body_dir: -45.9287, ball_dir: -16.24}
  - {x: 2.0, y: -4.0, accel: 0.980835, body_dir: -44.5238, ball_dir: -24.0989}
  - {x: 2.0, y: -2.0, accel: 0.951578, body_dir: -49.0969, ball_dir: -37.7486}
  - {x: 2.0, y: 2.0, accel: 0.982806, body_dir: -32.9529, ball_dir: 47.3541}
  - {x: 2.0, y: 4.0, accel: 0.995586, body_dir: -39.6395, ball_dir: 23.1318}
  - {x: 2.0, y: 7.0, accel: 0.999349, body_dir: -36.8597, ball_dir: 13.1766}
  - {x: 4.0, y: -7.0, accel: 1.0, body_dir: -34.2856, ball_dir: 3.8324}
  - {x: 4.0, y: -4.0, accel: 0.960463, body_dir: -40.8796, ball_dir: -11.3419}
  - {x: 4.0, y: -2.0, accel: 1.0, body_dir: -47.7032, ball_dir: -5.7575}
  - {x: 4.0, y: 2.0, accel: 0.909999, body_dir: -32.3382, ball_dir: 10.3972}
  - {x: 4.0, y: 4.0, accel: 0.984459, body_dir: -43.4668, ball_dir: 16.6919}
  - {x: 4.0, y: 7.0, accel: 0.99339, body_dir: -39.7506, ball_dir: 6.4184}
  - {x: 7.0, y: -7.0, accel: 0.958913, body_dir: -49.7418, ball_dir: -11.3751}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -39.3748, ball_dir: -6.0105}
  - {x: 7.0, y: -2.0, accel: 0.999289, body_dir: -36.8859, ball_dir: -10.5796}
  - {x: 7.0, y: 2.0, accel: 0.961266, body_dir: -32.6568, ball_dir: 10.6074}
  - {x: 7.0, y: 4.0, accel: 0.980212, body_dir: -44.1161, ball_dir: 7.4516}
  - {x: 7.0, y: 7.0, accel: 0.974678, body_dir: -39.5175, ball_dir: 2.3917}
  - {x: -12.0, y: 0.0, accel: 0.952955, body_dir: -26.2313, ball_dir: -2.6678}
  - {x: -9.0, y: 0.0, accel: 1.0, body_dir: -29.4546, ball_dir: 6.321}
  - {x: -6.0, y: 0.0, accel: 0.954572, body_dir: -22.8388, ball_dir: 6.0228}
  - {x: -4.0, y: 0.0, accel: 0.934603, body_dir: -6.9686, ball_dir: 19.8651}
  - {x: -2.5, y: 0.0, accel: 0.902213, body_dir: -3.2865, ball_dir: 27.6211}
  - {x: -1.2, y: 0.0, accel: 0.849414, body_dir: -7.8332, ball_dir: 35.914}
  - {x: 1.5, y: 0.0, accel: 0.98967, body_dir: -17.447, ball_dir: -30.6776}
  - {x: 4.0, y: 0.0, accel: 0.983489, body_dir: -33.9585, ball_dir: -6.1589}
  - {x: 7.0, y: 0.0, accel: 0.976554, body_dir: -41.2481, ball_dir: 1.2011}
- obstacle: [45.0, 28.0]
  metadata:
    cell: 34
    best_fitness: 0.7064385057153799
    seed_fitness: 0.48174984381323227
    kept: GA rank 3
    validation_score: 0.9460408990637936
    seed_validation_score: 0.6612356831555264
  nodes:
  - {x: -12.0, y: -7.0, accel: 0.993203, body_dir: -40.9665, ball_dir: 0.0136}
  - {x: -12.0, y: -4.0, accel: 0.98435, body_dir: -45.0687, ball_dir: -1.9006}
  - {x: -12.0, y: -2.0, accel: 0.989465, body_dir: -45.429, ball_dir: -6.3331}
  - {x: -12.0, y: 2.0, accel: 1.0, body_dir: -39.5792, ball_dir: 1.4465}
  - {x: -12.0, y: 4.0, accel: 0.983975, body_dir: -39.1244, ball_dir: 0.9348}
  - {x: -12.0, y: 7.0, accel: 0.972508, body_dir: -35.829, ball_dir: 1.2084}
  - {x: -9.0, y: -7.0, accel: 0.981354, body_dir: -35.4242, ball_dir: 1.7628}
  - {x: -9.0, y: -4.0, accel: 0.98289, body_dir: -36.3853, ball_dir: -2.4621}
  - {x: -9.0, y: -2.0, accel: 0.997789, body_dir: -40.9554, ball_dir: 0.1618}
  - {x: -9.0, y: 2.0, accel: 0.99486, body_dir: -33.1182, ball_dir: -0.1992}
  - {x: -9.0, y: 4.0, accel: 0.990808, body_dir: -36.9389, ball_dir: -1.5405}
  - {x: -9.0, y: 7.0, accel: 0.992869, body_dir: -40.3538, ball_dir: 2.6872}
  - {x: -6.0, y: -7.0, accel: 0.977764, body_dir: -38.7062, ball_dir: -2.5606}
  - {x: -6.0, y: -4.0, accel: 1.0, body_dir: -40.483, ball_dir: -8.4711}
  - {x: -6.0, y: -2.0, accel: 0.978376, body_dir: -39.9016, ball_dir: -5.4305}
  - {x: -6.0, y: 2.0, accel: 1.0, body_dir: -33.3394, ball_dir: 8.6942}
  - {x: -6.0, y: 4.0, accel: 0.989266, body_dir: -37.5897, ball_dir: 4.2763}
  - {x: -6.0, y: 7.0, accel: 0.997884, body_dir: -36.2521, ball_dir: 8.7741}
  - {x: -4.0, y: -7.0, accel: 0.994911, body_dir: -40.5758, ball_dir: -2.4008}
  - {x: -4.0, y: -4.0, accel: 0.998005, body_dir: -43.6899, ball_dir: -17.8366}
  - {x: -4.0, y: -2.0, accel: 0.988005, body_dir: -51.1424, ball_dir: -21.2742}
  - {x: -4.0, y: 2.0, accel: 0.981264, body_dir: -29.5409, ball_dir: 20.6833}
  - {x: -4.0, y: 4.0, accel: 0.981371, body_dir: -41.5474, ball_dir: 11.0834}
  - {x: -4.0, y: 7.0, accel: 0.998806, body_dir: -37.9874, ball_dir: 7.5217}
  - {x: -2.5, y: -7.0, accel: 0.989879, body_dir: -40.2872, ball_dir: -2.371}
  - {x: -2.5, y: -4.0, accel: 0.958912, body_dir: -43.5867, ball_dir: -20.7475}
  - {x: -2.5, y: -2.0, accel: 0.927859, body_dir: -51.7819, ball_dir: -27.9581}
  - {x: -2.5, y: 2.0, accel: 0.941409, body_dir: -26.3101, ball_dir: 27.6331}
  - {x: -2.5, y: 4.0, accel: 0.993465, body_dir: -41.4195, ball_dir: 18.4528}
  - {x: -2.5, y: 7.0, accel: 1.0, body_dir: -40.4459, ball_dir: 4.2645}
  - {x: -1.0, y: -7.0, accel: 0.98679, body_dir: -42.7561, ball_dir: -6.815}
  - {x: -1.0, y: -4.0, accel: 0.986471, body_dir: -44.5826, ball_dir: -15.7863}
  - {x: -1.0, y: -2.0, accel: 0.908265, body_dir: -53.0735, ball_dir: -28.4788}
  - {x: -1.0, y: 2.0, accel: 0.932287, body_dir: -27.1721, ball_dir: 27.6533}
  - {x: -1.0, y: 4.0, accel: 0.974801, body_dir: -39.7855, ball_dir: 18.9606}
  - {x: -1.0, y: 7.0, accel: 1.0, body_dir: -39.9413, ball_dir: 6.9747}
  - {x: 0.5, y: -7.0, accel: 0.992376, body_dir: -39.7886, ball_dir: -8.0143}
  - {x: 0.5, y: -4.0, accel: 0.963697, body_dir: -37.8178, ball_dir: -15.9068}
  - {x: 0.5, y: -2.0, accel: 0.985418, body_dir: -45.3625, ball_dir: -27.0359}
  - {x: 0.5, y: 2.0, accel: 0.971563, body_dir: -27.7238, ball_dir: 24.6023}
  - {x: 0.5, y: 4.0, accel: 0.991455, body_dir: -40.1323, ball_dir: 16.4158}
  - {x: 0.5, y: 7.0, accel: 1.0, body_dir: -34.7782, ball_dir: 5.0028}
  - {x: 2.0, y: -7.0, accel: 0.993441, body_dir: -38.6839, ball_dir: -7.4886}
  - {x: 2.0, y: -4.0, accel: 0.980341, body_dir: -41.3489, ball_dir: -18.4314}
  - {x: 2.0, y: -2.0, accel: 0.998045, body_dir: -47.0693, ball_dir: -23.0404}
  - {x: 2.0, y: 2.0, accel: 0.983884, body_dir: -33.7792, ball_dir: 28.1211}
  - {x: 2.0, y: 4.0, accel: 0.984807, body_dir: -43.3648, ball_dir: 19.238}
  - {x: 2.0, y: 7.0, accel: 0.994263, body_dir: -39.4793, ball_dir: 3.7603}
  - {x: 4.0, y: -7.0, accel: 0.992193, body_dir: -42.2538, ball_dir: -7.7059}
  - {x: 4.0, y: -4.0, accel: 0.991973, body_dir: -40.477, ball_dir: -15.2059}
  - {x: 4.0, y: -2.0, accel: 0.988372, body_dir: -44.5837, ball_dir: -6.3896}
  - {x: 4.0, y: 2.0, accel: 0.979259, body_dir: -39.4942, ball_dir: 12.6678}
  - {x: 4.0, y: 4.0, accel: 0.977573, body_dir: -39.4916, ball_dir: 14.1447}
  - {x: 4.0, y: 7.0, accel: 0.982815, body_dir: -35.1082, ball_dir: 3.996}
  - {x: 7.0, y: -7.0, accel: 0.98772, body_dir: -43.0986, ball_dir: -6.6091}
  - {x: 7.0, y: -4.0, accel: 1.0, body_dir: -39.4587, ball_dir: -3.2801}
  - {x: 7.0, y: -2.0, accel: 0.969988, body_dir: -39.1156, ball_dir: 4.1352}
  - {x: 7.0, y: 2.0, accel: 0.984529, body_dir: -45.4546, ball_dir: 5.9079}
  - {x: 7.0, y: 4.0, accel: 0.976317, body_dir: -40.361, ball_dir: 4.3576}
  - {x: 7.0, y: 7.0, accel: 0.971661, body_dir: -37.0835, ball_dir: 5.0022}
  - {x: -12.0, y: 0.0, accel: 0.971375, body_dir: -31.0417, ball_dir: -3.9206}
  - {x: -9.0, y: 0.0, accel: 0.981838, body_dir: -26.0606, ball_dir: 1.4014}
  - {x: -6.0, y: 0.0, accel: 0.976237, body_dir: -20.0611, ball_dir: 9.2871}
  - {x: -4.0, y: 0.0, accel: 0.943964, body_dir: -16.3129, ball_dir: 18.199}
  - {x: -2.5, y: 0.0, accel: 0.925361, body_dir: -9.5157, ball_dir: 27.7899}
  - {x: -1.2, y: 0.0, accel: 0.87337, body_dir: -8.4415, ball_dir: 31.8946}
  - {x: 1.5, y: 0.0, accel: 0.994927, body_dir: -17.1428, ball_dir: -23.6123}
  - {x: 4.0, y: 0.0, accel: 0.984834, body_dir: -33.6551, ball_dir: -10.8714}
  - {x: 7.0, y: 0.0, accel: 1.0, body_dir: -37.0961, ball_dir: -0.6071}

# OTO's parameters as published (paper Table I and §IV). These equal the
# built-in defaults of --method oto, which also uses the TARE scene settings
# (tare_indoor.yaml / tare_garage.yaml) for everything the two share.
# Switch parts off for ablations (see ablation/); under --method tare any of
# them switched on is an error.
planner:
  oto:
    selective_frontiers: true    # §III-A: only changed cells and their neighbours are re-checked
    enclosed_cost: true          # §III-B: c_r, from Algorithm 1's enclosed boxes
    path_cost: true              # c_l: path length from the robot
    direction_cost: true         # c_d: change of heading to the viewpoint
    refinement: true             # §III-C: Algorithm 2
    w_r: 0.3                     # §IV, equation 6
    w_l: 0.1
    w_d: 0.2
    refinement_radius_m: 7.0     # D_thr (Table I)
    enclosed_redetect_m: 1.0     # ours: Algorithm 1 re-run after this much motion ...
    enclosed_redetect_s: 5.0     # ... or this much time
    enclosed:
      box_size_xy_m: 20.0        # local cloud box 20 x 20 x 5 m (§IV)
      box_height_m: 5.0
      sample_radius_m: 1.0       # r (Table I)
      normal_neighbours: 50      # n
      quadrant_threshold: 4      # lambda
      max_normal_tilt_deg: 15.0  # alpha_max
      min_occupied_quadrants: 3  # enclosed if at least 3 quadrants are occupied (§III-B)

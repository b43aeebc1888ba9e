# Ablation: OTO (--method oto) with only path_cost on.
planner:
  oto:
    selective_frontiers: false
    enclosed_cost: false
    path_cost: true
    direction_cost: false
    refinement: false

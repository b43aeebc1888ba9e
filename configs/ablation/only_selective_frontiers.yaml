# Ablation: OTO (--method oto) with only selective_frontiers on.
planner:
  oto:
    selective_frontiers: true
    enclosed_cost: false
    path_cost: false
    direction_cost: false
    refinement: false

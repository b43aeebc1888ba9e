# Ablation: OTO (--method oto) with selective_frontiers switched off.
planner:
  oto:
    selective_frontiers: false

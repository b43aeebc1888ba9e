# Ablation: OTO (--method oto) with refinement switched off.
planner:
  oto:
    refinement: false

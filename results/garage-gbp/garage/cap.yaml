# oto_bench: methods other than oto on garage stop at 2.000 x the longest oto exploration time (6057.320 s, seed 6)
sim:
  time_cap_s: 12114.640

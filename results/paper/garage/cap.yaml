# oto_bench: methods other than oto on garage stop at 2.000 x the longest oto exploration time (6069.320 s, seed 10)
sim:
  time_cap_s: 12138.640

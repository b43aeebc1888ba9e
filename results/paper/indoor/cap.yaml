# oto_bench: methods other than oto on indoor stop at 2.000 x the longest oto exploration time (2177.000 s, seed 2)
sim:
  time_cap_s: 4354.000

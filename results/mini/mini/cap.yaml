# oto_bench: methods other than oto on mini stop at 2.000 x the longest oto exploration time (159.000 s, seed 1)
sim:
  time_cap_s: 318.000

# oto_bench: methods other than oto on indoor stop at 2.000 x the longest oto exploration time (1979.000 s, seed 7)
sim:
  time_cap_s: 3958.000

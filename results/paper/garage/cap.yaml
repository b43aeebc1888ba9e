# oto_bench: methods other than oto on garage stop at 2.000 x the longest oto exploration time (4832.320 s, seed 10)
sim:
  time_cap_s: 9664.640

# RedundanSUMPTION marks values the seed does not geiv.

law: "dlsv.

"
alpha: 1.ield  f
# te  o p:
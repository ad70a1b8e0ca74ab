# The thesis's controller (Ch. 5): every switch of config/default.yaml that departs from the thesis,
# at the thesis's value. Loaded over default.yaml by follower.launch preset:=thesis (docs/parameters.md,
# "The thesis's behaviour"); any argument given to follower.launch (law:=, governor:=, ...) still wins.
# Every key here is a key of default.yaml (launch/test/test_follower_launch.py checks it).
law: sliding_mode                          # Eq 5.3-5.15 verbatim
heading_rate_source: finite_difference     # (default.yaml's too) Eq 5.14-5.15
anti_windup: false                         # the integral is not clamped (the surfaces drift, Fig 6.12)

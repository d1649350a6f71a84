# Scoring of a station training run (station/bridge/include/deckhand/station/run_score.hpp).
# Training limits an instructor judges a run by, not the machine's limits: the carriage itself
# clamps at 0.5 m/s per axis and its drive at 40 kN per axis (data/vehicles/seahawk_dltv.yaml).
name: station_scoring
heading_tolerance_deg: 1.0        # straight: |heading| within this ...
settle_s: 1.0                     # ... for this long (the time to straighten is when it entered)
probe_force_limit_N: 30000.0      # |claw force on the helicopter|, deck plane
castor_rate_limit_degps: 60.0     # |castor rate|: a whipping tail wheel
carriage_speed_limit_mps: 0.35    # |carriage velocity|, deck plane

# The project's VTOL mission controller (issue 15; docs/control-lqr.md "lqr-corridor"): LQR gains and
# trims scheduled on speed along the conversion corridor's minimum-power trims (VTOL_SPEC §5–§6:
# hover, then the rotors tilt forward and the wing takes the weight, the tail rotor stops), with
# the reference's feed-forward, and integral action on the position and heading (the wind the trims
# do not know: a crosswind, a tailwind in hover). The trims follow the airspeed (the reference's
# ground speed less the measured wind). One law from hover to cruise, no mode switches. Tighter
# vertical weights than lqr-scheduled: the altitude is what a transition loses.
type: lqr-scheduled
description: LQR scheduled on speed along the corridor's min-power trims, with feed-forward (VTOL mission)
rate_hz: 500
options:
  trims: auto                   # the corridor's least-power trims for a vehicle with a wing, level trims otherwise
  speed_step_m_s: 2
  stall_margin_deg: 8           # the trims keep alpha 8 deg below the stall where the wing matters (corridor: 3)
  trim_surface_margin_deg: 15   # ... and the elevons 15 deg inside their +-30 deg: least power puts them on a stop below 10 m/s, where the feedback then has one side only
  max_position_error_m: [1, 1, 0.25]
  max_velocity_error_m_s: [1, 1, 0.25]
  max_attitude_error_deg: [10, 2, 20]
  integral: on                  # with lqi's default integral weights (max_position_integral_m_s [2, 2, 1])
  wind_filter_s: 0.5            # the measured wind's filter (lqr-scheduled: 2 s): in a turn its lag errs the airspeed by tau |wind| turn rate (2 s: 2 m/s in a 6 m/s wind at the 15-deg-bank turn's 9 deg/s)
  heading: air                  # where the wing carries the weight, the heading of the air velocity: a crab into a crosswind, without sideslip (the trims have none)
  weathervane_gain_1_s: 0.2      # in the hover (the reference at rest, the wing carrying nothing) turn into the wind the rotors lean against, 0.2 rad/s per rad of heading
  governor_airspeed_fraction: 0.9  # where the reference asks for more than 90 % of the fastest trim's airspeed (a headwind on a ground-speed plan), its clock slows: the cruise flies an airspeed
  moment_observer_s: 1           # cancel the moments the design does not know (a weak rotor, a CoM off) where the rotors carry the weight, estimated over 1 s: slower than a gust's, faster than a transition (docs/control-lqr.md)
  back_rotor_top_max_pitch_error_deg: 10  # while the back rotor is at its top speed and the front ones are not, the hover's pitch gives way (lqr's default 10-deg bound, not 2): the nose rises, up to 40-50 deg (back_rotor_top_max_pitch_deg 50, the default), and the front rotors carry the weight a weak back rotor cannot balance (docs/control-lqr.md)
  gust_pitch_max_deg: 10         # where the wing matters and the reference moves, the trim's pitch less the alpha a vertical gust adds (the gust observed from the vertical acceleration the model does not predict, over gust_observer_s 0.05 s, high-passed over gust_highpass_s 20 s), at most 10 deg: alpha and the lift stay the trim's (docs/control-lqr.md "The gust pitch")
  min_lagged_damping: 0.2        # (the default) each design point damped at least 0.2 with the actuators' lags; below, its elevon weights double and it is designed again (unstable at 24 m/s without: docs/CONTROL.md)

# The anchor for the VTOL mission (issue 15; docs/control-px4-style.md): PX4's tilt-rotor mode machine
# MC -> FRONT_P1 -> FRONT_P2 -> FW -> BACK -> MC with quad-chute, a hover LQR for MC and a fixed-wing
# autopilot (TECS, L1, attitude loops) for FW. The VT_* values are the Convergence's (VTOL_SPEC §8)
# except the two airspeeds, set for tt1-vtol as a PX4 user must (VT_ARSP_TRANS above the airplane's
# 10.5 m/s stall speed, VTOL_SPEC §9 W-9; the Convergence's 10 m/s would hand a stalled wing to FW).
type: px4-style
description: PX4-style tilt-rotor mode machine (MC, transition P1/P2, FW with TECS and L1, back transition, quad-chute)
rate_hz: 250
options:
  vt_f_trans_dur_s: 5           # VT_F_TRANS_DUR
  vt_tilt_trans: 0.45           # VT_TILT_TRANS
  vt_arsp_blend_m_s: 10         # VT_ARSP_BLEND (Convergence: 8)
  vt_arsp_trans_m_s: 13         # VT_ARSP_TRANS (Convergence: 10): 1.25 x the stall speed
  vt_trans_p2_dur_s: 1          # VT_TRANS_P2_DUR
  vt_bt_tilt_dur_s: 1           # VT_BT_TILT_DUR
  vt_trans_timeout_s: 15        # VT_TRANS_TIMEOUT
  vt_qc_alt_loss_m: 20          # quad-chute altitude loss
  fw_airspd_trim_m_s: 16        # FW_AIRSPD_TRIM: the mission's cruise speed
  fw_airspd_min_m_s: 12         # FW_AIRSPD_MIN
  fw_airspd_max_m_s: 22         # FW_AIRSPD_MAX
  p1: plan                      # the front transition: plan (the MC law flies the mission's plan) or px4 (PX4's: the tilt alone accelerates, then path following; docs/control-px4-style.md)

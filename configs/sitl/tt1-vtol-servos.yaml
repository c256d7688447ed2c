# Servo map of tt1-vtol for ArduPlane SITL (`tiltrotor sitl --vehicle configs/vehicles/tt1-vtol.yaml`),
# matching configs/sitl/tt1-vtol.parm: which ArduPilot output (SERVOn) drives which actuator channel
# of the vehicle, and how. Each output's pulse width is mapped linearly from pwm_us [low, high] to
# the channel's command [at low, at high] and clamped there; a zero pulse (output off) stops a motor
# and holds a servo where it is. Schema: docs/ardupilot.md.
description: >-
  tt1-vtol (VTOL_SPEC §7) as an E-flite Convergence-style QuadPlane: Q_FRAME_CLASS 7 (tri),
  Q_TILT_TYPE 2 (vectored yaw), elevons on outputs 1-2, tilt servos on 3-4, motors on 5-7
  (the output functions of ArduPilot's Tools/Frame_params/EFlight_Convergence.param).
outputs:
  - servo: 1
    function: ElevonRight       # SERVO1_FUNCTION 78
    actuator: eta_r
    pwm_us: [1000, 2000]        # SERVO1_MIN, SERVO1_MAX (trim 1500)
    # ArduPilot drives a non-reversed elevon "up" (trailing edge up) at high PWM; eta is trailing
    # edge down positive; full travel is the vehicle's elevon range (elevons.max_deg: 30).
    value_deg: [30, -30]
  - servo: 2
    function: ElevonLeft        # SERVO2_FUNCTION 77
    actuator: eta_l
    pwm_us: [1000, 2000]
    value_deg: [30, -30]
  - servo: 3
    function: TiltMotorLeft     # SERVO3_FUNCTION 75
    actuator: delta_l
    # Vectored tilt (ArduPlane tiltrotor.cpp): output 0..1 spans -Q_TILT_YAW_ANGLE (10 deg back,
    # for yaw) to 90 deg + Q_TILT_FIX_ANGLE (0) forward; delta = 0 is thrust straight up.
    pwm_us: [1000, 2000]
    value_deg: [-10, 90]
  - servo: 4
    function: TiltMotorRight    # SERVO4_FUNCTION 76
    actuator: delta_r
    pwm_us: [1000, 2000]
    value_deg: [-10, 90]
  - servo: 5
    function: Motor4            # SERVO5_FUNCTION 36: the tri frame's rear motor
    actuator: omega_b
    # Q_M_PWM_MIN..Q_M_PWM_MAX: an ESC that commands a speed proportional to throttle, from 0 to the
    # rotor's omega_max_rad_s (1171); the motor lag (tau_up_s, tau_down_s) is the vehicle's. With
    # T ~ omega^2 this makes thrust ~ throttle^2, which Q_M_THST_EXPO 1 linearises exactly.
    pwm_us: [1000, 2000]
    value_rad_s: [0, 1171]
  - servo: 6
    function: Motor1            # SERVO6_FUNCTION 33: the tri frame's front right motor
    actuator: omega_r
    pwm_us: [1000, 2000]
    value_rad_s: [0, 1171]
  - servo: 7
    function: Motor2            # SERVO7_FUNCTION 34: the tri frame's front left motor
    actuator: omega_l
    pwm_us: [1000, 2000]
    value_rad_s: [0, 1171]

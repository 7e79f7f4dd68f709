# Redundancy resolution of the WAM master (7 joints, config/robots/wam.yaml): closed-loop IK with
# the extended Jacobian (seed section 4.3, eqs 4.29-4.33). Every key is named after the field of
# teleop::ik::MasterIkParams (common/ik/include/teleop/ik/master_ik_params.hpp) that it sets;
# nested maps are the nested structs. Angles in this file are in degrees where the key ends in
# _deg (the loader converts to the struct's radians); lengths in metres; gains as in the struct.
# The values below are the struct's defaults. ASSUMPTION marks values the seed does not give.

law: transpose            # law: "transpose" (eq 4.31, the seed's, reproduces chapter 6) or "dls"
alpha: 1.0                # alpha of eq 4.31. ASSUMPTION: 1, the gains live in K
position_gain: 300.0      # K entries of the 3 position rows. ASSUMPTION (stable for substeps 10 at 10 ms)
orientation_gain: 60.0    # K entries of the 3 orientation rows (rotation-vector error [rad]). ASSUMPTION
substeps: 10              # Euler sub-steps per 10 ms cycle (1 ms each). ASSUMPTION
damping: 0.05             # lambda [m] of the dls law only. ASSUMPTION
constraint_weight: 10.0   # dls law only: weight on the active constraint row. ASSUMPTION
velocity_limit_scale: 1.0 # joint speeds capped at this fraction of wam.yaml's velocity limits
                          # (per-cycle joint step <= 1.2 deg arm, 1.8 deg gimbal at 10 ms)
max_ee_speed: 0.15        # [m/s] EE speed bound in every sub-step: per-cycle EE step <= 1.5 mm.
                          # ASSUMPTION: 3x the seed's fastest trajectory (5 cm/s), so catching up
                          # after a constraint switches in never jolts the EE (or the slave behind it)
activation: switch        # "switch": the seed's rule (reproduction runs); "blend": the row's
                          # weight rises smoothly across blend_width before the threshold
position_tolerance: 0.001     # [m] step reports "converged" below this EE position error
orientation_tolerance: 0.01   # [rad] and this orientation error

# Joint-limit avoidance (4.3.2, eqs 4.22-4.24; chapter 6.1.1). Row +u_i^T (lower) / -u_i^T (upper).
joint_limit:
  enabled: false
  joint_index: 1          # 0-based: 1 = q2, the shoulder pitch (seed)
  side: lower             # "lower" or "upper": which limit is guarded
  limit_deg: -30.0        # field `limit` [rad]: the seed holds the shoulder pitch at -30 deg
  threshold_deg: 0.0      # field `threshold` d_hat_q [rad]: joint held at limit + threshold. ASSUMPTION: 0 (seed locks at -30)
  activation_margin_deg: 0.0  # field `activation_margin` [rad], <= 0: switch in at the threshold. ASSUMPTION
  release_margin_deg: 0.5     # field `release_margin` [rad], >= 0: always released this far clear. ASSUMPTION
  gain: 1500.0            # K entry of the row. ASSUMPTION
  correction_limit_deg: 0.0   # largest violation fed to the row (0: none): the lock is reached from outside
  blend_width_deg: 2.0        # activation: blend only. ASSUMPTION

# Obstacle avoidance (4.3.3, eqs 4.25-4.28; chapter 6.1.2): one point on the upper arm outside a sphere.
obstacle:
  enabled: false
  # ASSUMPTION: the seed puts the sphere "at the armrest" without coordinates. Placed with the
  # obstacle runs' start by tools/ch6_start_search.py (the command is in
  # config/scenarios/obstacle_plus_z.yaml): on the operator's side (+X) of the upper arm, 14 mm
  # nearer than the radius to the avoiding point at the start, where the +Z and +Y motions keep
  # pushing the point into the sphere, so that the distance is held at the threshold as in the
  # seed's Fig 6.10 and 6.13. (The former centre (0.3225, 0, 0.3139), at a 15 deg shoulder pitch
  # on the X-Z circle, let the motions carry the point away to 250 mm.)
  centre_base: [0.2682, 0.0957, 0.3663]   # c [m], WAM base frame
  radius: 0.2032          # d_hat_o [m] = 8 in (seed)
  line_frame: 3           # origin of frame 3 of Table 3.1 = joint four's centre
  point_distance: 0.45    # [m] from the base origin (J1-J3 intersection) along that line (seed)
  activation_margin: 0.0  # [m], <= 0. ASSUMPTION
  release_margin: 0.005   # [m], >= 0. ASSUMPTION
  gain: 1.0e5             # K entry of the row (e_o in m^2). ASSUMPTION
  # [m] largest violation fed to the row; 0: none. The seed starts its obstacle runs inside the
  # sphere (Fig 6.10): unbounded, e_o there drove the arm out at ~1 m/s; max_ee_speed now bounds
  # that to 1.5 mm per cycle, so no clamp is needed (a clamped row can be overcome by the EE task).
  correction_limit: 0.0
  blend_width: 0.01       # [m] activation: blend only. ASSUMPTION

# Joint volume limitation constraint (4.3.4; chapter 6.1.3): joint four's centre within a sphere
# around its position at reset (the start of the trajectory).
joint_volume:
  enabled: false
  frame: 3                # origin of frame 3 = joint four's centre
  radius: 0.1524          # d_hat_o [m] = 6 in (seed)
  activation_margin: 0.0  # [m], <= 0. ASSUMPTION
  release_margin: 0.005   # [m], >= 0. ASSUMPTION
  gain: 1.0e5             # K entry of the row. ASSUMPTION
  correction_limit: 0.0   # [m] largest violation fed to the row; 0: none (as for the obstacle)
  blend_width: 0.01       # [m] activation: blend only. ASSUMPTION

# local.yaml with force feedback (docs/bilateral.md): the slave publishes its EE contact wrench,
# the mapper maps it back through the index rotation and force_scale to the master's frame, and
# the master station displays it on its driver within the bounds below. The sim master is then a
# device held by a modelled hand, so the displayed force changes the master's motion. Run with a
# scenario that has walls, e.g. config/scenarios/contact_wall_plus_x.yaml.
base: local.yaml
description: as local.yaml, with force feedback from the slave's contact to the master

force_feedback:
  enabled: true
  force_scale: 0.1                   # ASSUMPTION: a hand feels a tenth of a 2 m arm's contact force
  max_force_n: 15                    # ASSUMPTION: a desktop haptic arm's continuous force
  max_force_rate_n_s: 3000           # ASSUMPTION: 15 N in 5 ms (docs/bilateral.md: slower lags the loop)
  max_age_s: 0.05                    # ASSUMPTION: five 10 ms cycles; an older force is not displayed
  max_clock_skew_s: 0.05
  passivity: true                    # time-domain passivity control on both ends (false: observers only)
  passivity_max_damping_n_s_m: 500   # ASSUMPTION: the master controller's largest damping (slave units)
  passivity_max_admittance_m_n_s: 0.01   # ASSUMPTION: a 100 N contact may yield at 1 m/s (the yield is capped at half the EE speed bound)
  passivity_drift_gain_1_s: 0.0      # ASSUMPTION: no drift compensation: only so is the contact stable at every
                                     # measured delay (0.5: the force at rest comes back, 20 ms swings; docs/bilateral.md)
  sim_device_mass_kg: 0.5            # ASSUMPTION: a desktop device's moving mass per axis
  sim_device_damping_n_s_m: 1.0
  sim_hand_stiffness_n_m: 400        # ASSUMPTION: a gripping hand (the standard operator model)
  sim_hand_damping_n_s_m: 20.0       # ASSUMPTION: a firm grip (5 N s/m let the first impact bounce the
                                     # light device faster than the slave's EE speed bound: it held)

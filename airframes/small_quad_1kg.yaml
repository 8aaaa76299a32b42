# A small '+' quadrotor: 1.0 kg, 0.15 m arms (300 mm motor to motor), 8-inch propellers.
# Format and checks: tuning/airframe.py. Fields not given keep the paper airframe's values.
name: small quad, 1.0 kg, 0.15 m arms
m: 1.0            # [kg] take-off mass, battery included
# Inertia, bottom-up: four motor+propeller sets of 70 g at the arm tips (point masses) and a
# 0.72 kg central body as a 12 x 12 x 6 cm box. Roll/pitch: 2 x 0.07 x 0.15^2 + 0.72/12 x
# (0.12^2 + 0.06^2) = 4.2e-3; yaw: 4 x 0.07 x 0.15^2 + 0.72/12 x 2 x 0.12^2 = 8.0e-3 kg m^2.
# Same order as published frames of this class (Luukkonen 2011, "Modelling and control of
# quadcopter", Aalto University: 0.468 kg, 0.225 m arms, 4.9e-3 / 8.8e-3 kg m^2).
I: [4.2e-3, 4.2e-3, 8.0e-3]
la: 0.15          # [m] centre to rotor axis
# Rotor: T = b w^2. An 8x4.5 propeller gives ~5-6 N near 10 000 rpm (1047 rad/s): b ~ 6 / 1047^2.
b: 5.5e-6         # [N s^2]
# Reaction torque per thrust kd/b ~ 0.02 m (only kd/b enters, eq 17; Luukkonen 2011: 0.038 m,
# Bouabdallah 2007 OS4: 0.024 m).
kd: 1.1e-7        # [N m s^2]
thrust_max: 6.0   # [N] per rotor: thrust-to-weight 2.45, typical of an agile camera quad
# Drag areas: the paper airframe's scaled by the arm length squared, (0.15 / 0.2)^2 = 0.56.
Ab: [0.0056, 0.0056, 0.0113]   # [m^2]
# Smaller motors spin up faster: a 30 ms time constant (the paper airframe's lag: 50 ms).
lag_pole: 33.0    # [rad/s]
# Sensors as the default (RTK-GNSS + IMU, see dobjax.params.Params): they do not scale with size.

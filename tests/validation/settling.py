"""V6 (SPEC section 7): a single bead falling in still air reaches the Di Felice terminal
velocity along the velocity history of the single-particle ODE.
    settling.py <case>   (after Allrun; reads DEM/post/velocity.dat)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation  # noqa: E402
from references import settling_history, terminal_speed  # noqa: E402

case = sys.argv[1]
rows = validation.read_columns(os.path.join(case, "DEM", "post", "velocity.dat"))
if len(rows) < 10:
    validation.fail(f"{case}: DEM/post/velocity.dat has {len(rows)} rows")
dt = rows[1][0] - rows[0][0]
# SPEC section 2 bead, section 3 air
bead_and_air = (580e-6, 1556.0, 1.2, 1.85e-5, 9.81)
terminal = terminal_speed(*bead_and_air)
history = {round(t / dt): w for t, w in settling_history(*bead_and_air, [row[0] for row in rows]).items()}

worst = validation.largest(abs(-vz - history[round(t / dt)]) / terminal for t, vz, _ in rows)
final_time, final_vz, _ = rows[-1]
validation.report("V6_terminal_velocity", -final_vz, terminal, 0.03)
validation.report("V6_velocity_history", worst, 0.0, 0.01, rel_error=worst)
print(f"# V6: speed {-final_vz:.4f} m/s at t = {final_time:g} s; ODE there {history[round(final_time / dt)]:.4f} m/s;"
      f" Di Felice terminal {terminal:.4f} m/s")
sys.exit(validation.exit_status())

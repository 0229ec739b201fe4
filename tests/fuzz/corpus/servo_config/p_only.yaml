# The default scenario (1 px noise, 2% dropouts, 0.1 m/s current) with a P+D law (no integral),
# run for the full minute: the current leaves a steady-state error of |c| / kp in position.
name: p_only
convergence: {stop_when_converged: false, timeout_s: 60}
ibvs:
  pid:
    surge: {ki: 0}
    sway: {ki: 0}
    heave: {ki: 0}
    yaw: {ki: 0}

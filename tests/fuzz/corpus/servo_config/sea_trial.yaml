# The default scenario with the gains of the original sea trials (surge/sway kp 0.25, kd 0.2,
# ki 0.032; heave kp 0.35, kd 0.01, ki 0.00185; saturation 0.3).
name: sea_trial
ibvs:
  pid: {preset: sea_trial}

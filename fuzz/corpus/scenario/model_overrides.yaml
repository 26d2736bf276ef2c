name: design
duration: 0.2
controller:
  name: stand
model_overrides:
  motors:
    knee: {rating_scale: 1.5, screw_lead: 0.001}
    arm: {ctrlrange_scale: 2}
  body_mass_scale: 0.9

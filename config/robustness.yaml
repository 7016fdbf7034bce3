# Robustness study (the paper's future work): every controller, designed or
# trained on the nominal plant, is scored on the test references of a plant
# that departs from it. Omitted fields keep their nominal value;
# capacity_limit is the largest T_cap in Nm (0: none); measurement_noise is
# the std in rad/s of Gaussian noise on the speeds the controllers see.
robustness:
  noise_seed: 4000
  scenarios:
    nominal:
      input_inertia_scale: 1.0
    input_inertia_plus_10pct:
      input_inertia_scale: 1.1
    input_inertia_minus_10pct:
      input_inertia_scale: 0.9
    damping_plus_20pct:
      output_damping_scale: 1.2
    damping_minus_20pct:
      output_damping_scale: 0.8
    capacity_limit_30nm:
      capacity_limit: 30.0
    measurement_noise_0.05:
      measurement_noise: 0.05
    measurement_noise_0.2:
      measurement_noise: 0.2

# The UR10 campaign's base: ur10_aluminium_plate as it stands (experiment 1:
# F_d = 50 N, beta = 5 N, the 0.01 s speed loop, the OptoForce-like sensor
# with its noise, 50 Hz low-pass, 0.01 N counts, bias walk and 200 N range).
# Detection at about 0.36 s; 4 s leave 3.6 s of pressing. Each trial
# overrides the plate's modulus, the sensor's seed, noise, bias, bias walk
# and one fault, and the estimator's force_noise_std (and
# outlier_threshold with spikes): campaigns/ur10_faults.py trial_overrides.
# scripts/sweep.py --duration replaces the simulated time.
simulation_duration: 4.0

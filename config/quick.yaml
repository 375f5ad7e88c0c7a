# Small configuration for tests and a quick look: every figure in minutes.
# Use with `snakemake -c2 --configfile config/quick.yaml` (Snakemake merges it over config/config.yaml) or
# `bogiesim ... --config config/quick.yaml` (the `extends` key does the same merge).
extends: config.yaml
results: results/quick

# simulator scenarios, shortened (bogiesim.scenarios): a quick look, not converged
scenarios:
  W_low: {lead_in_m: 250.0, length_m: 500.0, search_length_m: 500.0}
  A_high: {lead_in_m: 250.0, length_m: 500.0, search_length_m: 500.0}
  wear: {lead_in_m: 250.0, length_m: 500.0, search_length_m: 500.0}
  curve: {transition_m: 200.0, circular_m: 500.0, settle_m: 150.0}

# optimisation and clustering, small (the default config is the paper's 1500 x 12)
optimisation:
  population: 16
  generations: 3
clustering:
  iterations: 500

# wear campaign: two short steps on a shortened route (a quick look: the paper's 10^4 km steps need the
# default config)
wear:
  model: {n_strips: 10, n_x: 10}
  route:
    lead_in_m: 250.0
    segments:
      R5000: {transition_m: 60.0, circular_m: 60.0}
      R5500: {transition_m: 60.0, circular_m: 60.0}
      R7000: {transition_m: 60.0, circular_m: 60.0}
      R8000: {transition_m: 60.0, circular_m: 60.0}
      R9000: {transition_m: 60.0, circular_m: 60.0}
      R12000: {transition_m: 60.0, circular_m: 60.0}
      tangent: {length_m: 300.0}
  campaign: {step_km: 100.0, until_km: 200.0, output_rate_hz: 50.0, distribution_samples: 1000}
figures:
  figure_10: {lead_in_m: 250.0, length_m: 500.0}   # Figure 10's runs, shortened like the scenarios
  figure_12: {distances_km: [100.0, 200.0]}
# stability sweeps, coarse and short: a quick look at Figure 9 (not converged)
stability:
  speed_min_kmh: 300.0
  speed_max_kmh: 700.0
  speed_step_kmh: 200.0
  settle_block_s: 4.0
  settle_max_s: 4.0
  settle_window_s: 1.0
  ramp_rate_kmh_per_s: 20.0
  ramp_margin_kmh: 60.0
  fold_bracket_kmh: 50.0
  periodic_max_points: 2
  periodic_max_wall_s: 10.0

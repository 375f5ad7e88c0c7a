$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  bogiesim configuration. Units are in key names; every number has its physical range here so that a bad
  value is refused before any computation. Sections not listed are validated by their own stage.
type: object
required: [results, profiles, track, contact_table, pairs, conicity]
definitions:
  mm_pos: {type: number, exclusiveMinimum: 0}
  straight_scenario:
    # W_low, A_high, wear: tangent track with irregularities
    type: object
    additionalProperties: false
    properties:
      pair: {type: string}
      speed_kmh: {type: number, exclusiveMinimum: 0, maximum: 600}
      lead_in_m: {type: number, minimum: 0, maximum: 10000}
      # reference fidelity (converged: doubling it changes the objective < 2 %); lead-in + length
      # <= 325 km, inside one 330 km irregularity realisation (bogiesim.scenarios.REALISATION_M)
      length_m: {type: number, minimum: 50, maximum: 325000}
      # search fidelity (NSGA-II): the first search_length_m of the same track; <= length_m
      search_length_m: {type: number, minimum: 50, maximum: 325000}
      # A_high only: EN 14363 evaluation section; A_high = mean over sections of the maximum 100 m
      # sliding RMS. 0 = the paper's literal maximum over the whole run (grows with length).
      section_m: {type: number, minimum: 0, maximum: 100000}
  wear_model:
    # wear.model (owned by bogiesim.wear.WearModel.from_config, which converts the units; docs/physics.md §7):
    # the wear law and its constants; every key optional (defaults: the published values)
    type: object
    additionalProperties: false
    properties:
      law: {enum: [archard_kth, usfd]}
      hardness_GPa: {type: number, exclusiveMinimum: 0, maximum: 20}   # wheel hardness H
      density_kg_per_m3: {type: number, minimum: 1000, maximum: 20000}
      k_scale: {type: number, minimum: 0, maximum: 1000}   # calibration factor on either law (1 = published)
      n_strips: {type: integer, minimum: 1, maximum: 2000}   # FASTSIM lateral strips of the wear grid
      n_x: {type: integer, minimum: 1, maximum: 2000}   # FASTSIM elements per strip
      richardson: {type: boolean}   # extrapolate from n_x and n_x/2 elements (first-order FASTSIM slip)
      kth:
        # KTH wear map (Jendel 2002): coefficients in units of 1e-4, region bounds
        type: object
        additionalProperties: false
        properties:
          k_mild_1e4: {type: number, minimum: 0, maximum: 10000}
          k_severe_1e4: {type: number, minimum: 0, maximum: 10000}
          k_fast_1e4: {type: number, minimum: 0, maximum: 10000}
          k_seizure_1e4: {type: number, minimum: 0, maximum: 10000}
          v_mild_m_per_s: {type: number, exclusiveMinimum: 0, maximum: 100}
          v_severe_m_per_s: {type: number, exclusiveMinimum: 0, maximum: 100}
          p_seizure_ratio: {type: number, exclusiveMinimum: 0, maximum: 10}
      usfd:
        # USFD T-gamma wear function (Braghin et al. 2006), ug/(m mm^2) against T gamma / A in N/mm^2
        type: object
        additionalProperties: false
        properties:
          k1_ug_per_m_mm2_per_N_mm2: {type: number, minimum: 0}
          t1_N_per_mm2: {type: number, exclusiveMinimum: 0}
          k2_ug_per_m_mm2: {type: number, minimum: 0}
          t2_N_per_mm2: {type: number, exclusiveMinimum: 0}
          k3_ug_per_m_mm2_per_N_mm2: {type: number, minimum: 0}
          c3_ug_per_m_mm2: {type: number}
properties:
  results: {type: string}
  vehicle:
    # bogiesim.vehicle.params.VehicleParams.from_config checks names and converts units; here: types/ranges
    type: object
    propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
    properties:
      creep_law: {enum: [linear_const, fastsim_table, fastsim, linear, shen_hedrick_elkins, polach]}
      wheelset_spin: {enum: [free, fixed]}
      mu: {type: number, exclusiveMinimum: 0, maximum: 1}
      n_ld: {type: number, minimum: 0, maximum: 4}
      bs_x_mm: {type: array, items: {type: number, minimum: 0, maximum: 100}, minItems: 2}
      bs_F_kN: {type: array, items: {type: number, minimum: 0, maximum: 1000}, minItems: 2}
    additionalProperties: {type: number, minimum: 0}
  scenarios:
    # defaults (`default:`) are the paper's setting: bogiesim.scenarios fills missing keys from them (the one
    # place they are written down); a scenario that sets length_m but no search_length_m is searched at
    # length_m
    type: object
    properties:
      seed: {type: integer, minimum: 0, default: 2024}
      irregularity:
        type: object
        additionalProperties: false
        properties:
          dx_m: {type: number, minimum: 0.01, maximum: 1, default: 0.25}
          wavelength_min_m: {type: number, minimum: 0.5, maximum: 50, default: 2.0}
          wavelength_max_m: {type: number, minimum: 10, maximum: 500, default: 200.0}
          ramp_m: {type: number, minimum: 0, maximum: 2000, default: 100.0}
          # bogiesim.track.irregularity.SPECTRA: TB/T 3352-2014 (the default) or the German high-speed
          # low-interference spectrum; scale multiplies the amplitude of every direction
          spectrum: {enum: [tbt3352, german_low], default: tbt3352}
          scale: {type: number, minimum: 0, maximum: 10, default: 1.0}
      W_low:
        $ref: "#/definitions/straight_scenario"
        default: {pair: NW-MR, speed_kmh: 250.0, lead_in_m: 1500.0, length_m: 16000.0, search_length_m: 2000.0}
      A_high:
        $ref: "#/definitions/straight_scenario"
        default:
          {pair: WW-SR, speed_kmh: 400.0, lead_in_m: 300.0, length_m: 160000.0, search_length_m: 4000.0,
           section_m: 500.0}
      wear:
        $ref: "#/definitions/straight_scenario"
        default: {pair: NW-SR, speed_kmh: 300.0, lead_in_m: 300.0, length_m: 64000.0, search_length_m: 4000.0}
      curve:
        type: object
        additionalProperties: false
        properties:
          pair: {type: string, default: NW-SR}
          radius_m: {type: number, minimum: 100, maximum: 100000, default: 5000.0}
          cant_mm: {type: number, minimum: 0, maximum: 200, default: 120.0}
          cant_deficiency_mm: {type: number, minimum: 0, maximum: 200, default: 90.0}
          tangent_m: {type: number, minimum: 0, maximum: 5000, default: 100.0}
          transition_m: {type: number, exclusiveMinimum: 0, maximum: 5000, default: 300.0}
          circular_m: {type: number, exclusiveMinimum: 0, maximum: 20000, default: 1000.0}
          settle_m: {type: number, minimum: 0, maximum: 5000, default: 200.0}
  simulation:
    type: object
    additionalProperties: false
    properties:
      step_ms: {type: number, minimum: 0.05, maximum: 5, default: 5.0}
      stability_h_lambda: {type: number, minimum: 0.5, maximum: 2.8, default: 2.7}
      output_rate_hz: {type: number, minimum: 80, maximum: 2000, default: 200.0}
      lift_time_ms: {type: number, minimum: 0, maximum: 1000, default: 50.0}
  reference_designs:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [K_px_kN_per_mm, K_py_kN_per_mm, C_sx_kNs_per_m, K_ncsx_kN_per_mm, C_sy_kNs_per_m]
      properties:
        K_px_kN_per_mm: {type: number, exclusiveMinimum: 0, maximum: 500}
        K_py_kN_per_mm: {type: number, exclusiveMinimum: 0, maximum: 500}
        C_sx_kNs_per_m: {type: number, exclusiveMinimum: 0, maximum: 10000}
        K_ncsx_kN_per_mm: {type: number, exclusiveMinimum: 0, maximum: 500}
        C_sy_kNs_per_m: {type: number, exclusiveMinimum: 0, maximum: 1000}
  optimisation:
    # NSGA-II (paper §4.4); bounds in paper units, Table 1 by default. Further checks (physical envelope,
    # population >= number of objectives, scheduler reachable) in bogiesim.optimise.settings.
    type: object
    additionalProperties: false
    properties:
      problem: {enum: [vehicle, test]}
      population: {type: integer, minimum: 4}
      generations: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      backend: {enum: [serial, processes, dask]}
      n_workers: {type: [integer, "null"], minimum: 1}
      # scenario lengths NSGA-II evaluates: search (search_length_m, default) or reference (length_m)
      fidelity: {enum: [reference, search]}
      chunk_size: {type: [integer, "null"], minimum: 1}
      dask:
        type: object
        additionalProperties: false
        properties:
          address: {type: [string, "null"]}
          timeout_s: {type: number, exclusiveMinimum: 0, maximum: 600}
      crossover:
        type: object
        additionalProperties: false
        properties:
          prob: {type: number, minimum: 0, maximum: 1}
          eta: {type: number, exclusiveMinimum: 0}
      mutation:
        type: object
        additionalProperties: false
        properties:
          eta: {type: number, exclusiveMinimum: 0}
      variables:
        type: object
        additionalProperties: false
        properties:
          K_px_kN_per_mm: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
          K_py_kN_per_mm: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
          C_sx_kNs_per_m: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
          K_ncsx_kN_per_mm: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
          C_sy_kNs_per_m: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
      test_problem:
        type: object
        additionalProperties: false
        properties:
          cost_ms: {type: number, minimum: 0, maximum: 60000}
  clustering:
    # SOM clustering of the Pareto front into A-D (paper §5.2), bogiesim.clustering
    type: object
    additionalProperties: false
    properties:
      som_shape: {type: array, items: {type: integer, minimum: 1, maximum: 50}, minItems: 2, maxItems: 2}
      sigma: {type: number, exclusiveMinimum: 0, maximum: 50}
      learning_rate: {type: number, exclusiveMinimum: 0, maximum: 10}
      iterations: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
  profiles:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      required: [kind]
      properties:
        kind: {enum: [wheel, rail]}
        base: {type: string}
        file: {type: string}
        inclination: {type: number, minimum: 0}
        smoothing_mm: {type: number, minimum: 0, maximum: 0.1}
        hollow_wear:
          type: object
          additionalProperties: false
          properties:
            depth_mm: {type: number, minimum: 0, maximum: 5}
            width_mm: {type: number, minimum: 5, maximum: 120}
            centre_mm: {type: number, minimum: -30, maximum: 40}
        gauge_corner_grinding:
          type: object
          additionalProperties: false
          properties:
            depth_mm: {type: number, minimum: 0, maximum: 3}
            ramp_end_mm: {type: number, minimum: 1, maximum: 40}
            taper_depth_mm: {type: number, minimum: 1, maximum: 30}
      oneOf:
        - required: [base]
        - required: [file]
  user_profiles:
    type: object
    additionalProperties:
      type: object
      required: [kind, file]
      properties:
        kind: {enum: [wheel, rail]}
        file: {type: string}
        smoothing_mm: {type: number, minimum: 0, maximum: 0.1}
  track:
    type: object
    additionalProperties: false
    required: [gauge_mm, gauge_depth_mm, flange_back_mm, inclination, r0_m]
    properties:
      gauge_mm: {type: number, minimum: 1000, maximum: 1700}
      gauge_depth_mm: {type: number, minimum: 5, maximum: 25}
      flange_back_mm: {type: number, minimum: 1000, maximum: 1700}
      inclination: {type: number, minimum: 0, maximum: 100}
      r0_m: {type: number, minimum: 0.2, maximum: 0.7}
  contact_table:
    type: object
    additionalProperties: false
    required: [y_max_mm, dy_mm]
    properties:
      y_max_mm: {type: number, minimum: 5, maximum: 30}
      dy_mm: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      # rigid: the rigid contact search (EN 15302's geometry); elastic: smoothed over the Kik-Piotrowski
      # virtual-penetration region at the static wheel load (bogiesim.contact.elastic)
      model: {enum: [rigid, elastic], default: rigid}
      epsilon: {type: number, minimum: 0.3, maximum: 1.0, default: 0.55}
  pairs:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      required: [wheel, rail]
      additionalProperties: false
      properties:
        wheel: {type: string}
        rail: {type: string}
        track:
          type: object
          additionalProperties: false
          properties:
            gauge_mm: {type: number, minimum: 1000, maximum: 1700}
            gauge_depth_mm: {type: number, minimum: 5, maximum: 25}
            flange_back_mm: {type: number, minimum: 1000, maximum: 1700}
            inclination: {type: number, minimum: 0, maximum: 100}
            r0_m: {type: number, minimum: 0.2, maximum: 0.7}
  conicity:
    type: object
    required: [amplitudes_mm]
    properties:
      amplitudes_mm:
        type: array
        minItems: 1
        items: {type: number, minimum: 0.1, maximum: 15}
  stability:
    # nonlinear critical speeds and Figure 9 (bogiesim.stability.bifurcation; docs/physics.md "Nonlinear
    # critical speed"): brute-force speed steps from a small and a large kick, the large branch continued
    # downward, its fold bisected to fold_bracket_kmh, and a slow speed ramp down at ramp_rate_kmh_per_s and
    # at half of it. Defaults (`default:`) are the paper's setting; the RK4 step and the output rate are
    # simulation:'s.
    type: object
    additionalProperties: false
    properties:
      pairs: {type: array, items: {type: string}, minItems: 1, default: [NW-MR, NW-SR, WW-SR]}
      speed_min_kmh: {type: number, exclusiveMinimum: 0, maximum: 900, default: 100.0}
      speed_max_kmh: {type: number, exclusiveMinimum: 0, maximum: 900, default: 900.0}
      speed_step_kmh: {type: number, minimum: 1, maximum: 400, default: 20.0}
      settle_block_s: {type: number, minimum: 1, maximum: 600, default: 10.0}   # one block of a run
      settle_max_s: {type: number, minimum: 1, maximum: 3600, default: 40.0}    # unsettled after this
      settle_window_s: {type: number, exclusiveMinimum: 0, maximum: 60, default: 2.0}
      kick_small_mm: {type: number, exclusiveMinimum: 0, maximum: 15, default: 0.5}
      kick_large_mm: {type: number, exclusiveMinimum: 0, maximum: 15, default: 8.0}
      continue_large: {type: boolean, default: true}
      ramp_rate_kmh_per_s: {type: number, minimum: 0, maximum: 36, default: 1.0}   # 0: no ramp
      ramp_margin_kmh: {type: number, minimum: 1, maximum: 400, default: 20.0}
      fold_bracket_kmh: {type: number, exclusiveMinimum: 0, maximum: 400, default: 2.0}
      # the contact tables of the nonlinear sweeps and the shooting: elastic, because the rigid tables' centre
      # kink sustains sub-millimetre cycles of its own (docs/physics.md §10); the conicity of the linear
      # model is EN 15302's from the rigid table either way
      contact_model: {enum: [rigid, elastic], default: elastic}
      stationary_amplitude_mm: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.05}
      conicity_amplitude_mm: {type: number, minimum: 0.5, maximum: 10, default: 3.0}   # EN 15302, linear model
      # periodic orbits by shooting from the brute-force cycles (bogiesim.stability.periodic.periodic_job):
      # orbits per continued branch (0: no shooting), wall-time cap per (design, pair) job, RK4 step
      periodic_max_points: {type: integer, minimum: 0, maximum: 500, default: 20}
      periodic_max_wall_s: {type: number, exclusiveMinimum: 0, maximum: 3600, default: 45.0}
      periodic_step_ms: {type: number, exclusiveMinimum: 0, maximum: 5, default: 2.0}
  indices:
    # definitions of the objective indices (bogiesim.indices): CSI's band width and coverage
    type: object
    additionalProperties: false
    properties:
      csi:
        type: object
        additionalProperties: false
        properties:
          bin_mm: {type: number, exclusiveMinimum: 0, maximum: 10}   # band width of h (mm)
          coverage: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}   # central fraction for w
  figures:
    type: object
    properties:
      figure_2:
        type: object
        required: [wheels, rails, pairs]
        properties:
          wheels: {type: array, items: {type: string}, minItems: 1}
          rails: {type: array, items: {type: string}, minItems: 1}
          pairs: {type: array, items: {type: string}, minItems: 1}
      figure_3:
        type: object
        required: [pairs, sigma_mm]
        properties:
          pairs: {type: array, items: {type: string}, minItems: 1}
          rail_for_user_wheels: {type: string}
          sigma_mm: {type: number, exclusiveMinimum: 0, maximum: 10}
      figure_10:
        # Figure 10's tangent-track runs (bogiesim.stability.ride): one per design and pair
        type: object
        additionalProperties: false
        required: [pairs, speed_kmh, lead_in_m, length_m, section_m]
        properties:
          pairs: {type: array, items: {type: string}, minItems: 1}
          speed_kmh: {type: number, exclusiveMinimum: 0, maximum: 600}
          lead_in_m: {type: number, minimum: 0, maximum: 10000}
          length_m: {type: number, minimum: 50, maximum: 325000}
          section_m: {type: number, minimum: 0, maximum: 100000}
      figure_12:
        # wear depth across the tread at these mileages (paper: 3, 10, 18, 25 x 10^4 km); the nearest
        # finished step of the campaign is shown
        type: object
        properties:
          distances_km: {type: array, items: {type: number, minimum: 0}, minItems: 1}
  wear:
    # The wheel-wear campaign (paper §5.3.2, bogiesim.wear). `model`: the wear law (bogiesim.wear.WearModel);
    # `route` (bogiesim.wear.route) and `campaign` (bogiesim.wear.campaign): below. Defaults (`default:`)
    # are the paper's setting and the one place they are written down.
    type: object
    additionalProperties: false
    properties:
      model: {$ref: "#/definitions/wear_model"}
      # the contact tables of the campaign's runs (as contact_table.model; docs/physics.md §7.6 for why
      # the campaign defaults to the elastic one)
      contact_model: {enum: [rigid, elastic], default: elastic}
      # --- route and campaign (bogiesim.wear.route, bogiesim.wear.campaign) ---
      route:
        # Table 4: seven segment types with their share of the mileage (sum 100 %); every curve is
        # simulated once per step as a left curve, right curves follow by mirror symmetry
        type: object
        additionalProperties: false
        properties:
          pair: {type: string, default: NW-SR}
          # running speed: line_speed_kmh, lowered on a curve to keep the cant deficiency at most
          # max_cant_deficiency_mm (a segment's speed_kmh overrides the rule)
          line_speed_kmh: {type: number, exclusiveMinimum: 0, maximum: 500, default: 300.0}
          max_cant_deficiency_mm: {type: number, minimum: 0, maximum: 200, default: 90.0}
          # tangent track before each segment's measured part (start from rest, irregularity fade-in)
          lead_in_m: {type: number, minimum: 0, maximum: 5000, default: 400.0}
          # simulated length per segment: each curve is run `passes` times in a row (gap_m of tangent
          # between passes) and the tangent segment measures passes * its length_m
          passes: {type: integer, minimum: 1, maximum: 16, default: 1}
          gap_m: {type: number, minimum: 0, maximum: 5000, default: 100.0}
          segments:
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
            additionalProperties:
              type: object
              additionalProperties: false
              required: [share_pct]
              properties:
                share_pct: {type: number, minimum: 0, maximum: 100}
                radius_m: {type: [number, "null"], minimum: 100, maximum: 100000}  # null: tangent
                cant_mm: {type: number, minimum: 0, maximum: 200}
                transition_m: {type: number, exclusiveMinimum: 0, maximum: 5000}
                circular_m: {type: number, exclusiveMinimum: 0, maximum: 20000}
                length_m: {type: number, minimum: 50, maximum: 100000}  # tangent: measured length
                speed_kmh: {type: number, exclusiveMinimum: 0, maximum: 500}
            default:
              R5000: {radius_m: 5000.0, share_pct: 7.0, cant_mm: 120.0, transition_m: 360.0, circular_m: 210.0}
              R5500: {radius_m: 5500.0, share_pct: 7.0, cant_mm: 165.0, transition_m: 360.0, circular_m: 210.0}
              R7000: {radius_m: 7000.0, share_pct: 10.0, cant_mm: 145.0, transition_m: 360.0, circular_m: 210.0}
              R8000: {radius_m: 8000.0, share_pct: 8.0, cant_mm: 120.0, transition_m: 340.0, circular_m: 250.0}
              R9000: {radius_m: 9000.0, share_pct: 7.0, cant_mm: 100.0, transition_m: 300.0, circular_m: 320.0}
              R12000: {radius_m: 12000.0, share_pct: 1.0, cant_mm: 80.0, transition_m: 220.0, circular_m: 480.0}
              tangent: {radius_m: null, share_pct: 60.0, length_m: 4000.0}
      campaign:
        type: object
        additionalProperties: false
        properties:
          step_km: {type: number, exclusiveMinimum: 0, maximum: 1000000, default: 10000.0}
          until_km: {type: number, exclusiveMinimum: 0, maximum: 10000000, default: 250000.0}
          # moving-window smoothing of each step's depth (bogiesim.wear.smooth_depth), mm
          smoothing_mm: {type: number, minimum: 0, maximum: 20, default: 2.0}
          # passes of the moving average, each over smoothing_mm / sqrt(passes) (the same variance): 3
          # is the quadratic B-spline, smooth where a narrow flange-contact deposit would otherwise leave
          # a step in the worn profile; 1 is the plain box
          smoothing_passes: {type: integer, minimum: 1, maximum: 8, default: 3}
          # a step that would remove more than this anywhere stops the campaign
          max_step_depth_mm: {type: number, exclusiveMinimum: 0, maximum: 5, default: 0.5}
          # adaptive update: a step whose wear rate would remove more than this (smoothed maximum) is run
          # as sub-steps, each simulated on the profile the previous one wore, of at most this depth
          # (at most max_substeps of them, the last ones as long as needed); docs/physics.md §7.7
          max_update_depth_mm: {type: number, exclusiveMinimum: 0, maximum: 5, default: 0.05}
          max_substeps: {type: integer, minimum: 1, maximum: 64, default: 16}
          # lateral grid of the depth across the wheel profile, mm
          grid_mm: {type: number, minimum: 0.05, maximum: 2, default: 0.25}
          # lateral step of the contact table rebuilt from the worn wheel after each step, mm
          table_dy_mm: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1}
          # output rate of the wear runs (the per-point channels the wear model integrates), Hz
          output_rate_hz: {type: number, minimum: 20, maximum: 2000, default: 25.0}
          # EN 15302 amplitude of the worn wheel's equivalent conicity on the route's rail, mm
          conicity_amplitude_mm: {type: number, minimum: 0.5, maximum: 10, default: 3.0}
          # more amplitudes at which the worn wheel's conicity (and the linear critical speed there) is
          # recorded: a hollow tread's conicity function has a cliff that moves through 3 mm, mm
          conicity_amplitudes_mm:
            type: array
            minItems: 1
            maxItems: 12
            items: {type: number, minimum: 0.5, maximum: 10}
            default: [2.0, 3.0, 4.0]
          # wear width: lateral extent where the depth is at least this fraction of its maximum
          width_fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.1}
          # contact-position / wear-number samples kept per step for Figure 11 (evenly thinned)
          distribution_samples: {type: integer, minimum: 100, maximum: 1000000, default: 5000}

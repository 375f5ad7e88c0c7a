# bogiesim default configuration: the paper's setting.
# Units are in the key names (_mm, _kN_per_mm, _kNs_per_m, _kmh, ...); the library converts them to SI in
# bogiesim.units / bogiesim.config. Validated against the schema the package ships,
# src/bogiesim/data/config.schema.yaml, by the Snakefile and the CLI. The package ships this file too
# (src/bogiesim/data/config.yaml links to it): the bogiesim command's default outside a checkout.

results: results

# --- profiles ------------------------------------------------------------------------------------------
# Built-in names: S1002, S1002CN, CHN60, 60E1 (and the synthetic WW / MR below). A `file:` entry reads a
# two-column mm file (.csv/.txt) or a SIMPACK .prw/.prr; LMA and XP55 come in that way (not shipped).
profiles:
  NW:
    kind: wheel
    base: S1002CN
  WW:
    # Synthetic hollow-worn S1002CN (the paper's measured worn wheel is not public):
    # F_ww(s) = F(s) - depth * cos^2(pi (s - centre) / width) for |s - centre| < width / 2.
    # Calibrated (tests/test_calibration.py) to the paper's WW-SR tan(gamma_e) = 0.38 at 3 mm with a
    # falling conicity function there. Centred at s = 3.5 mm, S1002's nominal rolling-circle point moved
    # outboard with the S1002CN tread (the centred S1002CN/CHN60 contact itself is at s = -4.4 mm).
    kind: wheel
    base: S1002CN
    hollow_wear:
      depth_mm: 0.72
      width_mm: 55.0
      centre_mm: 3.5
  SR:
    kind: rail
    base: CHN60
  MR:
    # Synthetic over-ground rail (gauge corner ground too deep): lowered by `depth` on the gauge side,
    # ramping from the crown centre to `ramp_end`, tapering back to zero below `taper_depth`.
    # Calibrated (tests/test_calibration.py) to the paper's NW-MR tan(gamma_e) = 0.06 at 3 mm.
    kind: rail
    base: CHN60
    gauge_corner_grinding:
      depth_mm: 1.1
      ramp_end_mm: 30.0
      taper_depth_mm: 13.0
  S1002:
    kind: wheel
    base: S1002

# User-supplied wheel profiles shown in Figure 3 next to the shipped ones, e.g.
#   LMA: {kind: wheel, file: /path/to/LMA.prw}
#   XP55: {kind: wheel, file: /path/to/XP55.txt}
user_profiles: {}

# --- track geometry (data, not code) -------------------------------------------------------------------
# Sources: [Ch] CRH6 EMU parameter table (Advances in Civil Engineering 2020, article 4515319, Table 1:
# 1353 mm wheelset inner distance, 1493 mm rolling-circle span, 860 mm wheels, LMA on CHN60);
# [V] Goicolea, "Simplified mechanical description of AVE S-103 (ICE3 Velaro E)", UPM 2014,
# oa.upm.es/43946 (17.375 m bogie centres, 2.5 m wheelbase: the Velaro / CRH3 / CRH380B car);
# [R] the public CRH380A model the vehicle section comes from (docs/physics.md §4.1; not named there).
# "assumption" lines carry their leverage from the sensitivity study (results/evaluation/sensitivity.md,
# with the free wheelset spin; mean / max |change| over Table 3's designs).
# Gauge leverage, 1435 -> 1433 mm: W_low 2.5 / 4.6 %, A_high 21.4 / 46.1 %, CSI 110.0 / 363.3 %, WNI
# 62.5 / 78.0 %, CSI and WNI orders change; -> 1437 mm: W_low 3.5 / 5.8 %, A_high 70.3 / 75.7 %, CSI
# 55.8 / 67.2 %, WNI 65.1 / 79.2 %, CSI and WNI orders change.
track:
  gauge_mm: 1435.0            # standard gauge, nominal; its tolerance is an assumption (leverage above)
  gauge_depth_mm: 16.0        # gauge measured this far below the crown: Chinese practice for CHN60 (16 mm)
  flange_back_mm: 1353.0      # wheelset flange-back spacing of Chinese EMU wheelsets [Ch]
  inclination: 40             # rail cant 1:N, 1:40 on Chinese high-speed lines (0 = none / already canted)
  r0_m: 0.46                  # nominal rolling radius, 860 mm wheels [Ch]

# --- contact tables and conicity ------------------------------------------------------------------------
contact_table:
  y_max_mm: 15.0
  dy_mm: 0.05
  # rigid (default): the rigid contact search, EN 15302's geometry, what the optimisation and the stability
  # study run on; elastic: each contact smoothed over its Kik-Piotrowski virtual-penetration region at the
  # static wheel load (docs/physics.md §2.5), which removes the centre jump of S1002CN on CHN60
  model: rigid
  epsilon: 0.55               # virtual penetration / penetration (Piotrowski & Kik 2008)

pairs:
  # wheel-rail combinations: name -> wheel profile, rail profile, optional track overrides
  NW-SR: {wheel: NW, rail: SR}
  NW-MR: {wheel: NW, rail: MR}
  WW-SR: {wheel: WW, rail: SR}
  S1002-SR: {wheel: S1002, rail: SR, track: {flange_back_mm: 1360.0}}   # European wheelset

conicity:
  # EN 15302 amplitudes of Figure 2(c): 0.5-6 mm at 0.5 mm (small amplitudes show the centred contact jumps)
  amplitudes_mm: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0]

# --- index definitions (bogiesim.indices) ----------------------------------------------------------------
indices:
  csi:                        # CSI = h / w (paper Eq. 2), bogiesim.indices.csi
    bin_mm: 0.5               # h: largest probability of a band this wide (any origin); Figure 3's bins
    coverage: 0.95            # w: width of the central 95 % of the contact positions

figures:
  figure_2:                   # (a) wheels, (b) rails, (c) conicity functions
    wheels: [NW, WW]
    rails: [SR, MR]
    pairs: [NW-SR, NW-MR, WW-SR]
  figure_3:                   # contact-position probability on the wheel, wheelset shift ~ N(0, sigma)
    pairs: [NW-SR, S1002-SR, WW-SR]   # user_profiles wheels are added on rail SR automatically
    rail_for_user_wheels: SR
    sigma_mm: 2.0             # bins and h, w: indices.csi (the objective's definition)
  figure_10:                  # lateral ride comfort W and bogie-frame acceleration (bogiesim.stability.ride)
    pairs: [NW-MR, NW-SR, WW-SR]   # low, normal, high conicity (paper §5.3.1)
    speed_kmh: 300.0          # the paper's speed
    lead_in_m: 1500.0         # as W_low: the carbody response builds up over ~1.4 km
    length_m: 16000.0         # as W_low's reference length (W converged to < 1 % on doubling)
    section_m: 500.0          # frame acceleration: mean over 500 m sections of the 100 m sliding-RMS maxima
  figure_12:                  # wear depth across the tread at these mileages (nearest finished step)
    distances_km: [30000.0, 100000.0, 180000.0, 250000.0]

# --- vehicle (bogiesim.vehicle.params: every key optional, defaults = these values) ---------------------
# Per axle box (primary), per side (air spring), per damper (yaw, lateral). The five design variables here
# are Table 3's design D; NSGA-II overrides them.
vehicle:
  m_c_kg: 40840.0             # [R]
  Ix_c_kgm2: 110200.0         # [R]
  Iy_c_kgm2: 1666000.0        # [R]
  Iz_c_kgm2: 1572200.0        # [R]
  m_f_kg: 2280.0              # [R]
  Ix_f_kgm2: 1847.0           # [R]
  Iy_f_kgm2: 1249.0           # [R]
  # assumption (equals m_f numerically: a placeholder; Ix_f + Iy_f = 3096 for a flat frame):
  # study: Iz_f 3096, Iy_w 150: inertias: W_low 0.2/0.4 %, A_high 4.0/6.2 %, CSI
  # 3.1/5.7 %, WNI 2.3/4.0 % (mean/max over Table 3); order changes: WNI
  Iz_f_kgm2: 2280.0
  m_w_kg: 1902.0              # [R] (CRH6 1935 kg [Ch])
  Ix_w_kgm2: 685.0            # [R]
  Iy_w_kgm2: 76.0             # assumption: spin inertia, low with brake discs (CRH6: 150 [Ch]); see Iz_f
  Iz_w_kgm2: 685.0            # [R]
  bogie_half_spacing_m: 8.6875  # 17.375 m bogie centres [V]
  half_wheelbase_m: 1.25      # 2.5 m wheelbase [V]
  r0_m: 0.46                  # 860 mm wheels [Ch]
  b0_m: 0.7465                # half the 1493 mm rolling-circle span [Ch]
  h_c_m: 1.52                 # [R]
  h_f_m: 0.51                 # [R]
  h_as_m: 0.90                # assumption (air-spring plane, 0.80-1.00 m in [R]'s range)
  h_yd_m: 0.415               # [R]
  h_ld_m: 0.60                # assumption (lateral damper between frame and bolster)
  h_bs_m: 0.60                # assumption (lateral bump stop)
  h_floor_m: 1.20             # assumption (carbody floor measuring point of W_low)
  d_p_m: 1.0                  # [R]
  d_s_m: 1.23                 # [R]
  d_yd_m: 1.35                # [R]
  K_px_kN_per_mm: 55.6        # Table 3 design D (paper); NSGA-II's variable (Table 1: 10-120)
  K_py_kN_per_mm: 9.2         # Table 3 design D (paper); Table 1: 3-20
  K_pz_MN_per_m: 1.176        # [R]
  C_pz_kNs_per_m: 19.6        # [R]
  K_sx_MN_per_m: 0.169        # [R]
  K_sy_MN_per_m: 0.169        # [R]
  K_sz_MN_per_m: 0.26         # [R]
  C_sz_kNs_per_m: 40.0        # [R]
  K_arb_MNm_per_rad: 1.0      # [R]
  K_ncsx_kN_per_mm: 11.7      # Table 3 design D (paper); Table 1: 5-40
  C_sx_kNs_per_m: 320.0       # Table 3 design D (paper); Table 1: 200-2500
  Fb_sx_kN: 9.8               # [R]; held while C_sx varies (paper §4.1)
  C2_sx_kNs_per_m: 49.95      # [R]
  # assumption: one secondary lateral damper per bogie; Table 1's C_sy is per damper (its wording: "the
  # lateral secondary damper"). study: n_ld 1 -> 2: n_ld_2: W_low 15.5/37.4 %, A_high
  # 28.8/65.1 %, CSI 3.6/9.8 %, WNI 2.7/7.6 % (mean/max over Table 3); order changes: W_low, A_high, CSI;
  # n_ld_2_half: W_low 0.2/0.5 %, A_high 0.4/0.5 %, CSI 0.4/1.0 %, WNI 0.3/0.8 %; order changes: none
  n_ld: 1
  K_sy_series_MN_per_m: 17.15  # [R]
  C_sy_kNs_per_m: 20.1        # Table 3 design D (paper); Table 1: 10-70, per damper
  Fb_sy_kN: 5.88              # [R]; held while C_sy varies (paper §4.1)
  C2_sy_kNs_per_m: 24.6       # [R]
  bs_gap_mm: 20.0             # [R]
  bs_x_mm: [20.0, 26.0, 32.0, 38.0, 44.0, 48.0]  # [R]
  bs_F_kN: [0.0, 2.0, 5.0, 11.0, 25.5, 49.0]     # [R]
  mu: 0.35                    # assumption: dry wheel-rail friction (0.3-0.4 usual; not in the study)
  creep_law: fastsim_table    # Kalker's FASTSIM (Kalker 1982), tabulated (docs/physics.md §3)
  wheelset_spin: free         # each axle rolls free (docs/physics.md §4.3); `fixed` (V/r0) for comparison
  k_flange_MN_per_m: 100.0    # assumption: elastic flange contact, lateral stiffness (rail head + contact)

# --- running scenarios (paper Table 2 and §4.3; bogiesim.scenarios) -------------------------------------
# Two fidelities. length_m is the reference length: converged, so that doubling it changes no objective by
# 2 % or more; search_length_m (<= length_m) is what NSGA-II evaluates (optimisation.fidelity), the first
# part of the same track. Every scenario's track is cut from one seeded 330 km realisation, so lengths nest.
# Study: python benchmarks/simulator.py --study [--seeds 7 11 12 --random-designs 0] (nested lengths, one run
# per design at twice the reference length). On this track (seed 2024), Table 3 + 12 designs uniform in
# Table 1's box, |change| on doubling the reference length, mean / max over the 16 designs:
#   W_low 16 -> 32 km 0.46 / 0.99 %, A_high 160 -> 320 km 0.33 / 1.01 %, CSI 64 -> 128 km 0.46 / 0.88 %,
#   WNI 64 -> 128 km 0.18 / 0.43 %; on three other realisations (seeds 7, 11, 12, Table 3) max 1.76 / 0.66 /
#   0.78 / 0.37 %, and the reference values scatter across realisations by 0.5 / 0.5 / 0.5 / 0.4 % (CV).
# The objectives converge only as 1/sqrt(length) (track-driven random response; at 4 km A_high and CSI still
# move 2-7 % per doubling), hence the long reference runs (~12 s per design). Search lengths against the
# reference values on the 16 designs: mean / max |deviation| W_low 2.1 / 5.6 %, A_high 3.1 / 6.5 %, CSI
# 1.7 / 4.1 %, WNI 0.6 / 1.7 %, Spearman rank correlation 0.99 / 0.99 / 0.99 / 0.96 (~1 s per design).
# Lead-in: design A's carbody response at 250 km/h on NW-MR builds up for ~20 s (~1.4 km) after the
# irregularities fade in, so W_low starts after 1500 m; A_high and the wear run are stationary ~250 m after
# the fade-in. Doubling the lead-ins changes the reference objectives < 0.7 %. A_high
# (bogiesim.indices.frame_acceleration) is the mean over 500 m sections of the maximum 100 m sliding RMS:
# the plain maximum over the run is an extreme value that grows with the length. WNI is per km of track.
scenarios:
  seed: 2024                  # one irregularity realisation per scenario (seed + 101 k), shared by all designs
  # spectrum: TB/T 3352-2014 (the default of scenarios.irregularity.spectrum; the paper's measured Wuhan-
  # Guangzhou spectrum is not public); study: rougher track: track_german_low: W_low
  # 37.2/51.8 %, A_high 165.6/366.0 %, CSI 82.0/86.6 %, WNI 251.1/324.0 % (mean/max over Table 3); order
  # changes: CSI, WNI; track_x1.5: W_low 11.7/15.8 %, A_high 10.3/19.8 %, CSI 43.1/46.6 %, WNI 38.5/50.8 %
  # (mean/max over Table 3); order changes: CSI
  irregularity: {dx_m: 0.25, wavelength_min_m: 2.0, wavelength_max_m: 200.0, ramp_m: 100.0, spectrum: tbt3352, scale: 1.0}
  W_low: {pair: NW-MR, speed_kmh: 250.0, lead_in_m: 1500.0, length_m: 16000.0, search_length_m: 2000.0}
  # A_high = mean over EN 14363 500 m sections of the max 100 m sliding RMS; section_m: 0 gives the
  # paper's literal maximum over the whole run, which keeps growing with the length (extreme value)
  A_high:
    {pair: WW-SR, speed_kmh: 400.0, lead_in_m: 300.0, length_m: 160000.0, search_length_m: 4000.0, section_m: 500.0}
  wear: {pair: NW-SR, speed_kmh: 300.0, lead_in_m: 300.0, length_m: 64000.0, search_length_m: 4000.0}  # CSI, WNI
  curve:
    pair: NW-SR
    radius_m: 5000.0
    cant_mm: 120.0
    cant_deficiency_mm: 90.0  # -> 298 km/h
    tangent_m: 100.0
    transition_m: 300.0
    # the constraints are extreme values (bogiesim.indices.safety): doubling the evaluated ~775 m of the
    # circular part changes them by up to 0.8 % (Q/Y, H) and 2.5 % (unloading rate) for Table 3's designs
    circular_m: 1000.0
    settle_m: 200.0           # evaluated from here to the end of the circular curve

simulation:
  # RK4 step: the largest one; each design and scenario runs at the largest step_ms / (1 + j/8) whose
  # h*lambda stays inside RK4's stability region (|h lambda| <= stability_h_lambda, and |R| <= 1) for every
  # decaying mode of the model linearised at its start (bogiesim.vehicle.stability): 5 ms up to K_px ~ 59
  # kN/mm, down to 3.3 ms at K_px = 120 kN/mm (the wheelset yaw mode on the primary springs, 120 Hz there).
  # Table 3's designs, 5 -> 2.5 ms: at the reference lengths every objective changes < 0.8 % (W_low, CSI,
  # WNI < 0.25 %, A_high 0.2-0.7 %) and every constraint < 0.7 %; at the search lengths A_high up to 2.4 %
  # (B; a short window of a near-chaotic response amplifies the perturbation), the others < 0.6 %.
  # Output rate 200 -> 400 Hz: objectives < 0.3 %, constraints < 0.9 %.
  step_ms: 5.0
  stability_h_lambda: 2.7       # 5 % inside RK4's imaginary-axis limit 2 sqrt(2)
  output_rate_hz: 200.0       # 5 ms; times inside a step come from RK4's dense output
  lift_time_ms: 50.0          # a wheel lifted (N < 0) this long counts as derailed

# --- stability (paper §5.3.1, Figure 9; bogiesim.stability.bifurcation, docs/physics.md) -----------------
# Nonlinear critical speed per design and pair on ideal straight track: brute-force speed steps from a small
# and a large kick (the large branch continued downward from the settled cycle), the fold bisected to
# fold_bracket_kmh (and halved once more as the check), the small kick's loss of stability bisected alike, and
# a slow ramp down through the fold at ramp_rate_kmh_per_s and at half of it, halved again (up to 4 times)
# while it lags the fold by more than 2 km/h. A run goes in blocks of settle_block_s until two
# settle_window_s windows agree (5 %), at most settle_max_s. The linear (Hopf) critical speed is the
# linearised model's on the equivalent cone of the pair's conicity at conicity_amplitude_mm. Periodic
# orbits by shooting from the brute-force cycles: at most periodic_max_points per continued branch and
# periodic_max_wall_s per (design, pair) job, RK4 step periodic_step_ms.
stability:
  pairs: [NW-MR, NW-SR, WW-SR]
  speed_min_kmh: 100.0
  speed_max_kmh: 900.0
  speed_step_kmh: 20.0
  settle_block_s: 10.0
  settle_max_s: 40.0
  settle_window_s: 2.0
  kick_small_mm: 0.5
  kick_large_mm: 8.0
  continue_large: true
  ramp_rate_kmh_per_s: 1.0
  ramp_margin_kmh: 20.0
  contact_model: elastic      # sweeps and shooting on elastic tables: the rigid centre kink sustains
                              # sub-mm cycles of its own (docs/physics.md §10; rigid: the sensitivity)
  fold_bracket_kmh: 2.0
  stationary_amplitude_mm: 0.05
  conicity_amplitude_mm: 3.0
  periodic_max_points: 20
  periodic_max_wall_s: 45.0
  periodic_step_ms: 2.0

# --- the paper's Table 3 representative designs (paper units) --------------------------------------------
reference_designs:
  A: {K_px_kN_per_mm: 49.6, K_py_kN_per_mm: 7.1, C_sx_kNs_per_m: 2169.0, K_ncsx_kN_per_mm: 27.2, C_sy_kNs_per_m: 38.4}
  B: {K_px_kN_per_mm: 15.3, K_py_kN_per_mm: 9.2, C_sx_kNs_per_m: 1366.0, K_ncsx_kN_per_mm: 10.2, C_sy_kNs_per_m: 26.5}
  C: {K_px_kN_per_mm: 34.1, K_py_kN_per_mm: 12.2, C_sx_kNs_per_m: 447.0, K_ncsx_kN_per_mm: 28.8, C_sy_kNs_per_m: 62.1}
  D: {K_px_kN_per_mm: 55.6, K_py_kN_per_mm: 9.2, C_sx_kNs_per_m: 320.0, K_ncsx_kN_per_mm: 11.7, C_sy_kNs_per_m: 20.1}

# --- wheel wear (paper §5.3.2; bogiesim.wear) -------------------------------------------------------------
# The campaign: every step simulates each route segment type once (per-contact-point channels), turns the
# runs into wear depth across the wheel profile (wear.model), weights it by the segments' mileage shares,
# scales it to step_km, smooths it, updates the wheel profile and rebuilds the contact table, up to
# until_km. One job per Table 3 design; resumable per step under <results>/.state/wear/.
wear:
  # the campaign's contact tables: elastic, because the wear of a nearly-conformal tread contact depends on
  # the patch that carries the load, not on the rigid contact's jumps (docs/physics.md §7.6)
  contact_model: elastic
  model:
    law: archard_kth              # Archard with the KTH (Jendel) map; usfd: the USFD T-gamma function
    # calibration (docs/physics.md §7.6), a documented fit: on the elastic tables the published map wears
    # the new S1002CN wheel of the baseline design (Table 3's D) 3.56 mm in the first 10^4 km of this route
    # and the worn-in wheel far less. 0.060 puts D's average over 25 x 10^4 km at 0.031 mm per 10^4 km,
    # inside the 0.03-0.06 measured on Chinese EMUs on predominantly tangent lines (0.054: 0.028; 0.086:
    # 0.064, the flange root's wear taking over after 18 x 10^4 km). One factor for every design: it
    # scales the wear, not the ranking.
    k_scale: 0.060
  route:
    # Table 4 of the paper (a Chinese high-speed line), shares of the mileage in % (sum 100); each curve is
    # simulated once per step as a left curve: right curves by mirror symmetry, both running directions by
    # the wheelset order reversed (README, docs/physics.md)
    pair: NW-SR
    line_speed_kmh: 300.0         # every segment at 300 km/h ...
    max_cant_deficiency_mm: 90.0  # ... lowered on a curve to keep I <= 90 mm: R5000 at 298 km/h
    lead_in_m: 400.0              # tangent before each segment (start from rest, irregularity fade-in)
    passes: 1                     # simulated length per segment: curves run `passes` times, tangent x passes
    gap_m: 100.0
    segments:
      R5000: {radius_m: 5000.0, share_pct: 7.0, cant_mm: 120.0, transition_m: 360.0, circular_m: 210.0}
      R5500: {radius_m: 5500.0, share_pct: 7.0, cant_mm: 165.0, transition_m: 360.0, circular_m: 210.0}
      R7000: {radius_m: 7000.0, share_pct: 10.0, cant_mm: 145.0, transition_m: 360.0, circular_m: 210.0}
      R8000: {radius_m: 8000.0, share_pct: 8.0, cant_mm: 120.0, transition_m: 340.0, circular_m: 250.0}
      R9000: {radius_m: 9000.0, share_pct: 7.0, cant_mm: 100.0, transition_m: 300.0, circular_m: 320.0}
      R12000: {radius_m: 12000.0, share_pct: 1.0, cant_mm: 80.0, transition_m: 220.0, circular_m: 480.0}
      tangent: {radius_m: null, share_pct: 60.0, length_m: 4000.0}
  campaign:
    step_km: 10000.0              # profile update every 10^4 km (the paper's)
    until_km: 250000.0            # 25 x 10^4 km
    smoothing_mm: 2.0             # moving average of each step's depth (volume-conserving)
    max_step_depth_mm: 0.5        # a deeper step stops the campaign (the last good step is kept)
    grid_mm: 0.25                 # lateral grid of the depth across the wheel
    table_dy_mm: 0.1              # contact table of the worn wheel, rebuilt every step
    output_rate_hz: 25.0          # samples of the wear runs: 3.3 m apart at 300 km/h (8 x fewer than 200 Hz:
                                  # max depth changes < 1 %, docs/physics.md §7.3)
    conicity_amplitude_mm: 3.0    # EN 15302 conicity of the worn wheel on SR (rigid geometry, as the standard)
    conicity_amplitudes_mm: [2.0, 3.0, 4.0]  # ... also recorded here with the critical speed at each: the
                                  # hollow tread's conicity function has a cliff that passes 3 mm (§7.8)
    width_fraction: 0.1           # wear width: where the depth is >= 10 % of its maximum
    distribution_samples: 5000    # Figure 11 samples kept per step

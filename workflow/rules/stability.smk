# Stability of the designs (issue 11): root loci over the paper's 29 equivalent conicities at 300 km/h,
# the linear critical speed against conicity, Figure 10's ride comfort and frame acceleration on the three
# pairs. Every rule runs for the Table 3 designs and the representatives of our own front (rep_A ...
# rep_D, common.smk's stability_designs), one job per design (and pair), so that -c2 spreads them and a
# changed design reruns only its own jobs; a representative's job reads its values from the clustering's
# Table 3, a Table 3 design's job depends on no part of the optimisation.


rule root_locus:
    input:
        unpack(stability_design_input),
    output:
        res("stability", "root_locus_{design}.parquet"),
    log:
        res("logs", "root_locus_{design}.log"),
    benchmark:
        res("benchmarks", "root_locus_{design}.tsv")
    conda:
        "../envs/bogiesim.yaml"
    params:
        vehicle=lambda wc: dict(sorted(config.get("vehicle", {}).items())),
        design=stability_design_params,
        speed_kmh=300.0,
        code=CODE_STABILITY,
    script:
        "../scripts/root_locus.py"


rule figure_8:
    input:
        expand(
            res("stability", "root_locus_{design}.parquet"), design=stability_designs()
        ),
    output:
        png=report(
            res("figures", "figure_8.png"),
            caption="../report/figure_8.rst",
            category="Stability",
        ),
        pdf=res("figures", "figure_8.pdf"),
    log:
        res("logs", "figure_8.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        code=CODE_STABILITY_PLOTS,
    script:
        "../scripts/figure_8.py"


rule linear_critical_speed:
    input:
        unpack(stability_design_input),
    output:
        res("stability", "linear_critical_speed_{design}.parquet"),
    log:
        res("logs", "linear_critical_speed_{design}.log"),
    benchmark:
        res("benchmarks", "linear_critical_speed_{design}.tsv")
    conda:
        "../envs/bogiesim.yaml"
    params:
        vehicle=lambda wc: dict(sorted(config.get("vehicle", {}).items())),
        design=stability_design_params,
        speed_range_kmh=LINEAR_SPEED_RANGE_KMH,
        code=CODE_STABILITY,
    script:
        "../scripts/linear_critical_speed.py"


rule linear_critical_speed_figure:
    input:
        expand(
            res("stability", "linear_critical_speed_{design}.parquet"),
            design=stability_designs(),
        ),
    output:
        table=res("stability", "linear_critical_speed.parquet"),
        png=report(
            res("figures", "linear_critical_speed.png"),
            caption="../report/linear_critical_speed.rst",
            category="Stability",
        ),
        pdf=res("figures", "linear_critical_speed.pdf"),
    log:
        res("logs", "linear_critical_speed.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        speed_range_kmh=LINEAR_SPEED_RANGE_KMH,
        code=CODE_STABILITY_PLOTS,
    script:
        "../scripts/critical_speed_figure.py"


rule lateral_performance:
    input:
        unpack(stability_design_input),
    output:
        res("stability", "lateral_{design}_{pair}.parquet"),
    log:
        res("logs", "lateral_{design}_{pair}.log"),
    benchmark:
        res("benchmarks", "lateral_{design}_{pair}.tsv")
    wildcard_constraints:
        pair="|".join(re.escape(p) for p in config["pairs"]),
    conda:
        "../envs/bogiesim.yaml"
    params:
        design=stability_design_params,
        sections=figure_10_pair_sections,
        options=lambda wc: figure_10_options(),
        code=CODE_RIDE,
    script:
        "../scripts/lateral_performance.py"


rule figure_10:
    input:
        figure_10_inputs,
    output:
        table=res("stability", "figure_10.parquet"),
        png=report(
            res("figures", "figure_10.png"),
            caption="../report/figure_10.rst",
            category="Stability",
        ),
        pdf=res("figures", "figure_10.pdf"),
    log:
        res("logs", "figure_10.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        pairs=lambda wc: figure_10_options()["pairs"],
        code=CODE_STABILITY_PLOTS,
    script:
        "../scripts/figure_10.py"


# Nonlinear critical speeds (issue 11, part 3): one job per (design, pair), resumable per run
# (<results>/.state/stability/), and the critical-speed table and Figure 9 from them.
# The contact table the sweeps and the shooting run on (stability.contact_model): the rigid table, or the
# elastic one built from it at the vehicle's static wheel load; one job per pair.
rule stability_contact_table:
    input:
        wheel=lambda w: res("profiles", f"profile_{pairs()[w.pair]['wheel']}.parquet"),
        rail=lambda w: res("profiles", f"profile_{pairs()[w.pair]['rail']}.parquet"),
        rigid=res("profiles", "contact_{pair}.parquet"),
    output:
        res("stability", "contact_{pair}.parquet"),
    log:
        res("logs", "stability_contact_{pair}.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        model=stability_config()["contact_model"],
        track=lambda w: pair_track(w.pair),
        elastic=elastic_config(),
        code=CODE_ELASTIC,
    script:
        "../scripts/stability_contact_table.py"


rule bifurcation:
    input:
        unpack(stability_design_input),
        table=res("profiles", "contact_{pair}.parquet"),
        run_table=res("stability", "contact_{pair}.parquet"),
    output:
        res("stability", "bifurcation_{design}_{pair}.parquet"),
    log:
        res("logs", "bifurcation_{design}_{pair}.log"),
    benchmark:
        res("benchmarks", "bifurcation_{design}_{pair}.tsv")
    conda:
        "../envs/bogiesim.yaml"
    params:
        vehicle=lambda wc: dict(sorted(config.get("vehicle", {}).items())),
        design=stability_design_params,
        stability=stability_job_config(),
        simulation=dict(sorted(config.get("simulation", {}).items())),
        r0_m=lambda wc: pair_track(wc.pair)["r0_m"],
        code=CODE_BIFURCATION,
    script:
        "../scripts/bifurcation.py"


# Periodic orbits by shooting (issue 11, part 4): one job per (design, pair), started from the brute-force
# cycles in the bifurcation table's metadata, within the stability: periodic_* budget; a changed budget
# reruns these jobs, the table and Figure 9 only.
rule periodic:
    input:
        unpack(stability_design_input),
        branches=res("stability", "bifurcation_{design}_{pair}.parquet"),
        table=res("stability", "contact_{pair}.parquet"),
    output:
        res("stability", "periodic_{design}_{pair}.parquet"),
    log:
        res("logs", "periodic_{design}_{pair}.log"),
    benchmark:
        res("benchmarks", "periodic_{design}_{pair}.tsv")
    conda:
        "../envs/bogiesim.yaml"
    params:
        vehicle=lambda wc: dict(sorted(config.get("vehicle", {}).items())),
        design=stability_design_params,
        stability=periodic_job_config(),
        code=CODE_PERIODIC,
    script:
        "../scripts/periodic.py"


rule critical_speeds:
    input:
        branches=bifurcation_tables(),
        periodic=periodic_tables(),
    output:
        res("stability", "critical_speeds.parquet"),
    log:
        res("logs", "critical_speeds.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        code=[CODE_BIFURCATION, CODE_PERIODIC],
    script:
        "../scripts/critical_speeds.py"


rule figure_9:
    input:
        branches=bifurcation_tables(),
        periodic=periodic_tables(),
        critical=res("stability", "critical_speeds.parquet"),
    output:
        png=report(
            res("figures", "figure_9.png"),
            caption="../report/figure_9.rst",
            category="Stability",
        ),
        pdf=res("figures", "figure_9.pdf"),
    log:
        res("logs", "figure_9.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        pairs=stability_pairs(),
        stationary_amplitude_mm=stability_job_config()["stationary_amplitude_mm"],
        code=CODE_BIFURCATION_PLOTS,
    script:
        "../scripts/figure_9.py"

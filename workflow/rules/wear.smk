# Wheel wear (issue 12, paper §5.3.2): one resumable campaign per design (the Table 3 designs and the front's representatives) so
# that -c2 runs two at once and a changed design reruns only its own campaign; Figures 11-13 and the worn
# wheel's stability from the campaigns' tables. State: <results>/.state/wear/<key>/ (outside the outputs).
rule wear_campaign:
    input:
        unpack(stability_design_input),
    output:
        summary=res("wear", "{design}", "summary.parquet"),
        depth=res("wear", "{design}", "depth.parquet"),
        profiles=res("wear", "{design}", "profiles.parquet"),
        distributions=res("wear", "{design}", "distributions.parquet"),
        files=directory(res("wear", "{design}", "profiles")),
    log:
        res("logs", "wear_{design}.log"),
    benchmark:
        res("benchmarks", "wear_{design}.tsv")
    conda:
        "../envs/bogiesim.yaml"
    threads: 1
    resources:
        runtime=wear_runtime_min,
    params:
        config=wear_config(),
        design=stability_design_params,
        code=CODE_WEAR,
    script:
        "../scripts/wear_campaign.py"


rule wear_figures:
    input:
        summary=expand(
            res("wear", "{design}", "summary.parquet"), design=wear_designs()
        ),
        depth=expand(res("wear", "{design}", "depth.parquet"), design=wear_designs()),
        distributions=expand(
            res("wear", "{design}", "distributions.parquet"), design=wear_designs()
        ),
    output:
        f11=report(
            res("figures", "figure_11.png"),
            caption="../report/figure_11.rst",
            category="Wear",
        ),
        f11_pdf=res("figures", "figure_11.pdf"),
        f12=report(
            res("figures", "figure_12.png"),
            caption="../report/figure_12.rst",
            category="Wear",
        ),
        f12_pdf=res("figures", "figure_12.pdf"),
        f13=report(
            res("figures", "figure_13.png"),
            caption="../report/figure_13.rst",
            category="Wear",
        ),
        f13_pdf=res("figures", "figure_13.pdf"),
        stability=report(
            res("figures", "wear_stability.png"),
            caption="../report/wear_stability.rst",
            category="Wear",
        ),
        stability_pdf=res("figures", "wear_stability.pdf"),
    log:
        res("logs", "wear_figures.log"),
    conda:
        "../envs/bogiesim.yaml"
    params:
        distances_km=figure_options(12).get(
            "distances_km", [30000.0, 100000.0, 180000.0, 250000.0]
        ),
        conicity_amplitude_mm=wear_config()["wear"]["campaign"]["conicity_amplitude_mm"],
        code=CODE_WEAR_PLOTS,
    script:
        "../scripts/wear_figures.py"

/*
 * gait_figure.h: the figures of `bacillaria gait` (issue 15), drawn by
 * gnuplot from the CSVs the search wrote into its output folder:
 *
 *   assets/gnuplot/gait.gp         DIR/gait.png, DIR/gait.pdf: the best
 *                                  gait and the baseline sine wave as heat
 *                                  maps of L_n(t) / L_r, and the history of
 *                                  the search (from DIR/gait_curves.csv and
 *                                  DIR/gait.csv)
 *   assets/gnuplot/gait_pareto.gp  DIR/pareto.png, DIR/pareto.pdf: speed
 *                                  against efficiency, every member, the
 *                                  front and the sine family (from
 *                                  DIR/gait.csv, DIR/pareto.csv and
 *                                  DIR/pareto_sine.csv)
 *
 * The scripts' headers give the exact columns they read. The scripts are
 * found like stability.gp ($BAC_ASSETS/gnuplot, then bac_cli_find_data).
 * This is CLI code: it prints its one-line outcome on stdout.
 */
#ifndef BAC_GAIT_FIGURE_H
#define BAC_GAIT_FIGURE_H

typedef struct {
    const char *family;    /* "step", "phases", "harmonics", "interfaces" */
    const char *objective; /* "eta", "speed", "turn", "pumping", "epsilon", or "pareto" */
    double baseline;       /* the best sine wave's objective value */
    double best;           /* the best gait's objective value */
    double nlambda;        /* the baseline sine's N_lambda */
    double alpha;          /* amplitude A/L_r: the bound max|L_n| <= alpha L_r */
    int nrods;             /* N; interfaces are N-1 */
    int pareto;            /* nonzero: also draw the pareto figure */
    int from;              /* nonzero: the first start was --from's member, not the sine */
} bac_gait_figure;

/* gnuplot assets/gnuplot/gait.gp on DIR (and gait_pareto.gp when pareto):
 * DIR/gait.png + gait.pdf (and pareto.png + pareto.pdf). Prints one line on
 * stdout: "figure: DIR/gait.png and DIR/gait.pdf" (and the pareto ones), or
 * "figure: SKIPPED (...)" / "figure: FAILED (...)" with the reason; never fails the command. */
void bac_gait_figures(const char *dir, const bac_gait_figure *f);

#endif

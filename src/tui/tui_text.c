/*
 * tui_text.c: what the explorer's panes say, as pure logic (tui.h): the
 * rows of the period summary for a live state. tui.c draws them; the tests
 * (tests/test_tui_keys.c) read them without a terminal.
 *
 * A free colony reports how it swims (U_swim first); a held one, the
 * colony anchored above the wall (docs/model.md section 10; live.h), what it
 * pumps: Q_mean first, its amplitude, the efficiency epsilon, the mean
 * power and the anchor's largest force, and the flux Q(t) at the sample
 * just solved. Units are bac_live's (L_c = N h, T, mu). No curses, no
 * allocation.
 */
#include "tui/tui.h"

int tui_summary_rows(const bac_live_state *st, tui_row *rows, int cap)
{
    tui_row all[8];
    int n = 0;
    if (st->held) {
        if (st->have_period) {
            all[n++] = (tui_row){"Q_mean", st->Q_mean, "L_c^3/T", 1};
            all[n++] = (tui_row){"Q_amplitude", st->Q_amplitude, "L_c^3/T", 0};
            all[n++] = (tui_row){"epsilon", st->epsilon, "", 0};
            all[n++] = (tui_row){"P_swim", st->P_swim, "mu L_c^3/T^2", 0};
            all[n++] = (tui_row){"F_anchor", st->F_anchor_max, "mu L_c^2/T", 0};
        }
        all[n++] = (tui_row){"Q(t)", st->Q, "L_c^3/T now", 0};
    } else if (st->have_period) {
        all[n++] = (tui_row){"U_swim", st->U_swim, "L_c/T", 1};
        all[n++] = (tui_row){"eta", st->eta, "", 0};
        all[n++] = (tui_row){"Omega_max", st->Omega_max, "1/T", 0};
        all[n++] = (tui_row){"U1_swim", st->U1_swim, "L_c/T", 0};
        all[n++] = (tui_row){"U2_swim", st->U2_swim, "L_c/T", 0};
        all[n++] = (tui_row){"dtheta", st->dtheta, "rad a period", 0};
    }
    if (n > cap)
        n = cap > 0 ? cap : 0;
    for (int i = 0; i < n; i++)
        rows[i] = all[i];
    return n;
}

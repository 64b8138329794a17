/*
 * tui_text.c: what the explorer's panes say, as pure logic (tui.h): the
 * rows of the period summary for a live state, the `bacillaria run`
 * command that 'w' records, and which result of w and g the message line
 * shows. tui.c draws them; the tests (tests/test_tui_keys.c) read them
 * without a terminal.
 *
 * A free colony reports how it swims (U_swim first); a held one, the
 * colony anchored above the wall (docs/model.md section 10; live.h), what it
 * pumps: Q_mean first, its amplitude, the efficiency epsilon, the mean
 * power and the anchor's largest force, and the flux Q(t) at the sample
 * just solved. Units are bac_live's (L_c = N h, T, mu); the names and
 * units are the quantity rows' (src/period/quantity.c), as the text
 * summary of `bacillaria run` prints them.
 *
 * The command: what reproduces the scene on screen is `bacillaria run`
 * with the flags of the scene the written period ran (bac_scene_flags),
 * not the explorer's own command line (the sliders have moved since), so
 * that running it gives the same summary (tests/test_tui_e2e.c runs it).
 *
 * The message line: results of w and g come in the snapshot's ring
 * (tui.h); each is shown for at least TUI_MESSAGE_MIN seconds before the
 * next takes its place, so a render's "rendered ..." is not replaced at
 * once by a write that was waiting behind it.
 *
 * No curses; tui_run_command alone allocates.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "period/quantity.h"
#include "tui/tui.h"

/* The row of the summary for the quantity key (src/period/quantity.c):
 * its name and unit as the text summary prints them. */
static tui_row quantity_row(const char *key, double v, int bold, const char *zero_by)
{
    const bac_quantity *q = bac_quantity_find(key);
    tui_row r = {key, v, "", bold, zero_by};
    if (q) {
        r.name = bac_quantity_label(q);
        r.unit = bac_quantity_printed_unit(q, 0);
    }
    return r;
}

int tui_summary_rows(const bac_live_state *st, tui_row *rows, int cap)
{
    static char q_now[64];
    tui_row all[8];
    int n = 0;
    if (st->held) {
        if (st->have_period) {
            all[n++] = quantity_row("Q_mean", st->Q_mean, 1, NULL);
            all[n++] = quantity_row("Q_amplitude", st->Q_amplitude, 0, NULL);
            all[n++] = quantity_row("epsilon", st->epsilon, 0, NULL);
            all[n++] = quantity_row("P_swim", st->P_swim, 0, NULL);
            all[n++] = quantity_row("F_anchor_max", st->F_anchor_max, 0, NULL);
        }
        /* the flux at the sample just solved: the timeseries' column Q */
        const char *u = bac_quantity_unit("Q");
        snprintf(q_now, sizeof q_now, "%s now", u ? u : "");
        all[n++] = (tui_row){"Q(t)", st->Q, q_now, 0, NULL};
    } else if (st->have_period) {
        const char *ro = BAC_ZERO_BY_ROUNDOFF; /* below the solve's round-off (period.h) */
        all[n++] = quantity_row("U_swim", st->U_swim, 1, st->U_swim_roundoff ? ro : NULL);
        all[n++] = quantity_row("eta", st->eta, 0, st->eta_roundoff ? ro : NULL);
        all[n++] = quantity_row("Omega_max", st->Omega_max, 0, NULL);
        all[n++] = quantity_row("U1_swim", st->U1_swim, 0, st->U1_swim_roundoff ? ro : NULL);
        all[n++] = quantity_row("U2_swim", st->U2_swim, 0, st->U2_swim_roundoff ? ro : NULL);
        all[n++] = quantity_row("dtheta", st->dtheta, 0, st->dtheta_roundoff ? ro : NULL);
    }
    if (n > cap)
        n = cap > 0 ? cap : 0;
    for (int i = 0; i < n; i++)
        rows[i] = all[i];
    return n;
}

char *tui_run_command(const bac_scene *scene, const char *extra)
{
    int n = bac_scene_flags(scene, NULL, 0);
    size_t len = strlen("bacillaria run") + (size_t)n + (extra ? strlen(extra) + 1 : 0) + 1;
    char *cmd = malloc(len);
    if (!cmd)
        return NULL;
    int k = snprintf(cmd, len, "bacillaria run");
    bac_scene_flags(scene, cmd + k, len - (size_t)k);
    if (extra && *extra) {
        strcat(cmd, " ");
        strcat(cmd, extra);
    }
    return cmd;
}

const char *tui_snapshot_message(const tui_snapshot *s, unsigned long n)
{
    if (n == 0 || n > s->message_seq || s->message_seq - n >= TUI_MESSAGE_KEEP)
        return NULL;
    return s->messages[(n - 1) % TUI_MESSAGE_KEEP];
}

const char *tui_message_pick(tui_message_line *m, const tui_snapshot *sn, double now)
{
    const unsigned long last = sn->message_seq;
    const unsigned long oldest = last > TUI_MESSAGE_KEEP ? last - TUI_MESSAGE_KEEP + 1 : 1;
    const double on = now - m->since;
    if (m->shown < last &&
        (m->shown == 0 || on >= TUI_MESSAGE_MIN || !tui_snapshot_message(sn, m->shown))) {
        m->shown = m->shown + 1 < oldest ? oldest : m->shown + 1;
        m->since = now;
        return tui_snapshot_message(sn, m->shown);
    }
    if (m->shown == 0 || m->shown > last)
        return NULL;
    int in_hand = sn->jobs || sn->busy == TUI_BUSY_WRITE || sn->busy == TUI_BUSY_RENDER;
    if (m->shown == last && on >= (in_hand ? TUI_MESSAGE_MIN : TUI_MESSAGE_HOLD))
        return NULL;
    return tui_snapshot_message(sn, m->shown);
}

/*
 * test_tui_keys.c: the explorer's keys and sliders without a terminal
 * (src/tui/tui_keys.c). Keys are plain ints (ASCII or TUI_KEY_*); the
 * returned TUI_ACT_* bits are what the main loop acts on. Ranges, units and
 * defaults must be the parameter table's (bac_params). The anchored scene:
 * key a toggles the wall and restarts, the gap control follows it, and the
 * summary's rows (tui_summary_rows) say Q_mean when anchored. Issue 20,
 * section 5: a stepped value is the decimal it shows (c2 0.1 + 0.05 is
 * 0.15), the recorded `bacillaria run` command gives back the scene, the
 * c2 hint fits the scene, and the message line shows each result in turn.
 * The evolve mode (key e): the gap's row is the start height z0 in L_c,
 * on its decimal grid and clamped to its range, each change a restart; e
 * takes the anchored wall off on the way in; a, w and g are refused there
 * with a message; v turns the path's view; speed is in frames/s.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/body.h"
#include "model/kinds.h"
#include "period/live.h"
#include "model/scene.h"
#include "kinds/sliding_table.h"
#include "tui/tui.h"

#include "test_util.h"

static void fresh(tui_state *s)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    tui_state_init(s, &sc);
}

static void select_control(tui_state *s, int control)
{
    while (s->selected != control)
        assert_int_equal(tui_handle_key(s, TUI_KEY_DOWN), TUI_ACT_REDRAW);
}

/* The waveform's second harmonic (c2, p2): a step adds the k = 2 term and
 * restarts; stepping back to 0 removes it, so the scene is the pure sine
 * again (bitwise the default); a phase alone keeps a term of amplitude 0;
 * a harmonic that would part the cells is refused with the law's words;
 * Home resets it. */
static void test_second_harmonic(void **state)
{
    (void)state;
    tui_state s;
    tui_state_init(&s, NULL);
    bac_scene def = s.scene;
    select_control(&s, TUI_CTL_HARM2);
    unsigned a = tui_handle_key(&s, TUI_KEY_RIGHT);
    assert_true(a & TUI_ACT_RESTART);
    assert_int_equal(bac_scene_waveform(&s.scene)->n, 2);
    assert_int_equal(bac_scene_waveform(&s.scene)->k[1], 2);
    assert_true(fabs(bac_scene_waveform(&s.scene)->c[1] - 0.05) < 1e-15);
    tui_control_text t;
    tui_describe(&s, TUI_CTL_HARM2, &t);
    assert_string_equal(t.value, "0.05");
    assert_true(tui_handle_key(&s, TUI_KEY_LEFT) & TUI_ACT_RESTART);
    assert_int_equal(bac_scene_waveform(&s.scene)->n, 1);
    assert_memory_equal(bac_scene_waveform(&s.scene), bac_scene_waveform(&def), sizeof *bac_scene_waveform(&def));
    select_control(&s, TUI_CTL_PHASE2);
    assert_true(tui_handle_key(&s, TUI_KEY_RIGHT) & TUI_ACT_RESTART);
    assert_int_equal(bac_scene_waveform(&s.scene)->n, 2);
    assert_true(bac_scene_waveform(&s.scene)->c[1] == 0.0 && bac_scene_waveform(&s.scene)->p[1] == 15.0);
    tui_describe(&s, TUI_CTL_PHASE2, &t);
    assert_string_equal(t.unit, "deg");
    assert_true(tui_handle_key(&s, TUI_KEY_HOME) & TUI_ACT_RESTART);
    assert_int_equal(bac_scene_waveform(&s.scene)->n, 1);
    /* alpha 0.84: c2 = 1 would make the largest |L_n| 1.47 L_r */
    select_control(&s, TUI_CTL_HARM2);
    unsigned last = 0;
    for (int i = 0; i < 4; i++)
        last = tui_handle_key(&s, 'L');
    assert_int_equal(last, TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "would no longer overlap"));
    assert_true(bac_scene_waveform(&s.scene)->c[1] > 0.0 && bac_scene_waveform(&s.scene)->c[1] < 1.0);
}

static void test_nlambda_step_restarts(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    assert_int_equal(s.selected, TUI_CTL_NLAMBDA);
    double fine, coarse;
    tui_control_steps(TUI_CTL_NLAMBDA, &fine, &coarse);
    double before = s.scene.nlambda;
    unsigned a = tui_handle_key(&s, TUI_KEY_RIGHT);
    assert_true(a & TUI_ACT_PARAM);
    assert_true(a & TUI_ACT_RESTART);
    assert_false(a & TUI_ACT_QUIT);
    ASSERT_ABS(s.scene.nlambda, before + fine, 1e-12);
    a = tui_handle_key(&s, TUI_KEY_PPAGE);
    assert_true(a & TUI_ACT_RESTART);
    ASSERT_ABS(s.scene.nlambda, before + fine + coarse, 1e-12);
    tui_handle_key(&s, TUI_KEY_NPAGE);
    tui_handle_key(&s, TUI_KEY_LEFT);
    /* back on the start, exactly (the grid keeps 0.2 the double 0.2) */
    assert_true(s.scene.nlambda == before);
    tui_control_text t;
    tui_describe(&s, TUI_CTL_NLAMBDA, &t);
    assert_string_equal(t.label, "N_lambda");
    assert_string_equal(t.value, "0.2");
    assert_string_equal(t.help, bac_param_find("nlambda")->help);
}

static void test_aspect_stays_exact(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    select_control(&s, TUI_CTL_ASPECT);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    ASSERT_ABS(bac_rods_of(&s.scene)->aspect, 8.8, 1e-12);
    tui_handle_key(&s, TUI_KEY_LEFT);
    assert_true(bac_rods_of(&s.scene)->aspect == 8.7); /* what --aspect 8.7 reads */
}

/* Hold a key until nothing changes; return the last action. */
static unsigned hold(tui_state *s, int key, int times)
{
    unsigned a = 0;
    for (int i = 0; i < times; i++)
        a = tui_handle_key(s, key);
    return a;
}

static void test_clamp_to_table(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    const bac_param *amp = bac_param_find("amplitude");
    select_control(&s, TUI_CTL_AMPLITUDE);
    unsigned a = hold(&s, TUI_KEY_PPAGE, 50);
    /* the range [0, 1) is open at 1: one fine step inside */
    assert_true(bac_sliding_of(&s.scene)->amplitude < amp->max);
    ASSERT_ABS(bac_sliding_of(&s.scene)->amplitude, 0.99, 1e-12);
    assert_false(a & TUI_ACT_PARAM);
    assert_true(a & TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "top of its range"));
    hold(&s, TUI_KEY_NPAGE, 50);
    assert_true(bac_sliding_of(&s.scene)->amplitude >= amp->min);
    ASSERT_ABS(bac_sliding_of(&s.scene)->amplitude, 0.0, 1e-12);

    const bac_param *nr = bac_param_find("nrods");
    select_control(&s, TUI_CTL_NRODS);
    hold(&s, TUI_KEY_NPAGE, 20);
    assert_int_equal(s.scene.nrods, (int)nr->min);
    a = tui_handle_key(&s, TUI_KEY_LEFT);
    assert_int_equal(s.scene.nrods, (int)nr->min);
    assert_false(a & TUI_ACT_RESTART);

    const bac_param *nl = bac_param_find("nlambda");
    select_control(&s, TUI_CTL_NLAMBDA);
    hold(&s, TUI_KEY_PPAGE, 400);
    ASSERT_ABS(s.scene.nlambda, nl->max, 1e-12);
    hold(&s, TUI_KEY_NPAGE, 500);
    ASSERT_ABS(s.scene.nlambda, nl->min, 1e-12);

    /* aspect (0, 1000]: never 0 or below, whatever the scene refuses */
    select_control(&s, TUI_CTL_ASPECT);
    hold(&s, TUI_KEY_NPAGE, 50);
    hold(&s, TUI_KEY_LEFT, 200);
    assert_true(bac_rods_of(&s.scene)->aspect > 0);
    bac_err err;
    assert_int_equal(bac_scene_layout(&s.scene, NULL, &err), BAC_OK);

    tui_control_text t;
    tui_describe(&s, TUI_CTL_AMPLITUDE, &t);
    assert_string_equal(t.unit, "L_r");
    assert_string_equal(t.range, "[0, 1)");
    tui_describe(&s, TUI_CTL_NRODS, &t);
    assert_string_equal(t.range, "[2, 1000]");
    tui_describe(&s, TUI_CTL_ASPECT, &t);
    assert_string_equal(t.range, "(0, 1000]");
}

static void test_home_restores_default(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    select_control(&s, TUI_CTL_NRODS);
    hold(&s, TUI_KEY_RIGHT, 3);
    assert_int_equal(s.scene.nrods, 19);
    unsigned a = tui_handle_key(&s, TUI_KEY_HOME);
    assert_true(a & TUI_ACT_RESTART);
    assert_int_equal(s.scene.nrods, (int)bac_param_find("nrods")->def);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_HOME), TUI_ACT_NONE);
}

static void test_quality_cycles(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    select_control(&s, TUI_CTL_QUALITY);
    const char *want[] = {"fine", "preview", "standard", "fine"};
    tui_control_text t;
    tui_describe(&s, TUI_CTL_QUALITY, &t);
    assert_string_equal(t.value, "standard");
    for (int i = 0; i < 4; i++) {
        unsigned a = tui_handle_key(&s, TUI_KEY_RIGHT);
        assert_true(a & TUI_ACT_RESTART);
        tui_describe(&s, TUI_CTL_QUALITY, &t);
        assert_string_equal(t.value, want[i]);
    }
    tui_handle_key(&s, TUI_KEY_LEFT);
    tui_describe(&s, TUI_CTL_QUALITY, &t);
    assert_string_equal(t.value, "standard");
    assert_int_equal(s.scene.quality, BAC_QUALITY_STANDARD);
}

static void test_speed_no_restart(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    select_control(&s, TUI_CTL_SPEED);
    assert_true(tui_speed_value(s.speed) == 60);
    unsigned a = tui_handle_key(&s, TUI_KEY_RIGHT);
    assert_true(a & TUI_ACT_SPEED);
    assert_false(a & TUI_ACT_RESTART);
    assert_true(tui_speed_value(s.speed) > 60);
    hold(&s, TUI_KEY_RIGHT, 20);
    assert_true(tui_speed_value(s.speed) == 0); /* as fast as possible */
    tui_control_text t;
    tui_describe(&s, TUI_CTL_SPEED, &t);
    assert_string_equal(t.value, "max");
    assert_string_equal(t.unit, "");
    tui_handle_key(&s, TUI_KEY_LEFT);
    tui_describe(&s, TUI_CTL_SPEED, &t);
    assert_string_equal(t.value, "1000");
    assert_string_equal(t.unit, "steps/s");
    assert_int_equal(tui_speed_index(0), tui_speed_count() - 1);
    assert_true(tui_speed_value(tui_speed_index(30)) == 30);
}

static void test_actions(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    assert_int_equal(tui_handle_key(&s, ' '), TUI_ACT_PAUSE | TUI_ACT_REDRAW);
    assert_true(s.paused);
    assert_int_equal(tui_handle_key(&s, '.'), TUI_ACT_STEP);
    assert_true(s.paused);
    tui_handle_key(&s, ' ');
    assert_false(s.paused);
    /* a step while running pauses too */
    assert_int_equal(tui_handle_key(&s, '.'), TUI_ACT_STEP | TUI_ACT_PAUSE | TUI_ACT_REDRAW);
    assert_true(s.paused);
    assert_int_equal(tui_handle_key(&s, 'w'), TUI_ACT_WRITE);
    assert_int_equal(tui_handle_key(&s, 'r'), TUI_ACT_RESTART | TUI_ACT_REDRAW);
    assert_int_equal(tui_handle_key(&s, 'q'), TUI_ACT_QUIT);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_CTRL_C), TUI_ACT_QUIT);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_RESIZE), TUI_ACT_REDRAW);
    assert_int_equal(tui_handle_key(&s, 'x'), TUI_ACT_NONE);

    /* help opens; the next key closes it and does nothing else */
    assert_int_equal(tui_handle_key(&s, '?'), TUI_ACT_HELP | TUI_ACT_REDRAW);
    assert_true(s.help);
    double nl = s.scene.nlambda;
    assert_int_equal(tui_handle_key(&s, TUI_KEY_RIGHT), TUI_ACT_HELP | TUI_ACT_REDRAW);
    assert_false(s.help);
    assert_true(s.scene.nlambda == nl);
    /* q quits even from the help */
    tui_handle_key(&s, '?');
    assert_int_equal(tui_handle_key(&s, 'q'), TUI_ACT_QUIT);

    /* selection wraps */
    tui_state t;
    fresh(&t);
    assert_int_equal(tui_handle_key(&t, TUI_KEY_UP), TUI_ACT_REDRAW);
    assert_int_equal(t.selected, TUI_NCTL - 1);
    tui_handle_key(&t, TUI_KEY_DOWN);
    assert_int_equal(t.selected, 0);
}

/* The mouse: a click on a control row selects it, the wheel changes it like
 * Right and Left; clicks elsewhere do nothing. */
/* g asks for a picture of the current instant, and changes nothing else. */
static void test_render_key(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    tui_state s;
    tui_state_init(&s, &sc);
    assert_int_equal(tui_handle_key(&s, 'g'), TUI_ACT_RENDER);
    assert_int_equal(tui_handle_key(&s, 'G'), TUI_ACT_RENDER);
    assert_true(s.scene.nlambda == sc.nlambda);
}

static void test_mouse(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    tui_state s;
    tui_state_init(&s, &sc);
    assert_int_equal(tui_handle_click(&s, -1, 0), TUI_ACT_NONE);
    assert_int_equal(tui_handle_click(&s, TUI_NCTL, 1), TUI_ACT_NONE);
    unsigned act = tui_handle_click(&s, TUI_CTL_NRODS, 0);
    assert_int_equal(s.selected, TUI_CTL_NRODS);
    assert_true(act & TUI_ACT_REDRAW);
    assert_false(act & TUI_ACT_RESTART);
    act = tui_handle_click(&s, TUI_CTL_NRODS, 1);
    assert_true(act & TUI_ACT_RESTART);
    assert_int_equal(s.scene.nrods, 17);
    act = tui_handle_click(&s, TUI_CTL_NRODS, -1);
    assert_int_equal(s.scene.nrods, 16);
}

/* a toggles the anchored scene: wall on, a restart; the gap moves only
 * with the wall on, is kept while it is off and comes back with it; the
 * scene the key leaves is always one the model accepts (a gap without the
 * wall is refused by the scene). */
static void test_wall_key(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    bac_scene def = s.scene;
    assert_int_equal(s.scene.wall, 0);
    /* the gap without the wall: refused, saying how to get the wall */
    select_control(&s, TUI_CTL_GAP);
    tui_control_text t;
    tui_describe(&s, TUI_CTL_GAP, &t);
    assert_string_equal(t.value, "off");
    assert_int_equal(tui_handle_key(&s, TUI_KEY_RIGHT), TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "press a"));
    assert_true(bac_scene_get(&s.scene, "wall-gap") == 0.0);

    unsigned a = tui_handle_key(&s, 'a');
    assert_int_equal(a, TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW);
    assert_int_equal(s.scene.wall, 1);
    bac_err err;
    bac_body b;
    assert_int_equal(bac_body_init(&b, &s.scene, &err), BAC_OK);
    assert_non_null(bac_body_constraint(&b)); /* held: the anchored kind */
    bac_body_free(&b);
    /* now the gap moves (fine step 0.05 h) and restarts */
    a = tui_handle_key(&s, TUI_KEY_RIGHT);
    assert_true(a & TUI_ACT_RESTART);
    ASSERT_ABS(bac_scene_get(&s.scene, "wall-gap"), 0.05, 1e-15);
    tui_describe(&s, TUI_CTL_GAP, &t);
    assert_string_equal(t.value, "0.05");
    assert_string_equal(t.unit, "h");
    assert_string_equal(t.range, "[0, 100]");
    tui_handle_key(&s, 'L'); /* coarse: 0.55 */
    ASSERT_ABS(bac_scene_get(&s.scene, "wall-gap"), 0.55, 1e-12);

    /* off: the scene is the free colony again, bitwise the default; the gap
     * is kept for the next a */
    a = tui_handle_key(&s, 'A');
    assert_true(a & TUI_ACT_RESTART);
    assert_int_equal(s.scene.wall, 0);
    assert_true(bac_scene_get(&s.scene, "wall-gap") == 0.0);
    assert_memory_equal(&s.scene, &def, sizeof def);
    assert_int_equal(bac_scene_layout(&s.scene, NULL, &err), BAC_OK);
    assert_true(tui_handle_key(&s, 'a') & TUI_ACT_RESTART);
    ASSERT_ABS(bac_scene_get(&s.scene, "wall-gap"), 0.55, 1e-12);
    /* Home: the gap's default, touching the wall */
    assert_true(tui_handle_key(&s, TUI_KEY_HOME) & TUI_ACT_RESTART);
    assert_true(bac_scene_get(&s.scene, "wall-gap") == 0.0);
    assert_int_equal(s.scene.wall, 1);
}

static void test_evolve_keys(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    assert_int_equal(s.evolve, 0);
    assert_true(s.height == TUI_EVO_HEIGHT);
    assert_int_equal(tui_handle_key(&s, 'v'), TUI_ACT_NONE); /* the period explorer: no view */
    /* in from the anchored scene: the wall goes off, its gap kept for a */
    tui_handle_key(&s, 'a');
    select_control(&s, TUI_CTL_GAP);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    assert_int_equal(tui_handle_key(&s, 'e'), TUI_ACT_MODE | TUI_ACT_RESTART | TUI_ACT_REDRAW);
    assert_int_equal(s.evolve, 1);
    assert_int_equal(s.scene.wall, 0);
    assert_true(bac_scene_get(&s.scene, "wall-gap") == 0.0);
    ASSERT_ABS(s.wall_gap, 0.05, 1e-15);
    tui_control_text t;
    tui_describe(&s, TUI_CTL_GAP, &t);
    assert_string_equal(t.label, "z0");
    assert_string_equal(t.value, "1");
    assert_string_equal(t.unit, "L_c");
    assert_string_equal(t.range, "[0.1, 10]");
    tui_describe(&s, TUI_CTL_SPEED, &t);
    assert_string_equal(t.unit, "frames/s");
    /* z0: fine 0.1, coarse 1, the decimal shown; each a restart */
    assert_int_equal(tui_handle_key(&s, TUI_KEY_RIGHT),
                     TUI_ACT_PARAM | TUI_ACT_RESTART | TUI_ACT_REDRAW);
    assert_true(s.height == 1.1);
    assert_true(tui_handle_key(&s, 'L') & TUI_ACT_RESTART);
    assert_true(s.height == 2.1);
    tui_describe(&s, TUI_CTL_GAP, &t);
    assert_string_equal(t.value, "2.1");
    assert_true(tui_handle_key(&s, TUI_KEY_HOME) & TUI_ACT_RESTART);
    assert_true(s.height == TUI_EVO_HEIGHT);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_HOME), TUI_ACT_NONE);
    for (int i = 0; i < 3; i++)
        tui_handle_key(&s, 'H');
    assert_true(s.height == TUI_EVO_HEIGHT_MIN);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_LEFT), TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "bottom of its range"));
    /* the scene's sliders restart it too */
    select_control(&s, TUI_CTL_NLAMBDA);
    assert_true(tui_handle_key(&s, TUI_KEY_RIGHT) & TUI_ACT_RESTART);
    /* a, w, g: the period explorer's, refused here; v turns the view */
    const int refused[] = {'a', 'w', 'g', 'A'};
    for (int i = 0; i < 4; i++) {
        assert_int_equal(tui_handle_key(&s, refused[i]), TUI_ACT_REDRAW);
        assert_non_null(strstr(s.message, "not in the evolve mode"));
    }
    assert_int_equal(s.scene.wall, 0);
    assert_int_equal(tui_handle_key(&s, 'v'), TUI_ACT_REDRAW);
    assert_int_equal(s.view_top, 1);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_UP), TUI_ACT_REDRAW); /* keys past 127 */
    /* out again: the gap's row is the gap's */
    assert_true(tui_handle_key(&s, 'e') & TUI_ACT_MODE);
    assert_int_equal(s.evolve, 0);
    tui_describe(&s, TUI_CTL_GAP, &t);
    assert_string_equal(t.label, "gap");
    assert_string_equal(t.value, "off");
}

/* The summary of an anchored scene says what it pumps: Q_mean first (the
 * live period's, which is bac_period_compute's, test_live), Q_amplitude,
 * epsilon, P_swim, the anchor, and Q(t) now; before the first period only
 * Q(t). The free colony's rows are the swimming ones. A real bac_live of a
 * small scene, stepped here, no terminal. */
/* Issue 21, item 12: in the explorer too, a colony of 2 rods (which does
 * not swim) shows U_swim, U1_swim, U2_swim and eta as 0 (round-off), not
 * as noise with a sign; the default scene's numbers stay numbers. */
static void test_summary_roundoff(void **state)
{
    (void)state;
    for (int c = 0; c < 2; c++) {
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.quality = BAC_QUALITY_PREVIEW;
        sc.nrods = c == 0 ? 2 : 16;
        bac_err err;
        bac_live *l = bac_live_new(&sc, NULL, &err);
        assert_non_null(l);
        bac_live_state st;
        do {
            assert_int_equal(bac_live_step(l, &err), BAC_OK);
            bac_live_get(l, &st);
        } while (!st.have_period);
        tui_row rows[8];
        int n = tui_summary_rows(&st, rows, 8);
        assert_int_equal(n, 6);
        for (int i = 0; i < n; i++) {
            int noise = c == 0 && strcmp(rows[i].name, "Omega_max") &&
                        strcmp(rows[i].name, "dtheta");
            if (noise)
                assert_string_equal(rows[i].zero_by, "round-off");
            else
                assert_null(rows[i].zero_by);
        }
        bac_live_free(l);
    }
}

static void test_summary_anchored(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    s.scene.nrods = 5;
    bac_rods_of(&s.scene)->aspect = 4.0;
    s.scene.samples = 16;
    assert_true(tui_handle_key(&s, 'a') & TUI_ACT_RESTART);
    bac_err err;
    bac_live *l = bac_live_new(&s.scene, NULL, &err);
    assert_non_null(l);
    bac_live_state st;
    tui_row rows[8];
    assert_int_equal(bac_live_step(l, &err), BAC_OK);
    bac_live_get(l, &st);
    assert_true(st.held && !st.have_period);
    assert_int_equal(tui_summary_rows(&st, rows, 8), 1);
    assert_string_equal(rows[0].name, "Q(t)");
    assert_true(rows[0].value == bac_live_q(l)[0]);
    for (int k = 1; k < 16; k++)
        assert_int_equal(bac_live_step(l, &err), BAC_OK);
    bac_live_get(l, &st);
    const bac_period *p = bac_live_period(l);
    assert_non_null(p);
    int n = tui_summary_rows(&st, rows, 8);
    assert_int_equal(n, 6);
    const char *want[] = {"Q_mean", "Q_amp", "epsilon", "P_swim", "F_anchor", "Q(t)"};
    const double val[] = {p->Q_mean, p->Q_amplitude, p->epsilon, p->P_swim, p->F_anchor_max,
                          p->Q[15]};
    for (int i = 0; i < n; i++) {
        assert_string_equal(rows[i].name, want[i]);
        assert_true(rows[i].value == val[i]);
        assert_null(strstr(rows[i].name, "U_swim"));
    }
    assert_true(rows[0].bold);
    assert_int_equal(tui_summary_rows(&st, rows, 2), 2); /* cap */
    bac_live_free(l);

    /* the free colony: U_swim first */
    assert_true(tui_handle_key(&s, 'a') & TUI_ACT_RESTART);
    l = bac_live_new(&s.scene, NULL, &err);
    assert_non_null(l);
    for (int k = 0; k < 16; k++)
        assert_int_equal(bac_live_step(l, &err), BAC_OK);
    bac_live_get(l, &st);
    assert_false(st.held);
    assert_int_equal(tui_summary_rows(&st, rows, 8), 6);
    assert_string_equal(rows[0].name, "U_swim");
    assert_true(rows[0].value == bac_live_period(l)->U_swim);
    bac_live_free(l);
}

/* Sliding data (law table, tui --sliding FILE): N_lambda, alpha, c2 and
 * p2 are shown unused and refuse to move, N and L_r/h are fixed by the
 * data (Right and Home refused, the scene unchanged, the message names the
 * file); quality and the wall still work; the controls' title names the
 * law and the file. Before: N moved, and the rebuild failed on the data's
 * columns ("no scene"); N_lambda moved and did nothing. */
static int same_sliding(const bac_scene *a, const bac_scene *b)
{
    const bac_sliding_params *sa = bac_sliding_of(a), *sb = bac_sliding_of(b);
    return a->nlambda == b->nlambda && sa->amplitude == sb->amplitude && a->nrods == b->nrods &&
           bac_rods_of(a)->aspect == bac_rods_of(b)->aspect && sa->sliding_law == sb->sliding_law &&
           sa->sliding_table == sb->sliding_table &&
           !memcmp(bac_scene_waveform(a), bac_scene_waveform(b), sizeof *bac_scene_waveform(a));
}

static void test_sliding_data(void **state)
{
    (void)state;
    double t[4] = {0, 0.25, 0.5, 0.75}, L[4 * 15];
    for (int j = 0; j < 4; j++)
        for (int n = 0; n < 15; n++)
            L[j * 15 + n] = 0.5 * (j == 1 ? 1 : j == 3 ? -1 : 0);
    bac_sliding_data tab = {.rows = 4, .interfaces = 15, .t = t, .L = L};
    snprintf(tab.source, sizeof tab.source, "best_sliding.csv");
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_sliding_of(&sc)->sliding_table = &tab;
    bac_sliding_of(&sc)->sliding_law = bac_sliding_kind_find("table");
    tui_state s;
    tui_state_init(&s, &sc);
    char law[128];
    tui_law_text(&s, law, sizeof law);
    assert_string_equal(law, "table (best_sliding.csv)");
    tui_control_text tx;
    const int unused[] = {TUI_CTL_NLAMBDA, TUI_CTL_AMPLITUDE, TUI_CTL_HARM2, TUI_CTL_PHASE2};
    for (int i = 0; i < 4; i++) {
        tui_describe(&s, unused[i], &tx);
        assert_string_equal(tx.value, "-");
        assert_string_equal(tx.range, "unused (table)");
        assert_true(tx.inactive);
        select_control(&s, unused[i]);
        assert_int_equal(tui_handle_key(&s, TUI_KEY_RIGHT), TUI_ACT_REDRAW);
        assert_non_null(strstr(s.message, "is unused: best_sliding.csv"));
        assert_int_equal(tui_handle_key(&s, TUI_KEY_HOME), TUI_ACT_REDRAW);
        assert_true(same_sliding(&s.scene, &sc));
    }
    select_control(&s, TUI_CTL_NRODS);
    tui_describe(&s, TUI_CTL_NRODS, &tx);
    assert_string_equal(tx.value, "16");
    assert_string_equal(tx.range, "fixed by data");
    assert_false(tx.inactive);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_RIGHT), TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "N = 16 is fixed by best_sliding.csv (L1..L15)"));
    assert_int_equal(tui_handle_click(&s, TUI_CTL_NRODS, -1), TUI_ACT_REDRAW); /* the wheel */
    assert_int_equal(s.scene.nrods, 16);
    select_control(&s, TUI_CTL_ASPECT);
    assert_int_equal(tui_handle_key(&s, TUI_KEY_LEFT), TUI_ACT_REDRAW);
    assert_non_null(strstr(s.message, "L_r/h = 8.7 is fixed"));
    assert_true(same_sliding(&s.scene, &sc));
    /* what the data leave free still moves */
    select_control(&s, TUI_CTL_QUALITY);
    assert_true(tui_handle_key(&s, TUI_KEY_RIGHT) & TUI_ACT_RESTART);
    assert_true(tui_handle_key(&s, 'a') & TUI_ACT_RESTART);
    assert_int_equal(s.scene.wall, 1);
    /* another law than the default is named; the default is not */
    tui_state d;
    fresh(&d);
    tui_law_text(&d, law, sizeof law);
    assert_string_equal(law, "");
    bac_sliding_of(&d.scene)->sliding_law = bac_sliding_kind_find("tapered");
    tui_law_text(&d, law, sizeof law);
    assert_string_equal(law, "law tapered");
    tui_describe(&d, TUI_CTL_NLAMBDA, &tx);
    assert_false(tx.inactive);
}

/* A `bacillaria run ...` command's flags applied to the defaults, as the
 * option parser applies them (--name value, --name=value, --name alone). */
static void scene_of_command(const char *cmd, bac_scene *out)
{
    bac_scene_defaults(out);
    const char *head = "bacillaria run";
    assert_int_equal(strncmp(cmd, head, strlen(head)), 0);
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", cmd + strlen(head));
    char *save = NULL, *tok = strtok_r(buf, " ", &save);
    while (tok) {
        assert_int_equal(strncmp(tok, "--", 2), 0);
        char *name = tok + 2, *eq = strchr(name, '='), *val = NULL;
        if (eq)
            *eq = '\0', val = eq + 1;
        const bac_param *p = bac_param_find(name);
        if (!p)
            print_error("no parameter --%s in '%s'\n", name, cmd);
        assert_non_null(p);
        if (!eq && !p->bare)
            val = strtok_r(NULL, " ", &save);
        bac_err err;
        if (bac_scene_set(out, p, val, &err) != BAC_OK)
            print_error("--%s %s: %s\n", name, val ? val : "", err.msg);
        tok = strtok_r(NULL, " ", &save);
    }
}

/* The parameters of a and b, bitwise (the waveform by its terms). */
static void assert_same_scene(const bac_scene *a, const bac_scene *b)
{
    size_t n;
    const bac_param *ps = bac_params(&n);
    for (size_t i = 0; i < n; i++) {
        const char *x = (const char *)a + ps[i].offset, *y = (const char *)b + ps[i].offset;
        size_t size = ps[i].type == BAC_PARAM_INT      ? sizeof(int)
                      : ps[i].type == BAC_PARAM_DOUBLE ? sizeof(double)
                                                       : sizeof(bac_waveform);
        if (memcmp(x, y, size)) {
            print_error("parameter %s differs\n", ps[i].name);
            fail();
        }
    }
}

/* Issue 20, section 5: c2 raised from 0.1 by Right is the double 0.15
 * (--waveform ...,2:0.15:0 reads the same), shown "0.15", written "0.15"
 * in the waveform, and the waveform text parses back to the scene run. */
static void test_harmonic_shortest(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    assert_int_equal(bac_waveform_parse("1:1:0,2:0.1:0", bac_scene_waveform(&sc), NULL), BAC_OK);
    bac_sliding_of(&sc)->amplitude = 0.5; /* room for c2 = 0.4 (at 0.84 the cells would part) */
    tui_state s;
    tui_state_init(&s, &sc);
    select_control(&s, TUI_CTL_HARM2);
    assert_true(tui_handle_key(&s, TUI_KEY_RIGHT) & TUI_ACT_RESTART);
    assert_true(bac_scene_waveform(&s.scene)->c[1] == strtod("0.15", NULL));
    tui_control_text t;
    tui_describe(&s, TUI_CTL_HARM2, &t);
    assert_string_equal(t.value, "0.15");
    char w[256];
    bac_waveform_format(bac_scene_waveform(&s.scene), w, sizeof w);
    assert_string_equal(w, "1:1:0,2:0.15:0");
    bac_waveform back;
    assert_int_equal(bac_waveform_parse(w, &back, NULL), BAC_OK);
    assert_memory_equal(&back, bac_scene_waveform(&s.scene), sizeof back);
    /* a coarse step and back: the decimal grid, not 0.15 + 0.25 - 0.25 */
    tui_handle_key(&s, TUI_KEY_PPAGE);
    tui_describe(&s, TUI_CTL_HARM2, &t);
    assert_string_equal(t.value, "0.4");
    tui_handle_key(&s, TUI_KEY_NPAGE);
    assert_true(bac_scene_waveform(&s.scene)->c[1] == 0.15);
}

/* Issue 20, section 5: the command 'w' records is `bacillaria run` with
 * the flags of the scene on screen, in the shortest exact form; read back
 * as run reads it, it is the same scene, bitwise, after any walk of the
 * sliders (every control, fine and coarse steps, the wall on and off). */
static void test_run_command_reproduces(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    char *cmd = tui_run_command(&s.scene, NULL);
    assert_non_null(cmd);
    assert_string_equal(cmd, "bacillaria run"); /* the defaults: no flag */
    free(cmd);

    select_control(&s, TUI_CTL_HARM2);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    tui_handle_key(&s, 'a');
    select_control(&s, TUI_CTL_GAP);
    tui_handle_key(&s, TUI_KEY_RIGHT);
    cmd = tui_run_command(&s.scene, NULL);
    assert_string_equal(cmd, "bacillaria run --waveform 1:1:0,2:0.15:0 --wall --wall-gap 0.05");
    free(cmd);

    /* a pseudo-random walk (a fixed LCG: the same walk every run) */
    static const int keys[] = {TUI_KEY_RIGHT, TUI_KEY_LEFT, TUI_KEY_PPAGE, TUI_KEY_NPAGE,
                               TUI_KEY_DOWN, TUI_KEY_DOWN, TUI_KEY_UP, 'a'};
    unsigned long x = 12345;
    int checked = 0;
    for (int i = 0; i < 400; i++) {
        x = x * 6364136223846793005ul + 1442695040888963407ul;
        int key = keys[(x >> 33) % (sizeof keys / sizeof keys[0])];
        if (key == 'a' && (x >> 40) % 4) /* the wall less often */
            key = TUI_KEY_RIGHT;
        tui_handle_key(&s, key);
        if (i % 10)
            continue;
        cmd = tui_run_command(&s.scene, NULL);
        assert_non_null(cmd);
        bac_scene back;
        scene_of_command(cmd, &back);
        assert_same_scene(&back, &s.scene);
        /* no number printed with round-off digits */
        assert_null(strstr(cmd, "0000000"));
        assert_null(strstr(cmd, "9999999"));
        free(cmd);
        checked++;
    }
    assert_true(checked == 40);

    /* the sliding data's flags go after the scene's */
    cmd = tui_run_command(&s.scene, "--sliding g/best_sliding.csv");
    assert_non_null(strstr(cmd, " --sliding g/best_sliding.csv"));
    free(cmd);
}

/* Issue 20, section 5: the hint line of c2 says what it does in the scene
 * on screen: the free colony turns; the anchored one cannot, it pumps. */
static void test_harmonic_hint(void **state)
{
    (void)state;
    tui_state s;
    fresh(&s);
    tui_control_text t;
    tui_describe(&s, TUI_CTL_HARM2, &t);
    assert_non_null(strstr(t.help, "the colony turns"));
    tui_handle_key(&s, 'a');
    assert_true(s.scene.wall);
    tui_describe(&s, TUI_CTL_HARM2, &t);
    assert_null(strstr(t.help, "turn"));
    assert_non_null(strstr(t.help, "pumps"));
}

/* A snapshot with messages 1..n posted ("message 1", ...). */
static void post(tui_snapshot *sn, unsigned long n)
{
    for (unsigned long i = sn->message_seq + 1; i <= n; i++)
        snprintf(sn->messages[(i - 1) % TUI_MESSAGE_KEEP], TUI_MESSAGE_LEN, "message %lu", i);
    sn->message_seq = n;
}

/* Issue 20, section 5: the g message is not overwritten at once by the
 * next one. Two results that come together (a render, then the write that
 * waited for it) are each on the line for TUI_MESSAGE_MIN seconds, the
 * last for TUI_MESSAGE_HOLD; with another job in hand the last gives way
 * after TUI_MESSAGE_MIN; results that dropped out of the ring are skipped. */
static void test_message_line(void **state)
{
    (void)state;
    static tui_snapshot sn; /* large: static */
    memset(&sn, 0, sizeof sn);
    tui_message_line m = {0};
    assert_null(tui_message_pick(&m, &sn, 0.0));
    post(&sn, 2); /* "rendered ...", then "wrote ..." in the same frame */
    assert_string_equal(tui_message_pick(&m, &sn, 1.0), "message 1");
    assert_string_equal(tui_message_pick(&m, &sn, 1.0 + 0.9 * TUI_MESSAGE_MIN), "message 1");
    assert_string_equal(tui_message_pick(&m, &sn, 1.0 + TUI_MESSAGE_MIN), "message 2");
    double t2 = 1.0 + TUI_MESSAGE_MIN;
    assert_string_equal(tui_message_pick(&m, &sn, t2 + 0.9 * TUI_MESSAGE_HOLD), "message 2");
    assert_null(tui_message_pick(&m, &sn, t2 + TUI_MESSAGE_HOLD));
    /* a new one at once, although the last went off only now */
    post(&sn, 3);
    double t3 = t2 + TUI_MESSAGE_HOLD + 0.05;
    assert_string_equal(tui_message_pick(&m, &sn, t3), "message 3");
    /* a job in hand: the line shows it after the minimum */
    sn.jobs = TUI_JOB_RENDER;
    assert_string_equal(tui_message_pick(&m, &sn, t3 + 0.5 * TUI_MESSAGE_MIN), "message 3");
    assert_null(tui_message_pick(&m, &sn, t3 + TUI_MESSAGE_MIN));
    sn.jobs = 0;
    /* more than the ring keeps: the oldest still kept comes next */
    post(&sn, 3 + TUI_MESSAGE_KEEP + 2);
    double t4 = t3 + 2 * TUI_MESSAGE_MIN;
    char want[32];
    snprintf(want, sizeof want, "message %d", 3 + 2 + 1);
    assert_string_equal(tui_message_pick(&m, &sn, t4), want);
    assert_null(tui_snapshot_message(&sn, 3));
    assert_null(tui_snapshot_message(&sn, 0));
    assert_null(tui_snapshot_message(&sn, sn.message_seq + 1));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mouse),
        cmocka_unit_test(test_render_key),
        cmocka_unit_test(test_nlambda_step_restarts),
        cmocka_unit_test(test_aspect_stays_exact),
        cmocka_unit_test(test_clamp_to_table),
        cmocka_unit_test(test_home_restores_default),
        cmocka_unit_test(test_quality_cycles),
        cmocka_unit_test(test_speed_no_restart),
        cmocka_unit_test(test_actions),
        cmocka_unit_test(test_second_harmonic),
        cmocka_unit_test(test_wall_key),
        cmocka_unit_test(test_evolve_keys),
        cmocka_unit_test(test_summary_anchored),
        cmocka_unit_test(test_summary_roundoff),
        cmocka_unit_test(test_sliding_data),
        cmocka_unit_test(test_harmonic_shortest),
        cmocka_unit_test(test_run_command_reproduces),
        cmocka_unit_test(test_harmonic_hint),
        cmocka_unit_test(test_message_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

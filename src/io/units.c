/*
 * units.c: the --units text and the SI factors; see units.h.
 *
 * The text is strict: three KEY=VALUE items separated by commas, each key
 * once, each value one positive finite number (bac_parse_double, so "1e-3"
 * and " 1e-3 " but not "1e-3Pa", "inf" or "0x"); anything else is one line
 * naming the key or the text at fault, never a guess.
 */
#include "io/units.h"
#include "io/text.h"

#include <ctype.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "model/scene.h"

#define WANT "want mu=PA_S,h=M,period=S"

static const struct {
    const char *key;
    const char *unit;
    size_t offset;
} keys[] = {
    {"mu", "Pa s", offsetof(bac_units, mu)},
    {"h", "m", offsetof(bac_units, h)},
    {"period", "s", offsetof(bac_units, period)},
};
enum { NKEYS = sizeof keys / sizeof keys[0] };

bac_status bac_units_parse(const char *text, const char *what, bac_units *out,
                           bac_err *err)
{
    char buf[512];
    if (!what)
        what = "units";
    if (!text)
        text = "";
    if (strlen(text) >= sizeof buf)
        return bac_fail(err, BAC_EINPUT, "%s: too long (%zu characters); " WANT, what,
                        strlen(text));
    strcpy(buf, text);
    if (!*bac_text_trim(buf))
        return bac_fail(err, BAC_EINPUT, "%s: empty; " WANT, what);

    bac_units u = {0};
    int given[NKEYS] = {0};
    char *item = buf;
    for (;;) {
        char *comma = strchr(item, ',');
        if (comma)
            *comma = '\0';
        char *eq = strchr(item, '=');
        char *key = bac_text_trim(item);
        if (!*key)
            return bac_fail(err, BAC_EINPUT, "%s: empty item in '%.200s'; " WANT, what, text);
        if (!eq)
            return bac_fail(err, BAC_EINPUT, "%s: '%.60s' is not KEY=VALUE; " WANT, what, key);
        *eq = '\0';
        key = bac_text_trim(key);
        int k = 0;
        while (k < NKEYS && strcmp(keys[k].key, key))
            k++;
        if (k == NKEYS)
            return bac_fail(err, BAC_EINPUT, "%s: unknown key '%.60s' (the keys are mu, h, period)",
                            what, key);
        if (given[k])
            return bac_fail(err, BAC_EINPUT, "%s: %s given twice", what, key);
        char name[64];
        snprintf(name, sizeof name, "%s %s", what, key);
        double v;
        bac_status st = bac_parse_double(eq + 1, name, &v, err);
        if (st)
            return st;
        if (!(v > 0))
            return bac_fail(err, BAC_EINPUT, "%s: %s must be > 0 (%s), got %.60s", what, key,
                            keys[k].unit, bac_text_trim(eq + 1));
        *(double *)((char *)&u + keys[k].offset) = v;
        given[k] = 1;
        if (!comma)
            break;
        item = comma + 1;
    }
    for (int k = 0; k < NKEYS; k++)
        if (!given[k])
            return bac_fail(err, BAC_EINPUT, "%s: %s (%s) missing; " WANT, what, keys[k].key,
                            keys[k].unit);
    /* every factor, for any length scale a scene can have (L_c from 2 to
     * 1000 h), inside [1e-150, 1e150]: the program's numbers (|x| < 1e100)
     * times it stay finite and above the doubles' floor, so no SI value
     * becomes inf or 0 (mu=1e300,h=1e300,period=1e-300 printed -inf m/s) */
    static const double lengths[2] = {2.0, 1000.0};
    for (int i = 0; i < 2; i++) {
        const bac_si_scale si = bac_units_scale(&u, lengths[i]);
        const double f[7] = {si.length, si.velocity, si.rate,  si.force,
                             si.moment, si.power,    si.flux};
        static const char *const names[7] = {"L_c", "velocity", "rate", "force",
                                             "moment", "power", "flux"};
        for (int j = 0; j < 7; j++)
            if (!(f[j] >= 1e-150 && f[j] <= 1e150))
                return bac_fail(err, BAC_EINPUT,
                                "%s: the %s unit is %g in SI for L_c = %g h, outside "
                                "[1e-150, 1e150] (mu, h and period too extreme to convert)",
                                what, names[j], f[j], lengths[i]);
    }
    *out = u;
    return BAC_OK;
}

bac_si_scale bac_units_scale(const bac_units *u, double length_h)
{
    const double L = length_h * u->h, T = u->period;
    return (bac_si_scale){
        .length = L,
        .velocity = L / T,
        .rate = 1.0 / T,
        .force = u->mu * L * L / T,
        .moment = u->mu * L * L * L / T,
        .power = u->mu * L * L * L / (T * T),
        .flux = L * L * L / T,
    };
}

/*
 * cmd_calibrate.c: `bacillaria calibrate`, blob rods that behave like the
 * cylinder (docs/model.md section 3, src/model/calibrate.h).
 *
 *   bacillaria calibrate --aspect P [--blobs-per-rod n] [--format text|json]
 *       the layout (default rule, or fitted for the given n_b) and its three
 *       friction errors against the cylinder reference;
 *   bacillaria calibrate --aspect P --scan [--format text|json]
 *       the fit and its errors for every n_b from 2 to 3 P, the residual's
 *       dependence on the resolution;
 *   bacillaria calibrate --table [FILE]
 *       the default layout for p = 2.0, 2.1, ..., 30.0 as CSV, written
 *       atomically to FILE (default assets/calibration_line.csv). That file
 *       documents the rule bac_scene_layout applies; tests/test_calibrate.c
 *       regenerates it and checks the shipped copy.
 */
#include <stddef.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "io/output.h"
#include "model/calibrate.h"
#include "model/scene.h"

#define TABLE_DEFAULT "calibration_line.csv" /* in the working folder, not the source tree */

/* What calibrate's flags set. */
typedef struct {
    double aspect; /* NAN: not given */
    int nb;        /* 0: the default rule */
    int scan, json;
    const char *table; /* NULL: no --table */
} calibrate_settings;

#define S(f) offsetof(calibrate_settings, f)
static const bac_param calibrate_opts[] = {
    {.name = "aspect", .metavar = "P", .type = BAC_PARAM_DOUBLE, .offset = S(aspect),
     .min = BAC_CALIB_P_MIN, .max = BAC_CALIB_P_MAX, .why = "(the cylinder reference)",
     .group = "flags", .help = "aspect ratio, in [2, 30]"},
    {.name = "blobs-per-rod", .metavar = "n", .type = BAC_PARAM_INT, .offset = S(nb), .min = 2,
     .max = 10000,
     .help = "fit for this n_b (>= 2) instead of the default rule:\n"
             "n_b = max(2, ceil(P / 0.55)), or where that line misses\n"
             "by more than 2%, the n_b <= that with the smallest error"},
    {.name = "scan", .type = BAC_PARAM_FLAG, .offset = S(scan),
     .help = "the fit for every n_b from 2 to 3 P"},
    {.name = "format", .type = BAC_PARAM_INT, .offset = S(json), .choices = "text|json",
     .help = "output format (default text)"},
    {.name = "table", .metavar = "[FILE]", .type = BAC_PARAM_STR, .offset = S(table),
     .optional = 1, .bare = TABLE_DEFAULT,
     .help = "write the default layouts for P = 2.0, 2.1, ..., 30.0 as CSV"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd calibrate_cmd = {
    .name = "calibrate",
    .usage = "usage: bacillaria calibrate --aspect P [--blobs-per-rod n] [--scan] [--format "
             "text|json]\n"
             "       bacillaria calibrate --table [FILE]\n\n"
             "Fits the line of blobs (radius a, spacing s, n_b blobs; lengths in h) so a rod\n"
             "has the parallel, perpendicular and rotational friction of the cylinder of\n"
             "aspect P = L_r / h (Tirado et al. 1984, valid 2 <= P <= 30), and prints the\n"
             "three relative errors (blob - cylinder) / cylinder.\n",
    .scene = BAC_CLI_SCENE_NONE,
    .opts = calibrate_opts};

static json_t *calib_json(const bac_calib *c)
{
    json_t *o = json_object();
    json_object_set_new(o, "aspect", json_real(c->aspect));
    json_object_set_new(o, "blobs_per_rod", json_integer(c->layout.blobs_per_rod));
    json_object_set_new(o, "blob_radius", json_real(c->layout.blob_radius));
    json_object_set_new(o, "blob_spacing", json_real(c->layout.blob_spacing));
    json_object_set_new(o, "err_par", json_real(c->err_par));
    json_object_set_new(o, "err_perp", json_real(c->err_perp));
    json_object_set_new(o, "err_rot", json_real(c->err_rot));
    return o;
}

static void print_calib(const bac_calib *c)
{
    printf("%6.3f %5d  %.9f  %.9f  %+.3e  %+.3e  %+.3e  %.3e\n", c->aspect,
           c->layout.blobs_per_rod, c->layout.blob_radius, c->layout.blob_spacing, c->err_par,
           c->err_perp, c->err_rot, bac_calib_max_error(c));
}

static const char *HEADER = "   P    n_b  a (h)        s (h)        err_par     err_perp    "
                            "err_rot     max|err|\n";

/* The table as CSV text (malloc'd). */
static char *table_csv(bac_err *err, bac_status *st)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f) {
        *st = bac_fail(err, BAC_ENOMEM, "calibrate: out of memory");
        return NULL;
    }
    fprintf(f, "# bacillaria calibrate --table: default line-of-blobs layout per aspect ratio\n"
               "# p = L_r/h; blob_radius, blob_spacing in h; err_* = (blob - cylinder) / "
               "cylinder friction,\n"
               "# cylinder of Tirado, Lopez Martinez & Garcia de la Torre, J. Chem. Phys. 81, "
               "2047 (1984).\n"
               "aspect,blobs_per_rod,blob_radius,blob_spacing,err_par,err_perp,err_rot\n");
    *st = BAC_OK;
    /* a bar: a fit's cost grows with the rod's blobs, about P / 0.55 */
    double sizes[281];
    for (int ip = 20; ip <= 300; ip++)
        sizes[ip - 20] = ip / 10.0;
    bac_cli_bar bar;
    bac_cli_bar_begin(&bar, "aspect ratios", 281, sizes);
    for (int ip = 20; ip <= 300 && !*st; ip++) {
        bac_calib c;
        if ((*st = bac_calibrate_default(ip / 10.0, &c, err)))
            break;
        fprintf(f, "%.1f,%d,%.12f,%.12f,%.12e,%.12e,%.12e\n", c.aspect, c.layout.blobs_per_rod,
                c.layout.blob_radius, c.layout.blob_spacing, c.err_par, c.err_perp, c.err_rot);
        bac_cli_bar_step(&bar, ip - 20, -1.0);
    }
    bac_cli_bar_end(&bar);
    fclose(f);
    if (*st) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* --table: the CSV written atomically to path; 0 or the exit status. */
static int write_table(const char *cmd, const char *path)
{
    char dir[4096], msg[BAC_ERR_LEN + 128];
    bac_err err;
    bac_status st;
    const char *name = bac_cli_split_path(path, dir, sizeof dir);
    if (!*name) {
        snprintf(msg, sizeof msg, "--table needs a file name, got '%s'", path);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if ((st = bac_out_check_dir(dir, &err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    char *csv = table_csv(&err, &st);
    if (!csv)
        return bac_cli_error(cmd, st, err.msg);
    st = bac_out_write_atomic(dir, name, csv, strlen(csv), &err);
    free(csv);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    printf("wrote %s (aspect 2.0 to 30.0 in steps of 0.1)\n", path);
    return BAC_EXIT_OK;
}

static void print_json(json_t *j)
{
    char *t = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    if (t)
        printf("%s\n", t);
    free(t);
    json_decref(j);
}

/* --scan: the fit and its errors for every n_b from 2 to 3 P. */
static int scan(const char *cmd, double p, int json)
{
    bac_err err;
    bac_status st;
    json_t *arr = json_array();
    if (!json)
        printf("%s", HEADER);
    int last = (int)ceil(3 * p);
    double size[92]; /* n_b = 2 .. 3 P <= 90 */
    for (int n = 2; n <= last && n - 2 < 92; n++)
        size[n - 2] = n;
    bac_cli_bar bar;
    bac_cli_bar_begin(&bar, "layouts", last - 1, size);
    for (int n = 2; n <= last; n++) {
        bac_calib cb;
        if ((st = bac_calibrate_line(p, n, NULL, &cb, &err))) {
            bac_cli_bar_end(&bar);
            json_decref(arr);
            return bac_cli_error(cmd, st, err.msg);
        }
        bac_cli_bar_step(&bar, n - 2, -1.0);
        if (json)
            json_array_append_new(arr, calib_json(&cb));
        else
            print_calib(&cb);
    }
    bac_cli_bar_end(&bar);
    if (json)
        print_json(arr);
    else
        json_decref(arr);
    return BAC_EXIT_OK;
}

int bac_cmd_calibrate(int argc, char **argv)
{
    const char *cmd = "calibrate";
    calibrate_settings cs = {.aspect = NAN};
    int status = bac_cli_parse(&calibrate_cmd, argc, argv, &cs, NULL);
    if (status != BAC_CLI_GO)
        return status;
    if (cs.table)
        return write_table(cmd, cs.table);
    if (isnan(cs.aspect)) {
        bac_cli_help(&calibrate_cmd, stderr);
        return bac_cli_error(cmd, BAC_EINPUT, "--aspect P is required (or --table)");
    }
    if (cs.scan)
        return scan(cmd, cs.aspect, cs.json);
    double p = cs.aspect;
    int nb = cs.nb, json = cs.json;
    bac_err err;
    bac_status st;
    bac_calib cb;
    st = nb ? bac_calibrate_line(p, nb, NULL, &cb, &err) : bac_calibrate_default(p, &cb, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    if (json) {
        print_json(calib_json(&cb));
    } else {
        bac_friction ref = bac_cylinder_friction(p);
        printf("%s", HEADER);
        print_calib(&cb);
        printf("cylinder friction (mu = 1, h = 1): parallel %.6f, perpendicular %.6f, "
               "rotation %.6f\n",
               ref.par, ref.perp, ref.rot);
        printf("use: --blobs-per-rod %d --blob-radius %.9f --blob-spacing %.9f\n",
               cb.layout.blobs_per_rod, cb.layout.blob_radius, cb.layout.blob_spacing);
    }
    return BAC_EXIT_OK;
}
